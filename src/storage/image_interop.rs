//! Conversions between owning textures and `image` buffers (feature `image`).
//! The colour space is chosen by the texel type: an `RgbaImage` becomes an
//! `OwnedTexture<Rgba8>` (linear) or an `OwnedTexture<Rgba8Srgb>` (sRGB),
//! as the caller names it; no conversion guesses.

use crate::error::Error;
use crate::format::texel::{R8, Rgba8, Rgba8Srgb, Rgba32F};
use crate::storage::build::BuildOptions;
use crate::storage::layout::Layout;
use crate::storage::owned::OwnedTexture;
use image::{GrayImage, ImageBuffer, Rgba32FImage, RgbaImage};

macro_rules! image_conversions {
    ($texel:ty, $image:ty, $from:ident, $from_with_layout:ident, $subpixel:ty, $what:literal) => {
        impl OwnedTexture<$texel> {
            #[doc = concat!("Build from an `", stringify!($image), "`, its pixels read as ", $what, ", in the default layout ([`Tiled`](crate::Tiled)).")]
            ///
            /// ```
            /// # use mipfilter::*;
            #[doc = concat!("let image = image::", stringify!($image), "::new(4, 2);")]
            #[doc = concat!("let texture = OwnedTexture::<", stringify!($texel), ">::", stringify!($from), "(&image, BuildOptions::default()).unwrap();")]
            /// assert_eq!((texture.width(), texture.height(), texture.level_count()), (4, 2, 3));
            /// let level1 = texture.level_image(1).unwrap();
            /// assert_eq!(level1.dimensions(), (2, 1));
            /// ```
            pub fn $from(image: &$image, options: BuildOptions) -> Result<Self, Error> {
                Self::$from_with_layout(image, options)
            }
        }

        impl<L: Layout> OwnedTexture<$texel, L> {
            #[doc = concat!("Build from an `", stringify!($image), "`, its pixels read as ", $what, ", in layout `L`.")]
            ///
            /// ```
            /// # use mipfilter::*;
            #[doc = concat!("let image = image::", stringify!($image), "::new(4, 2);")]
            #[doc = concat!("let texture = OwnedTexture::<", stringify!($texel), ", Linear>::", stringify!($from_with_layout), "(&image, BuildOptions::default()).unwrap();")]
            /// assert_eq!(texture.level_count(), 3);
            /// ```
            pub fn $from_with_layout(image: &$image, options: BuildOptions) -> Result<Self, Error> {
                let (width, height) = image.dimensions();
                // The buffer may be longer than its pixels; take exactly those.
                let needed = width as usize * height as usize;
                let channels = core::mem::size_of::<$texel>() / core::mem::size_of::<$subpixel>();
                let raw = image.as_raw();
                let pixels = raw.get(..needed * channels).unwrap_or(raw);
                let base: &[$texel] = bytemuck::try_cast_slice(pixels)
                    .map_err(|_| Error::BaseTooShort { needed, got: pixels.len() / channels })?;
                OwnedTexture::new_with_layout(base, width, height, width as usize, options)
            }

            /// Level `level` as an image buffer of the same kind.
            pub fn level_image(&self, level: usize) -> Result<ImageBuffer<<$image as ImageTexture>::Pixel, Vec<$subpixel>>, Error> {
                let levels = self.level_count();
                let info = *self.geometry().level(level).ok_or(Error::LevelOutOfRange { level, levels })?;
                let texels = self.level_to_vec(level)?;
                let raw: Vec<$subpixel> = bytemuck::cast_slice(&texels).to_vec();
                // The buffer holds exactly width * height pixels.
                ImageBuffer::from_raw(info.width, info.height, raw)
                    .ok_or(Error::OutputTooShort { needed: texels.len(), got: 0 })
            }
        }
    };
}

/// The pixel type of each supported image buffer.
pub trait ImageTexture {
    /// The buffer's pixel type.
    type Pixel: image::Pixel;
}
impl ImageTexture for RgbaImage {
    type Pixel = image::Rgba<u8>;
}
impl ImageTexture for GrayImage {
    type Pixel = image::Luma<u8>;
}
impl ImageTexture for Rgba32FImage {
    type Pixel = image::Rgba<f32>;
}

use alloc::vec::Vec;

image_conversions!(Rgba8, RgbaImage, from_rgba_image, from_rgba_image_with_layout, u8, "linear 8-bit RGBA");
image_conversions!(
    Rgba8Srgb,
    RgbaImage,
    from_rgba_image,
    from_rgba_image_with_layout,
    u8,
    "sRGB-encoded colour with linear alpha"
);
image_conversions!(R8, GrayImage, from_gray_image, from_gray_image_with_layout, u8, "linear 8-bit grey");
image_conversions!(Rgba32F, Rgba32FImage, from_rgba32f_image, from_rgba32f_image_with_layout, f32, "linear float RGBA");

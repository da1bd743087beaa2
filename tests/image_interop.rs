//! `image` interop (feature `image`): owning textures from `image` buffers,
//! the colour space named by the texel type, and levels read back into
//! buffers; both ways, each format.
#![cfg(feature = "image")]

use mipfilter::*;

#[test]
fn rgba_images_become_linear_or_srgb_textures_and_come_back() {
    let image = image::RgbaImage::from_fn(6, 4, |x, y| image::Rgba([(x * 40) as u8, (y * 60) as u8, 200, 255]));
    let linear = OwnedTexture::<Rgba8>::from_rgba_image(&image, BuildOptions::default()).unwrap();
    let srgb = OwnedTexture::<Rgba8Srgb, Linear>::from_rgba_image_with_layout(&image, BuildOptions::default()).unwrap();
    // Level 0 comes back byte for byte.
    assert_eq!(linear.level_image(0).unwrap(), image);
    assert_eq!(srgb.level_image(0).unwrap(), image);
    // The colour space is the type's: the same bytes decode differently.
    let (a, b) = (linear.texel(0, 5, 0).unwrap().to_linear(), srgb.texel(0, 5, 0).unwrap().to_linear());
    assert!((a[0] - 200.0 / 255.0).abs() < 1e-6, "{a:?}");
    assert!((b[0] - 0.5776).abs() < 1e-3, "{b:?}"); // sRGB 200 is about 0.578 linear
    // Level 1 (3x2) is the box average: in bytes for linear, in light for sRGB.
    let level1 = linear.level_image(1).unwrap();
    assert_eq!(level1.dimensions(), (3, 2));
    assert_eq!(level1.get_pixel(0, 0).0, [20, 30, 200, 255]);
    assert_eq!(srgb.level_image(1).unwrap().dimensions(), (3, 2));
    assert!(matches!(linear.level_image(9), Err(Error::LevelOutOfRange { level: 9, levels: 3 })));
}

#[test]
fn grey_and_float_images_round_trip() {
    let grey = image::GrayImage::from_fn(4, 4, |x, y| image::Luma([(x * 16 + y) as u8]));
    let texture = OwnedTexture::<R8>::from_gray_image(&grey, BuildOptions::default()).unwrap();
    assert_eq!(texture.level_image(0).unwrap(), grey);
    // Level 1 is 8.5, 40.5, 10.5, 42.5 rounded to even (8, 40, 10, 42); level 2 their mean, 25.
    assert_eq!(texture.level_image(1).unwrap().as_raw(), &[8, 40, 10, 42]);
    assert_eq!(texture.level_image(2).unwrap().get_pixel(0, 0).0, [25]);
    let float = image::Rgba32FImage::from_fn(2, 2, |x, y| image::Rgba([x as f32, y as f32, 0.5, 1.0]));
    let texture = OwnedTexture::<Rgba32F>::from_rgba32f_image(&float, BuildOptions::default()).unwrap();
    assert_eq!(texture.level_image(0).unwrap(), float);
    assert_eq!(texture.level_image(1).unwrap().get_pixel(0, 0).0, [0.5, 0.5, 0.5, 1.0]);
}

#[test]
fn an_empty_image_is_an_error() {
    let empty = image::RgbaImage::new(0, 3);
    assert_eq!(
        OwnedTexture::<Rgba8>::from_rgba_image(&empty, BuildOptions::default()).err(),
        Some(Error::ZeroDimension { width: 0, height: 3 })
    );
}

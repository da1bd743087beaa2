//! `OwnedTexture` (feature `alloc`): a texture that holds its own storage,
//! for engines that keep textures in their own structs. It samples through
//! the same [`Sampler`](crate::Sampler) entry points as the borrowed
//! [`Texture`] (both are [`AsTexture`]).

use crate::build::{BuildOptions, build_chain, generate_chain};
use crate::error::Error;
use crate::layout::{Geometry, Layout, Tiled};
use crate::texel::Texel;
use crate::texture::{AsTexture, Chain, Texture, check_base, sealed, summary};
use alloc::vec::Vec;

/// A texture and all its mip levels in storage it owns.
///
/// ```
/// use mipfilter::{BuildOptions, OwnedTexture, Rgba8, Sampler};
/// struct Material { albedo: OwnedTexture<Rgba8> } // storage and texture in one struct
/// let base = vec![Rgba8([255, 128, 0, 255]); 64 * 64];
/// let mut material = Material { albedo: OwnedTexture::new(&base, 64, 64, 64, BuildOptions::default())? };
/// let rgba = Sampler::TRILINEAR.sample_lod(&material.albedo, 0.5, 0.5, 2.0);
/// assert_eq!(rgba, [1.0, 128.0 / 255.0, 0.0, 1.0]);
/// // Paint level 0, then regenerate the levels below it.
/// *material.albedo.texel_mut(0, 0).unwrap() = Rgba8([0; 4]);
/// material.albedo.regenerate();
/// assert_eq!(material.albedo.level_count(), 7);
/// # Ok::<(), mipfilter::Error>(())
/// ```
pub struct OwnedTexture<T: Texel, L: Layout = Tiled> {
    texels: Vec<T>,
    chain: Chain<T, L>,
    options: BuildOptions,
}

impl<T: Texel, L: Layout> Clone for OwnedTexture<T, L> {
    fn clone(&self) -> Self {
        OwnedTexture { texels: self.texels.clone(), chain: self.chain, options: self.options }
    }
}

impl<T: Texel, L: Layout> core::fmt::Debug for OwnedTexture<T, L> {
    /// A summary (size, format, layout, levels), never the texels.
    fn fmt(&self, f: &mut core::fmt::Formatter<'_>) -> core::fmt::Result {
        summary::<T, L>(f, "OwnedTexture", self.chain.geometry())
    }
}

impl<T: Texel, L: Layout> sealed::Sealed for OwnedTexture<T, L> {}

impl<T: Texel, L: Layout> AsTexture for OwnedTexture<T, L> {
    type Texel = T;
    type Layout = L;
    #[inline(always)]
    fn as_texture(&self) -> Texture<'_, T, L> {
        self.chain.texture(&self.texels)
    }
}

impl<T: Texel, L: Layout> OwnedTexture<T, L> {
    /// Build from a row-major `width x height` base (rows `stride` texels
    /// apart): allocate the storage, lay level 0 out and generate every
    /// level. Sizes are checked before anything is allocated, and an
    /// allocation the allocator refuses is `Error::AllocationFailed`.
    ///
    /// ```
    /// use mipfilter::{BuildOptions, Error, OwnedTexture, R8};
    /// let too_wide = OwnedTexture::<R8>::new(&[], 70_000, 1, 70_000, BuildOptions::default());
    /// assert!(matches!(too_wide, Err(Error::TooLarge { .. })));
    /// ```
    pub fn new(base: &[T], width: u32, height: u32, stride: usize, options: BuildOptions) -> Result<Self, Error> {
        let chain = Chain::<T, L>::new(width, height)?;
        check_base(base, width, height, stride)?;
        let mut texels = allocate::<T>(chain.required_len())?;
        build_chain::<T, L>(base, stride, &mut texels, chain.geometry(), options);
        Ok(OwnedTexture { texels, chain, options })
    }

    /// The borrowed view (what [`AsTexture::as_texture`] gives).
    #[inline]
    #[must_use]
    pub fn texture(&self) -> Texture<'_, T, L> {
        self.as_texture()
    }

    /// Width of level 0.
    #[inline]
    #[must_use]
    pub fn width(&self) -> u32 {
        self.chain.geometry().level_clamped(0).width
    }

    /// Height of level 0.
    ///
    /// ```
    /// # use mipfilter::*;
    /// let t = OwnedTexture::<R8>::new(&[R8(0); 6], 3, 2, 3, BuildOptions::default()).unwrap();
    /// assert_eq!((t.width(), t.height()), (3, 2));
    /// ```
    #[inline]
    #[must_use]
    pub fn height(&self) -> u32 {
        self.chain.geometry().level_clamped(0).height
    }

    /// Number of mip levels.
    #[inline]
    #[must_use]
    pub fn level_count(&self) -> usize {
        self.chain.geometry().level_count()
    }

    /// The chain's geometry.
    #[inline]
    #[must_use]
    pub fn geometry(&self) -> &Geometry {
        self.chain.geometry()
    }

    /// Texel `(x, y)` of `level`, if it exists.
    ///
    /// ```
    /// # use mipfilter::*;
    /// let t = OwnedTexture::<R8>::new(&[R8(0), R8(255)], 2, 1, 2, BuildOptions::default()).unwrap();
    /// assert_eq!(t.texel(1, 0, 0), Some(R8(128)));
    /// ```
    #[inline]
    #[must_use]
    pub fn texel(&self, level: usize, x: u32, y: u32) -> Option<T> {
        self.as_texture().texel(level, x, y)
    }

    /// Copy `level` out as row-major texels into `out` (see [`Texture::read_level`]).
    pub fn read_level(&self, level: usize, out: &mut [T]) -> Result<(), Error> {
        self.as_texture().read_level(level, out)
    }

    /// `level` as a new row-major `Vec`.
    ///
    /// ```
    /// # use mipfilter::*;
    /// let t = OwnedTexture::<R8, Linear>::new(&[R8(0), R8(4), R8(8), R8(12)], 2, 2, 2, BuildOptions::default()).unwrap();
    /// assert_eq!(t.level_to_vec(1).unwrap(), [R8(6)]);
    /// ```
    pub fn level_to_vec(&self, level: usize) -> Result<Vec<T>, Error> {
        let levels = self.level_count();
        let info = self.geometry().level(level).ok_or(Error::LevelOutOfRange { level, levels })?;
        let mut out = allocate::<T>(info.width as usize * info.height as usize)?;
        self.read_level(level, &mut out)?;
        Ok(out)
    }

    /// Texel `(x, y)` of level 0, to edit in place; call
    /// [`OwnedTexture::regenerate`] afterwards to bring the levels below up
    /// to date.
    #[must_use]
    pub fn texel_mut(&mut self, x: u32, y: u32) -> Option<&mut T> {
        let index = self.chain.texel_index(x, y)?;
        self.texels.get_mut(index)
    }

    /// Replace level 0 with a row-major image of the same size and
    /// regenerate every level.
    ///
    /// ```
    /// # use mipfilter::*;
    /// let mut t = OwnedTexture::<R8>::new(&[R8(0); 4], 2, 2, 2, BuildOptions::default()).unwrap();
    /// t.write_level0(&[R8(40); 4], 2).unwrap();
    /// assert_eq!(t.texel(1, 0, 0), Some(R8(40)));
    /// ```
    pub fn write_level0(&mut self, base: &[T], stride: usize) -> Result<(), Error> {
        self.chain.build(base, stride, &mut self.texels, self.options)
    }

    /// Generate levels 1 and below again from level 0.
    pub fn regenerate(&mut self) {
        generate_chain::<T, L>(&mut self.texels, self.chain.geometry().levels(), self.options);
    }

    /// The whole storage, in layout order.
    #[inline]
    #[must_use]
    pub fn texels(&self) -> &[T] {
        &self.texels
    }

    /// The storage, given up.
    #[must_use]
    pub fn into_texels(self) -> Vec<T> {
        self.texels
    }
}

/// `len` zeroed texels, or `Error::AllocationFailed` (never an abort).
pub(crate) fn allocate<T: Texel>(len: usize) -> Result<Vec<T>, Error> {
    let mut texels = Vec::new();
    texels.try_reserve_exact(len).map_err(|_| Error::AllocationFailed { texels: len })?;
    texels.resize(len, T::zeroed());
    Ok(texels)
}

#[cfg(test)]
mod tests {
    use super::allocate;
    use crate::{Error, R8, Rgba32F};

    /// A refused allocation is a typed error, not an abort (the bad-input
    /// table's row): far more than any address space holds.
    #[test]
    fn a_refused_allocation_is_an_error() {
        let texels = usize::MAX / 8;
        assert_eq!(allocate::<Rgba32F>(texels).err(), Some(Error::AllocationFailed { texels }));
        assert_eq!(allocate::<R8>(3).map(|v| v.len()), Ok(3));
    }
}

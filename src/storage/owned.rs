//! `OwnedTexture` (feature `alloc`): a texture that holds its own storage,
//! for engines that keep textures in their own structs. It samples through
//! the same [`Sampler`](crate::Sampler) entry points as the borrowed
//! [`Texture`] (both are texture kinds, `TextureKind`), and the owning
//! arrays, cube maps and volumes likewise.

use crate::error::Error;
use crate::format::texel::Texel;
use crate::storage::array::{ArrayShape, TextureArray};
use crate::storage::build::{BuildOptions, build_chain, generate_chain};
use crate::storage::cube::{CubeFace, CubeTexture, cube_shape};
use crate::storage::layout::{Geometry, Layout, Tiled};
use crate::storage::texture::{Chain, Texture, check_base, check_stacked_base, summary};
use crate::storage::volume::{Volume, VolumeGeometry, generate_volume};
use alloc::vec::Vec;

/// A texture and all its mip levels in storage it owns.
///
/// ```
/// use mipfilter::{BuildOptions, Lod, OwnedTexture, Rgba8, Sampler};
/// struct Material { albedo: OwnedTexture<Rgba8> } // storage and texture in one struct
/// let base = vec![Rgba8([255, 128, 0, 255]); 64 * 64];
/// let mut material = Material { albedo: OwnedTexture::new(&base, 64, 64, 64, BuildOptions::default())? };
/// let rgba = Sampler::TRILINEAR.sample(&material.albedo, [0.5, 0.5], Lod::At(2.0));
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

impl<T: Texel> OwnedTexture<T> {
    /// [`OwnedTexture::new_with_layout`] in the default layout, [`Tiled`]:
    /// the texel type comes from `base`, so nothing needs annotating.
    ///
    /// ```
    /// use mipfilter::{BuildOptions, Lod, OwnedTexture, Rgba8Srgb, Sampler};
    /// let pixels = vec![Rgba8Srgb([255, 255, 255, 255]); 64 * 64];
    /// let texture = OwnedTexture::new(&pixels, 64, 64, 64, BuildOptions::default())?;
    /// assert_eq!(Sampler::TRILINEAR.sample(&texture, [0.5, 0.5], Lod::Base), [1.0; 4]);
    /// # Ok::<(), mipfilter::Error>(())
    /// ```
    pub fn new(base: &[T], width: u32, height: u32, stride: usize, options: BuildOptions) -> Result<Self, Error> {
        Self::new_with_layout(base, width, height, stride, options)
    }
}

impl<T: Texel, L: Layout> OwnedTexture<T, L> {
    /// Build from a row-major `width x height` base (rows `stride` texels
    /// apart) in layout `L`: allocate the storage, lay level 0 out and
    /// generate every level. Sizes are checked before anything is allocated, and an
    /// allocation the allocator refuses is `Error::AllocationFailed`.
    ///
    /// ```
    /// use mipfilter::{BuildOptions, Error, OwnedTexture, R8};
    /// let too_wide = OwnedTexture::<R8>::new(&[], 70_000, 1, 70_000, BuildOptions::default());
    /// assert!(matches!(too_wide, Err(Error::TooLarge { .. })));
    /// ```
    pub fn new_with_layout(
        base: &[T],
        width: u32,
        height: u32,
        stride: usize,
        options: BuildOptions,
    ) -> Result<Self, Error> {
        let chain = Chain::<T, L>::of_levels(width, height, options.level_count)?;
        check_base(base, width, height, stride)?;
        let mut texels = allocate::<T>(chain.required_len())?;
        build_chain::<T, L>(base, stride, &mut texels, chain.geometry(), options);
        Ok(OwnedTexture { texels, chain, options })
    }

    /// The borrowed view.
    #[inline]
    #[must_use]
    pub fn texture(&self) -> Texture<'_, T, L> {
        self.chain.texture(&self.texels)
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
        self.texture().texel(level, x, y)
    }

    /// Copy `level` out as row-major texels into `out` (see [`Texture::read_level`]).
    pub fn read_level(&self, level: usize, out: &mut [T]) -> Result<(), Error> {
        self.texture().read_level(level, out)
    }

    /// `level` as a new row-major `Vec`.
    ///
    /// ```
    /// # use mipfilter::*;
    /// let t = OwnedTexture::<R8, Linear>::new_with_layout(&[R8(0), R8(4), R8(8), R8(12)], 2, 2, 2, BuildOptions::default()).unwrap();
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

/// A texture array (see [`TextureArray`]) in storage it owns.
///
/// ```
/// use mipfilter::{BuildOptions, Lod, OwnedTextureArray, R8, Sampler};
/// let base = [[R8(0); 4], [R8(200); 4]].concat(); // two 2x2 layers, stacked
/// let mut atlas = OwnedTextureArray::<R8>::new(&base, 2, 2, 2, 2, BuildOptions::default())?;
/// assert!((Sampler::TRILINEAR.sample(&atlas.array().layer_at(1.0), [0.5, 0.5], Lod::Base)[0] - 200.0 / 255.0).abs() < 1e-6);
/// *atlas.texel_mut(1, 0, 0).unwrap() = R8(0);
/// atlas.regenerate();
/// assert_eq!(atlas.array().layer(1).unwrap().texel(1, 0, 0), Some(R8(150)));
/// # Ok::<(), mipfilter::Error>(())
/// ```
pub struct OwnedTextureArray<T: Texel, L: Layout = Tiled> {
    texels: Vec<T>,
    shape: ArrayShape<T, L>,
    options: BuildOptions,
}

impl<T: Texel, L: Layout> Clone for OwnedTextureArray<T, L> {
    fn clone(&self) -> Self {
        OwnedTextureArray { texels: self.texels.clone(), shape: self.shape, options: self.options }
    }
}

impl<T: Texel, L: Layout> core::fmt::Debug for OwnedTextureArray<T, L> {
    /// A summary (size, format, layout, levels, layers), never the texels.
    fn fmt(&self, f: &mut core::fmt::Formatter<'_>) -> core::fmt::Result {
        summary::<T, L>(f, "OwnedTextureArray", self.shape.chain.geometry())?;
        write!(f, " x {} layers", self.shape.layers)
    }
}

impl<T: Texel> OwnedTextureArray<T> {
    /// [`OwnedTextureArray::new_with_layout`] in the default layout, [`Tiled`].
    ///
    /// ```
    /// use mipfilter::{BuildOptions, OwnedTextureArray, R8};
    /// let layers = [R8(10), R8(10), R8(10), R8(10), R8(90), R8(90), R8(90), R8(90)]; // two 2x2
    /// let array = OwnedTextureArray::new(&layers, 2, 2, 2, 2, BuildOptions::default())?;
    /// assert_eq!(array.array().layer(1).unwrap().texel(1, 0, 0), Some(R8(90)));
    /// # Ok::<(), mipfilter::Error>(())
    /// ```
    pub fn new(
        base: &[T],
        width: u32,
        height: u32,
        layers: u32,
        stride: usize,
        options: BuildOptions,
    ) -> Result<Self, Error> {
        Self::new_with_layout(base, width, height, layers, stride, options)
    }
}

impl<T: Texel, L: Layout> OwnedTextureArray<T, L> {
    /// Build from `layers` stacked row-major images in layout `L` (as
    /// [`TextureArray::build_with_layout`]); sizes are checked before
    /// anything is allocated.
    ///
    /// ```
    /// use mipfilter::{BuildOptions, Error, OwnedTextureArray, R8};
    /// let too_many = OwnedTextureArray::<R8>::new(&[], 1, 1, 5000, 1, BuildOptions::default());
    /// assert!(matches!(too_many, Err(Error::LayerCount { layers: 5000, max: 2048 })));
    /// ```
    pub fn new_with_layout(
        base: &[T],
        width: u32,
        height: u32,
        layers: u32,
        stride: usize,
        options: BuildOptions,
    ) -> Result<Self, Error> {
        let shape = ArrayShape::<T, L>::new(width, height, layers, options.level_count)?;
        shape.check_base(base, stride)?;
        let mut texels = allocate::<T>(shape.len)?;
        shape.build(base, stride, &mut texels, options)?;
        Ok(OwnedTextureArray { texels, shape, options })
    }

    /// The borrowed view: sample it, or its layers.
    #[inline]
    #[must_use]
    pub fn array(&self) -> TextureArray<'_, T, L> {
        self.shape.view(&self.texels)
    }

    /// Texel `(x, y)` of level 0 of `layer`, to edit in place; call
    /// [`OwnedTextureArray::regenerate`] afterwards.
    #[must_use]
    pub fn texel_mut(&mut self, layer: u32, x: u32, y: u32) -> Option<&mut T> {
        if layer >= self.shape.layers {
            return None;
        }
        let index = self.shape.chain.texel_index(x, y)? + layer as usize * self.shape.layer_len();
        self.texels.get_mut(index)
    }

    /// Generate every layer's levels 1 and below again from level 0.
    pub fn regenerate(&mut self) {
        // The storage has the shape's length: this cannot fail.
        let _ = self.shape.generate(&mut self.texels, self.options);
    }

    /// The storage, given up.
    #[must_use]
    pub fn into_texels(self) -> Vec<T> {
        self.texels
    }
}

/// A cube map or cube-map array (see [`CubeTexture`]) in storage it owns.
///
/// ```
/// use mipfilter::{BuildOptions, CubeFace, Lod, OwnedCubeTexture, R8, Sampler};
/// let base: Vec<R8> = (0..6).flat_map(|k| [R8(40 * k); 4]).collect();
/// let mut sky = OwnedCubeTexture::<R8>::new(&base, 2, 1, 2, BuildOptions::default())?;
/// *sky.texel_mut(0, CubeFace::NegativeZ, 0, 0).unwrap() = R8(0);
/// sky.regenerate();
/// assert_eq!(sky.cube().face(0, CubeFace::NegativeZ).unwrap().texel(1, 0, 0), Some(R8(150)));
/// assert_eq!(Sampler::NEAREST.sample(&sky.cube(), [0.0, 1.0, 0.0], Lod::Base)[0], 80.0 / 255.0);
/// # Ok::<(), mipfilter::Error>(())
/// ```
pub struct OwnedCubeTexture<T: Texel, L: Layout = Tiled> {
    faces: OwnedTextureArray<T, L>,
}

impl<T: Texel, L: Layout> Clone for OwnedCubeTexture<T, L> {
    fn clone(&self) -> Self {
        OwnedCubeTexture { faces: self.faces.clone() }
    }
}

impl<T: Texel, L: Layout> core::fmt::Debug for OwnedCubeTexture<T, L> {
    /// A summary (face size, format, layout, levels, cubes), never the texels.
    fn fmt(&self, f: &mut core::fmt::Formatter<'_>) -> core::fmt::Result {
        summary::<T, L>(f, "OwnedCubeTexture", self.faces.shape.chain.geometry())?;
        write!(f, " x {} cubes", self.faces.shape.layers / 6)
    }
}

impl<T: Texel> OwnedCubeTexture<T> {
    /// [`OwnedCubeTexture::new_with_layout`] in the default layout, [`Tiled`].
    ///
    /// ```
    /// use mipfilter::{BuildOptions, Lod, OwnedCubeTexture, R8, Sampler};
    /// let faces: Vec<R8> = (0..6).flat_map(|k| [R8(40 * k); 4]).collect(); // six 2x2 faces
    /// let sky = OwnedCubeTexture::new(&faces, 2, 1, 2, BuildOptions::default())?;
    /// assert_eq!(Sampler::NEAREST.sample(&sky.cube(), [0.0, 1.0, 0.0], Lod::Base)[0], 80.0 / 255.0);
    /// # Ok::<(), mipfilter::Error>(())
    /// ```
    pub fn new(base: &[T], size: u32, cubes: u32, stride: usize, options: BuildOptions) -> Result<Self, Error> {
        Self::new_with_layout(base, size, cubes, stride, options)
    }
}

impl<T: Texel, L: Layout> OwnedCubeTexture<T, L> {
    /// Build from stacked face images in layout `L` (as
    /// [`CubeTexture::build_with_layout`]); sizes are checked before
    /// anything is allocated.
    ///
    /// ```
    /// use mipfilter::{BuildOptions, Error, OwnedCubeTexture, R8};
    /// let err = OwnedCubeTexture::<R8>::new(&[R8(0); 6], 1, 0, 1, BuildOptions::default()).err();
    /// assert_eq!(err, Some(Error::LayerCount { layers: 0, max: 2048 }));
    /// ```
    pub fn new_with_layout(
        base: &[T],
        size: u32,
        cubes: u32,
        stride: usize,
        options: BuildOptions,
    ) -> Result<Self, Error> {
        let shape = cube_shape::<T, L>(size, size, cubes, options.level_count)?;
        shape.check_base(base, stride)?;
        let mut texels = allocate::<T>(shape.len)?;
        shape.build(base, stride, &mut texels, options)?;
        Ok(OwnedCubeTexture { faces: OwnedTextureArray { texels, shape, options } })
    }

    /// The borrowed view.
    #[inline]
    #[must_use]
    pub fn cube(&self) -> CubeTexture<'_, T, L> {
        CubeTexture::from_array(self.faces.array())
    }

    /// Texel `(x, y)` of level 0 of face `face` of cube `cube`, to edit in
    /// place; call [`OwnedCubeTexture::regenerate`] afterwards.
    #[must_use]
    pub fn texel_mut(&mut self, cube: u32, face: CubeFace, x: u32, y: u32) -> Option<&mut T> {
        let layer = cube.checked_mul(6)?.checked_add(face.index() as u32)?;
        self.faces.texel_mut(layer, x, y)
    }

    /// Generate every face's levels 1 and below again from level 0.
    pub fn regenerate(&mut self) {
        self.faces.regenerate();
    }

    /// The storage, given up.
    #[must_use]
    pub fn into_texels(self) -> Vec<T> {
        self.faces.into_texels()
    }
}

/// A 3D texture (see [`Volume`]) and all its levels in storage it owns.
///
/// ```
/// use mipfilter::{BuildOptions, Lod, OwnedVolume, R32F, Sampler};
/// let base: Vec<R32F> = (0..8).map(|k| R32F(k as f32)).collect(); // 2x2x2
/// let mut fog = OwnedVolume::<R32F>::new(&base, 2, 2, 2, 2, BuildOptions::default())?;
/// assert_eq!(Sampler::TRILINEAR.sample(&fog, [0.5; 3], Lod::At(1.0))[0], 3.5); // the 1x1x1 mean
/// *fog.texel_mut(0, 0, 0).unwrap() = R32F(8.0);
/// fog.regenerate();
/// assert_eq!(fog.volume().texel(1, 0, 0, 0), Some(R32F(4.5)));
/// # Ok::<(), mipfilter::Error>(())
/// ```
pub struct OwnedVolume<T: Texel, L: Layout = Tiled> {
    texels: Vec<T>,
    geometry: VolumeGeometry,
    options: BuildOptions,
    layout: core::marker::PhantomData<L>,
}

impl<T: Texel, L: Layout> Clone for OwnedVolume<T, L> {
    fn clone(&self) -> Self {
        OwnedVolume {
            texels: self.texels.clone(),
            geometry: self.geometry,
            options: self.options,
            layout: core::marker::PhantomData,
        }
    }
}

impl<T: Texel, L: Layout> core::fmt::Debug for OwnedVolume<T, L> {
    /// A summary (size, levels), never the texels.
    fn fmt(&self, f: &mut core::fmt::Formatter<'_>) -> core::fmt::Result {
        write!(f, "Owned{:?}", self.volume())
    }
}

impl<T: Texel> OwnedVolume<T> {
    /// [`OwnedVolume::new_with_layout`] in the default layout, [`Tiled`].
    ///
    /// ```
    /// use mipfilter::{BuildOptions, Error, OwnedVolume, R8};
    /// let fog = OwnedVolume::<R8>::new(&[R8(9); 8], 2, 2, 2, 2, BuildOptions::default())?;
    /// assert_eq!(fog.volume().level_count(), 2);
    /// # Ok::<(), Error>(())
    /// ```
    pub fn new(
        base: &[T],
        width: u32,
        height: u32,
        depth: u32,
        stride: usize,
        options: BuildOptions,
    ) -> Result<Self, Error> {
        Self::new_with_layout(base, width, height, depth, stride, options)
    }
}

impl<T: Texel, L: Layout> OwnedVolume<T, L> {
    /// Build from a row-major volume in layout `L` (as
    /// [`Volume::build_with_layout`]); sizes are checked before anything is
    /// allocated.
    ///
    /// ```
    /// use mipfilter::{BuildOptions, Error, OwnedVolume, R8};
    /// let err = OwnedVolume::<R8>::new(&[R8(0); 4], 2, 2, 2, 2, BuildOptions::default()).err();
    /// assert_eq!(err, Some(Error::BaseTooShort { needed: 8, got: 4 }));
    /// ```
    pub fn new_with_layout(
        base: &[T],
        width: u32,
        height: u32,
        depth: u32,
        stride: usize,
        options: BuildOptions,
    ) -> Result<Self, Error> {
        let geometry = VolumeGeometry::partial::<L>(width, height, depth, options.level_count)?;
        check_stacked_base(base, width, height, depth, stride)?;
        let mut texels = allocate::<T>(geometry.len())?;
        Volume::<T, L>::build_with_layout(base, width, height, depth, stride, &mut texels, options)?;
        Ok(OwnedVolume { texels, geometry, options, layout: core::marker::PhantomData })
    }

    /// The borrowed view.
    #[inline]
    #[must_use]
    pub fn volume(&self) -> Volume<'_, T, L> {
        Volume::from_parts(&self.texels, self.geometry)
    }

    /// Texel `(x, y, z)` of level 0, to edit in place; call
    /// [`OwnedVolume::regenerate`] afterwards.
    #[must_use]
    pub fn texel_mut(&mut self, x: u32, y: u32, z: u32) -> Option<&mut T> {
        let index = self.geometry.texel_index::<L>(0, x, y, z)?;
        self.texels.get_mut(index)
    }

    /// Generate levels 1 and below again from level 0.
    pub fn regenerate(&mut self) {
        generate_volume::<T, L>(&mut self.texels, &self.geometry, self.options.alpha);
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

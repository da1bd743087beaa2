//! Cube maps (spec section 15): six square faces in Vulkan's order, stored as
//! a texture array of six layers per cube. The rules that map a direction to
//! a face, transform derivatives and read across edges are the sampler
//! stage's (`sampler/cube.rs`).

use crate::error::Error;
use crate::format::texel::Texel;
use crate::storage::array::{ArrayShape, TextureArray, layer_index};
use crate::storage::build::BuildOptions;
use crate::storage::layout::{Geometry, Layout, Tiled, level_count};
use crate::storage::texture::{Texture, summary};

/// A cube-map face, in Vulkan's layer order.
///
/// ```
/// use mipfilter::CubeFace;
/// assert_eq!(CubeFace::ALL[3], CubeFace::NegativeY);
/// assert_eq!(CubeFace::NegativeY.index(), 3);
/// ```
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub enum CubeFace {
    /// +X, layer 0.
    PositiveX,
    /// -X, layer 1.
    NegativeX,
    /// +Y, layer 2.
    PositiveY,
    /// -Y, layer 3.
    NegativeY,
    /// +Z, layer 4.
    PositiveZ,
    /// -Z, layer 5.
    NegativeZ,
}

impl CubeFace {
    /// The six faces in layer order.
    pub const ALL: [CubeFace; 6] = [
        CubeFace::PositiveX,
        CubeFace::NegativeX,
        CubeFace::PositiveY,
        CubeFace::NegativeY,
        CubeFace::PositiveZ,
        CubeFace::NegativeZ,
    ];

    /// The face's layer within its cube (0 to 5).
    #[inline]
    #[must_use]
    pub const fn index(self) -> usize {
        self as usize
    }
}

/// A cube map, or an array of `cubes` cube maps: six square mip chains per
/// cube, face `f` of cube `c` at layer `6 c + f` of a [`TextureArray`].
/// Every [`Sampler`](crate::Sampler) operation but fetch takes it at a
/// direction (its first cube; [`CubeTexture::as_cube_array`] for all of
/// them); filtering is seamless.
///
/// ```
/// use mipfilter::{BuildOptions, CubeTexture, Lod, R8, Sampler};
/// // Six 2x2 faces, face k filled with 40 k.
/// let base: Vec<R8> = (0..6).flat_map(|k| [R8(40 * k); 4]).collect();
/// let mut storage = vec![R8(0); CubeTexture::<R8>::required_len(2, 1)];
/// let cube = CubeTexture::<R8>::build(&base, 2, 1, 2, &mut storage, BuildOptions::default())?;
/// // Straight down -Y (face 3) reads 120.
/// assert!((Sampler::BILINEAR.sample(&cube, [0.0, -1.0, 0.0], Lod::Base)[0] - 120.0 / 255.0).abs() < 1e-6);
/// # Ok::<(), mipfilter::Error>(())
/// ```
pub struct CubeTexture<'a, T: Texel, L: Layout = Tiled> {
    array: TextureArray<'a, T, L>,
}

impl<T: Texel, L: Layout> Clone for CubeTexture<'_, T, L> {
    fn clone(&self) -> Self {
        *self
    }
}
impl<T: Texel, L: Layout> Copy for CubeTexture<'_, T, L> {}

impl<T: Texel, L: Layout> core::fmt::Debug for CubeTexture<'_, T, L> {
    /// A summary (face size, format, layout, levels, cubes), never the texels.
    fn fmt(&self, f: &mut core::fmt::Formatter<'_>) -> core::fmt::Result {
        summary::<T, L>(f, "CubeTexture", self.array.geometry())?;
        write!(f, " x {} cubes", self.cubes())
    }
}

/// The array shape of `cubes` cubes of `size x size` faces of their first
/// `levels` levels (`None`: the full chain), checked.
pub(crate) fn cube_shape<T: Texel, L: Layout>(
    width: u32,
    height: u32,
    cubes: u32,
    levels: Option<usize>,
) -> Result<ArrayShape<T, L>, Error> {
    if width != height {
        return Err(Error::NotSquare { width, height });
    }
    // The size is checked before the count (ArrayShape::new's order); a
    // count past u32 saturates, which the layer check rejects.
    ArrayShape::new(width, height, cubes.saturating_mul(6), levels)
}

impl<'a, T: Texel> CubeTexture<'a, T> {
    /// [`CubeTexture::build_with_layout`] in the default layout, [`Tiled`].
    ///
    /// ```
    /// use mipfilter::{BuildOptions, CubeTexture, Lod, R8, Sampler, Tiled};
    /// let faces: Vec<R8> = (0..6).flat_map(|k| [R8(40 * k); 4]).collect(); // six 2x2 faces
    /// let mut storage = vec![R8(0); 6 * Tiled::required_len(2, 2)]; // six faces' chains
    /// let cube = CubeTexture::build(&faces, 2, 1, 2, &mut storage, BuildOptions::default())?;
    /// assert_eq!(Sampler::NEAREST.sample(&cube, [0.0, -1.0, 0.0], Lod::Base)[0], 120.0 / 255.0);
    /// # Ok::<(), mipfilter::Error>(())
    /// ```
    pub fn build(
        base: &[T],
        size: u32,
        cubes: u32,
        stride: usize,
        storage: &'a mut [T],
        options: BuildOptions,
    ) -> Result<Self, Error> {
        Self::build_with_layout(base, size, cubes, stride, storage, options)
    }

    /// [`CubeTexture::build_faces_with_layout`] in the default layout, [`Tiled`].
    ///
    /// ```
    /// use mipfilter::{BuildOptions, CubeTexture, Error, R8};
    /// let mut storage = vec![R8(0); 256];
    /// let bad = CubeTexture::build_faces(&[R8(0); 48], 4, 2, 1, 4, &mut storage, BuildOptions::default());
    /// assert!(matches!(bad, Err(Error::NotSquare { width: 4, height: 2 })));
    /// ```
    pub fn build_faces(
        base: &[T],
        width: u32,
        height: u32,
        cubes: u32,
        stride: usize,
        storage: &'a mut [T],
        options: BuildOptions,
    ) -> Result<Self, Error> {
        Self::build_faces_with_layout(base, width, height, cubes, stride, storage, options)
    }

    /// [`CubeTexture::from_levels_with_layout`] in the default layout, [`Tiled`].
    ///
    /// ```
    /// use mipfilter::{CubeFace, CubeTexture, R8};
    /// let texels: Vec<R8> = (0..6).map(R8).collect(); // one cube of 1x1 faces
    /// let cube = CubeTexture::from_levels(&texels, 1, 1)?;
    /// assert_eq!(cube.face(0, CubeFace::NegativeZ).unwrap().texel(0, 0, 0), Some(R8(5)));
    /// # Ok::<(), mipfilter::Error>(())
    /// ```
    pub fn from_levels(storage: &'a [T], size: u32, cubes: u32) -> Result<Self, Error> {
        Self::from_levels_with_layout(storage, size, cubes)
    }

    /// [`CubeTexture::from_partial_levels_with_layout`] in the default layout, [`Tiled`].
    ///
    /// ```
    /// use mipfilter::{CubeTexture, Lod, R8, Sampler};
    /// // One cube of 16x16 faces without mips (a point light's shadow map).
    /// let faces: Vec<R8> = (0..6).flat_map(|k| [R8(40 * k); 256]).collect();
    /// let cube = CubeTexture::from_partial_levels(&faces, 16, 1, 1)?;
    /// assert_eq!(cube.level_count(), 1);
    /// assert_eq!(Sampler::TRILINEAR.sample(&cube, [0.0, 0.0, -1.0], Lod::At(2.0))[0], 200.0 / 255.0);
    /// # Ok::<(), mipfilter::Error>(())
    /// ```
    pub fn from_partial_levels(storage: &'a [T], size: u32, cubes: u32, levels: usize) -> Result<Self, Error> {
        Self::from_partial_levels_with_layout(storage, size, cubes, levels)
    }
}

impl<'a, T: Texel, L: Layout> CubeTexture<'a, T, L> {
    /// Texels `cubes` cubes of `size x size` faces need (0 for a size or
    /// count the crate rejects: more than `MAX_LAYERS / 6` cubes).
    ///
    /// ```
    /// use mipfilter::{CubeTexture, R8, Linear};
    /// assert_eq!(CubeTexture::<R8, Linear>::required_len(2, 1), 6 * 5);
    /// ```
    #[must_use]
    pub const fn required_len(size: u32, cubes: u32) -> usize {
        Self::required_len_partial(size, cubes, level_count(size, size))
    }

    /// Texels `cubes` cubes of `size x size` faces of their first `levels`
    /// levels need (0 for a size, count or level count the crate rejects).
    ///
    /// ```
    /// use mipfilter::{CubeTexture, R8, Linear};
    /// assert_eq!(CubeTexture::<R8, Linear>::required_len_partial(2, 1, 1), 6 * 4);
    /// ```
    #[must_use]
    pub const fn required_len_partial(size: u32, cubes: u32, levels: usize) -> usize {
        match cubes.checked_mul(6) {
            Some(layers) => TextureArray::<T, L>::required_len_partial(size, size, layers, levels),
            None => 0,
        }
    }

    /// Lay the faces' row-major images into `storage` and generate every
    /// level of every face: face `f` of cube `c` starts at texel
    /// `(6 c + f) * stride * size` of `base` (the faces stacked in
    /// [`CubeFace`] order), rows `stride` texels apart. Row 0 of a face is
    /// `t = 0`, column 0 is `s = 0`.
    ///
    /// ```
    /// use mipfilter::{BuildOptions, CubeTexture, Error, R8};
    /// let mut short = [R8(0); 8];
    /// let bad = CubeTexture::<R8>::build(&[R8(0); 24], 2, 1, 2, &mut short, BuildOptions::default());
    /// assert!(matches!(bad, Err(Error::StorageTooShort { got: 8, .. })));
    /// ```
    pub fn build_with_layout(
        base: &[T],
        size: u32,
        cubes: u32,
        stride: usize,
        storage: &'a mut [T],
        options: BuildOptions,
    ) -> Result<Self, Error> {
        Self::build_faces_with_layout(base, size, size, cubes, stride, storage, options)
    }

    /// [`CubeTexture::build_with_layout`] from faces of `width x height`: an
    /// `Error::NotSquare` unless they are square (for callers holding
    /// images of unchecked sizes).
    ///
    /// ```
    /// use mipfilter::{BuildOptions, CubeTexture, Error, R8};
    /// let mut storage = vec![R8(0); 256];
    /// let bad = CubeTexture::<R8>::build_faces(&[R8(0); 48], 4, 2, 1, 4, &mut storage, BuildOptions::default());
    /// assert!(matches!(bad, Err(Error::NotSquare { width: 4, height: 2 })));
    /// ```
    pub fn build_faces_with_layout(
        base: &[T],
        width: u32,
        height: u32,
        cubes: u32,
        stride: usize,
        storage: &'a mut [T],
        options: BuildOptions,
    ) -> Result<Self, Error> {
        let shape = cube_shape::<T, L>(width, height, cubes, options.level_count)?;
        shape.build(base, stride, storage, options)?;
        Ok(CubeTexture { array: shape.view(storage) })
    }

    /// Wrap a buffer that already holds every level of every face, in layout `L`.
    pub fn from_levels_with_layout(storage: &'a [T], size: u32, cubes: u32) -> Result<Self, Error> {
        let shape = cube_shape::<T, L>(size, size, cubes, None)?;
        shape.check_storage(storage.len())?;
        Ok(CubeTexture { array: shape.view(storage) })
    }

    /// Wrap a buffer that holds the first `levels` levels of every face's
    /// chain, in layout `L` (a partial chain, Vulkan's `mipLevels`): from 1
    /// to the full chain, else [`Error::LevelCount`]; the storage needs
    /// [`CubeTexture::required_len_partial`] texels.
    ///
    /// ```
    /// use mipfilter::{CubeTexture, Error, R8, Linear};
    /// let faces = [R8(0); 6 * 4]; // 2x2 faces: at most 2 levels
    /// let bad = CubeTexture::<R8, Linear>::from_partial_levels_with_layout(&faces, 2, 1, 3);
    /// assert_eq!(bad.err(), Some(Error::LevelCount { levels: 3, max: 2 }));
    /// ```
    pub fn from_partial_levels_with_layout(
        storage: &'a [T],
        size: u32,
        cubes: u32,
        levels: usize,
    ) -> Result<Self, Error> {
        let shape = cube_shape::<T, L>(size, size, cubes, Some(levels))?;
        shape.check_storage(storage.len())?;
        Ok(CubeTexture { array: shape.view(storage) })
    }

    /// The faces as a texture array (layer `6 c + f`), for the owning form.
    #[cfg(feature = "alloc")]
    pub(crate) fn from_array(array: TextureArray<'a, T, L>) -> Self {
        CubeTexture { array }
    }

    /// How many cubes.
    #[inline]
    #[must_use]
    pub fn cubes(&self) -> u32 {
        self.array.layers() / 6
    }

    /// The face size (level 0).
    #[inline]
    #[must_use]
    pub fn size(&self) -> u32 {
        self.array.width()
    }

    /// Levels of each face's chain.
    #[inline]
    #[must_use]
    pub fn level_count(&self) -> usize {
        self.array.level_count()
    }

    /// One face's chain geometry.
    #[inline]
    #[must_use]
    pub fn geometry(&self) -> &Geometry {
        self.array.geometry()
    }

    /// The faces as a texture array of `6 * cubes` layers.
    #[inline]
    #[must_use]
    pub fn as_array(&self) -> &TextureArray<'a, T, L> {
        &self.array
    }

    /// Face `face` of cube `cube` as a texture, `None` past the last cube.
    ///
    /// ```
    /// # use mipfilter::{CubeFace, CubeTexture, R8, Linear};
    /// let texels: Vec<R8> = (0..6).map(R8).collect(); // one cube of 1x1 faces
    /// let cube = CubeTexture::<R8, Linear>::from_levels_with_layout(&texels, 1, 1).unwrap();
    /// assert_eq!(cube.face(0, CubeFace::PositiveZ).unwrap().texel(0, 0, 0), Some(R8(4)));
    /// ```
    #[inline]
    #[must_use]
    pub fn face(&self, cube: u32, face: CubeFace) -> Option<Texture<'a, T, L>> {
        (cube < self.cubes()).then(|| self.array.layer_unchecked(cube * 6 + face.index() as u32))
    }

    /// The cube a cube-array layer coordinate selects
    /// (`clamp(round_ties_even(l), 0, cubes - 1)`), as a one-cube texture.
    ///
    /// ```
    /// # use mipfilter::{CubeFace, CubeTexture, R8, Linear};
    /// let texels: Vec<R8> = (0..12).map(R8).collect(); // two cubes of 1x1 faces
    /// let cubes = CubeTexture::<R8, Linear>::from_levels_with_layout(&texels, 1, 2).unwrap();
    /// assert_eq!(cubes.cube_at(0.9).face(0, CubeFace::PositiveX).unwrap().texel(0, 0, 0), Some(R8(6)));
    /// ```
    #[must_use]
    pub fn cube_at(&self, coordinate: f32) -> CubeTexture<'a, T, L> {
        let cube = layer_index(coordinate, self.cubes()) as usize;
        let len = self.array.layer_len();
        let texels = self.array.texels();
        let start = cube.saturating_mul(6 * len).min(texels.len());
        let end = start.saturating_add(6 * len).min(texels.len());
        // Six layers of the same chain: the shape is valid.
        let one = TextureArray::from_parts(&texels[start..end], self.array, 6);
        CubeTexture { array: one }
    }

    /// The whole array of cubes as the texture kind whose coordinates are
    /// `[x, y, z, cube]` (a `samplerCubeArray`); the cube map itself
    /// samples its first cube.
    ///
    /// ```
    /// use mipfilter::{CubeTexture, Linear, Lod, R8, Sampler};
    /// let texels: Vec<R8> = (0..12).map(R8).collect(); // two cubes of 1x1 faces
    /// let cubes = CubeTexture::<R8, Linear>::from_levels_with_layout(&texels, 1, 2).unwrap();
    /// // -Y (face 3) of cube 1: texel 9.
    /// let c = Sampler::NEAREST.sample(&cubes.as_cube_array(), [0.0, -1.0, 0.0, 1.0], Lod::Base);
    /// assert_eq!(c[0], 9.0 / 255.0);
    /// ```
    #[must_use]
    pub fn as_cube_array(&self) -> CubeArray<'a, T, L> {
        CubeArray { cubes: *self }
    }

    /// Face `face` of cube 0 (the one a single cube has).
    #[inline]
    pub(crate) fn face_of_first(&self, face: CubeFace) -> Texture<'a, T, L> {
        self.array.layer_unchecked(face.index() as u32)
    }
}

/// A [`CubeTexture`]'s cubes as one texture kind (GLSL's `samplerCubeArray`):
/// coordinates `[x, y, z, cube]`, the cube coordinate rounded and clamped as
/// an array's layer ([`layer_index`]). Made by [`CubeTexture::as_cube_array`].
///
/// ```
/// # use mipfilter::{CubeTexture, Linear, R8};
/// # let texels: Vec<R8> = (0..12).map(R8).collect();
/// # let cubes = CubeTexture::<R8, Linear>::from_levels_with_layout(&texels, 1, 2).unwrap();
/// assert_eq!(cubes.as_cube_array().cubes(), 2);
/// ```
pub struct CubeArray<'a, T: Texel, L: Layout = Tiled> {
    cubes: CubeTexture<'a, T, L>,
}

impl<T: Texel, L: Layout> Clone for CubeArray<'_, T, L> {
    fn clone(&self) -> Self {
        *self
    }
}
impl<T: Texel, L: Layout> Copy for CubeArray<'_, T, L> {}

impl<T: Texel, L: Layout> core::fmt::Debug for CubeArray<'_, T, L> {
    fn fmt(&self, f: &mut core::fmt::Formatter<'_>) -> core::fmt::Result {
        f.debug_struct("CubeArray").field("cubes", &self.cubes).finish()
    }
}

impl<'a, T: Texel, L: Layout> CubeArray<'a, T, L> {
    /// How many cubes.
    #[inline]
    #[must_use]
    pub fn cubes(&self) -> u32 {
        self.cubes.cubes()
    }

    /// The cube a cube coordinate selects (as [`CubeTexture::cube_at`]).
    ///
    /// ```
    /// # use mipfilter::{CubeFace, CubeTexture, Linear, R8};
    /// # let texels: Vec<R8> = (0..12).map(R8).collect();
    /// # let cubes = CubeTexture::<R8, Linear>::from_levels_with_layout(&texels, 1, 2).unwrap();
    /// let second = cubes.as_cube_array().cube_at(7.0); // clamped to the last cube
    /// assert_eq!(second.face(0, CubeFace::PositiveX).unwrap().texel(0, 0, 0), Some(R8(6)));
    /// ```
    #[inline]
    #[must_use]
    pub fn cube_at(&self, coordinate: f32) -> CubeTexture<'a, T, L> {
        self.cubes.cube_at(coordinate)
    }

    /// Cube `index` (in range: a [`layer_index`] result).
    #[inline]
    pub(crate) fn cube(&self, index: u32) -> CubeTexture<'a, T, L> {
        self.cubes.cube_at(index as f32)
    }
}

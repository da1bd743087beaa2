//! Cube maps (spec section 15): six square faces in Vulkan's order, stored as
//! a texture array of six layers per cube; the direction-to-face rule, the
//! derivative transform and the rule that reads across a face's edges.

use crate::array::{ArrayShape, TextureArray, layer_index};
use crate::build::BuildOptions;
use crate::error::Error;
use crate::layout::{Geometry, Layout, Tiled};
use crate::lod_math::LodFloat;
use crate::texel::Texel;
use crate::texture::{Texture, summary};
use wide::f32x4;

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

/// Which axis (0 = x, 1 = y, 2 = z) and sign each face coordinate takes from
/// a direction: Vulkan's major-axis table ("Cube Map Face Selection").
#[derive(Clone, Copy)]
struct FaceAxes {
    /// The major axis and its sign (`ma`).
    major: (usize, f32),
    /// `sc = sign * r[axis]`.
    s: (usize, f32),
    /// `tc = sign * r[axis]`.
    t: (usize, f32),
}

/// The table, one row per face in layer order.
const FACE_AXES: [FaceAxes; 6] = [
    FaceAxes { major: (0, 1.0), s: (2, -1.0), t: (1, -1.0) },
    FaceAxes { major: (0, -1.0), s: (2, 1.0), t: (1, -1.0) },
    FaceAxes { major: (1, 1.0), s: (0, 1.0), t: (2, 1.0) },
    FaceAxes { major: (1, -1.0), s: (0, 1.0), t: (2, -1.0) },
    FaceAxes { major: (2, 1.0), s: (0, 1.0), t: (1, -1.0) },
    FaceAxes { major: (2, -1.0), s: (0, -1.0), t: (1, -1.0) },
];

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

    #[inline]
    fn axes(self) -> FaceAxes {
        FACE_AXES[self.index()]
    }

    /// The face whose major axis is `axis` with `positive` sign.
    #[inline]
    fn of_axis(axis: usize, positive: bool) -> CubeFace {
        CubeFace::ALL[2 * axis.min(2) + usize::from(!positive)]
    }
}

/// Where a direction meets the cube: the face, and the face coordinates
/// `s, t` in `[0, 1]` (Vulkan's `s = (sc / |ma| + 1) / 2`, `t` alike).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct CubeCoords {
    /// The face the direction selects.
    pub face: CubeFace,
    /// Face coordinate along the face's `s` axis.
    pub s: f32,
    /// Face coordinate along the face's `t` axis.
    pub t: f32,
    /// `|ma|`, the major component's magnitude (0 for a zero direction).
    pub major: f32,
}

/// Face selection on any float type (one sample, or four lanes): the face
/// index (0 to 5, as a float), `s`, `t` and `|ma|`, by [`cube_coords`]'s rule.
#[inline(always)]
pub(crate) fn face_coords<F: LodFloat>(direction: [F; 3]) -> [F; 4] {
    let (zero, one) = (F::splat(0.0), F::splat(1.0));
    let [x, y, z] = sanitise(direction);
    let abs = |c: F| F::select(c.lt(zero), zero - c, c);
    let (ax, ay, az) = (abs(x), abs(y), abs(z));
    // Ties to x before y before z.
    let x_major = ay.le(ax) & az.le(ax);
    let y_major = !x_major & az.le(ay);
    let major_value = F::select(x_major, x, F::select(y_major, y, z));
    let negative = major_value.lt(zero);
    let axis = F::select(x_major, zero, F::select(y_major, one, F::splat(2.0)));
    let face = axis + axis + F::select(negative, one, zero);
    let ma = abs(major_value);
    // (sc, tc) by the face's row of Vulkan's table: one select per face.
    let (r, minus_r) = ([x, y, z], [zero - x, zero - y, zero - z]);
    let signed = |(axis, sign): (usize, f32)| if sign > 0.0 { r[axis] } else { minus_r[axis] };
    // The +axis and -axis rows of each major axis, chosen by sign, then by
    // axis (z's where neither x nor y is major).
    let by_sign = |axis: usize, pick: fn(&FaceAxes) -> (usize, f32)| {
        let (plus, minus) = (&FACE_AXES[2 * axis], &FACE_AXES[2 * axis + 1]);
        F::select(negative, signed(pick(minus)), signed(pick(plus)))
    };
    let by_axis = |pick: fn(&FaceAxes) -> (usize, f32)| {
        F::select(x_major, by_sign(0, pick), F::select(y_major, by_sign(1, pick), by_sign(2, pick)))
    };
    let (sc, tc) = (by_axis(|axes| axes.s), by_axis(|axes| axes.t));
    let degenerate = ma.eq(zero);
    let safe_ma = F::select(degenerate, one, ma);
    let half = F::splat(0.5);
    let s = F::select(degenerate, half, half * (sc / safe_ma + one));
    let t = F::select(degenerate, half, half * (tc / safe_ma + one));
    [face, s, t, ma]
}

/// Face selection (spec section 15, Vulkan's "Cube Map Face Selection"): the
/// component of largest magnitude picks the face, ties to x before y before
/// z. NaN components read as 0; where any component is infinite, the
/// infinite ones read as ±1 and the finite ones as 0; the zero direction
/// reads the centre of +X (`s = t = 0.5`).
///
/// ```
/// use mipfilter::{cube_coords, CubeFace};
/// let c = cube_coords([1.0, 0.0, 0.0]);
/// assert_eq!((c.face, c.s, c.t), (CubeFace::PositiveX, 0.5, 0.5));
/// // +X's s runs towards -Z, its t towards -Y.
/// let c = cube_coords([1.0, -0.5, -0.5]);
/// assert_eq!((c.face, c.s, c.t), (CubeFace::PositiveX, 0.75, 0.75));
/// assert_eq!(cube_coords([0.0, 0.0, 0.0]).s, 0.5);
/// ```
#[must_use]
pub fn cube_coords(direction: [f32; 3]) -> CubeCoords {
    let [face, s, t, major] = face_coords(direction);
    // The face index is 0.0 to 5.0: exact.
    CubeCoords { face: CubeFace::ALL[(face as usize).min(5)], s, t, major }
}

/// [`cube_coords`] of four directions at once (the batches' face selection).
#[inline(always)]
pub(crate) fn cube_coords4(directions: [[f32; 3]; 4]) -> [CubeCoords; 4] {
    // Written out: array maps of closures here cost a call per element.
    let [d0, d1, d2, d3] = directions;
    let lanes = [
        f32x4::from([d0[0], d1[0], d2[0], d3[0]]),
        f32x4::from([d0[1], d1[1], d2[1], d3[1]]),
        f32x4::from([d0[2], d1[2], d2[2], d3[2]]),
    ];
    let [face, s, t, major] = face_coords(lanes);
    let (face, s, t, major) = (face.to_array(), s.to_array(), t.to_array(), major.to_array());
    let lane =
        |k: usize| CubeCoords { face: CubeFace::ALL[(face[k] as usize).min(5)], s: s[k], t: t[k], major: major[k] };
    [lane(0), lane(1), lane(2), lane(3)]
}

/// The direction as the face rule reads it: NaN components as 0; where any
/// component is infinite, the infinite ones as ±1 and the finite ones as 0.
#[inline(always)]
fn sanitise<F: LodFloat>(direction: [F; 3]) -> [F; 3] {
    let (zero, one) = (F::splat(0.0), F::splat(1.0));
    let [x, y, z] = direction;
    let (x, y, z) = (F::select(x.is_nan(), zero, x), F::select(y.is_nan(), zero, y), F::select(z.is_nan(), zero, z));
    let any_infinite = !(x.is_finite() & y.is_finite() & z.is_finite());
    let sign = |c: F| F::select(c.lt(zero), F::splat(-1.0), one);
    let unit = |c: F| F::select(any_infinite, F::select(c.is_finite(), zero, sign(c)), c);
    [unit(x), unit(y), unit(z)]
}

/// A direction derivative (`d(x, y, z)` along one screen axis) as the
/// derivative of the face coordinates `(ds, dt)` (Vulkan's "Cube Map
/// Derivative Transformation"): `ds = (|ma| dsc - sc dma) / (2 ma^2)`,
/// `dt` alike, where `dma` is the derivative of `|ma|`. A zero direction
/// gives infinite derivatives (the coarsest level).
///
/// ```
/// use mipfilter::{cube_coords, cube_derivative};
/// let dir = [1.0, 0.0, 0.0];
/// // Moving along -Z on +X's centre moves s at half the rate.
/// assert_eq!(cube_derivative(dir, &cube_coords(dir), [0.0, 0.0, -0.5]), [0.25, 0.0]);
/// ```
#[must_use]
pub fn cube_derivative(direction: [f32; 3], coords: &CubeCoords, derivative: [f32; 3]) -> [f32; 2] {
    let r = sanitise(direction);
    let axes = coords.face.axes();
    let ma = coords.major;
    if ma == 0.0 {
        return [f32::INFINITY; 2];
    }
    let dma = axes.major.1 * derivative[axes.major.0];
    let along = |(axis, sign): (usize, f32)| {
        let (c, dc) = (sign * r[axis], sign * derivative[axis]);
        (ma * dc - c * dma) / (2.0 * ma * ma)
    };
    [along(axes.s), along(axes.t)]
}

/// The texel a face's texel `(i, j)` reads when it lies outside the face on
/// exactly one axis (spec section 15, Vulkan's "Cube Map Edge Handling"):
/// the texel of the face that the direction through `(i, j)`'s centre meets.
/// For a texel one step outside an edge that is the adjacent face's texel
/// along the shared edge (Vulkan's edge table); further out (the taps of a
/// long anisotropic footprint) it is where the direction lands.
///
/// Computed exactly in integers: in units of half a texel on a face `n`
/// texels wide, the centre of `(i, j)` is `2i + 1 - n`, `2j + 1 - n` along
/// `s` and `t` and `n` along the major axis.
///
/// ```
/// use mipfilter::{cube_texel_across_edge, CubeFace};
/// // Left of +X's column 0 (towards +Z) is +Z's last column, same row.
/// assert_eq!(cube_texel_across_edge(CubeFace::PositiveX, -1, 2, 4), (CubeFace::PositiveZ, 3, 2));
/// // Above +X's row 0 (towards +Y) is +Y's last column.
/// assert_eq!(cube_texel_across_edge(CubeFace::PositiveX, 1, -1, 4), (CubeFace::PositiveY, 3, 2));
/// ```
#[must_use]
pub fn cube_texel_across_edge(face: CubeFace, i: i32, j: i32, size: u32) -> (CubeFace, u32, u32) {
    let n = i64::from(size.max(1));
    let axes = face.axes();
    let mut r = [0i64; 3];
    // sign * r[axis] = c, so r[axis] = sign * c (signs are ±1).
    let place = |r: &mut [i64; 3], (axis, sign): (usize, f32), c: i64| r[axis] = if sign > 0.0 { c } else { -c };
    place(&mut r, axes.major, n);
    place(&mut r, axes.s, 2 * i64::from(i) + 1 - n);
    place(&mut r, axes.t, 2 * i64::from(j) + 1 - n);
    let (ax, ay, az) = (r[0].abs(), r[1].abs(), r[2].abs());
    let axis = if ax >= ay && ax >= az {
        0
    } else if ay >= az {
        1
    } else {
        2
    };
    let target = CubeFace::of_axis(axis, r[axis] > 0);
    let new = target.axes();
    let major = r[axis].abs();
    let texel = |(axis, sign): (usize, f32)| {
        let c = if sign > 0.0 { r[axis] } else { -r[axis] };
        // floor(n (c / major + 1) / 2), c in [-major, major]: in [0, n].
        let index = (n * (c + major)).div_euclid(2 * major);
        index.clamp(0, n - 1) as u32
    };
    (target, texel(new.s), texel(new.t))
}

/// A cube map, or an array of `cubes` cube maps: six square mip chains per
/// cube, face `f` of cube `c` at layer `6 c + f` of a [`TextureArray`].
/// Sample it with [`Sampler::sample_cube`](crate::Sampler::sample_cube) and
/// its relatives; filtering is seamless.
///
/// ```
/// use mipfilter::{BuildOptions, CubeTexture, R8, Sampler};
/// // Six 2x2 faces, face k filled with 40 k.
/// let base: Vec<R8> = (0..6).flat_map(|k| [R8(40 * k); 4]).collect();
/// let mut storage = vec![R8(0); CubeTexture::<R8>::required_len(2, 1)];
/// let cube = CubeTexture::<R8>::build(&base, 2, 1, 2, &mut storage, BuildOptions::default())?;
/// // Straight down -Y (face 3) reads 120.
/// assert!((Sampler::BILINEAR.sample_cube(&cube, [0.0, -1.0, 0.0])[0] - 120.0 / 255.0).abs() < 1e-6);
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

/// The array shape of `cubes` cubes of `size x size` faces, checked.
pub(crate) fn cube_shape<T: Texel, L: Layout>(width: u32, height: u32, cubes: u32) -> Result<ArrayShape<T, L>, Error> {
    if width != height {
        return Err(Error::NotSquare { width, height });
    }
    // The size is checked before the count (ArrayShape::new's order); a
    // count past u32 saturates, which the layer check rejects.
    ArrayShape::new(width, height, cubes.saturating_mul(6))
}

impl<'a, T: Texel> CubeTexture<'a, T> {
    /// [`CubeTexture::build_with_layout`] in the default layout, [`Tiled`].
    ///
    /// ```
    /// use mipfilter::{BuildOptions, CubeTexture, R8, Sampler, Tiled};
    /// let faces: Vec<R8> = (0..6).flat_map(|k| [R8(40 * k); 4]).collect(); // six 2x2 faces
    /// let mut storage = vec![R8(0); 6 * Tiled::required_len(2, 2)]; // six faces' chains
    /// let cube = CubeTexture::build(&faces, 2, 1, 2, &mut storage, BuildOptions::default())?;
    /// assert_eq!(Sampler::NEAREST.sample_cube(&cube, [0.0, -1.0, 0.0])[0], 120.0 / 255.0);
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
        match cubes.checked_mul(6) {
            Some(layers) => TextureArray::<T, L>::required_len(size, size, layers),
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
        let shape = cube_shape::<T, L>(width, height, cubes)?;
        shape.build(base, stride, storage, options)?;
        Ok(CubeTexture { array: shape.view(storage) })
    }

    /// Wrap a buffer that already holds every level of every face, in layout `L`.
    pub fn from_levels_with_layout(storage: &'a [T], size: u32, cubes: u32) -> Result<Self, Error> {
        let shape = cube_shape::<T, L>(size, size, cubes)?;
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

    /// Face `face` of cube 0 (the one a single cube has).
    #[inline]
    pub(crate) fn face_of_first(&self, face: CubeFace) -> Texture<'a, T, L> {
        self.array.layer_unchecked(face.index() as u32)
    }
}

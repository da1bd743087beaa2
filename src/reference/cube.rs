//! Cube maps in the reference (spec section 15): face selection, the
//! derivative transform, then any 2D filter on the selected face read
//! through [`CubeFaceSource`], whose texels cross the face's edges.

use super::{Source, compare_reference, gather, sample_grad, sample_lod, source};
use crate::arrays::build4;
use crate::format::texel::Texel;
use crate::sampler::CompareOp;
use crate::sampler::Sampler;
use crate::sampler::cube::{cube_coords, cube_derivative, cube_texel_across_edge};
use crate::storage::cube::{CubeFace, CubeTexture};
use crate::storage::layout::{Geometry, Layout, Level};

/// One face of a cube (cube 0 of a [`CubeTexture`]) as the reference's
/// filters read it: texels inside the face are the face's; a texel outside
/// it on one axis is [`cube_texel_across_edge`]'s; a texel outside on both
/// axes (a corner) is the average of the three texels that meet there: the
/// face's corner texel and the two across its edges (Vulkan's rule). A
/// nearest filter clamps to the face instead ([`Source::read_nearest`]:
/// Vulkan's `CLAMP_TO_EDGE` for nearest filtering of cube maps). The
/// sampler's wrap modes, border and offsets do not apply (Vulkan: cube maps
/// filter seamlessly and take no offsets).
///
/// ```
/// use mipfilter::{reference::{self, CubeFaceSource}, CubeFace, CubeTexture, R32F, Linear, Sampler};
/// let texels: Vec<R32F> = (0..6).map(|k| R32F(k as f32)).collect(); // 1x1 faces
/// let cube = CubeTexture::<R32F, Linear>::from_levels_with_layout(&texels, 1, 1).unwrap();
/// let face = CubeFaceSource::new(&cube, CubeFace::PositiveX);
/// let level = *cube.geometry().level(0).unwrap();
/// // Left of +X is +Z (4); its top-left corner meets +Y (2) and +Z (4).
/// assert_eq!(reference::wrapped_texel(&Sampler::BILINEAR, &face, &level, -1, 0)[0], 4.0);
/// assert_eq!(reference::wrapped_texel(&Sampler::BILINEAR, &face, &level, -1, -1)[0], 2.0);
/// ```
#[derive(Clone, Copy, Debug)]
pub struct CubeFaceSource<'c, 'a, T: Texel, L: Layout> {
    cube: &'c CubeTexture<'a, T, L>,
    face: CubeFace,
}

impl<'c, 'a, T: Texel, L: Layout> CubeFaceSource<'c, 'a, T, L> {
    /// Face `face` of `cube`'s first cube.
    #[must_use]
    pub fn new(cube: &'c CubeTexture<'a, T, L>, face: CubeFace) -> Self {
        CubeFaceSource { cube, face }
    }

    /// Texel `(x, y)` of `level` of face `face`, decoded.
    #[inline]
    fn on_face(&self, face: CubeFace, level: &Level, x: u32, y: u32) -> [f32; 4] {
        self.cube.as_array().texel_of_layer(face.index() as u32, level, x, y).to_linear()
    }
}

/// Texel `(i, j)` of `level` of `face` read seamlessly, the texels
/// themselves from `texel(face, x, y)`: inside the face its own, outside on
/// one axis across the edge ([`cube_texel_across_edge`]), outside on both
/// the mean of the three that meet at the corner.
#[inline]
fn seamless(face: CubeFace, level: &Level, i: i32, j: i32, texel: impl Fn(CubeFace, u32, u32) -> [f32; 4]) -> [f32; 4] {
    let n = level.width;
    let last = n as i32 - 1;
    let inside = |c: i32| (0..=last).contains(&c);
    let across = |i: i32, j: i32| {
        let (face, x, y) = cube_texel_across_edge(face, i, j, n);
        texel(face, x, y)
    };
    match (inside(i), inside(j)) {
        // Both in range: the casts are exact.
        (true, true) => texel(face, i as u32, j as u32),
        (false, true) | (true, false) => across(i, j),
        (false, false) => {
            let (ci, cj) = (i.clamp(0, last), j.clamp(0, last));
            let corner = texel(face, ci as u32, cj as u32);
            let (a, b) = (across(i, cj), across(ci, j));
            build4(|c| (corner[c] + a[c] + b[c]) / 3.0)
        }
    }
}

/// The texel a nearest filter reads on a face: clamped to it.
#[inline]
fn clamped(level: &Level, i: i32, j: i32) -> (u32, u32) {
    let last = level.width.saturating_sub(1) as i32;
    // Clamped into 0..=last (a face is at most 2^16 wide): the casts are exact.
    (i.clamp(0, last) as u32, j.clamp(0, last) as u32)
}

impl<T: Texel, L: Layout> source::Sealed for CubeFaceSource<'_, '_, T, L> {}

impl<T: Texel, L: Layout> Source for CubeFaceSource<'_, '_, T, L> {
    #[inline]
    fn geometry(&self) -> &Geometry {
        self.cube.geometry()
    }
    #[inline]
    fn stored(&self, level: &Level, x: u32, y: u32) -> [f32; 4] {
        self.on_face(self.face, level, x, y)
    }
    fn read_nearest(&self, _sampler: &Sampler, level: &Level, i: i32, j: i32) -> [f32; 4] {
        let (x, y) = clamped(level, i, j);
        self.stored(level, x, y)
    }
    fn read(&self, _sampler: &Sampler, level: &Level, i: i32, j: i32) -> [f32; 4] {
        seamless(self.face, level, i, j, |face, x, y| self.on_face(face, level, x, y))
    }
}

/// A cube face whose every texel reads as its depth comparison (1 or 0, as
/// [`Compared`](super::Compared) reads a 2D texture): comparisons before
/// filtering, so a corner averages the three comparisons that meet there
/// (the cube maps' shadow samplers). A type of its own, so that the plain
/// face's reads pay nothing for it.
pub(crate) struct ComparedFace<'c, 'a, T: Texel, L: Layout> {
    face: CubeFaceSource<'c, 'a, T, L>,
    op: CompareOp,
    reference: f32,
}

impl<'c, 'a, T: Texel, L: Layout> ComparedFace<'c, 'a, T, L> {
    fn new(cube: &'c CubeTexture<'a, T, L>, face: CubeFace, op: CompareOp, reference: f32) -> Self {
        ComparedFace { face: CubeFaceSource::new(cube, face), op, reference: compare_reference::<T>(reference) }
    }

    #[inline]
    fn on_face(&self, face: CubeFace, level: &Level, x: u32, y: u32) -> [f32; 4] {
        let depth = self.face.on_face(face, level, x, y)[0];
        [if self.op.passes(self.reference, depth) { 1.0 } else { 0.0 }, 0.0, 0.0, 1.0]
    }
}

impl<T: Texel, L: Layout> source::Sealed for ComparedFace<'_, '_, T, L> {}

impl<T: Texel, L: Layout> Source for ComparedFace<'_, '_, T, L> {
    #[inline]
    fn geometry(&self) -> &Geometry {
        self.face.geometry()
    }
    #[inline]
    fn stored(&self, level: &Level, x: u32, y: u32) -> [f32; 4] {
        self.on_face(self.face.face, level, x, y)
    }
    fn read_nearest(&self, _sampler: &Sampler, level: &Level, i: i32, j: i32) -> [f32; 4] {
        let (x, y) = clamped(level, i, j);
        self.stored(level, x, y)
    }
    fn read(&self, _sampler: &Sampler, level: &Level, i: i32, j: i32) -> [f32; 4] {
        seamless(self.face.face, level, i, j, |face, x, y| self.on_face(face, level, x, y))
    }
}

/// [`sample_lod`] on a cube (its first cube): the face and face coordinates
/// of `direction` ([`cube_coords`]), then the filter on that face, seamless.
///
/// ```
/// use mipfilter::{reference, CubeTexture, R32F, Linear, Sampler};
/// let texels: Vec<R32F> = (0..6).map(|k| R32F(k as f32)).collect();
/// let cube = CubeTexture::<R32F, Linear>::from_levels_with_layout(&texels, 1, 1).unwrap();
/// assert_eq!(reference::sample_cube_lod(&Sampler::NEAREST, &cube, [0.0, 0.0, -2.0], 0.0)[0], 5.0);
/// ```
#[must_use]
pub fn sample_cube_lod<T: Texel, L: Layout>(
    sampler: &Sampler,
    cube: &CubeTexture<'_, T, L>,
    direction: [f32; 3],
    lod: f32,
) -> [f32; 4] {
    cube_lod(sampler, cube, direction, lod, None)
}

/// [`sample_cube_lod`] at LOD 0.
#[must_use]
pub fn sample_cube<T: Texel, L: Layout>(
    sampler: &Sampler,
    cube: &CubeTexture<'_, T, L>,
    direction: [f32; 3],
) -> [f32; 4] {
    sample_cube_lod(sampler, cube, direction, 0.0)
}

/// [`sample_grad`] on a cube: the direction's screen derivatives `ddx`,
/// `ddy` transformed to the selected face ([`cube_derivative`]), then the
/// 2D rule on the face (LOD, anisotropy, EWA), seamless.
///
/// ```
/// use mipfilter::{reference, CubeTexture, R32F, Linear, Sampler};
/// let texels: Vec<R32F> = (0..6).map(|k| R32F(k as f32)).collect();
/// let cube = CubeTexture::<R32F, Linear>::from_levels_with_layout(&texels, 1, 1).unwrap();
/// let c = reference::sample_cube_grad(&Sampler::TRILINEAR, &cube, [1.0, 0.0, 0.0], [0.0, 0.0, 0.1], [0.0, 0.1, 0.0]);
/// assert_eq!(c[0], 0.0); // the middle of +X's only texel
/// ```
#[must_use]
pub fn sample_cube_grad<T: Texel, L: Layout>(
    sampler: &Sampler,
    cube: &CubeTexture<'_, T, L>,
    direction: [f32; 3],
    ddx: [f32; 3],
    ddy: [f32; 3],
) -> [f32; 4] {
    cube_grad(sampler, cube, direction, ddx, ddy, None)
}

/// [`sample_cube_lod`], of depth comparisons against `compared` where given
/// (the cube maps' shadow samplers).
pub(crate) fn cube_lod<T: Texel, L: Layout>(
    sampler: &Sampler,
    cube: &CubeTexture<'_, T, L>,
    direction: [f32; 3],
    lod: f32,
    compared: Option<f32>,
) -> [f32; 4] {
    let coords = cube_coords(direction);
    match compared {
        None => sample_lod(sampler, &CubeFaceSource::new(cube, coords.face), coords.s, coords.t, lod),
        Some(r) => {
            let face = ComparedFace::new(cube, coords.face, sampler.compare_op(), r);
            sample_lod(sampler, &face, coords.s, coords.t, lod)
        }
    }
}

/// [`sample_cube_grad`], of depth comparisons against `compared` where given.
pub(crate) fn cube_grad<T: Texel, L: Layout>(
    sampler: &Sampler,
    cube: &CubeTexture<'_, T, L>,
    direction: [f32; 3],
    ddx: [f32; 3],
    ddy: [f32; 3],
    compared: Option<f32>,
) -> [f32; 4] {
    let coords = cube_coords(direction);
    let face_ddx = cube_derivative(direction, &coords, ddx);
    let face_ddy = cube_derivative(direction, &coords, ddy);
    let (s, t) = (coords.s, coords.t);
    match compared {
        None => sample_grad(sampler, &CubeFaceSource::new(cube, coords.face), s, t, face_ddx, face_ddy),
        Some(r) => {
            let face = ComparedFace::new(cube, coords.face, sampler.compare_op(), r);
            sample_grad(sampler, &face, s, t, face_ddx, face_ddy)
        }
    }
}

/// Gather on a cube map: [`gather`] on the face `direction` selects, its
/// footprint reading across the face's edges (a corner texel is the
/// average of the three that meet there); with `compared`, the four
/// comparisons against that reference by the sampler's
/// [`compare_op`](Sampler::compare_op) (each texel compared before a
/// corner's three are averaged).
///
/// ```
/// use mipfilter::{reference, CubeTexture, R32F, Linear, Sampler};
/// let texels: Vec<R32F> = (0..6).map(|k| R32F(k as f32)).collect(); // 1x1 faces
/// let cube = CubeTexture::<R32F, Linear>::from_levels_with_layout(&texels, 1, 1).unwrap();
/// // The centre of +X (0): (i0, j0) = (0, 0), its only texel; (i1, j0) is
/// // across its right edge, on -Z (5).
/// let g = reference::gather_cube(&Sampler::BILINEAR, &cube, [1.0, 0.0, 0.0], 0, None);
/// assert_eq!((g[3], g[2]), (0.0, 5.0));
/// ```
#[must_use]
pub fn gather_cube<T: Texel, L: Layout>(
    sampler: &Sampler,
    cube: &CubeTexture<'_, T, L>,
    direction: [f32; 3],
    component: usize,
    compared: Option<f32>,
) -> [f32; 4] {
    let coords = cube_coords(direction);
    match compared {
        None => gather(sampler, &CubeFaceSource::new(cube, coords.face), coords.s, coords.t, component),
        Some(r) => {
            let face = ComparedFace::new(cube, coords.face, sampler.compare_op(), r);
            gather(sampler, &face, coords.s, coords.t, 0)
        }
    }
}

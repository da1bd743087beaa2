//! The cube-map rules of the sampler stage (spec section 15): the
//! direction-to-face rule, the derivative transform and the rule that reads
//! across a face's edges. The faces' storage is `storage/cube.rs`.

use crate::sampler::lod_math::LodFloat;
use crate::storage::cube::CubeFace;
use wide::f32x4;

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

/// The row of [`FACE_AXES`] of `face`.
#[inline]
fn face_axes(face: CubeFace) -> FaceAxes {
    FACE_AXES[face.index()]
}

/// The face whose major axis is `axis` with `positive` sign.
#[inline]
fn face_of_axis(axis: usize, positive: bool) -> CubeFace {
    CubeFace::ALL[2 * axis.min(2) + usize::from(!positive)]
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
    let axes = face_axes(coords.face);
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
    let axes = face_axes(face);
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
    let target = face_of_axis(axis, r[axis] > 0);
    let new = face_axes(target);
    let major = r[axis].abs();
    let texel = |(axis, sign): (usize, f32)| {
        let c = if sign > 0.0 { r[axis] } else { -r[axis] };
        // floor(n (c / major + 1) / 2), c in [-major, major]: in [0, n].
        let index = (n * (c + major)).div_euclid(2 * major);
        index.clamp(0, n - 1) as u32
    };
    (target, texel(new.s), texel(new.t))
}

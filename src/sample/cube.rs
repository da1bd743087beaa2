//! The cube-map kinds: [`CubeTexture`] (its first cube; and the owning
//! `OwnedCubeTexture`) at a direction, and [`CubeArray`] at a direction and
//! a cube. A sample footprint that
//! stays inside its face on every level it reads is filtered by the 2D
//! kernels on that face (there, seamless filtering and clamping to the edge
//! read the same texels); one that reaches an edge goes through the
//! reference's seamless filter ([`reference::sample_cube_lod`] and
//! relatives). Batches send each run of consecutive samples on one face
//! through the 2D batch kernels.

use crate::arrays::Each;
use crate::format::texel::Texel;
use crate::kernel::Gathered;
use crate::reference;
use crate::sample::array::for_each_layer_run;
use crate::sample::query::{CompareKind, GatherKind, GatherOne, Many, One, Sealed, TextureKind, gathered_at};
use crate::sampler::cube::{CubeCoords, cube_coords, cube_coords4, cube_derivative};
use crate::sampler::lod::{AnisotropicPlan, LevelChoice, anisotropic_plan};
use crate::sampler::wrap::Wrap;
use crate::sampler::{Anisotropy, Filter, Precision, Sampler};
use crate::storage::cube::{CubeArray, CubeTexture};
use crate::storage::layout::{Geometry, Layout};
use core::ops::Range;

/// Samples a batch holds on its stack between kernel calls.
const RUN: usize = 64;

/// Where a footprint centre may lie on a face, per axis: `[low, high)`,
/// for every tap to stay inside the face on every level the filter may read
/// at `lambda` (the next coarser one included, so that the kernels'
/// rounding of lambda cannot step past the check).
///
/// A sampler that filters nearest within every level (mag and min) reads no
/// texel across an edge at all: Vulkan clamps nearest taps on cube maps to
/// the face (`CLAMP_TO_EDGE`), which is what the 2D kernels on the face do,
/// so every footprint counts as inside, however far its taps reach.
#[derive(Clone, Copy)]
struct Interior {
    low: f32,
    high: f32,
    clamps_to_face: bool,
}

impl Interior {
    fn new(sampler: &Sampler, geometry: &Geometry, lambda: f32) -> Self {
        if sampler.mag_filter() == Filter::Nearest && sampler.min_filter() == Filter::Nearest {
            return Interior { low: 0.0, high: 1.0, clamps_to_face: true };
        }
        let choice = LevelChoice::new(sampler, lambda, geometry.level_count());
        let coarsest = if lambda > 0.0 && sampler.uses_mips() { choice.level + 1 } else { choice.level };
        let n = geometry.level_clamped(coarsest).width as f32;
        // Nearest reads floor(s n) (inside for s in [0, 1)); bilinear
        // floor(s n - 0.5) and the texel after it.
        let margin = match choice.filter {
            Filter::Nearest => 0.0,
            Filter::Linear => 0.5 / n,
        };
        Interior { low: margin, high: 1.0 - margin, clamps_to_face: false }
    }

    /// Whether `(s, t)`, with taps up to `reach` either side, is inside.
    #[inline]
    fn holds(&self, s: f32, t: f32, reach: [f32; 2]) -> bool {
        if self.clamps_to_face {
            return true;
        }
        let within = |c: f32, reach: f32| c - reach >= self.low && c + reach < self.high;
        within(s, reach[0]) && within(t, reach[1])
    }
}

/// [`Interior`] at `lambda`, for one footprint.
fn inside_face(sampler: &Sampler, geometry: &Geometry, s: f32, t: f32, reach: [f32; 2], lambda: f32) -> bool {
    Interior::new(sampler, geometry, lambda).holds(s, t, reach)
}

impl Sampler {
    /// The sampler the 2D kernels use on a face: clamped to its edges, no
    /// offsets, `f32` arithmetic (the seamless path is the reference's).
    fn on_face(&self) -> Sampler {
        self.with_wrap(Wrap::ClampToEdge, Wrap::ClampToEdge).with_offset([0, 0]).with_precision(Precision::F32)
    }
}

impl<T: Texel, L: Layout> CubeTexture<'_, T, L> {
    /// One sample at an explicit LOD: on its face by the 2D kernels when
    /// its footprint stays inside the face, else seamlessly.
    fn sample_at_lod(&self, sampler: &Sampler, direction: [f32; 3], lod: f32) -> [f32; 4] {
        let coords = cube_coords(direction);
        if inside_face(sampler, self.geometry(), coords.s, coords.t, [0.0; 2], sampler.clamp_lambda(lod)) {
            self.face_of_first(coords.face).sample_one(&sampler.on_face(), [coords.s, coords.t], One::Lod(lod))
        } else {
            reference::sample_cube_lod(sampler, self, direction, lod)
        }
    }

    /// One sample with direction derivatives, transformed to the face as
    /// Vulkan does ([`cube_derivative`]).
    fn sample_at_grad(&self, sampler: &Sampler, direction: [f32; 3], ddx: [f32; 3], ddy: [f32; 3]) -> [f32; 4] {
        let coords = cube_coords(direction);
        let (face_ddx, face_ddy) = (cube_derivative(direction, &coords, ddx), cube_derivative(direction, &coords, ddy));
        if grad_inside_face(sampler, self, &coords, face_ddx, face_ddy) {
            let face = self.face_of_first(coords.face);
            face.sample_one(&sampler.on_face(), [coords.s, coords.t], One::Grad(face_ddx, face_ddy))
        } else {
            reference::sample_cube_grad(sampler, self, direction, ddx, ddy)
        }
    }
}

/// Whether the footprint of face derivatives stays inside the face (never
/// for EWA, which the reference filters).
fn grad_inside_face<T: Texel, L: Layout>(
    sampler: &Sampler,
    cube: &CubeTexture<'_, T, L>,
    coords: &CubeCoords,
    ddx: [f32; 2],
    ddy: [f32; 2],
) -> bool {
    if sampler.anisotropy() == Anisotropy::Ewa {
        return false;
    }
    let n = cube.size();
    let plan: AnisotropicPlan = anisotropic_plan(sampler, ddx, ddy, n, n, cube.level_count());
    // The taps sit within half the major axis either side.
    let reach = if plan.taps > 1 { plan.major.each(|m| 0.5 * m.abs()) } else { [0.0; 2] };
    inside_face(sampler, cube.geometry(), coords.s, coords.t, reach, plan.lambda)
}

/// The batches' loop: each sample's face and face coordinates; samples
/// inside their face gathered into runs on one face for the 2D batch
/// kernels, the others filtered one by one, seamlessly.
fn cube_runs<T: Texel, L: Layout>(
    sampler: &Sampler,
    cube: &CubeTexture<'_, T, L>,
    directions: &[[f32; 3]],
    out: &mut [[f32; 4]],
    lods: Many<'_, [f32; 3]>,
) {
    let face_sampler = sampler.on_face();
    let mut run = FaceRun::default();
    // One interior per distinct lambda (one for a batch at one LOD;
    // LODs repeat along a row).
    let mut last_interior: Option<(u32, Interior)> = None;
    for (chunk, group) in directions.chunks(4).enumerate() {
        // Face selection four at a time (the last chunk padded).
        let last = group.len() - 1;
        let padded = [group[0], group[1.min(last)], group[2.min(last)], group[3.min(last)]];
        let coords4 = cube_coords4(padded);
        for (j, (&direction, &coords)) in group.iter().zip(&coords4).enumerate() {
            let k = chunk * 4 + j;
            let lod = explicit_lod(lods, k);
            let (inside, derivatives) = match lods {
                Many::Grad(ddx, ddy) => {
                    let face_ddx = cube_derivative(direction, &coords, ddx[k]);
                    let face_ddy = cube_derivative(direction, &coords, ddy[k]);
                    (grad_inside_face(sampler, cube, &coords, face_ddx, face_ddy), Some((face_ddx, face_ddy)))
                }
                _ => {
                    let lambda = sampler.clamp_lambda(lod);
                    let interior = match last_interior {
                        Some((bits, interior)) if bits == lambda.to_bits() => interior,
                        _ => Interior::new(sampler, cube.geometry(), lambda),
                    };
                    last_interior = Some((lambda.to_bits(), interior));
                    (interior.holds(coords.s, coords.t, [0.0; 2]), None)
                }
            };
            if !inside {
                out[k] = match lods {
                    Many::Grad(ddx, ddy) => reference::sample_cube_grad(sampler, cube, direction, ddx[k], ddy[k]),
                    _ => reference::sample_cube_lod(sampler, cube, direction, lod),
                };
                continue;
            }
            if run.len == RUN || (run.len > 0 && run.face != coords.face.index()) {
                run.flush(&face_sampler, cube, lods, out);
            }
            if run.len == 0 {
                run.face = coords.face.index();
            }
            run.push(k, coords, lod, derivatives);
        }
    }
    run.flush(&face_sampler, cube, lods, out);
}

/// Sample `k`'s explicit LOD (0 with derivatives, where it is unused).
#[inline]
fn explicit_lod(lods: Many<'_, [f32; 3]>, k: usize) -> f32 {
    match lods {
        Many::Lod(lod) => lod,
        Many::PerSample(lods) => lods.get(k).copied().unwrap_or(0.0),
        Many::Grad(..) => 0.0,
    }
}

/// A direction difference: the derivative of a quad.
#[inline]
fn difference(a: [f32; 3], b: [f32; 3]) -> [f32; 3] {
    [b[0] - a[0], b[1] - a[1], b[2] - a[2]]
}

impl<T: Texel, L: Layout> Sealed for CubeTexture<'_, T, L> {}

/// A cube map: its first cube ([`CubeTexture::cube_at`] picks another,
/// [`CubeTexture::as_cube_array`] samples the array), at a direction.
/// Seamless: a footprint that crosses a face's edge reads the adjacent face
/// (spec section 15). Wrap modes, offsets and GPU precision do not apply.
impl<T: Texel, L: Layout> TextureKind for CubeTexture<'_, T, L> {
    type Coord = [f32; 3];
    type Deriv = [f32; 3];

    #[inline]
    fn sample_one(&self, sampler: &Sampler, direction: [f32; 3], lod: One<[f32; 3]>) -> [f32; 4] {
        match lod {
            One::Lod(lod) => self.sample_at_lod(sampler, direction, lod),
            One::Grad(ddx, ddy) => self.sample_at_grad(sampler, direction, ddx, ddy),
        }
    }

    fn sample_many(&self, sampler: &Sampler, directions: &[[f32; 3]], lods: Many<'_, [f32; 3]>, out: &mut [[f32; 4]]) {
        cube_runs(sampler, self, directions, out, lods);
    }

    #[inline]
    fn quad_derivatives(quad: &[[f32; 3]; 4]) -> ([f32; 3], [f32; 3]) {
        (difference(quad[0], quad[1]), difference(quad[0], quad[2]))
    }
}

/// Depth comparison on a cube map (point-light shadows): every texel the
/// seamless filter reads is compared, then filtered (the reference's path).
impl<T: Texel, L: Layout> CompareKind for CubeTexture<'_, T, L> {
    fn compare_one(&self, sampler: &Sampler, direction: [f32; 3], reference: f32, lod: One<[f32; 3]>) -> f32 {
        match lod {
            One::Lod(lod) => reference::cube_lod(sampler, self, direction, lod, Some(reference))[0],
            One::Grad(ddx, ddy) => reference::cube_grad(sampler, self, direction, ddx, ddy, Some(reference))[0],
        }
    }

    fn compare_many(
        &self,
        sampler: &Sampler,
        directions: &[[f32; 3]],
        references: &[f32],
        lods: Many<'_, [f32; 3]>,
        out: &mut [f32],
    ) {
        for (k, slot) in out.iter_mut().enumerate() {
            *slot = self.compare_one(sampler, directions[k], references[k], lods.at(k));
        }
    }
}

/// Gather on a cube map: the bilinear footprint's four texels on the face,
/// across its edges where it reaches them.
impl<T: Texel, L: Layout> GatherKind for CubeTexture<'_, T, L> {
    fn gather_one(&self, sampler: &Sampler, direction: [f32; 3], what: GatherOne) -> [f32; 4] {
        match what {
            GatherOne::Component(c) => reference::gather_cube(sampler, self, direction, c, None),
            GatherOne::Compared(r) => reference::gather_cube(sampler, self, direction, 0, Some(r)),
        }
    }

    fn gather_many(&self, sampler: &Sampler, directions: &[[f32; 3]], what: Gathered<'_>, out: &mut [[f32; 4]]) {
        for (k, slot) in out.iter_mut().enumerate() {
            *slot = self.gather_one(sampler, directions[k], gathered_at(what, k));
        }
    }
}

/// [`for_each_layer_run`] over a cube array's cubes, with each sample's direction.
fn cube_array_runs<'a, T: Texel, L: Layout>(
    cubes: &CubeArray<'a, T, L>,
    coords: &[[f32; 4]],
    mut run: impl FnMut(&CubeTexture<'a, T, L>, Range<usize>, &[[f32; 3]]),
) {
    let cube_of = |c: &[f32; 4]| c[3];
    let direction = |c: &[f32; 4]| [c[0], c[1], c[2]];
    for_each_layer_run(coords, cubes.cubes(), cube_of, direction, |cube, samples, directions| {
        run(&cubes.cube(cube), samples, directions)
    });
}

/// The direction and the cube of a cube array's coordinate.
#[inline]
fn split_cube<'a, T: Texel, L: Layout>(
    cubes: &CubeArray<'a, T, L>,
    [x, y, z, cube]: [f32; 4],
) -> (CubeTexture<'a, T, L>, [f32; 3]) {
    (cubes.cube_at(cube), [x, y, z])
}

impl<T: Texel, L: Layout> Sealed for CubeArray<'_, T, L> {}

/// A cube array: `[x, y, z, cube]`, the cube rounded as an array's layer
/// ([`layer_index`](crate::layer_index)), then the cube map's filter.
impl<T: Texel, L: Layout> TextureKind for CubeArray<'_, T, L> {
    type Coord = [f32; 4];
    type Deriv = [f32; 3];

    #[inline]
    fn sample_one(&self, sampler: &Sampler, coord: [f32; 4], lod: One<[f32; 3]>) -> [f32; 4] {
        let (cube, direction) = split_cube(self, coord);
        cube.sample_one(sampler, direction, lod)
    }

    fn sample_many(&self, sampler: &Sampler, coords: &[[f32; 4]], lods: Many<'_, [f32; 3]>, out: &mut [[f32; 4]]) {
        cube_array_runs(self, coords, |cube, run, directions| {
            cube.sample_many(sampler, directions, lods.slice(run.clone()), &mut out[run]);
        });
    }

    #[inline]
    fn quad_derivatives(quad: &[[f32; 4]; 4]) -> ([f32; 3], [f32; 3]) {
        let [a, b, c, _] = quad.each(|[x, y, z, _]| [x, y, z]);
        (difference(a, b), difference(a, c))
    }
}

impl<T: Texel, L: Layout> CompareKind for CubeArray<'_, T, L> {
    #[inline]
    fn compare_one(&self, sampler: &Sampler, coord: [f32; 4], reference: f32, lod: One<[f32; 3]>) -> f32 {
        let (cube, direction) = split_cube(self, coord);
        cube.compare_one(sampler, direction, reference, lod)
    }

    fn compare_many(
        &self,
        sampler: &Sampler,
        coords: &[[f32; 4]],
        references: &[f32],
        lods: Many<'_, [f32; 3]>,
        out: &mut [f32],
    ) {
        cube_array_runs(self, coords, |cube, run, directions| {
            cube.compare_many(sampler, directions, &references[run.clone()], lods.slice(run.clone()), &mut out[run]);
        });
    }
}

impl<T: Texel, L: Layout> GatherKind for CubeArray<'_, T, L> {
    #[inline]
    fn gather_one(&self, sampler: &Sampler, coord: [f32; 4], what: GatherOne) -> [f32; 4] {
        let (cube, direction) = split_cube(self, coord);
        cube.gather_one(sampler, direction, what)
    }

    fn gather_many(&self, sampler: &Sampler, coords: &[[f32; 4]], what: Gathered<'_>, out: &mut [[f32; 4]]) {
        for (k, slot) in out.iter_mut().enumerate() {
            *slot = self.gather_one(sampler, coords[k], gathered_at(what, k));
        }
    }
}

#[cfg(feature = "alloc")]
mod owned {
    use super::*;
    use crate::sample::texture::through_view;
    use crate::storage::owned::OwnedCubeTexture;
    through_view!(sample OwnedCubeTexture, cube, CubeTexture, [f32; 3], [f32; 3]);
    through_view!(compare OwnedCubeTexture, cube);
    through_view!(gather OwnedCubeTexture, cube);
}

/// Samples on one face waiting for the 2D batch kernels.
struct FaceRun {
    face: usize,
    len: usize,
    index: [usize; RUN],
    uv: [[f32; 2]; RUN],
    lod: [f32; RUN],
    ddx: [[f32; 2]; RUN],
    ddy: [[f32; 2]; RUN],
    result: [[f32; 4]; RUN],
}

impl Default for FaceRun {
    fn default() -> Self {
        FaceRun {
            face: 0,
            len: 0,
            index: [0; RUN],
            uv: [[0.0; 2]; RUN],
            lod: [0.0; RUN],
            ddx: [[0.0; 2]; RUN],
            ddy: [[0.0; 2]; RUN],
            result: [[0.0; 4]; RUN],
        }
    }
}

impl FaceRun {
    fn push(&mut self, index: usize, coords: CubeCoords, lod: f32, derivatives: Option<([f32; 2], [f32; 2])>) {
        let k = self.len;
        self.index[k] = index;
        self.uv[k] = [coords.s, coords.t];
        self.lod[k] = lod;
        if let Some((ddx, ddy)) = derivatives {
            self.ddx[k] = ddx;
            self.ddy[k] = ddy;
        }
        self.len += 1;
    }

    /// Filter the run on its face and scatter the results (out of line:
    /// inlined at its two calls it made the batch loop about two
    /// instructions a sample dearer, callgrind).
    #[inline(never)]
    fn flush<T: Texel, L: Layout>(
        &mut self,
        sampler: &Sampler,
        cube: &CubeTexture<'_, T, L>,
        lods: Many<'_, [f32; 3]>,
        out: &mut [[f32; 4]],
    ) {
        let n = self.len;
        if n == 0 {
            return;
        }
        let face = cube.face_of_first(crate::storage::cube::CubeFace::ALL[self.face]);
        let (uv, result) = (&self.uv[..n], &mut self.result[..n]);
        let face_lods = match lods {
            Many::Lod(lod) => Many::Lod(lod),
            Many::PerSample(_) => Many::PerSample(&self.lod[..n]),
            Many::Grad(..) => Many::Grad(&self.ddx[..n], &self.ddy[..n]),
        };
        face.sample_many(sampler, uv, face_lods, result);
        for (&k, &value) in self.index[..n].iter().zip(result.iter()) {
            out[k] = value;
        }
        self.len = 0;
    }
}

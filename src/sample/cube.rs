//! The cube-map entry points, as methods of [`Sampler`]. A footprint that
//! stays inside its face on every level it reads is filtered by the 2D
//! kernels on that face (there, seamless filtering and clamping to the edge
//! read the same texels); one that reaches an edge goes through the
//! reference's seamless filter ([`reference::sample_cube_lod`] and
//! relatives). Batches send each run of consecutive samples on one face
//! through the 2D batch kernels.

use crate::error::Error;
use crate::format::texel::Texel;
use crate::reference;
use crate::sample::texture::check_batch;
use crate::sampler::cube::{CubeCoords, cube_coords, cube_coords4, cube_derivative};
use crate::sampler::lod::{AnisotropicPlan, LevelChoice, anisotropic_plan};
use crate::sampler::wrap::Wrap;
use crate::sampler::{Anisotropy, Filter, Precision, Sampler};
use crate::storage::cube::CubeTexture;
use crate::storage::layout::{Geometry, Layout};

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

    /// Filter a cube map (its first cube; [`CubeTexture::cube_at`] picks
    /// one of an array) in `direction` at LOD 0. Seamless: a footprint that
    /// crosses a face's edge reads the adjacent face (spec section 15).
    /// Wrap modes, offsets and GPU precision do not apply to cube maps.
    ///
    /// ```
    /// use mipfilter::{BuildOptions, CubeTexture, R8, Sampler};
    /// let base: Vec<R8> = (0..6).flat_map(|k| [R8(40 * k); 4]).collect();
    /// let mut storage = vec![R8(0); CubeTexture::<R8>::required_len(2, 1)];
    /// let cube = CubeTexture::<R8>::build(&base, 2, 1, 2, &mut storage, BuildOptions::default())?;
    /// // Exactly on the edge between +X (0) and +Y (80): half of each.
    /// let edge = Sampler::BILINEAR.sample_cube(&cube, [1.0, 1.0, 0.0]);
    /// assert!((edge[0] - 40.0 / 255.0).abs() < 1e-6);
    /// # Ok::<(), mipfilter::Error>(())
    /// ```
    #[must_use]
    pub fn sample_cube<T: Texel, L: Layout>(&self, cube: &CubeTexture<'_, T, L>, direction: [f32; 3]) -> [f32; 4] {
        self.sample_cube_lod(cube, direction, 0.0)
    }

    /// [`Sampler::sample_cube`] at an explicit LOD (bias and clamps applied).
    ///
    /// ```
    /// use mipfilter::{BuildOptions, CubeTexture, R8, Sampler};
    /// let base: Vec<R8> = (0..6).flat_map(|k| [R8(40 * k); 4]).collect();
    /// let mut storage = vec![R8(0); CubeTexture::<R8>::required_len(2, 1)];
    /// let cube = CubeTexture::<R8>::build(&base, 2, 1, 2, &mut storage, BuildOptions::default())?;
    /// // The 1x1 level of +Z (160): every bilinear tap crosses an edge.
    /// let c = Sampler::TRILINEAR.sample_cube_lod(&cube, [0.0, 0.0, 1.0], 1.0);
    /// assert_eq!(c, mipfilter::reference::sample_cube_lod(&Sampler::TRILINEAR, &cube, [0.0, 0.0, 1.0], 1.0));
    /// # Ok::<(), mipfilter::Error>(())
    /// ```
    #[must_use]
    pub fn sample_cube_lod<T: Texel, L: Layout>(
        &self,
        cube: &CubeTexture<'_, T, L>,
        direction: [f32; 3],
        lod: f32,
    ) -> [f32; 4] {
        let coords = cube_coords(direction);
        if inside_face(self, cube.geometry(), coords.s, coords.t, [0.0; 2], self.clamp_lambda(lod)) {
            self.on_face().sample_lod(&cube.face_of_first(coords.face), coords.s, coords.t, lod)
        } else {
            reference::sample_cube_lod(self, cube, direction, lod)
        }
    }

    /// [`Sampler::sample_cube`] with the LOD (and anisotropy) from the
    /// direction's screen derivatives `ddx = d(x, y, z)/dx`, `ddy` likewise,
    /// transformed to the face as Vulkan does ([`cube_derivative`](crate::cube_derivative)).
    ///
    /// ```
    /// use mipfilter::{BuildOptions, CubeTexture, R8, Sampler};
    /// let base: Vec<R8> = (0..6).flat_map(|k| [R8(40 * k); 16]).collect();
    /// let mut storage = vec![R8(0); CubeTexture::<R8>::required_len(4, 1)];
    /// let cube = CubeTexture::<R8>::build(&base, 4, 1, 4, &mut storage, BuildOptions::default())?;
    /// let c = Sampler::anisotropic(4.0).sample_cube_grad(&cube, [0.2, 0.1, -1.0], [0.05, 0.0, 0.0], [0.0, 0.01, 0.0]);
    /// assert!((c[0] - 200.0 / 255.0).abs() < 1e-6); // -Z throughout
    /// # Ok::<(), mipfilter::Error>(())
    /// ```
    #[must_use]
    pub fn sample_cube_grad<T: Texel, L: Layout>(
        &self,
        cube: &CubeTexture<'_, T, L>,
        direction: [f32; 3],
        ddx: [f32; 3],
        ddy: [f32; 3],
    ) -> [f32; 4] {
        let coords = cube_coords(direction);
        let (face_ddx, face_ddy) = (cube_derivative(direction, &coords, ddx), cube_derivative(direction, &coords, ddy));
        if self.grad_inside_face(cube, &coords, face_ddx, face_ddy) {
            self.on_face().sample_grad(&cube.face_of_first(coords.face), coords.s, coords.t, face_ddx, face_ddy)
        } else {
            reference::sample_cube_grad(self, cube, direction, ddx, ddy)
        }
    }

    /// Whether the footprint of face derivatives stays inside the face
    /// (never for EWA, which the reference filters).
    fn grad_inside_face<T: Texel, L: Layout>(
        &self,
        cube: &CubeTexture<'_, T, L>,
        coords: &CubeCoords,
        ddx: [f32; 2],
        ddy: [f32; 2],
    ) -> bool {
        if self.anisotropy() == Anisotropy::Ewa {
            return false;
        }
        let n = cube.size();
        let plan: AnisotropicPlan = anisotropic_plan(self, ddx, ddy, n, n, cube.level_count());
        // The taps sit within half the major axis either side.
        let reach = if plan.taps > 1 { plan.major.map(|m| 0.5 * m.abs()) } else { [0.0; 2] };
        inside_face(self, cube.geometry(), coords.s, coords.t, reach, plan.lambda)
    }

    /// [`Sampler::sample_cube`] for many directions.
    ///
    /// ```
    /// use mipfilter::{BuildOptions, CubeTexture, R8, Sampler};
    /// let base: Vec<R8> = (0..6).flat_map(|k| [R8(40 * k); 16]).collect();
    /// let mut storage = vec![R8(0); CubeTexture::<R8>::required_len(4, 1)];
    /// let cube = CubeTexture::<R8>::build(&base, 4, 1, 4, &mut storage, BuildOptions::default())?;
    /// let dirs = [[1.0, 0.1, 0.2], [-1.0, 0.0, 0.0], [0.0, 0.0, -1.0]];
    /// let mut out = [[0.0; 4]; 3];
    /// Sampler::BILINEAR.sample_cube_batch(&cube, &dirs, &mut out)?;
    /// assert_eq!(out.map(|c| (c[0] * 255.0).round()), [0.0, 40.0, 200.0]);
    /// # Ok::<(), mipfilter::Error>(())
    /// ```
    pub fn sample_cube_batch<T: Texel, L: Layout>(
        &self,
        cube: &CubeTexture<'_, T, L>,
        directions: &[[f32; 3]],
        out: &mut [[f32; 4]],
    ) -> Result<(), Error> {
        check_batch(directions.len(), &[], out.len())?;
        self.cube_runs(cube, directions, out, CubeLods::Uniform(0.0))
    }

    /// [`Sampler::sample_cube_lod`] for many directions, a LOD each.
    ///
    /// ```
    /// use mipfilter::{BuildOptions, CubeTexture, R8, Sampler};
    /// let base: Vec<R8> = (0..6).flat_map(|k| [R8(40 * k); 16]).collect();
    /// let mut storage = vec![R8(0); CubeTexture::<R8>::required_len(4, 1)];
    /// let cube = CubeTexture::<R8>::build(&base, 4, 1, 4, &mut storage, BuildOptions::default())?;
    /// let mut out = [[0.0; 4]; 2];
    /// Sampler::TRILINEAR.sample_cube_lod_batch(&cube, &[[0.0, 1.0, 0.0]; 2], &[0.0, 0.5], &mut out)?;
    /// assert_eq!(out[0][0], 80.0 / 255.0); // +Y's centre
    /// # Ok::<(), mipfilter::Error>(())
    /// ```
    pub fn sample_cube_lod_batch<T: Texel, L: Layout>(
        &self,
        cube: &CubeTexture<'_, T, L>,
        directions: &[[f32; 3]],
        lod: &[f32],
        out: &mut [[f32; 4]],
    ) -> Result<(), Error> {
        check_batch(directions.len(), &[lod.len()], out.len())?;
        self.cube_runs(cube, directions, out, CubeLods::PerSample(lod))
    }

    /// [`Sampler::sample_cube_grad`] for many directions, derivatives each.
    ///
    /// ```
    /// use mipfilter::{BuildOptions, CubeTexture, R8, Sampler};
    /// let base: Vec<R8> = (0..6).flat_map(|k| [R8(40 * k); 16]).collect();
    /// let mut storage = vec![R8(0); CubeTexture::<R8>::required_len(4, 1)];
    /// let cube = CubeTexture::<R8>::build(&base, 4, 1, 4, &mut storage, BuildOptions::default())?;
    /// let (dirs, ddx, ddy) = ([[0.1, -1.0, 0.1]], [[0.01, 0.0, 0.0]], [[0.0, 0.0, 0.01]]);
    /// let mut out = [[0.0; 4]; 1];
    /// Sampler::TRILINEAR.sample_cube_grad_batch(&cube, &dirs, &ddx, &ddy, &mut out)?;
    /// assert_eq!(out[0], Sampler::TRILINEAR.sample_cube_grad(&cube, dirs[0], ddx[0], ddy[0]));
    /// # Ok::<(), mipfilter::Error>(())
    /// ```
    pub fn sample_cube_grad_batch<T: Texel, L: Layout>(
        &self,
        cube: &CubeTexture<'_, T, L>,
        directions: &[[f32; 3]],
        ddx: &[[f32; 3]],
        ddy: &[[f32; 3]],
        out: &mut [[f32; 4]],
    ) -> Result<(), Error> {
        check_batch(directions.len(), &[ddx.len(), ddy.len()], out.len())?;
        self.cube_runs(cube, directions, out, CubeLods::Derivatives(ddx, ddy))
    }

    /// The batches' loop: each sample's face and face coordinates; samples
    /// inside their face gathered into runs on one face for the 2D batch
    /// kernels, the others filtered one by one, seamlessly.
    fn cube_runs<T: Texel, L: Layout>(
        &self,
        cube: &CubeTexture<'_, T, L>,
        directions: &[[f32; 3]],
        out: &mut [[f32; 4]],
        lods: CubeLods<'_>,
    ) -> Result<(), Error> {
        let face_sampler = self.on_face();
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
                let lod = lods.lod(k);
                let (inside, derivatives) = match lods {
                    CubeLods::Derivatives(ddx, ddy) => {
                        let face_ddx = cube_derivative(direction, &coords, ddx[k]);
                        let face_ddy = cube_derivative(direction, &coords, ddy[k]);
                        (self.grad_inside_face(cube, &coords, face_ddx, face_ddy), Some((face_ddx, face_ddy)))
                    }
                    _ => {
                        let lambda = self.clamp_lambda(lod);
                        let interior = match last_interior {
                            Some((bits, interior)) if bits == lambda.to_bits() => interior,
                            _ => Interior::new(self, cube.geometry(), lambda),
                        };
                        last_interior = Some((lambda.to_bits(), interior));
                        (interior.holds(coords.s, coords.t, [0.0; 2]), None)
                    }
                };
                if !inside {
                    out[k] = match lods {
                        CubeLods::Derivatives(ddx, ddy) => {
                            reference::sample_cube_grad(self, cube, direction, ddx[k], ddy[k])
                        }
                        _ => reference::sample_cube_lod(self, cube, direction, lod),
                    };
                    continue;
                }
                if run.len == RUN || (run.len > 0 && run.face != coords.face.index()) {
                    run.flush(&face_sampler, cube, lods, out)?;
                }
                if run.len == 0 {
                    run.face = coords.face.index();
                }
                run.push(k, coords, lod, derivatives);
            }
        }
        run.flush(&face_sampler, cube, lods, out)
    }
}

/// The LODs of a cube batch.
#[derive(Clone, Copy)]
enum CubeLods<'a> {
    /// One LOD for every sample.
    Uniform(f32),
    /// A LOD per sample.
    PerSample(&'a [f32]),
    /// Direction derivatives per sample.
    Derivatives(&'a [[f32; 3]], &'a [[f32; 3]]),
}

impl CubeLods<'_> {
    /// Sample `k`'s explicit LOD (0 with derivatives, where it is unused).
    #[inline]
    fn lod(&self, k: usize) -> f32 {
        match *self {
            CubeLods::Uniform(lod) => lod,
            CubeLods::PerSample(lods) => lods.get(k).copied().unwrap_or(0.0),
            CubeLods::Derivatives(..) => 0.0,
        }
    }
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

    /// Filter the run on its face and scatter the results.
    fn flush<T: Texel, L: Layout>(
        &mut self,
        sampler: &Sampler,
        cube: &CubeTexture<'_, T, L>,
        lods: CubeLods<'_>,
        out: &mut [[f32; 4]],
    ) -> Result<(), Error> {
        let n = self.len;
        if n == 0 {
            return Ok(());
        }
        let face = cube.face_of_first(crate::storage::cube::CubeFace::ALL[self.face]);
        let (uv, result) = (&self.uv[..n], &mut self.result[..n]);
        match lods {
            CubeLods::Uniform(lod) => sampler.sample_batch_at_lod(&face, uv, lod, result)?,
            CubeLods::PerSample(_) => sampler.sample_lod_batch(&face, uv, &self.lod[..n], result)?,
            CubeLods::Derivatives(..) => {
                sampler.sample_grad_batch(&face, uv, &self.ddx[..n], &self.ddy[..n], result)?
            }
        }
        for (&k, &value) in self.index[..n].iter().zip(result.iter()) {
            out[k] = value;
        }
        self.len = 0;
        Ok(())
    }
}

//! spec section 8, item 8: every fast path (single sample, batch, quad, the
//! anisotropic gather) equals the scalar reference within 1e-5 on data in
//! [0, 1], for every format, wrap mode (border too), filter and mip mode, over
//! coordinates far outside [0, 1], exact edges, NaN and infinities, LODs below
//! 0 and past the last level, and derivatives zero, tiny, huge, sheared or NaN.

use crate::common::strategies::*;
use crate::common::*;
use mipfilter::*;
use proptest::prelude::*;
use proptest::test_runner::TestCaseError;

const TOLERANCE: f32 = 1e-5;

fn close(fast: [f32; 4], spec: [f32; 4], what: &str, q: &Query) -> Result<(), TestCaseError> {
    for c in 0..4 {
        prop_assert!(
            (fast[c] - spec[c]).abs() <= TOLERANCE,
            "{what}: channel {c}: fast {fast:?} vs reference {spec:?} at {q:?}"
        );
    }
    Ok(())
}

fn kernels_match_reference<T: TestTexel, L: Layout>(
    w: u32,
    h: u32,
    seed: u64,
    s: Sampler,
    queries: &[Query],
) -> Result<(), TestCaseError> {
    let mut owned = Owned::<T>::random::<L>(w, h, seed);
    let t = owned.build::<L>(BuildOptions::default());
    // Single samples.
    for q in queries {
        close(s.sample(&t, [q.u, q.v], Lod::Base), reference::sample(&s, &t, q.u, q.v), "sample", q)?;
        close(
            s.sample(&t, [q.u, q.v], Lod::At(q.lod)),
            reference::sample_lod(&s, &t, q.u, q.v, q.lod),
            "sample_lod",
            q,
        )?;
        close(
            s.sample(&t, [q.u, q.v], Lod::Grad(q.ddx, q.ddy)),
            reference::sample_grad(&s, &t, q.u, q.v, q.ddx, q.ddy),
            "sample_grad",
            q,
        )?;
    }
    // Batches, with a length that is not a multiple of four.
    let n = queries.len();
    let Batch { uv, lod, ddx, ddy, quads } = Batch::of(queries);
    let mut out = vec![[f32::NAN; 4]; n];
    s.sample_batch(&t, &uv, Lods::Base, &mut out).unwrap();
    for (q, got) in queries.iter().zip(&out) {
        close(*got, reference::sample(&s, &t, q.u, q.v), "sample_batch", q)?;
    }
    s.sample_batch(&t, &uv, Lods::PerSample(&lod), &mut out).unwrap();
    for (q, got) in queries.iter().zip(&out) {
        close(*got, reference::sample_lod(&s, &t, q.u, q.v, q.lod), "sample_lod_batch", q)?;
    }
    // Runs of one LOD (17 long, past the uniform-loop threshold, not a
    // multiple of four) between mixed stretches: both batch loops, and the
    // switch between them.
    let long = 3 * 17 + n;
    let at = |k: usize| &queries[k % n];
    let run_lod = |k: usize| if k < 3 * 17 { queries[(k / 17) % n].lod } else { at(k).lod };
    let uv2: Vec<[f32; 2]> = (0..long).map(|k| [at(k).u, at(k).v]).collect();
    let lod2: Vec<f32> = (0..long).map(run_lod).collect();
    let mut out2 = vec![[f32::NAN; 4]; long];
    s.sample_batch(&t, &uv2, Lods::PerSample(&lod2), &mut out2).unwrap();
    for (k, got) in out2.iter().enumerate() {
        close(*got, reference::sample_lod(&s, &t, uv2[k][0], uv2[k][1], lod2[k]), "sample_lod_batch (runs)", at(k))?;
    }
    s.sample_batch(&t, &uv, Lods::Grad(&ddx, &ddy), &mut out).unwrap();
    for (q, got) in queries.iter().zip(&out) {
        close(*got, reference::sample_grad(&s, &t, q.u, q.v, q.ddx, q.ddy), "sample_grad_batch", q)?;
    }
    // Quads: the four pixels of a quad around each query, one footprint each,
    // one at a time and as a batch.
    let mut by_quad = vec![[[f32::NAN; 4]; 4]; n];
    s.quad_batch(&t, &quads, &mut by_quad).unwrap();
    for (quad, got) in quads.iter().zip(&by_quad) {
        prop_assert_eq!(*got, s.quad(&t, *quad));
    }
    for q in queries {
        let uv = q.quad();
        let (ddx, ddy) = coarse_derivatives(&uv);
        let quad = s.quad(&t, uv);
        for k in 0..4 {
            close(quad[k], reference::sample_grad(&s, &t, uv[k][0], uv[k][1], ddx, ddy), "sample_quad", q)?;
        }
    }
    // Texel-space variants go through the same kernels.
    for q in queries {
        let (x, y) = (q.u * w as f32, q.v * h as f32);
        let (u, v) = ((x + 0.5) / w as f32, (y + 0.5) / h as f32);
        close(
            s.sample(&t, t.to_uv([x, y]), Lod::At(q.lod)),
            reference::sample_lod(&s, &t, u, v, q.lod),
            "sample_texel_lod",
            q,
        )?;
    }
    Ok(())
}

macro_rules! for_format_and_layout {
    ($format:expr, $tiled:expr, $check:ident ( $($arg:expr),* )) => {
        match ($format, $tiled) {
            (0, true) => $check::<Rgba8, Tiled>($($arg),*),
            (1, true) => $check::<Rgba8Srgb, Tiled>($($arg),*),
            (2, true) => $check::<R8, Tiled>($($arg),*),
            (3, true) => $check::<Rgba32F, Tiled>($($arg),*),
            (_, true) => $check::<R32F, Tiled>($($arg),*),
            (0, false) => $check::<Rgba8, Linear>($($arg),*),
            (1, false) => $check::<Rgba8Srgb, Linear>($($arg),*),
            (2, false) => $check::<R8, Linear>($($arg),*),
            (3, false) => $check::<Rgba32F, Linear>($($arg),*),
            (_, false) => $check::<R32F, Linear>($($arg),*),
        }
    };
}

proptest! {
    #![proptest_config(config(768))]
    #[test]
    fn every_fast_path_equals_the_reference(
        w in dimension(), h in dimension(), format in 0u8..5, tiled in any::<bool>(), seed in any::<u64>(),
        s in sampler(), queries in prop::collection::vec(query(), 1..11)
    ) {
        for_format_and_layout!(format, tiled, kernels_match_reference(w, h, seed, s, &queries))?;
    }

    /// Anisotropic footprints specifically: long, thin, sheared, every ratio up to and past 16.
    #[test]
    fn anisotropic_gather_equals_the_reference(
        w in 1u32..=70, h in 1u32..=70, format in 0u8..5, seed in any::<u64>(), wrap in 0usize..5,
        max_aniso in 1.0f32..=16.0, u in -1.0f32..2.0, v in -1.0f32..2.0,
        angle in 0.0f32..std::f32::consts::TAU, length in 0.0f32..3.0, ratio in 1.0f32..40.0, shear in -1.0f32..1.0
    ) {
        let s = Sampler::anisotropic(max_aniso).with_wrap(WRAPS[wrap], WRAPS[(wrap + 1) % 5]).with_border([0.2, 0.4, 0.6, 0.8]);
        let (sin, cos) = angle.sin_cos();
        let ddx = [cos * length, sin * length];
        let minor = length / ratio;
        let ddy = [-sin * minor + shear * ddx[0] * 0.1, cos * minor + shear * ddx[1] * 0.1];
        let q = Query { u, v, lod: 0.0, ddx, ddy };
        let check = |fast: [f32; 4], spec: [f32; 4]| close(fast, spec, "anisotropic", &q);
        match format {
            0 => { let mut o = Owned::<Rgba8>::random::<Tiled>(w, h, seed); let t = o.build::<Tiled>(BuildOptions::default());
                   check(s.sample(&t, [u, v], Lod::Grad(ddx, ddy)), reference::sample_grad(&s, &t, u, v, ddx, ddy))?; }
            1 => { let mut o = Owned::<Rgba8Srgb>::random::<Tiled>(w, h, seed); let t = o.build::<Tiled>(BuildOptions::default());
                   check(s.sample(&t, [u, v], Lod::Grad(ddx, ddy)), reference::sample_grad(&s, &t, u, v, ddx, ddy))?; }
            2 => { let mut o = Owned::<R8>::random::<Tiled>(w, h, seed); let t = o.build::<Tiled>(BuildOptions::default());
                   check(s.sample(&t, [u, v], Lod::Grad(ddx, ddy)), reference::sample_grad(&s, &t, u, v, ddx, ddy))?; }
            3 => { let mut o = Owned::<Rgba32F>::random::<Tiled>(w, h, seed); let t = o.build::<Tiled>(BuildOptions::default());
                   check(s.sample(&t, [u, v], Lod::Grad(ddx, ddy)), reference::sample_grad(&s, &t, u, v, ddx, ddy))?; }
            _ => { let mut o = Owned::<R32F>::random::<Tiled>(w, h, seed); let t = o.build::<Tiled>(BuildOptions::default());
                   check(s.sample(&t, [u, v], Lod::Grad(ddx, ddy)), reference::sample_grad(&s, &t, u, v, ddx, ddy))?; }
        }
    }
}

proptest! {
    #![proptest_config(config(16))]
    /// Textures of 128 to 1024 texels a side (the sizes of real textures; the
    /// whole-tile build paths; level offsets beyond 2^16), both layouts: few
    /// cases, many queries each.
    #[test]
    fn large_textures_equal_the_reference(
        w in prop_oneof![128u32..=1024, Just(256u32), Just(1024u32)], h in prop_oneof![128u32..=1024, Just(512u32)],
        format in 0u8..5, tiled in any::<bool>(), seed in any::<u64>(),
        s in sampler(), queries in prop::collection::vec(query(), 24..40)
    ) {
        for_format_and_layout!(format, tiled, kernels_match_reference(w, h, seed, s, &queries))?;
    }
}

#[test]
fn batch_length_errors() {
    let mut owned = Owned::<R8>::random::<Tiled>(4, 4, 1);
    let t = owned.build::<Tiled>(BuildOptions::default());
    let mut out = [[0.0; 4]; 2];
    let s = Sampler::TRILINEAR;
    assert_eq!(
        s.sample_batch(&t, &[[0.0; 2]; 3], Lods::Base, &mut out),
        Err(Error::OutputTooShort { needed: 3, got: 2 })
    );
    assert_eq!(
        s.sample_batch(&t, &[[0.0; 2]; 2], Lods::PerSample(&[0.0; 1]), &mut out),
        Err(Error::LengthMismatch { expected: 2, got: 1 })
    );
    assert_eq!(
        s.sample_batch(&t, &[[0.0; 2]; 2], Lods::PerSample(&[0.0; 3]), &mut out),
        Err(Error::LengthMismatch { expected: 2, got: 3 })
    );
    assert_eq!(
        s.sample_batch(&t, &[[0.0; 2]; 1], Lods::Grad(&[[0.0; 2]; 1], &[]), &mut out),
        Err(Error::LengthMismatch { expected: 1, got: 0 })
    );
    // Empty batches are fine, and a longer output keeps its tail.
    assert_eq!(s.sample_batch(&t, &[], Lods::Base, &mut out), Ok(()));
    out[1] = [9.0; 4];
    s.sample_batch(&t, &[[0.5, 0.5]], Lods::Base, &mut out).unwrap();
    assert_eq!(out[1], [9.0; 4]);
}

/// Regression (found by the `sampling` fuzz target): the kernels clamped
/// 8-bit results to [0, 1] even when `ClampToBorder` could read a border
/// colour outside it, so they disagreed with the reference there.
#[test]
fn border_colours_outside_unit_range_reach_8bit_results() {
    let mut owned = Owned::<R8>::random::<Tiled>(3, 2, 11);
    let t = owned.build::<Tiled>(BuildOptions::default());
    for border in [[-1.0e18, 2.0, -0.5, -1.0e18], [3.0, -2.0, 0.25, 7.0]] {
        let s = Sampler::BILINEAR.with_wrap(Wrap::Repeat, Wrap::ClampToBorder).with_border(border);
        for (u, v) in [(0.0f32, 0.0f32), (0.3, -0.2), (0.9, 1.1)] {
            let (fast, spec) = (s.sample(&t, [u, v], Lod::Base), reference::sample(&s, &t, u, v));
            let mut out = [[0.0; 4]; 1];
            s.sample_batch(&t, &[[u, v]], Lods::Base, &mut out).unwrap();
            for c in 0..4 {
                let tolerance = 1e-5 * spec[c].abs().max(1.0);
                assert!((fast[c] - spec[c]).abs() <= tolerance, "{fast:?} vs {spec:?}");
                assert!((out[0][c] - spec[c]).abs() <= tolerance, "{:?} vs {spec:?}", out[0]);
            }
        }
    }
}

/// A long quad batch over a perspective plane (magnified near the bottom,
/// minified and anisotropic near the horizon, so it has runs of one level
/// choice and mixed stretches): every pixel equals `sample_grad` with its
/// quad's coarse derivatives (the reference, within 1e-5), and the batch
/// equals `sample_quad` one quad at a time, for every filter.
#[test]
fn a_long_quad_batch_over_a_plane_equals_the_reference() {
    let samplers = [
        Sampler::TRILINEAR,
        Sampler::BILINEAR,
        Sampler::NEAREST.with_mip_mode(MipMode::Nearest),
        Sampler::anisotropic(16.0),
        Sampler::anisotropic(4.0).with_lod_bias(0.5),
        Sampler::anisotropic(16.0).with_anisotropy(Anisotropy::Ewa),
        Sampler::TRILINEAR.with_wrap(Wrap::ClampToBorder, Wrap::MirroredRepeat).with_border([1.0, 0.0, 0.5, 1.0]),
    ];
    let (screen, size) = (48usize, 64u32);
    let at = |x: usize, y: usize| {
        let below = y as f32 + 2.5;
        [(x as f32 - 24.0) / below * 0.5, 24.0 / below * 0.25]
    };
    let quads: Vec<[[f32; 2]; 4]> = (0..screen / 2)
        .flat_map(|qy| (0..screen / 2).map(move |qx| (2 * qx, 2 * qy)))
        .map(|(x, y)| [at(x, y), at(x + 1, y), at(x, y + 1), at(x + 1, y + 1)])
        .collect();
    for tiled in [true, false] {
        let mut owned = Owned::<Rgba8>::random::<Tiled>(size, size, 7);
        let mut linear_owned = Owned::<Rgba8>::random::<Linear>(size, size, 7);
        for s in samplers {
            let mut by_batch = vec![[[f32::NAN; 4]; 4]; quads.len()];
            let check = |by_batch: &[[[f32; 4]; 4]],
                         single: &dyn Fn([[f32; 2]; 4]) -> [[f32; 4]; 4],
                         reference: &dyn Fn(f32, f32, [f32; 2], [f32; 2]) -> [f32; 4]| {
                for (quad, got) in quads.iter().zip(by_batch) {
                    assert_eq!(*got, single(*quad), "{s:?}: batch vs sample_quad at {quad:?}");
                    let (ddx, ddy) = coarse_derivatives(quad);
                    for k in 0..4 {
                        let want = reference(quad[k][0], quad[k][1], ddx, ddy);
                        for c in 0..4 {
                            assert!((got[k][c] - want[c]).abs() <= TOLERANCE, "{s:?}: {got:?} vs {want:?} at {quad:?}");
                        }
                    }
                }
            };
            if tiled {
                let t = owned.build::<Tiled>(BuildOptions::default());
                s.quad_batch(&t, &quads, &mut by_batch).unwrap();
                check(&by_batch, &|q| s.quad(&t, q), &|u, v, dx, dy| reference::sample_grad(&s, &t, u, v, dx, dy));
            } else {
                let t = linear_owned.build::<Linear>(BuildOptions::default());
                s.quad_batch(&t, &quads, &mut by_batch).unwrap();
                check(&by_batch, &|q| s.quad(&t, q), &|u, v, dx, dy| reference::sample_grad(&s, &t, u, v, dx, dy));
            }
        }
    }
}

/// Issue: anisotropic batches disagreed with single samples in the last
/// bits from five taps on (the single path summed taps lane-wise, the batch
/// one by one). Every anisotropic entry point now sums the taps in tap
/// order: one sample has the same bits through `sample_grad`,
/// `sample_grad_batch`, `sample_quad` and `sample_quad_batch` (a quad's
/// pixels with the quad's coarse derivatives), at every max anisotropy, in
/// `f32` and GPU precision. Random footprints on a 256x256 texture.
fn anisotropic_entry_points_agree<T: TestTexel>(precision: Precision) {
    let mut owned = Owned::<T>::random::<Tiled>(256, 256, 77);
    let t = owned.build::<Tiled>(BuildOptions::default());
    let mut rng = SplitMix(78);
    let n = 4000;
    for max_aniso in [1.0, 2.0, 4.0, 5.0, 8.0, 16.0] {
        let s = Sampler::anisotropic(max_aniso).with_precision(precision);
        // Quads whose coarse derivatives give footprints of 1 to 16+ taps
        // along a random axis, at random LODs.
        let quads: Vec<[[f32; 2]; 4]> = (0..n / 4)
            .map(|_| {
                let (u, v) = (rng.unit() * 3.0 - 1.0, rng.unit() * 3.0 - 1.0);
                let angle = rng.unit() * std::f32::consts::TAU;
                let (long, short) = (2f32.powf(rng.unit() * 8.0 - 9.0), 2f32.powf(rng.unit() * 4.0 - 4.0));
                let ddx = [angle.cos() * long, angle.sin() * long];
                let ddy = [-angle.sin() * long * short, angle.cos() * long * short];
                [[u, v], [u + ddx[0], v + ddx[1]], [u + ddy[0], v + ddy[1]], [u + ddx[0] + ddy[0], v + ddx[1] + ddy[1]]]
            })
            .collect();
        let mut quad_out = vec![[[0.0; 4]; 4]; quads.len()];
        s.quad_batch(&t, &quads, &mut quad_out).unwrap();
        // Every pixel with its quad's derivatives, as one batch.
        let mut uv = Vec::new();
        let (mut ddx, mut ddy) = (Vec::new(), Vec::new());
        for q in &quads {
            let (dx, dy) = coarse_derivatives(q);
            for p in q {
                uv.push(*p);
                ddx.push(dx);
                ddy.push(dy);
            }
        }
        let mut batch = vec![[0.0; 4]; uv.len()];
        s.sample_batch(&t, &uv, Lods::Grad(&ddx, &ddy), &mut batch).unwrap();
        let bits = |c: [f32; 4]| c.map(f32::to_bits);
        for (k, q) in quads.iter().enumerate() {
            let single_quad = s.quad(&t, *q);
            for p in 0..4 {
                let i = 4 * k + p;
                let single = s.sample(&t, [uv[i][0], uv[i][1]], Lod::Grad(ddx[i], ddy[i]));
                let what = format!("{max_aniso}x {precision:?} {:?} {:?} {:?}", uv[i], ddx[i], ddy[i]);
                assert_eq!(bits(batch[i]), bits(single), "sample_grad_batch vs sample_grad, {what}");
                assert_eq!(bits(quad_out[k][p]), bits(single), "sample_quad_batch vs sample_grad, {what}");
                assert_eq!(bits(single_quad[p]), bits(single), "sample_quad vs sample_grad, {what}");
            }
        }
    }
}

#[test]
fn anisotropic_entry_points_are_bit_identical() {
    anisotropic_entry_points_agree::<Rgba8>(Precision::F32);
    anisotropic_entry_points_agree::<Rgba32F>(Precision::F32);
    anisotropic_entry_points_agree::<Rgba8>(Precision::Gpu8);
}

/// Issue: the isotropic derivative path (`max_anisotropy == 1`, what
/// `TRILINEAR` uses) was reached by the property tests with probability
/// near 0, with no bias and runs shorter than its 256-sample block. Here:
/// batches of 1000 (four blocks, the last partial) with biases, LOD ranges
/// and every wrap, each sample against the reference and the single-sample
/// path.
#[test]
fn long_isotropic_derivative_batches_equal_the_reference() {
    let mut owned = Owned::<Rgba8>::random::<Tiled>(64, 32, 91);
    let t = owned.build::<Tiled>(BuildOptions::default());
    let mut rng = SplitMix(92);
    let n = 1000;
    for case in 0..12u32 {
        let s = sampler_from(case * 4 % 48, case as usize % 5, (case as usize + 2) % 5, [0.2, 0.4, 0.6, 0.8], 1.0)
            .with_lod_bias([0.0, 1.25, -0.75, 2.5][case as usize % 4])
            .with_lod_range([0.0, 0.5, 1.0][case as usize % 3], [20.0, 3.5, 2.0][case as usize % 3]);
        assert_eq!(s.max_anisotropy(), 1.0);
        let uv: Vec<[f32; 2]> = (0..n).map(|_| [rng.unit() * 3.0 - 1.0, rng.unit() * 3.0 - 1.0]).collect();
        // Derivatives drifting slowly along the batch (runs of equal LODs
        // and changes inside blocks), magnified and minified.
        let ddx: Vec<[f32; 2]> = (0..n).map(|k| [2f32.powf((k / 40) as f32 * 0.4 - 8.0), 0.0]).collect();
        let ddy: Vec<[f32; 2]> = (0..n).map(|k| [0.0, 2f32.powf(((n - k) / 70) as f32 * 0.5 - 9.0)]).collect();
        let mut out = vec![[0.0; 4]; n];
        s.sample_batch(&t, &uv, Lods::Grad(&ddx, &ddy), &mut out).unwrap();
        for k in 0..n {
            let single = s.sample(&t, [uv[k][0], uv[k][1]], Lod::Grad(ddx[k], ddy[k]));
            let spec = reference::sample_grad(&s, &t, uv[k][0], uv[k][1], ddx[k], ddy[k]);
            assert_close(out[k], spec, TOLERANCE, &format!("batch sample {k}, case {case}"));
            assert_close(single, spec, TOLERANCE, &format!("single sample {k}, case {case}"));
        }
    }
}

/// Anisotropic batches take chunks whose four footprints are one tap each
/// through the explicit-LOD loop (runs of one level choice), skipping the
/// plan where the squared lengths are within `2^-22` of each other. Here:
/// batches of 1100 (five blocks, the last partial) whose stretches mix
/// exactly isotropic footprints (rotated), ones a few ulps apart (inside
/// the shortcut), ones just past the tap count's slack (`eta` about
/// `1 + 2^-18`: two taps), footprints of 2 to 16 taps, and anisotropic ones
/// past the last level (one tap by the plan, not by the shortcut), at
/// several biases and LOD ranges; every sample bit for bit
/// against `sample_grad` and within the tolerance of the reference.
#[test]
fn anisotropic_batches_of_one_tap_footprints_equal_the_single_samples() {
    fn check<T: TestTexel>(seed: u64) {
        let mut owned = Owned::<T>::random::<Tiled>(64, 64, seed);
        let t = owned.build::<Tiled>(BuildOptions::default());
        let mut rng = SplitMix(seed + 1);
        let n = 1100;
        for case in 0..6usize {
            let s = Sampler::anisotropic([16.0, 4.0, 2.0][case % 3])
                .with_lod_bias([0.0, 0.75, -1.5][case % 3])
                .with_lod_range([0.0, 0.5][case % 2], [20.0, 3.0][case % 2]);
            let (mut uv, mut ddx, mut ddy) = (Vec::new(), Vec::new(), Vec::new());
            let mut kind = 0;
            while uv.len() < n {
                // A stretch of one kind, 1 to 40 samples long.
                let stretch = 1 + rng.below(40) as usize;
                kind = (kind + 1 + rng.below(4) as usize) % 5;
                for _ in 0..stretch {
                    let angle = rng.unit() * std::f32::consts::TAU;
                    let long = 2f32.powf(rng.unit() * 9.0 - 9.0);
                    let (c, sn) = (angle.cos() * long, angle.sin() * long);
                    let ratio = match kind {
                        0 => 1.0,
                        1 => 1.0 + f32::EPSILON * (1 + rng.below(2)) as f32,
                        2 => 1.0 + 1.0 / 131_072.0,
                        // 3: 2 to 16 taps; 4: the same footprints past the
                        // last level, where the plan is one tap.
                        _ => 2.0 + rng.unit() * 14.0,
                    };
                    let scale = if kind == 4 { 4096.0 } else { 1.0 };
                    uv.push([rng.unit() * 3.0 - 1.0, rng.unit() * 3.0 - 1.0]);
                    ddx.push([c * ratio * scale, sn * ratio * scale]);
                    ddy.push([-sn * scale, c * scale]);
                }
            }
            let mut out = vec![[0.0; 4]; uv.len()];
            s.sample_batch(&t, &uv, Lods::Grad(&ddx, &ddy), &mut out).unwrap();
            for k in 0..uv.len() {
                let single = s.sample(&t, [uv[k][0], uv[k][1]], Lod::Grad(ddx[k], ddy[k]));
                let what = format!("{} sample {k}, case {case}: {:?} {:?} {:?}", T::NAME, uv[k], ddx[k], ddy[k]);
                assert_eq!(out[k].map(f32::to_bits), single.map(f32::to_bits), "batch vs single, {what}");
                let spec = reference::sample_grad(&s, &t, uv[k][0], uv[k][1], ddx[k], ddy[k]);
                assert_close(out[k], spec, TOLERANCE, &what);
            }
        }
    }
    check::<Rgba8>(301);
    check::<Rgba32F>(302);
}

//! GPU precision (spec section 7a): every entry point of a `Precision::Gpu8`
//! sampler on `Rgba8`, `Rgba8Srgb` and `R8` is within 1/255 of the `f32`
//! reference (with the border clamped to [0, 1], as the mode stores it; plus
//! 1/8190 for sRGB colour, the 12-bit table's rounding), on every wrap mode,
//! filter, mip mode and the edge cases of the strategies (coordinates far
//! outside, NaN and infinities, LODs out of range, degenerate derivatives);
//! bit-identical between `Tiled` and `Linear`; never the default.

use crate::common::strategies::*;
use crate::common::*;
use mipfilter::*;
use proptest::prelude::*;
use proptest::test_runner::TestCaseError;

/// The bound of spec section 7a for format `T`, per channel, with 1e-6 for
/// the `f32` reference's own rounding.
fn bound<T: Texel>(channel: usize) -> f32 {
    let srgb_colour = core::any::type_name::<T>().ends_with("Rgba8Srgb") && channel < 3;
    1.0 / 255.0 + if srgb_colour { 1.0 / 8190.0 } else { 0.0 } + 1e-6
}

fn within<T: Texel>(gpu: [f32; 4], spec: [f32; 4], what: &str, q: &Query) -> Result<(), TestCaseError> {
    for c in 0..4 {
        prop_assert!(gpu[c].is_finite() && (0.0..=1.0).contains(&gpu[c]), "{what}: {gpu:?} at {q:?}");
        prop_assert!(
            (gpu[c] - spec[c]).abs() <= bound::<T>(c),
            "{what}: channel {c}: gpu8 {gpu:?} vs reference {spec:?} at {q:?}"
        );
    }
    Ok(())
}

/// Every entry point of `s` at GPU precision against the `f32` reference,
/// on layout `L`; returns the results so the layouts can be compared.
fn gpu8_matches_reference<T: TestTexel, L: Layout>(
    w: u32,
    h: u32,
    seed: u64,
    s: Sampler,
    queries: &[Query],
) -> Result<Vec<[f32; 4]>, TestCaseError> {
    let mut owned = Owned::<T>::random::<L>(w, h, seed);
    let t = owned.build::<L>(BuildOptions::default());
    let gpu = s.with_precision(Precision::Gpu8);
    // The reference with the border as the mode stores it.
    let spec = s.with_border(s.border().map(|b| b.clamp(0.0, 1.0)));
    let mut results = Vec::new();
    for q in queries {
        let got = gpu.sample(&t, [q.u, q.v], Lod::At(q.lod));
        within::<T>(got, reference::sample_lod(&spec, &t, q.u, q.v, q.lod), "sample_lod", q)?;
        results.push(got);
        let got = gpu.sample(&t, [q.u, q.v], Lod::Grad(q.ddx, q.ddy));
        // EWA ignores the precision: exactly the f32 path.
        if s.anisotropy() == Anisotropy::Ewa {
            prop_assert_eq!(got, s.sample(&t, [q.u, q.v], Lod::Grad(q.ddx, q.ddy)));
        } else {
            within::<T>(got, reference::sample_grad(&spec, &t, q.u, q.v, q.ddx, q.ddy), "sample_grad", q)?;
        }
        results.push(got);
    }
    let Batch { uv, lod, ddx, ddy, quads } = Batch::of(queries);
    let n = queries.len();
    let mut out = vec![[f32::NAN; 4]; n];
    gpu.sample_batch(&t, &uv, Lods::PerSample(&lod), &mut out).unwrap();
    for (q, got) in queries.iter().zip(&out) {
        prop_assert_eq!(*got, gpu.sample(&t, [q.u, q.v], Lod::At(q.lod)), "sample_lod_batch");
    }
    gpu.sample_batch(&t, &uv, Lods::Uniform(0.75), &mut out).unwrap();
    for (q, got) in queries.iter().zip(&out) {
        prop_assert_eq!(*got, gpu.sample(&t, [q.u, q.v], Lod::At(0.75)), "sample_batch_at_lod");
    }
    // EWA is the f32 path, whose batches may round differently (1e-5).
    let same = |a: [f32; 4], b: [f32; 4]| {
        if s.anisotropy() == Anisotropy::Ewa { (0..4).all(|c| (a[c] - b[c]).abs() <= 1e-5) } else { a == b }
    };
    gpu.sample_batch(&t, &uv, Lods::Grad(&ddx, &ddy), &mut out).unwrap();
    for (q, got) in queries.iter().zip(&out) {
        let single = gpu.sample(&t, [q.u, q.v], Lod::Grad(q.ddx, q.ddy));
        prop_assert!(same(*got, single), "sample_grad_batch {:?} vs {:?}", got, single);
    }
    let mut by_quad = vec![[[f32::NAN; 4]; 4]; n];
    gpu.quad_batch(&t, &quads, &mut by_quad).unwrap();
    for (quad, got) in quads.iter().zip(&by_quad) {
        let (qx, qy) = coarse_derivatives(quad);
        let single = gpu.quad(&t, *quad);
        for k in 0..4 {
            prop_assert!(same(got[k], single[k]), "sample_quad_batch {:?} vs {:?}", got, single);
            let pixel = gpu.sample(&t, [quad[k][0], quad[k][1]], Lod::Grad(qx, qy));
            prop_assert!(same(got[k], pixel), "sample_quad {:?} vs {:?}", got[k], pixel);
        }
    }
    Ok(results)
}

fn both_layouts<T: TestTexel>(w: u32, h: u32, seed: u64, s: Sampler, queries: &[Query]) -> Result<(), TestCaseError> {
    let tiled = gpu8_matches_reference::<T, Tiled>(w, h, seed, s, queries)?;
    let linear = gpu8_matches_reference::<T, Linear>(w, h, seed, s, queries)?;
    let bits = |v: &[[f32; 4]]| v.iter().flatten().map(|x| x.to_bits()).collect::<Vec<_>>();
    prop_assert_eq!(bits(&tiled), bits(&linear), "Tiled and Linear differ");
    Ok(())
}

proptest! {
    #![proptest_config(config(384))]
    #[test]
    fn gpu_precision_is_within_1_255_of_the_reference_and_layout_independent(
        w in dimension(), h in dimension(), format in 0u8..3, seed in any::<u64>(),
        s in sampler(), queries in prop::collection::vec(query(), 1..11)
    ) {
        match format {
            0 => both_layouts::<Rgba8>(w, h, seed, s, &queries)?,
            1 => both_layouts::<Rgba8Srgb>(w, h, seed, s, &queries)?,
            _ => both_layouts::<R8>(w, h, seed, s, &queries)?,
        }
    }
}

/// The bound is reached, not just respected: a black and white checker
/// with the fractions at the worst rounding (1/512 off on both axes) differs
/// from the f32 reference by close to 1/256, and a constant texture gives
/// exactly its value (no rounding at all).
#[test]
fn the_error_is_the_weight_rounding_and_constants_are_exact() {
    let mut checker =
        Owned::<Rgba8>::from_fn::<Tiled>(8, 8, |x, y| Rgba8(if (x + y) % 2 == 0 { [0; 4] } else { [255; 4] }));
    let t = checker.build::<Tiled>(BuildOptions::default());
    let s = Sampler::BILINEAR.with_precision(Precision::Gpu8);
    let mut worst = 0.0f32;
    for i in 0..512 {
        let f = i as f32 / 512.0;
        let u = (2.5 + f) / 8.0;
        let got = s.sample(&t, [u, u], Lod::Base)[0];
        let want = reference::sample(&Sampler::BILINEAR, &t, u, u)[0];
        worst = worst.max((got - want).abs());
    }
    assert!(worst <= 1.0 / 256.0 + 1e-6, "{worst}");
    assert!(worst > 1.0 / 300.0, "the rounding shows: {worst}");
    let mut flat = Owned::<Rgba8>::from_fn::<Tiled>(8, 8, |_, _| Rgba8([10, 128, 200, 255]));
    let t = flat.build::<Tiled>(BuildOptions::default());
    let s = Sampler::anisotropic(16.0).with_precision(Precision::Gpu8);
    let want = [10.0 / 255.0, 128.0 / 255.0, 200.0 / 255.0, 1.0];
    assert_eq!(s.sample(&t, [0.3, 0.6], Lod::Grad([0.7, 0.1], [0.0, 0.01])), want);
    assert_eq!(s.sample(&t, [0.3, 0.6], Lod::At(1.37)), want);
    let mut r8 = Owned::<R8>::from_fn::<Tiled>(4, 4, |x, _| R8(x as u8 * 60));
    let t = r8.build::<Tiled>(BuildOptions::default());
    let got = Sampler::TRILINEAR.with_precision(Precision::Gpu8).sample(&t, [0.4, 0.4], Lod::At(0.5));
    assert_eq!(&got[1..], &[0.0, 0.0, 1.0], "R8's substitutes stay exact");
}

#[test]
fn gpu_precision_is_never_the_default() {
    for s in [Sampler::default(), Sampler::NEAREST, Sampler::BILINEAR, Sampler::TRILINEAR, Sampler::anisotropic(16.0)] {
        assert_eq!(s.precision(), Precision::F32);
    }
    // Formats without an 8-bit path ignore it: exactly the f32 results.
    let mut owned = Owned::<R32F>::random::<Tiled>(9, 7, 3);
    let t = owned.build::<Tiled>(BuildOptions::default());
    let s = Sampler::TRILINEAR;
    assert_eq!(
        s.with_precision(Precision::Gpu8).sample(&t, [0.3, 0.7], Lod::At(0.6)),
        s.sample(&t, [0.3, 0.7], Lod::At(0.6))
    );
}

/// The bad-input rows at GPU precision: NaN, infinite, huge, zero and
/// subnormal derivatives and coordinates, and degenerate quads (a NaN
/// corner, four equal points, an enormous quad) give finite results in
/// [0, 1], within the bound of the f32 reference, and quads equal
/// `sample_grad` with their coarse derivatives.
#[test]
fn bad_input_at_gpu_precision_is_defined() {
    let mut owned = Owned::<R8>::from_fn::<Tiled>(4, 4, |x, y| R8((x * 60 + y * 5) as u8));
    let t = owned.build::<Tiled>(BuildOptions::default());
    let (nan, inf, tiny) = (f32::NAN, f32::INFINITY, f32::from_bits(3));
    let q = Query { u: 0.0, v: 0.0, lod: 0.0, ddx: [0.0; 2], ddy: [0.0; 2] };
    for s in [Sampler::TRILINEAR, Sampler::anisotropic(16.0), Sampler::NEAREST.with_mip_mode(MipMode::Linear)] {
        let gpu = s.with_precision(Precision::Gpu8);
        for (u, v) in [(nan, 0.3), (inf, -inf), (1e30, -3e38), (0.3, 0.3)] {
            for lod in [nan, inf, -inf, 1e30, 0.4] {
                within::<R8>(gpu.sample(&t, [u, v], Lod::At(lod)), reference::sample_lod(&s, &t, u, v, lod), "lod", &q)
                    .unwrap();
            }
            for (ddx, ddy) in [
                ([nan, 0.1], [0.0, 0.1]),
                ([inf, 0.0], [0.0, inf]),
                ([1e30, 0.0], [0.0, 1e20]),
                ([0.0; 2], [0.0; 2]),
                ([tiny, 0.0], [0.0, tiny]),
                ([0.5, 0.0], [0.0, 0.01]),
            ] {
                let got = gpu.sample(&t, [u, v], Lod::Grad(ddx, ddy));
                within::<R8>(got, reference::sample_grad(&s, &t, u, v, ddx, ddy), "grad", &q).unwrap();
            }
        }
        for quad in [
            [[0.3, 0.3], [nan, 0.3], [0.3, 0.35], [0.35, 0.35]],
            [[0.3, 0.3]; 4],
            [[-3.0e30, -1.0e30], [3.0e30, -1.0e30], [-3.0e30, 2.0e30], [3.0e30, 2.0e30]],
            [[0.3, 0.3], [0.3 + tiny, 0.3], [0.3, 0.3 + tiny], [inf, 0.3]],
        ] {
            let (ddx, ddy) = coarse_derivatives(&quad);
            let got = gpu.quad(&t, quad);
            let mut batch = [[[0.0; 4]; 4]; 2];
            gpu.quad_batch(&t, &[quad, quad], &mut batch).unwrap();
            assert_eq!(batch, [got; 2]);
            for k in 0..4 {
                assert_eq!(got[k], gpu.sample(&t, [quad[k][0], quad[k][1]], Lod::Grad(ddx, ddy)));
                let want = reference::sample_grad(&s, &t, quad[k][0], quad[k][1], ddx, ddy);
                within::<R8>(got[k], want, "quad", &q).unwrap();
            }
        }
    }
}

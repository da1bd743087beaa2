//! The reference held to an independent `f64` model of the spec
//! (`common/oracle.rs`), which calls none of the crate's `lod`, `wrap` or
//! `reference` code: the footprint, `lambda`, the level choice, the tap count
//! and positions (through the values they produce), bilinear, trilinear,
//! anisotropic and EWA values, and the convex hull of what a footprint can
//! touch (spec section 8, item 2), for the reference and every fast path.
//! The kernels are held to the reference in `tests/suite/kernels.rs`.

use crate::common::oracle::{Answer, Oracle, expected_layer};
use crate::common::strategies::*;
use crate::common::*;
use mipfilter::__testing::lod;
use mipfilter::*;
use proptest::prelude::*;
use proptest::test_runner::TestCaseError;

/// f32 against f64 on data in [0, 1]: a few roundings of each term.
const VALUE_TOLERANCE: f64 = 2e-5;
fn compare(got: [f32; 4], want: &Answer, tolerance: f64, what: &str) -> Result<(), TestCaseError> {
    if want.sensitive {
        return Ok(());
    }
    for c in 0..4 {
        let (g, w) = (f64::from(got[c]), want.value[c]);
        prop_assert!(
            (g - w).abs() <= tolerance * w.abs().max(1.0) + want.spread[c],
            "{what}: channel {c}: crate {got:?} vs oracle {:?}",
            want.value
        );
    }
    Ok(())
}

fn in_hull(got: [f32; 4], want: &Answer, what: &str) -> Result<(), TestCaseError> {
    let (low, high) = want.hull;
    for c in 0..4 {
        let g = f64::from(got[c]);
        let slack = 1e-6 * low[c].abs().max(high[c].abs()).max(1.0);
        prop_assert!(g.is_finite(), "{what}: channel {c} not finite: {got:?}");
        prop_assert!(
            g >= low[c] - slack && g <= high[c] + slack,
            "{what}: channel {c} = {g} outside the footprint's hull [{}, {}]",
            low[c],
            high[c]
        );
    }
    Ok(())
}

/// Coordinates where `f32` keeps enough fraction bits to compare values.
fn near_coordinate() -> impl Strategy<Value = f32> {
    prop_oneof![
        8 => -1.5f32..2.5,
        1 => prop::sample::select(vec![0.0f32, 1.0, -1.0, 0.5, f32::NAN, f32::INFINITY, f32::NEG_INFINITY, 1.0e30]),
    ]
}

fn values_match<T: TestTexel, L: Layout>(
    w: u32,
    h: u32,
    seed: u64,
    s: Sampler,
    queries: &[Query],
    stats: &mut (u32, u32),
) -> Result<(), TestCaseError> {
    let mut owned = Owned::<T>::random::<L>(w, h, seed);
    let t = owned.build::<L>(BuildOptions::default());
    let oracle = Oracle::new(&t, &s);
    for q in queries {
        let lod = oracle.sample_lod(q.u, q.v, q.lod);
        compare(reference::sample_lod(&s, &t, q.u, q.v, q.lod), &lod, VALUE_TOLERANCE, "reference sample_lod")?;
        let grad = oracle.sample_grad(q.u, q.v, q.ddx, q.ddy);
        compare(
            reference::sample_grad(&s, &t, q.u, q.v, q.ddx, q.ddy),
            &grad,
            VALUE_TOLERANCE,
            "reference sample_grad",
        )?;
        // The sampler's own entry points too: EWA and some footprints run
        // the reference inside them, and must meet the model, not only it.
        compare(s.sample(&t, [q.u, q.v], Lod::At(q.lod)), &lod, VALUE_TOLERANCE, "sample_lod")?;
        compare(s.sample(&t, [q.u, q.v], Lod::Grad(q.ddx, q.ddy)), &grad, VALUE_TOLERANCE, "sample_grad")?;
        // Texel space (spec section 1): x = u w - 0.5, derivatives in texels.
        let (wf, hf) = (w as f32, h as f32);
        let (x, y) = (q.u * wf - 0.5, q.v * hf - 0.5);
        let (tdx, tdy) = ([q.ddx[0] * wf, q.ddx[1] * hf], [q.ddy[0] * wf, q.ddy[1] * hf]);
        let texel =
            oracle.sample_grad((x + 0.5) / wf, (y + 0.5) / hf, [tdx[0] / wf, tdx[1] / hf], [tdy[0] / wf, tdy[1] / hf]);
        compare(
            s.sample(&t, t.to_uv([x, y]), Lod::Grad(t.to_uv_derivative(tdx), t.to_uv_derivative(tdy))),
            &texel,
            VALUE_TOLERANCE,
            "sample_texel_grad",
        )?;
        // Counted where the inputs come from the generators' ordinary ranges
        // (not their NaN, infinite, huge or tie values, drawn on purpose).
        let plain = |x: f32, r: f32| x.is_finite() && x.abs() <= r;
        let position = plain(q.u, 2.5) && plain(q.v, 2.5);
        if position && plain(q.lod, 10.0) && q.lod.fract() != 0.0 && (q.lod * 2.0).fract() != 0.0 {
            stats.0 += 1;
            stats.1 += u32::from(!lod.sensitive);
        }
        if position && q.ddx.iter().chain(&q.ddy).all(|&d| plain(d, 0.3) && d.abs() > 1e-6) {
            stats.0 += 1;
            stats.1 += u32::from(!grad.sensitive);
        }
    }
    Ok(())
}

/// Values of every filter, mip mode, wrap and anisotropy method (EWA within
/// the range its weight table allows, `Oracle::ewa_level`) against the
/// oracle, where no decision is within rounding of its threshold; and at
/// least 90% of the queries drawn from the ordinary ranges compared by value
/// (a model that called everything sensitive would check nothing).
#[test]
fn reference_values_equal_the_oracle() {
    let queries = prop::collection::vec(
        (near_coordinate(), near_coordinate(), lod_value(), [derivative(), derivative()], [derivative(), derivative()])
            .prop_map(|(u, v, lod, ddx, ddy)| Query { u, v, lod, ddx, ddy }),
        6,
    );
    let cases = (dimension(), dimension(), 0u8..5, any::<bool>(), any::<u64>(), sampler(), queries);
    let stats = std::cell::Cell::new((0u32, 0u32));
    let config = ProptestConfig { source_file: Some(file!()), ..config(384) };
    let mut runner = proptest::test_runner::TestRunner::new(config);
    let result = runner.run(&cases, |(w, h, format, tiled, seed, s, queries)| {
        let mut counts = (0, 0);
        match (format, tiled) {
            (0, true) => values_match::<Rgba8, Tiled>(w, h, seed, s, &queries, &mut counts),
            (1, false) => values_match::<Rgba8Srgb, Linear>(w, h, seed, s, &queries, &mut counts),
            (2, _) => values_match::<R8, Tiled>(w, h, seed, s, &queries, &mut counts),
            (3, _) => values_match::<Rgba32F, Linear>(w, h, seed, s, &queries, &mut counts),
            _ => values_match::<R32F, Tiled>(w, h, seed, s, &queries, &mut counts),
        }?;
        let (total, compared) = stats.get();
        stats.set((total + counts.0, compared + counts.1));
        Ok(())
    });
    if let Err(e) = result {
        panic!("{e}");
    }
    let (total, compared) = stats.get();
    assert!(compared * 10 >= total * 9, "only {compared} of {total} ordinary queries compared by value");
}

/// The oracle compares most queries: a model that called everything
/// "sensitive" would check nothing.
#[test]
fn most_queries_are_compared_by_value() {
    let mut rng = SplitMix(99);
    let (mut total, mut compared) = (0u32, 0u32);
    for case in 0..200u32 {
        let s = sampler_from(
            case % 48,
            (case / 48) as usize % 5,
            (case / 7) as usize % 5,
            [0.3, 0.6, 0.9, 1.0],
            1.0 + (case % 16) as f32,
        );
        let mut owned = Owned::<Rgba32F>::random::<Tiled>(1 + rng.below(40), 1 + rng.below(40), u64::from(case));
        let t = owned.build::<Tiled>(BuildOptions::default());
        let oracle = Oracle::new(&t, &s);
        for _ in 0..8 {
            let (u, v) = (rng.unit() * 2.0 - 0.5, rng.unit() * 2.0 - 0.5);
            let d = |rng: &mut SplitMix| (rng.unit() - 0.5) * 0.4;
            let (ddx, ddy) = ([d(&mut rng), d(&mut rng)], [d(&mut rng), d(&mut rng)]);
            let answers = [oracle.sample_lod(u, v, rng.unit() * 8.0 - 2.0), oracle.sample_grad(u, v, ddx, ddy)];
            let got = [reference::sample_lod(&s, &t, u, v, 0.0), reference::sample_grad(&s, &t, u, v, ddx, ddy)];
            let _ = got;
            total += 2;
            compared += answers.iter().filter(|a| !a.sensitive).count() as u32;
        }
    }
    assert!(compared * 10 >= total * 9, "only {compared} of {total} queries compared by value");
}

// ---- The footprint itself: the public plan and level choice. ----

proptest! {
    #![proptest_config(config(512))]

    /// `lod::anisotropic_plan`'s tap count, lambda and major axis against the
    /// oracle's f64 footprint (spec sections 5 and 7), for random, zero,
    /// subnormal, huge, infinite and NaN derivatives.
    #[test]
    fn the_plan_equals_the_oracle_footprint(
        w in prop_oneof![dimension(), 1u32..=4096], h in prop_oneof![dimension(), 1u32..=4096],
        s in sampler(), ddx in [derivative(), derivative()], ddy in [derivative(), derivative()]
    ) {
        let levels = level_count(w, h);
        let mut storage = vec![R32F(0.0); Linear::required_len(w, h)];
        let base = vec![R32F(0.5); (w * h) as usize];
        let t = Texture::<R32F, Linear>::build_with_layout(&base, w, h, w as usize, &mut storage, BuildOptions::default()).unwrap();
        let oracle = Oracle::new(&t, &s);
        let want = oracle.plan(ddx, ddy, f64::from(s.max_anisotropy()));
        let got = lod::anisotropic_plan(&s, ddx, ddy, w, h, levels);
        let isotropic = oracle.plan(ddx, ddy, 1.0);
        if !isotropic.sensitive {
            let got = f64::from(lod::isotropic_lambda(&s, lod::Footprint::new(ddx, ddy, w, h)));
            prop_assert!(
                got == isotropic.lambda || (got - isotropic.lambda).abs() <= 1.0 / 4096.0,
                "isotropic lambda {} vs {}", got, isotropic.lambda
            );
        }
        if !want.sensitive {
            prop_assert_eq!(got.taps, want.taps, "{:?} vs {:?}", got, want);
            let lambda = f64::from(got.lambda);
            prop_assert!(
                lambda == want.lambda || (lambda - want.lambda).abs() <= 1.0 / 4096.0,
                "lambda {} vs {}", lambda, want.lambda
            );
            if want.taps > 1 {
                prop_assert_eq!([f64::from(got.major[0]), f64::from(got.major[1])], want.major);
            }
        }
    }

    /// `lod::LevelChoice` against the oracle's reading of spec sections 5 and 6.
    #[test]
    fn the_level_choice_equals_the_oracle(s in sampler(), lambda in lod_value(), levels in 1usize..=17) {
        let w = 1u32 << (levels - 1);
        let mut storage = vec![R8(0); Linear::required_len(w, 1)];
        let base = vec![R8(9); w as usize];
        let t = Texture::<R8, Linear>::build_with_layout(&base, w, 1, w as usize, &mut storage, BuildOptions::default()).unwrap();
        let oracle = Oracle::new(&t, &s);
        let clamped = mipfilter::__testing::clamp_lambda(&s, lambda);
        let want = oracle.clamp_lambda(f64::from(lambda));
        prop_assert!(f64::from(clamped) == want || (f64::from(clamped) - want).abs() <= 1e-6 * want.abs(), "{} vs {}", clamped, want);
        let got = lod::LevelChoice::new(&s, clamped, levels);
        let (filter, chosen, sensitive) = oracle.level_choice(want);
        if !sensitive {
            prop_assert_eq!(got.filter, filter);
            prop_assert_eq!(got.level, chosen[0].0);
            let next = chosen.get(1).map_or(0.0, |c| c.1);
            prop_assert!((f64::from(got.next_weight) - next).abs() < 1e-6, "{:?} vs {:?}", got, chosen);
        }
    }
}

/// Nearest between levels rounds `ceil(lambda + 0.5) - 1`: exactly at the tie
/// `k + 0.5` it reads level `k`, just above it level `k + 1`.
#[test]
fn nearest_mip_tie_reads_the_finer_level() {
    let s = Sampler::new(Filter::Linear, Filter::Linear, MipMode::Nearest);
    // A 16x1 texture whose levels are constant and distinct: level k reads k * 10.
    let mut chain = vec![R32F(0.0); Linear::required_len(16, 1)];
    let geometry = Geometry::new::<Linear>(16, 1).unwrap();
    for (k, level) in geometry.levels().iter().enumerate() {
        for x in 0..level.width {
            chain[Linear::texel_index(level, x, 0)] = R32F(10.0 * k as f32);
        }
    }
    let t = Texture::<R32F, Linear>::from_levels_with_layout(&chain, 16, 1).unwrap();
    for k in 0..4 {
        let tie = k as f32 + 0.5;
        let above = f32::from_bits(tie.to_bits() + 1);
        let below = f32::from_bits(tie.to_bits() - 1);
        let level_of = |lod: f32| s.sample(&t, [0.3, 0.5], Lod::At(lod))[0] / 10.0;
        assert_eq!(level_of(tie), k as f32, "tie at {tie}");
        assert_eq!(level_of(below), k as f32, "below {tie}");
        assert_eq!(level_of(above), k as f32 + 1.0, "above {tie}");
        assert_eq!(reference::sample_lod(&s, &t, 0.3, 0.5, tie)[0], 10.0 * k as f32);
        let mut out = [[0.0; 4]; 5];
        s.sample_batch(&t, &[[0.3, 0.5]; 5], Lods::PerSample(&[below, tie, above, tie, tie]), &mut out).unwrap();
        assert_eq!(out.map(|o| o[0] / 10.0), [k as f32, k as f32, k as f32 + 1.0, k as f32, k as f32]);
    }
}

// ---- Property 2, tight: the hull of the texels the footprint can touch. ----

fn every_result_in_the_footprint_hull<T: TestTexel, L: Layout>(
    w: u32,
    h: u32,
    seed: u64,
    s: Sampler,
    queries: &[Query],
) -> Result<(), TestCaseError> {
    let mut owned = Owned::<T>::random::<L>(w, h, seed);
    let t = owned.build::<L>(BuildOptions::default());
    let oracle = Oracle::new(&t, &s);
    let n = queries.len();
    let Batch { uv, lod: lods, ddx, ddy, .. } = Batch::of(queries);
    let (mut by_lod, mut by_grad) = (vec![[0.0; 4]; n], vec![[0.0; 4]; n]);
    s.sample_batch(&t, &uv, Lods::PerSample(&lods), &mut by_lod).unwrap();
    s.sample_batch(&t, &uv, Lods::Grad(&ddx, &ddy), &mut by_grad).unwrap();
    for (k, q) in queries.iter().enumerate() {
        let lod = oracle.sample_lod(q.u, q.v, q.lod);
        in_hull(s.sample(&t, [q.u, q.v], Lod::At(q.lod)), &lod, "sample_lod")?;
        let (x, y) = (q.u * w as f32 - 0.5, q.v * h as f32 - 0.5);
        in_hull(s.sample(&t, t.to_uv([x, y]), Lod::At(q.lod)), &lod, "sample_texel_lod")?;
        in_hull(s.sample(&t, [q.u, q.v], Lod::Base), &oracle.sample_lod(q.u, q.v, 0.0), "sample")?;
        in_hull(reference::sample_lod(&s, &t, q.u, q.v, q.lod), &lod, "reference::sample_lod")?;
        in_hull(by_lod[k], &lod, "sample_lod_batch")?;
        let grad = oracle.sample_grad(q.u, q.v, q.ddx, q.ddy);
        in_hull(s.sample(&t, [q.u, q.v], Lod::Grad(q.ddx, q.ddy)), &grad, "sample_grad")?;
        in_hull(reference::sample_grad(&s, &t, q.u, q.v, q.ddx, q.ddy), &grad, "reference::sample_grad")?;
        in_hull(by_grad[k], &grad, "sample_grad_batch")?;
    }
    Ok(())
}

proptest! {
    #![proptest_config(config(384))]
    #[test]
    fn p2_results_lie_in_the_hull_of_the_texels_the_footprint_touches(
        w in dimension(), h in dimension(), format in 0u8..5, tiled in any::<bool>(), seed in any::<u64>(),
        s in sampler(), queries in prop::collection::vec(query(), 1..9)
    ) {
        match (format, tiled) {
            (0, true) => every_result_in_the_footprint_hull::<Rgba8, Tiled>(w, h, seed, s, &queries),
            (0, false) => every_result_in_the_footprint_hull::<Rgba8, Linear>(w, h, seed, s, &queries),
            (1, _) => every_result_in_the_footprint_hull::<Rgba8Srgb, Tiled>(w, h, seed, s, &queries),
            (2, _) => every_result_in_the_footprint_hull::<R8, Linear>(w, h, seed, s, &queries),
            (3, true) => every_result_in_the_footprint_hull::<Rgba32F, Tiled>(w, h, seed, s, &queries),
            (3, false) => every_result_in_the_footprint_hull::<Rgba32F, Linear>(w, h, seed, s, &queries),
            _ => every_result_in_the_footprint_hull::<R32F, Tiled>(w, h, seed, s, &queries),
        }?;
    }
}

/// The hull is local: a texture that is 0 everywhere but one far corner,
/// sampled away from it, never sees the corner's value. (A whole-chain hull
/// would allow it, so this shows the property can fail.)
#[test]
fn the_footprint_hull_excludes_far_texels() {
    let (w, h) = (32u32, 32u32);
    let mut owned = Owned::<R32F>::from_fn::<Tiled>(w, h, |x, y| R32F(if x == 31 && y == 31 { 1.0 } else { 0.0 }));
    let t = owned.build::<Tiled>(BuildOptions::default());
    let s = Sampler::TRILINEAR.with_wrap(Wrap::ClampToEdge, Wrap::ClampToEdge);
    let answer = Oracle::new(&t, &s).sample_lod(0.1, 0.1, 0.0);
    assert_eq!(answer.hull, ([0.0, 0.0, 0.0, 1.0], [0.0, 0.0, 0.0, 1.0]));
}

/// EWA honours the mip mode and the mag filter (spec section 7b), like every
/// filter: `MipMode::None` reads level 0 only, `Nearest` one level, and a
/// magnified footprint is the mag filter on level 0.
#[test]
fn ewa_honours_the_mip_mode_and_the_mag_filter() {
    // Levels that are constant and distinct: level k reads 10 k.
    let mut chain = vec![R32F(0.0); Linear::required_len(64, 64)];
    let geometry = Geometry::new::<Linear>(64, 64).unwrap();
    for (k, level) in geometry.levels().iter().enumerate() {
        for y in 0..level.height {
            for x in 0..level.width {
                chain[Linear::texel_index(level, x, y)] = R32F(10.0 * k as f32);
            }
        }
    }
    let t = Texture::<R32F, Linear>::from_levels_with_layout(&chain, 64, 64).unwrap();
    let ewa =
        |mag, mip| Sampler::new(mag, Filter::Linear, mip).with_max_anisotropy(4.0).with_anisotropy(Anisotropy::Ewa);
    // A footprint of 4 texels by 2 (minor axis 2: lambda 1).
    let (ddx, ddy) = ([4.0 / 64.0, 0.0], [0.0, 2.0 / 64.0]);
    let at = |s: Sampler| {
        (s.sample(&t, [0.5, 0.5], Lod::Grad(ddx, ddy))[0], reference::sample_grad(&s, &t, 0.5, 0.5, ddx, ddy)[0])
    };
    assert_eq!(at(ewa(Filter::Linear, MipMode::None)), (0.0, 0.0), "MipMode::None reads level 0 only");
    assert_eq!(at(ewa(Filter::Linear, MipMode::Nearest)), (10.0, 10.0), "MipMode::Nearest reads level 1");
    assert_eq!(at(ewa(Filter::Linear, MipMode::Linear)), (10.0, 10.0), "lambda 1 exactly: level 1 alone");
    let (ddx, ddy) = ([6.0 / 64.0, 0.0], [0.0, 3.0 / 64.0]); // lambda = log2(3): 1.585
    let blended = ewa(Filter::Linear, MipMode::Linear).sample(&t, [0.5, 0.5], Lod::Grad(ddx, ddy))[0];
    // The crate's log2 may be 2^-12 off (spec section 5): 10 per level.
    assert!((blended - 15.849625).abs() < 10.0 / 4096.0, "MipMode::Linear blends levels 1 and 2: {blended}");
    // Magnified: the mag filter on level 0. A level-0 checker shows it: nearest
    // returns one texel exactly, where EWA's Gaussian would blend.
    let base: Vec<R32F> = (0..64 * 64).map(|i| R32F(((i % 64 + i / 64) % 2) as f32)).collect();
    let mut storage = vec![R32F(0.0); Linear::required_len(64, 64)];
    let checker =
        Texture::<R32F, Linear>::build_with_layout(&base, 64, 64, 64, &mut storage, BuildOptions::default()).unwrap();
    let small = ([0.25 / 64.0, 0.0], [0.0, 0.25 / 64.0]);
    for (u, v) in [(10.5 / 64.0, 20.5 / 64.0), (11.2 / 64.0, 20.7 / 64.0)] {
        let want = reference::nearest(&Sampler::NEAREST, &checker, 0, u, v);
        let s = ewa(Filter::Nearest, MipMode::Linear);
        assert_eq!(s.sample(&checker, [u, v], Lod::Grad(small.0, small.1)), want);
        assert_eq!(reference::sample_grad(&s, &checker, u, v, small.0, small.1), want);
    }
}

/// EWA's weights are spec section 7b's table, `table[i] = exp(-2 i / 127) -
/// exp(-2)` at `i = floor(128 r^2)`: the model above allows any weight within
/// a table step, so this pins the steps themselves. A texture of zeros with
/// one texel 1 returns that texel's weight over the footprint's weight sum,
/// which does not depend on the texels: so the results for two hot texels of
/// one footprint are in the ratio of their table entries (two `f32`
/// roundings apart). `r^2` here is the spec's implicit ellipse in `f64`;
/// texels within `1e-4` of a step are skipped. Texels in the last step
/// (`r^2 >= 127/128`) weigh exactly 0: the ellipse's edge.
#[test]
fn ewa_weights_are_the_spec_table() {
    let n = 64u32;
    let table = |i: usize| (-2.0 * i as f64 / 127.0).exp() - (-2.0f64).exp();
    let s = Sampler::new(Filter::Linear, Filter::Linear, MipMode::None)
        .with_max_anisotropy(16.0)
        .with_anisotropy(Anisotropy::Ewa);
    let mut rng = SplitMix(808);
    let (mut checked, mut last_step) = (0, 0);
    for case in 0..24 {
        // Axes of 2 to 6 texels, any angle; the centre away from the edges.
        let angle = rng.unit() * std::f32::consts::PI;
        let (long, short) = (2.0 + rng.unit() * 4.0, 1.5 + rng.unit() * 0.5);
        let ddx = [long * angle.cos() / n as f32, long * angle.sin() / n as f32];
        let ddy = [-short * angle.sin() / n as f32, short * angle.cos() / n as f32];
        // The spec's ellipse, in texels of level 0 (the only level read).
        let (a0, a1) = ([ddx[0] as f64 * 64.0, ddx[1] as f64 * 64.0], [ddy[0] as f64 * 64.0, ddy[1] as f64 * 64.0]);
        let a = a0[1] * a0[1] + a1[1] * a1[1] + 1.0;
        let b = -2.0 * (a0[0] * a0[1] + a1[0] * a1[1]);
        let c = a0[0] * a0[0] + a1[0] * a1[0] + 1.0;
        let f = a * c - b * b / 4.0;
        // Odd cases: a random centre; even ones: the centre put so that
        // texel (32, 32) lies in the last step (r^2 = 1 - 1/256) in a random
        // direction from it.
        let (u, v) = if case % 2 == 1 {
            (0.3 + rng.unit() * 0.4, 0.3 + rng.unit() * 0.4)
        } else {
            let turn = f64::from(rng.unit()) * std::f64::consts::TAU;
            let e = [turn.cos(), turn.sin()];
            let q = (a * e[0] * e[0] + b * e[0] * e[1] + c * e[1] * e[1]) / f;
            let d = ((1.0 - 1.0 / 256.0) / q).sqrt();
            (((32.0 - d * e[0] + 0.5) / 64.0) as f32, ((32.0 - d * e[1] + 0.5) / 64.0) as f32)
        };
        let (sc, tc) = (f64::from(u) * 64.0 - 0.5, f64::from(v) * 64.0 - 0.5);
        let r2 = |x: i64, y: i64| {
            let (ss, tt) = (x as f64 - sc, y as f64 - tc);
            (a * ss * ss + b * ss * tt + c * tt * tt) / f
        };
        let hot = |x: i64, y: i64| {
            let mut owned = Owned::<R32F>::from_fn::<Linear>(n, n, |i, j| {
                R32F(if (i64::from(i), i64::from(j)) == (x, y) { 1.0 } else { 0.0 })
            });
            let t = owned.build::<Linear>(BuildOptions::default());
            (s.sample(&t, [u, v], Lod::Grad(ddx, ddy))[0], reference::sample_grad(&s, &t, u, v, ddx, ddy)[0])
        };
        // The texel nearest the centre: step 0 or 1 (r^2 < 1/2 / (1 + ...)).
        let (cx, cy) = (sc.round() as i64, tc.round() as i64);
        let centre_step = (r2(cx, cy) * 128.0).floor() as usize;
        let (centre, centre_reference) = hot(cx, cy);
        assert_eq!(centre, centre_reference, "case {case}: sampler and reference");
        for y in cy - 8..=cy + 8 {
            for x in cx - 8..=cx + 8 {
                let q = r2(x, y);
                let near_step = ((q * 128.0) - (q * 128.0).round()).abs() < 128e-4;
                if q >= 1.0 || near_step || (x, y) == (cx, cy) {
                    continue;
                }
                let step = (q * 128.0).floor() as usize;
                let (got, got_reference) = hot(x, y);
                assert_eq!(got, got_reference, "case {case}: sampler and reference at ({x}, {y})");
                if step == 127 {
                    assert_eq!(got, 0.0, "case {case}: r^2 {q} is in the last step: weight 0");
                    last_step += 1;
                } else {
                    let want = table(step) / table(centre_step);
                    let ratio = f64::from(got) / f64::from(centre);
                    assert!(
                        (ratio - want).abs() <= 1e-6 * want,
                        "case {case}: texel ({x}, {y}) at r^2 {q}: weight ratio {ratio} vs table[{step}] / table[{centre_step}] = {want}"
                    );
                }
                checked += 1;
            }
        }
    }
    assert!(checked > 500 && last_step >= 12, "{checked} texels checked, {last_step} in the last step");
}

/// EWA where only a clamped LOD leads: footprints the level-of-detail rule
/// alone never makes, held to the model (`Oracle::ewa`), at the production
/// entry point and the reference.
///
/// * Small ellipses: `with_lod_range(1, 1)` reads level 1 for footprints
///   of about one level-0 texel, so the ellipse at that level is the unit
///   reconstruction circle widened by axes of 0.45 to 0.65 texels: the
///   scan box must reach the texels at `r^2` near 1 (a box from a wrong
///   extent formula, smaller than the ellipse, loses them).
/// * Long slanted ellipses: `with_lod_range(0.25, 0.25)` reads level 0 for
///   footprints of 180 to 190 texels by 12 to 13, on the diagonal, so the
///   axis cap (64 texels at the level read, spec section 7b) shrinks both
///   axes by about a third. The texture is diagonal stripes along the
///   major axis, 11.3 texels wide (16 in `i + j`); footprints centred in a
///   stripe read 1 exactly (the shrunk minor semi-axis with the unit
///   circle is at most 4.7 texels), ones on a stripe's edge a blend: a
///   minor axis shrunk wrongly (one component scaled, the other not)
///   reaches the next stripe.
#[test]
fn ewa_footprints_at_clamped_lods_match_the_model() {
    let mut rng = SplitMix(2212);
    let check = |t: &Texture<R32F, Linear>, s: &Sampler, u: f32, v: f32, ddx: [f32; 2], ddy: [f32; 2]| {
        let want = Oracle::new(t, s).ewa(u, v, ddx, ddy);
        assert!(!want.sensitive, "a query the model cannot decide: {u} {v} {ddx:?} {ddy:?}");
        for (what, got) in [
            ("sample_grad", s.sample(t, [u, v], Lod::Grad(ddx, ddy))),
            ("reference", reference::sample_grad(s, t, u, v, ddx, ddy)),
        ] {
            let (g, w) = (f64::from(got[0]), want.value[0]);
            assert!(
                (g - w).abs() <= VALUE_TOLERANCE + want.spread[0],
                "{what}: {g} vs model {w} +- {} at ({u}, {v}) {ddx:?} {ddy:?}",
                want.spread[0]
            );
        }
        want.value[0]
    };
    let ewa = |min_lod, max_lod| {
        Sampler::new(Filter::Linear, Filter::Linear, MipMode::Nearest)
            .with_max_anisotropy(16.0)
            .with_anisotropy(Anisotropy::Ewa)
            .with_lod_range(min_lod, max_lod)
    };

    let n = 32u32;
    let base: Vec<R32F> = (0..n * n).map(|_| R32F(rng.unit())).collect();
    let mut storage = vec![R32F(0.0); Linear::required_len(n, n)];
    let noise =
        Texture::<R32F, Linear>::build_with_layout(&base, n, n, n as usize, &mut storage, BuildOptions::default())
            .unwrap();
    let s = ewa(1.0, 1.0);
    for _ in 0..200 {
        let angle = rng.unit() * std::f32::consts::PI;
        let (long, short) = (0.9 + rng.unit() * 0.4, 0.9 + rng.unit() * 0.4);
        let ddx = [long * angle.cos() / n as f32, long * angle.sin() / n as f32];
        let ddy = [-short * angle.sin() / n as f32, short * angle.cos() / n as f32];
        check(&noise, &s, 0.1 + rng.unit() * 0.8, 0.1 + rng.unit() * 0.8, ddx, ddy);
    }

    let n = 128u32;
    let stripes: Vec<R32F> = (0..n * n).map(|i| R32F(f32::from(u8::from((i % n + i / n) % 32 < 16)))).collect();
    let mut storage = vec![R32F(0.0); Linear::required_len(n, n)];
    let striped =
        Texture::<R32F, Linear>::build_with_layout(&stripes, n, n, n as usize, &mut storage, BuildOptions::default())
            .unwrap();
    let s = ewa(0.25, 0.25);
    let (mut inside, mut across) = (0, 0);
    for case in 0..60 {
        let (long, short) = (180.0 + rng.unit() * 10.0, 12.0 + rng.unit());
        let h = std::f32::consts::FRAC_1_SQRT_2;
        let ddx = [-long * h / n as f32, long * h / n as f32];
        let ddy = [short * h / n as f32, short * h / n as f32];
        // Texel indices i + j in [0, 16) + 32 k read 1: a centre on the
        // stripe's middle line (i + j = 7.5), or on its edge (i + j = 15.5).
        let along = rng.unit() * n as f32;
        let line = if case % 2 == 0 { 7.5 } else { 15.5 };
        let (x, y) = (along, line - along + 128.0);
        let value = check(&striped, &s, (x + 0.5) / n as f32, (y + 0.5) / n as f32, ddx, ddy);
        if case % 2 == 0 {
            assert_eq!(value, 1.0, "the model's ellipse stays in its stripe");
            inside += 1;
        } else {
            assert!(value > 0.2 && value < 0.8, "the model's ellipse straddles the edge: {value}");
            across += 1;
        }
    }
    assert_eq!((inside, across), (30, 30));
}

/// Arrays (spec section 14) against the model: layers of random sizes and
/// both layouts, the layer of each sample by the layer rule written out in
/// the oracle (ties to even, clamped, NaN to 0: coordinates drawn near
/// halves and past both ends), every array batch held to the oracle of that
/// layer (EWA within its table's range) where no decision is sensitive, and
/// to the hull always.
fn array_values_match<L: Layout>(
    w: u32,
    h: u32,
    layers: u32,
    seed: u64,
    s: Sampler,
    queries: &[(Query, f32)],
) -> Result<(), TestCaseError> {
    let images: Vec<Owned<Rgba32F>> = (0..layers).map(|k| Owned::random::<L>(w, h, seed ^ u64::from(k))).collect();
    let base: Vec<Rgba32F> = images.iter().flat_map(|o| o.base.iter().copied()).collect();
    let mut storage = vec![Rgba32F([0.0; 4]); TextureArray::<Rgba32F, L>::required_len(w, h, layers)];
    let array = TextureArray::<Rgba32F, L>::build_with_layout(
        &base,
        w,
        h,
        layers,
        w as usize,
        &mut storage,
        BuildOptions::default(),
    )
    .unwrap();
    let oracles: Vec<Oracle> = (0..layers).map(|k| Oracle::new(&array.layer(k).unwrap(), &s)).collect();
    let uv: Vec<[f32; 2]> = queries.iter().map(|(q, _)| [q.u, q.v]).collect();
    let layer: Vec<f32> = queries.iter().map(|&(_, l)| l).collect();
    let lod: Vec<f32> = queries.iter().map(|(q, _)| q.lod).collect();
    let (ddx, ddy): (Vec<_>, Vec<_>) = queries.iter().map(|(q, _)| (q.ddx, q.ddy)).unzip();
    let n = queries.len();
    let (mut plain, mut at_lod, mut at_grad) = (vec![[0.0; 4]; n], vec![[0.0; 4]; n], vec![[0.0; 4]; n]);
    s.sample_batch(&array, &layered(&uv, &layer), Lods::Base, &mut plain).unwrap();
    s.sample_batch(&array, &layered(&uv, &layer), Lods::PerSample(&lod), &mut at_lod).unwrap();
    s.sample_batch(&array, &layered(&uv, &layer), Lods::Grad(&ddx, &ddy), &mut at_grad).unwrap();
    for (k, (q, l)) in queries.iter().enumerate() {
        let oracle = &oracles[expected_layer(*l, layers) as usize];
        let what = |name: &str| format!("{name} at layer coordinate {l}");
        let base = oracle.sample_lod(q.u, q.v, 0.0);
        compare(plain[k], &base, VALUE_TOLERANCE, &what("sample_array_batch"))?;
        in_hull(plain[k], &base, &what("sample_array_batch"))?;
        let lod = oracle.sample_lod(q.u, q.v, q.lod);
        compare(at_lod[k], &lod, VALUE_TOLERANCE, &what("sample_array_lod_batch"))?;
        in_hull(at_lod[k], &lod, &what("sample_array_lod_batch"))?;
        let grad = oracle.sample_grad(q.u, q.v, q.ddx, q.ddy);
        compare(at_grad[k], &grad, VALUE_TOLERANCE, &what("sample_array_grad_batch"))?;
        in_hull(at_grad[k], &grad, &what("sample_array_grad_batch"))?;
    }
    Ok(())
}

/// Layer coordinates: in range, on and near the halves, past both ends, NaN.
fn layer_coordinate() -> impl Strategy<Value = f32> {
    prop_oneof![
        4 => -0.6f32..5.6,
        2 => (0u32..6).prop_map(|k| k as f32 + 0.5),
        1 => prop::sample::select(vec![f32::NAN, f32::INFINITY, f32::NEG_INFINITY, -1.0e9, 1.0e9, 0.4999999, 1.5000001]),
    ]
}

proptest! {
    #![proptest_config(config(96))]
    #[test]
    fn array_values_equal_the_oracle_of_their_layer(
        w in 1u32..=24, h in 1u32..=24, layers in 1u32..=5, tiled in any::<bool>(), seed in any::<u64>(),
        s in sampler(),
        points in prop::collection::vec(
            (near_coordinate(), near_coordinate(), lod_value(), [derivative(), derivative()], [derivative(), derivative()])
                .prop_map(|(u, v, lod, ddx, ddy)| Query { u, v, lod, ddx, ddy }),
            1..40),
        // Runs of one layer, some longer than the 256-sample block, and
        // single samples alike.
        runs in prop::collection::vec((layer_coordinate(), prop_oneof![3 => 1usize..8, 1 => 200usize..300]), 1..5)
    ) {
        let queries: Vec<(Query, f32)> = runs
            .iter()
            .flat_map(|&(layer, len)| (0..len).map(move |i| (i, layer)))
            .enumerate()
            .map(|(k, (_, layer))| (points[k % points.len()], layer))
            .collect();
        if tiled {
            array_values_match::<Tiled>(w, h, layers, seed, s, &queries)?;
        } else {
            array_values_match::<Linear>(w, h, layers, seed, s, &queries)?;
        }
    }
}

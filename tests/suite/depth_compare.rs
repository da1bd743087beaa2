//! Depth comparison (spec section 13): compare-then-filter equals filtering
//! a texture of the comparisons' 0s and 1s (made here, by an independent
//! comparison), for every filter, entry point and operator; the batch (the
//! kernels' percentage-closer filtering) equals the reference within 1e-5
//! and is layout independent; gather with a reference returns the four
//! comparisons; bad references are defined.

use crate::common::strategies::*;
use crate::common::*;
use mipfilter::*;
use proptest::prelude::*;
use proptest::test_runner::TestCaseError;

/// Vulkan's table, written out: does `reference OP depth` hold?
pub(crate) fn holds(op: CompareOp, reference: f32, depth: f32) -> bool {
    let (r, d) = (f64::from(reference), f64::from(depth));
    match op {
        CompareOp::Never => false,
        CompareOp::Less => r < d,
        CompareOp::Equal => r == d,
        CompareOp::LessOrEqual => r <= d,
        CompareOp::Greater => r > d,
        CompareOp::NotEqual => r != d,
        CompareOp::GreaterOrEqual => r >= d,
        CompareOp::Always => true,
    }
}

/// A depth format for the tests: its texels from unit depths, and whether
/// the reference is clamped to [0, 1] (unorm).
trait DepthTexel: TestTexel {
    const UNORM: bool;
    fn from_depth(d: f32) -> Self;
}
impl DepthTexel for D16 {
    const UNORM: bool = true;
    fn from_depth(d: f32) -> Self {
        D16((d.clamp(0.0, 1.0) * 65535.0).round() as u16)
    }
}
impl DepthTexel for D32F {
    const UNORM: bool = false;
    fn from_depth(d: f32) -> Self {
        D32F(d)
    }
}

/// Depths that tie often (a few distinct values) so `Equal` and the
/// boundaries of the other operators are exercised.
fn depth_of(seed: u64, k: usize) -> f32 {
    let mut rng = SplitMix(seed.wrapping_add(k as u64 * 0x9e37_79b9));
    [0.0, 0.25, 0.5, 0.75, 1.0][(rng.unit() * 4.999) as usize]
}

fn compare_is_filtering_the_comparisons<T: DepthTexel, L: Layout>(
    w: u32,
    h: u32,
    seed: u64,
    s: Sampler,
    op: CompareOp,
    reference: f32,
    queries: &[Query],
) -> Result<Vec<u32>, TestCaseError> {
    let s = s.with_compare(op);
    let mut owned = Owned::<T>::from_fn::<L>(w, h, |x, y| T::from_depth(depth_of(seed, (y * w + x) as usize)));
    let t = owned.build::<L>(BuildOptions::default());
    // The comparisons of every stored texel, level by level, as an R32F
    // chain of 0s and 1s in the same layout; the border compared too.
    let clamped = if T::UNORM && !reference.is_nan() { reference.clamp(0.0, 1.0) } else { reference };
    let pass = |depth: f32| if holds(op, clamped, depth) { 1.0 } else { 0.0 };
    let mut storage = vec![R32F(0.0); t.geometry().len()];
    for (k, level) in t.geometry().levels().iter().enumerate() {
        for y in 0..level.height {
            for x in 0..level.width {
                storage[L::texel_index(level, x, y)] = R32F(pass(t.texel(k, x, y).unwrap().to_linear()[0]));
            }
        }
    }
    let passes = Texture::<R32F, L>::from_levels_with_layout(&storage, w, h).unwrap();
    let plain = s.with_border([pass(s.border()[0]), 0.0, 0.0, 1.0]);
    let mut results = vec![];
    for q in queries {
        let want = reference::sample_lod(&plain, &passes, q.u, q.v, q.lod)[0];
        let got = s.compare(&t, [q.u, q.v], reference, Lod::At(q.lod));
        prop_assert_eq!(got.to_bits(), want.to_bits(), "sample_compare_lod {} vs {} at {:?}", got, want, q);
        let want = reference::sample_grad(&plain, &passes, q.u, q.v, q.ddx, q.ddy)[0];
        let got = s.compare(&t, [q.u, q.v], reference, Lod::Grad(q.ddx, q.ddy));
        prop_assert_eq!(got.to_bits(), want.to_bits(), "sample_compare_grad {} vs {} at {:?}", got, want, q);
        let want = reference::gather(&plain, &passes, q.u, q.v, 0);
        prop_assert_eq!(s.gather_compare(&t, [q.u, q.v], reference), want, "gather_compare at {:?}", q);
        results.push(s.compare(&t, [q.u, q.v], reference, Lod::Base).to_bits());
    }
    // The batch: the kernels' percentage-closer filtering, within 1e-5.
    let uv: Vec<[f32; 2]> = queries.iter().map(|q| [q.u, q.v]).collect();
    let references = vec![reference; uv.len()];
    let mut out = vec![f32::NAN; uv.len()];
    s.compare_batch(&t, &uv, &references, Lods::Base, &mut out).unwrap();
    for (q, got) in queries.iter().zip(&out) {
        let want = s.compare(&t, [q.u, q.v], reference, Lod::Base);
        prop_assert!((got - want).abs() <= 1e-5, "sample_compare_batch {} vs {} at {:?}", got, want, q);
        prop_assert!((0.0..=1.0).contains(got), "{got} at {q:?}");
        results.push(got.to_bits());
    }
    let mut gathered = vec![[f32::NAN; 4]; uv.len()];
    s.gather_compare_batch(&t, &uv, &references, &mut gathered).unwrap();
    for (q, got) in queries.iter().zip(&gathered) {
        prop_assert_eq!(*got, s.gather_compare(&t, [q.u, q.v], reference), "gather_compare_batch at {:?}", q);
    }
    Ok(results)
}

proptest! {
    #![proptest_config(config(256))]
    #[test]
    fn compare_then_filter_is_filtering_the_comparisons(
        w in dimension(), h in dimension(), unorm in any::<bool>(), seed in any::<u64>(), op in 0usize..8,
        reference in prop_oneof![4 => prop::sample::select(vec![-0.5f32, 0.0, 0.25, 0.5, 0.75, 1.0, 1.5]),
                                 2 => -0.2f32..1.2, 1 => Just(f32::NAN)],
        s in sampler(), queries in prop::collection::vec(query(), 1..8)
    ) {
        let op = CompareOp::ALL[op];
        let (tiled, linear) = if unorm {
            (compare_is_filtering_the_comparisons::<D16, Tiled>(w, h, seed, s, op, reference, &queries)?,
             compare_is_filtering_the_comparisons::<D16, Linear>(w, h, seed, s, op, reference, &queries)?)
        } else {
            (compare_is_filtering_the_comparisons::<D32F, Tiled>(w, h, seed, s, op, reference, &queries)?,
             compare_is_filtering_the_comparisons::<D32F, Linear>(w, h, seed, s, op, reference, &queries)?)
        };
        prop_assert_eq!(tiled, linear, "Tiled and Linear differ");
    }
}

/// Bilinear PCF by hand on a 2x2 map: the weighted count of lit texels.
#[test]
fn bilinear_compare_is_percentage_closer_filtering() {
    let depths = [D32F(0.1), D32F(0.9), D32F(0.5), D32F(0.3)];
    let mut storage = [D32F(0.0); Linear::required_len(2, 2)];
    let map =
        Texture::<D32F, Linear>::build_with_layout(&depths, 2, 2, 2, &mut storage, BuildOptions::default()).unwrap();
    let s = Sampler::BILINEAR.with_wrap(Wrap::ClampToEdge, Wrap::ClampToEdge).with_compare(CompareOp::Less);
    // At (0.5 + 0.25) texels: weights (0.75, 0.25) across, (0.5, 0.5) down.
    let (u, v) = (0.625, 0.5);
    // Lit where 0.4 < D: texels 1 (0.9) and 2 (0.5).
    let want = 0.25 * 0.5 + 0.75 * 0.5;
    assert!((s.compare(&map, [u, v], 0.4, Lod::Base) - want).abs() < 1e-6);
    let mut out = [0.0; 1];
    s.compare_batch(&map, &[[u, v]], &[0.4], Lods::Base, &mut out).unwrap();
    assert!((out[0] - want).abs() < 1e-6);
}

/// NaN and out-of-range references, and NaN coordinates: defined.
#[test]
fn bad_references_are_defined() {
    let depths = [D16(0), D16(32768), D16(65535), D16(16384)];
    let mut storage = [D16(0); Tiled::required_len(2, 2)];
    let map = Texture::<D16>::build(&depths, 2, 2, 2, &mut storage, BuildOptions::default()).unwrap();
    for op in CompareOp::ALL {
        let s = Sampler::BILINEAR.with_compare(op);
        let nan = s.compare(&map, [0.3, 0.6], f32::NAN, Lod::Base);
        // IEEE: a NaN reference passes only NotEqual and Always.
        let want = if matches!(op, CompareOp::NotEqual | CompareOp::Always) { 1.0 } else { 0.0 };
        assert_eq!(nan, want, "{op:?}");
        // Unorm depths clamp the reference: 7 compares as 1, -3 as 0.
        assert_eq!(s.compare(&map, [0.3, 0.6], 7.0, Lod::Base), s.compare(&map, [0.3, 0.6], 1.0, Lod::Base), "{op:?}");
        assert_eq!(s.compare(&map, [0.3, 0.6], -3.0, Lod::Base), s.compare(&map, [0.3, 0.6], 0.0, Lod::Base), "{op:?}");
        let value = s.compare(&map, [f32::NAN, f32::INFINITY], 0.5, Lod::Base);
        assert!((0.0..=1.0).contains(&value));
        let mut out = [9.0; 2];
        s.compare_batch(&map, &[[f32::NAN, 0.5], [0.3, 0.6]], &[0.5, f32::NAN], Lods::Base, &mut out).unwrap();
        assert_eq!(out[1], want, "{op:?}");
        assert!(out.iter().all(|x| (0.0..=1.0).contains(x)));
    }
    let s = Sampler::BILINEAR;
    let mut out = [0.0; 2];
    assert_eq!(
        s.compare_batch(&map, &[[0.5; 2]; 2], &[0.5], Lods::Base, &mut out),
        Err(Error::LengthMismatch { expected: 2, got: 1 })
    );
}

//! Spec section 8, item 11: NaN and infinite texels in a float texture are
//! data. A tap that reads one makes that channel of the result non-finite,
//! whatever its weight, in the reference and every fast path alike; no other
//! channel, and no other sample, becomes non-finite; nothing panics. Checked
//! under every filter, mip mode, wrap and anisotropy method, against the
//! independent model (`common/oracle.rs`), whose f64 sums propagate
//! non-finite texels by plain arithmetic.

use crate::common::oracle::{Answer, Oracle};
use crate::common::strategies::*;
use crate::common::*;
use mipfilter::*;
use proptest::prelude::*;
use proptest::test_runner::TestCaseError;

/// Same finiteness channel by channel.
fn same_pattern(a: [f32; 4], b: [f32; 4], what: &str) -> Result<(), TestCaseError> {
    for c in 0..4 {
        prop_assert_eq!(a[c].is_finite(), b[c].is_finite(), "{}: channel {}: {:?} vs reference {:?}", what, c, a, b);
        if a[c].is_finite() {
            prop_assert!((a[c] - b[c]).abs() <= 1e-5, "{}: channel {}: {:?} vs reference {:?}", what, c, a, b);
        }
    }
    Ok(())
}

/// The reference against the oracle, where the oracle's decisions are firm.
fn matches_oracle(got: [f32; 4], want: &Answer, what: &str) -> Result<(), TestCaseError> {
    if want.sensitive {
        return Ok(());
    }
    for c in 0..4 {
        prop_assert_eq!(
            got[c].is_finite(),
            want.value[c].is_finite(),
            "{}: channel {}: reference {:?} vs oracle {:?}",
            what,
            c,
            got,
            want.value
        );
    }
    Ok(())
}

fn poisoned(w: u32, h: u32, seed: u64, spots: &[(u32, u32, usize, f32)]) -> Owned<Rgba32F> {
    let mut owned = Owned::<Rgba32F>::random::<Tiled>(w, h, seed);
    for &(x, y, c, value) in spots {
        let (x, y) = (x % w, y % h);
        owned.base[(y * w + x) as usize].0[c] = value;
    }
    owned
}

proptest! {
    #![proptest_config(config(256))]

    #[test]
    fn non_finite_texels_reach_exactly_the_results_that_read_them(
        w in 1u32..=24, h in 1u32..=24, seed in any::<u64>(), s in sampler(),
        spots in prop::collection::vec(
            (0u32..24, 0u32..24, 0usize..4, prop::sample::select(vec![f32::NAN, f32::INFINITY, f32::NEG_INFINITY])), 1..4),
        queries in prop::collection::vec(query(), 1..9)
    ) {
        let mut owned = poisoned(w, h, seed, &spots);
        let t = owned.build::<Tiled>(BuildOptions::default());
        let oracle = Oracle::new(&t, &s);
        let n = queries.len();
        let Batch { uv, lod: lods, ddx, ddy, .. } = Batch::of(&queries);
        let (mut by_lod, mut by_grad) = (vec![[0.0; 4]; n], vec![[0.0; 4]; n]);
        s.sample_batch(&t, &uv, Lods::PerSample(&lods), &mut by_lod).unwrap();
        s.sample_batch(&t, &uv, Lods::Grad(&ddx, &ddy), &mut by_grad).unwrap();
        for (k, q) in queries.iter().enumerate() {
            let spec = reference::sample_lod(&s, &t, q.u, q.v, q.lod);
            matches_oracle(spec, &oracle.sample_lod(q.u, q.v, q.lod), "reference::sample_lod")?;
            same_pattern(s.sample(&t, [q.u, q.v], Lod::At(q.lod)), spec, "sample_lod")?;
            same_pattern(by_lod[k], spec, "sample_lod_batch")?;
            let spec = reference::sample_grad(&s, &t, q.u, q.v, q.ddx, q.ddy);
            matches_oracle(spec, &oracle.sample_grad(q.u, q.v, q.ddx, q.ddy), "reference::sample_grad")?;
            same_pattern(s.sample(&t, [q.u, q.v], Lod::Grad(q.ddx, q.ddy)), spec, "sample_grad")?;
            same_pattern(by_grad[k], spec, "sample_grad_batch")?;
            let uv = q.quad();
            let (qx, qy) = coarse_derivatives(&uv);
            let quad = s.quad(&t, uv);
            for p in 0..4 {
                same_pattern(quad[p], reference::sample_grad(&s, &t, uv[p][0], uv[p][1], qx, qy), "sample_quad")?;
            }
        }
    }
}

/// A NaN texel with weight zero still reaches the result: bilinear exactly at
/// the centre of its neighbour reads it with weight 0 (spec item 11, "whatever
/// its weight"), and only in the channel it is in.
#[test]
fn a_non_finite_texel_of_weight_zero_still_reaches_the_result() {
    for poison in [f32::NAN, f32::INFINITY, f32::NEG_INFINITY] {
        let mut owned = poisoned(4, 4, 5, &[(2, 1, 1, poison)]);
        let t = owned.build::<Linear>(BuildOptions::default());
        let s = Sampler::BILINEAR.with_wrap(Wrap::ClampToEdge, Wrap::ClampToEdge);
        // The centre of texel (1, 1): texel (2, 1) has weight 0 in the footprint.
        let (u, v) = (1.5 / 4.0, 1.5 / 4.0);
        let mut batch = [[0.0; 4]; 1];
        s.sample_batch(&t, &[[u, v]], Lods::Base, &mut batch).unwrap();
        for got in [reference::sample(&s, &t, u, v), s.sample(&t, [u, v], Lod::Base), batch[0]] {
            assert!(!got[1].is_finite(), "{poison}: {got:?}");
            assert!(got[0].is_finite() && got[2].is_finite() && got[3].is_finite(), "{poison}: {got:?}");
        }
        // Away from it (texel (0, 3)'s centre), every channel is finite.
        let far = s.sample(&t, [0.5 / 4.0, 3.5 / 4.0], Lod::Base);
        assert!(far.iter().all(|c| c.is_finite()), "{far:?}");
        // Trilinear at a LOD whose blend weight on level 1 is 0 reads level 1
        // no more than it must: exactly level 0's result.
        let trilinear = Sampler::TRILINEAR.with_wrap(Wrap::ClampToEdge, Wrap::ClampToEdge);
        assert_eq!(trilinear.sample(&t, [0.5 / 4.0, 3.5 / 4.0], Lod::At(0.0)), far);
    }
}

/// A case the property test found: five anisotropic taps along v land, in
/// exact arithmetic, on texel centres of a 1x19 texture, so rounding decides
/// whether each bilinear footprint reaches the NaN texel next to them at
/// weight ~0. The oracle must call that sensitive rather than demand one
/// answer (it did not, once: a flaky failure).
#[test]
fn taps_on_texel_centres_beside_a_nan_texel_are_sensitive() {
    let mut owned = poisoned(1, 19, 0, &[(0, 8, 0, f32::NAN)]);
    let t = owned.build::<Tiled>(BuildOptions::default());
    let s = Sampler::new(Filter::Nearest, Filter::Linear, MipMode::None)
        .with_max_anisotropy(4.525678)
        .with_lod_range(0.0, 7.802547);
    let oracle = Oracle::new(&t, &s);
    let (u, v, ddx, ddy) = (0.0, 0.5, [0.0, 5.0], [0.0, 0.0]);
    let want = oracle.sample_grad(u, v, ddx, ddy);
    let got = reference::sample_grad(&s, &t, u, v, ddx, ddy);
    assert!(want.sensitive || got[0].is_finite() == want.value[0].is_finite(), "{got:?} vs {:?}", want.value);
    assert!(want.sensitive, "the taps sit on texel centres");
}

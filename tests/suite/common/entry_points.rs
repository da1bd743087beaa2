//! Every sampling entry point of one texture against the reference (1e-5),
//! and the reference against the independent oracle where its decisions are
//! not sensitive: shared by the tests of formats the first tests did not
//! cover (a user's own format, the packed and half formats).

use super::oracle::Oracle;
use super::strategies::{Batch, Query, coarse_derivatives};
use mipfilter::*;
use proptest::prelude::*;
use proptest::test_runner::TestCaseError;

fn close(fast: [f32; 4], spec: [f32; 4], what: &str) -> Result<(), TestCaseError> {
    for c in 0..4 {
        let same_non_finite = !spec[c].is_finite() && fast[c].to_bits() == spec[c].to_bits();
        prop_assert!(same_non_finite || (fast[c] - spec[c]).abs() <= 1e-5, "{what}: {fast:?} vs reference {spec:?}");
    }
    Ok(())
}

/// Checks every entry point on `t` for `queries`; returns every result, in
/// order, so that two layouts can be compared bit for bit.
pub fn every_entry_point_matches_reference<T: Texel, L: Layout>(
    t: &Texture<'_, T, L>,
    s: Sampler,
    queries: &[Query],
) -> Result<Vec<[f32; 4]>, TestCaseError> {
    let (w, h) = (t.width(), t.height());
    let oracle = Oracle::new(t, &s);
    let n = queries.len();
    let Batch { uv, lod: lods, ddx, ddy, .. } = Batch::of(queries);
    let (mut plain, mut by_lod, mut by_grad) = (vec![[0.0; 4]; n], vec![[0.0; 4]; n], vec![[0.0; 4]; n]);
    s.sample_batch(t, &uv, Lods::Base, &mut plain).unwrap();
    s.sample_batch(t, &uv, Lods::PerSample(&lods), &mut by_lod).unwrap();
    s.sample_batch(t, &uv, Lods::Grad(&ddx, &ddy), &mut by_grad).unwrap();
    let mut results = Vec::new();
    let mut keep = |value: [f32; 4]| {
        results.push(value);
        value
    };
    for (k, q) in queries.iter().enumerate() {
        let spec = reference::sample(&s, t, q.u, q.v);
        close(keep(s.sample(t, [q.u, q.v], Lod::Base)), spec, "sample")?;
        close(keep(plain[k]), spec, "sample_batch")?;
        let spec = reference::sample_lod(&s, t, q.u, q.v, q.lod);
        close(keep(s.sample(t, [q.u, q.v], Lod::At(q.lod))), spec, "sample_lod")?;
        close(keep(by_lod[k]), spec, "sample_lod_batch")?;
        let want = oracle.sample_lod(q.u, q.v, q.lod);
        if !want.sensitive && q.u.abs() < 10.0 && q.v.abs() < 10.0 {
            for c in 0..4 {
                prop_assert!((f64::from(spec[c]) - want.value[c]).abs() < 2e-5, "{spec:?} vs oracle {:?}", want.value);
            }
        }
        let spec = reference::sample_grad(&s, t, q.u, q.v, q.ddx, q.ddy);
        close(keep(s.sample(t, [q.u, q.v], Lod::Grad(q.ddx, q.ddy))), spec, "sample_grad")?;
        close(keep(by_grad[k]), spec, "sample_grad_batch")?;
        let (x, y) = (q.u * w as f32 - 0.5, q.v * h as f32 - 0.5);
        let (un, vn) = ((x + 0.5) / w as f32, (y + 0.5) / h as f32);
        let spec = reference::sample_lod(&s, t, un, vn, q.lod);
        close(keep(s.sample(t, (t).to_uv([x, y]), Lod::At(q.lod))), spec, "sample_texel_lod")?;
        close(keep(s.sample(t, (t).to_uv([x, y]), Lod::Base)), reference::sample(&s, t, un, vn), "sample_texel")?;
        let uv = q.quad();
        let (qx, qy) = coarse_derivatives(&uv);
        let quad = s.quad(t, uv);
        for p in 0..4 {
            close(keep(quad[p]), reference::sample_grad(&s, t, uv[p][0], uv[p][1], qx, qy), "sample_quad")?;
        }
    }
    Ok(results)
}

//! A format the crate does not know, implemented through the public `Texel`
//! trait with only the required items: RGB565 (5-6-5 bits, the embedded
//! displays' format). It goes through mip generation (the trait's default
//! area average) and every sampling entry point, which must equal the
//! reference, and the reference the independent model.

mod common;
use common::oracle::Oracle;
use common::strategies::*;
use common::*;
use mipfilter::*;
use proptest::prelude::*;

#[derive(Clone, Copy, Debug, Default, PartialEq, bytemuck::Pod, bytemuck::Zeroable)]
#[repr(transparent)]
struct Rgb565(u16);

impl Rgb565 {
    fn fields(self) -> [u16; 3] {
        [self.0 >> 11, (self.0 >> 5) & 63, self.0 & 31]
    }
}

impl Texel for Rgb565 {
    const CHANNELS: usize = 3;
    fn to_linear(self) -> [f32; 4] {
        let [r, g, b] = self.fields();
        [f32::from(r) / 31.0, f32::from(g) / 63.0, f32::from(b) / 31.0, 1.0]
    }
    fn from_linear(linear: [f32; 4]) -> Self {
        let quantise = |x: f32, max: f32| (x.clamp(0.0, 1.0) * max).round() as u16;
        Rgb565((quantise(linear[0], 31.0) << 11) | (quantise(linear[1], 63.0) << 5) | quantise(linear[2], 31.0))
    }
}

impl TestTexel for Rgb565 {
    const NAME: &'static str = "Rgb565";
    fn from_unit(v: [f32; 4]) -> Self {
        Rgb565::from_linear(v)
    }
}

fn close(fast: [f32; 4], spec: [f32; 4], what: &str) -> Result<(), TestCaseError> {
    for c in 0..4 {
        prop_assert!((fast[c] - spec[c]).abs() <= 1e-5, "{what}: {fast:?} vs reference {spec:?}");
    }
    Ok(())
}

use proptest::test_runner::TestCaseError;

fn every_entry_point<L: Layout>(w: u32, h: u32, seed: u64, s: Sampler, queries: &[Query]) -> Result<(), TestCaseError> {
    let mut owned = Owned::<Rgb565>::random::<L>(w, h, seed);
    let t = owned.build::<L>(BuildOptions::default());
    let oracle = Oracle::new(&t, &s);
    let n = queries.len();
    let Batch { uv, lod: lods, ddx, ddy, .. } = Batch::of(queries);
    let (mut plain, mut by_lod, mut by_grad) = (vec![[0.0; 4]; n], vec![[0.0; 4]; n], vec![[0.0; 4]; n]);
    s.sample_batch(&t, &uv, &mut plain).unwrap();
    s.sample_lod_batch(&t, &uv, &lods, &mut by_lod).unwrap();
    s.sample_grad_batch(&t, &uv, &ddx, &ddy, &mut by_grad).unwrap();
    for (k, q) in queries.iter().enumerate() {
        let spec = reference::sample(&s, &t, q.u, q.v);
        close(s.sample(&t, q.u, q.v), spec, "sample")?;
        close(plain[k], spec, "sample_batch")?;
        let spec = reference::sample_lod(&s, &t, q.u, q.v, q.lod);
        close(s.sample_lod(&t, q.u, q.v, q.lod), spec, "sample_lod")?;
        close(by_lod[k], spec, "sample_lod_batch")?;
        let want = oracle.sample_lod(q.u, q.v, q.lod);
        if !want.sensitive && q.u.abs() < 10.0 && q.v.abs() < 10.0 {
            for c in 0..4 {
                prop_assert!((f64::from(spec[c]) - want.value[c]).abs() < 2e-5, "{spec:?} vs oracle {:?}", want.value);
            }
        }
        let spec = reference::sample_grad(&s, &t, q.u, q.v, q.ddx, q.ddy);
        close(s.sample_grad(&t, q.u, q.v, q.ddx, q.ddy), spec, "sample_grad")?;
        close(by_grad[k], spec, "sample_grad_batch")?;
        let (x, y) = (q.u * w as f32 - 0.5, q.v * h as f32 - 0.5);
        let (un, vn) = ((x + 0.5) / w as f32, (y + 0.5) / h as f32);
        close(s.sample_texel_lod(&t, x, y, q.lod), reference::sample_lod(&s, &t, un, vn, q.lod), "sample_texel_lod")?;
        close(s.sample_texel(&t, x, y), reference::sample(&s, &t, un, vn), "sample_texel")?;
        let uv = q.quad();
        let (qx, qy) = coarse_derivatives(&uv);
        let quad = s.sample_quad(&t, uv);
        for p in 0..4 {
            close(quad[p], reference::sample_grad(&s, &t, uv[p][0], uv[p][1], qx, qy), "sample_quad")?;
        }
    }
    Ok(())
}

proptest! {
    #![proptest_config(config(256))]
    #[test]
    fn a_custom_format_samples_through_every_entry_point(
        w in dimension(), h in dimension(), tiled in any::<bool>(), seed in any::<u64>(),
        s in sampler(), queries in prop::collection::vec(query(), 1..9)
    ) {
        if tiled {
            every_entry_point::<Tiled>(w, h, seed, s, &queries)?;
        } else {
            every_entry_point::<Linear>(w, h, seed, s, &queries)?;
        }
    }
}

/// The trait's default area average: each level is the linear mean of its
/// footprint in the level above, quantised by the format's own `from_linear`.
#[test]
fn a_custom_format_generates_its_chain_by_the_default_average() {
    let mut owned = Owned::<Rgb565>::random::<Tiled>(6, 4, 3);
    let t = owned.build::<Tiled>(BuildOptions::default());
    assert_eq!(t.level_count(), 3);
    for y in 0..2 {
        for x in 0..3 {
            let mut mean = [0.0f64; 3];
            for (dx, dy) in [(0, 0), (1, 0), (0, 1), (1, 1)] {
                let c = t.texel(0, 2 * x + dx, 2 * y + dy).unwrap().to_linear();
                for k in 0..3 {
                    mean[k] += f64::from(c[k]) / 4.0;
                }
            }
            let want =
                [(mean[0] * 31.0).round() as u16, (mean[1] * 63.0).round() as u16, (mean[2] * 31.0).round() as u16];
            let got = t.texel(1, x, y).unwrap().fields();
            for k in 0..3 {
                // Exact but for a mean within f32 rounding of a half step.
                assert!(got[k].abs_diff(want[k]) <= 1, "({x}, {y}) channel {k}: {got:?} vs {want:?}");
            }
        }
    }
}

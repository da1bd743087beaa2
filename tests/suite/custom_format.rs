//! A format the crate does not know, implemented through the public `Texel`
//! trait with only the required items: RGB565 (5-6-5 bits, the embedded
//! displays' format). It goes through mip generation (the trait's default
//! area average) and every sampling entry point, which must equal the
//! reference, and the reference the independent model.

use crate::common::strategies::*;
use crate::common::*;
use mipfilter::*;
use proptest::prelude::*;

#[derive(Clone, Copy, Debug, Default, PartialEq, bytemuck::Pod, bytemuck::Zeroable)]
#[repr(transparent)]
struct Custom565(u16);

impl Custom565 {
    fn fields(self) -> [u16; 3] {
        [self.0 >> 11, (self.0 >> 5) & 63, self.0 & 31]
    }
}

impl Texel for Custom565 {
    const CHANNELS: usize = 3;
    fn to_linear(self) -> [f32; 4] {
        let [r, g, b] = self.fields();
        [f32::from(r) / 31.0, f32::from(g) / 63.0, f32::from(b) / 31.0, 1.0]
    }
    fn from_linear(linear: [f32; 4]) -> Self {
        let quantise = |x: f32, max: f32| (x.clamp(0.0, 1.0) * max).round() as u16;
        Custom565((quantise(linear[0], 31.0) << 11) | (quantise(linear[1], 63.0) << 5) | quantise(linear[2], 31.0))
    }
}

impl TestTexel for Custom565 {
    const NAME: &'static str = "Custom565";
    fn from_unit(v: [f32; 4]) -> Self {
        Custom565::from_linear(v)
    }
}

proptest! {
    #![proptest_config(config(256))]
    #[test]
    fn a_custom_format_samples_through_every_entry_point(
        w in dimension(), h in dimension(), tiled in any::<bool>(), seed in any::<u64>(),
        s in sampler(), queries in prop::collection::vec(query(), 1..9)
    ) {
        if tiled {
            let mut owned = Owned::<Custom565>::random::<Tiled>(w, h, seed);
            every_entry_point_matches_reference(&owned.build::<Tiled>(BuildOptions::default()), s, &queries)?;
        } else {
            let mut owned = Owned::<Custom565>::random::<Linear>(w, h, seed);
            every_entry_point_matches_reference(&owned.build::<Linear>(BuildOptions::default()), s, &queries)?;
        }
    }
}

/// The trait's default area average: each level is the linear mean of its
/// footprint in the level above, quantised by the format's own `from_linear`.
#[test]
fn a_custom_format_generates_its_chain_by_the_default_average() {
    let mut owned = Owned::<Custom565>::random::<Tiled>(6, 4, 3);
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

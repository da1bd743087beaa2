//! The LODs and anisotropic plans of four samples at once (spec sections 5
//! and 7): `lod_math`'s arithmetic on four lanes, the same operations as
//! the scalar instance `sampler/lod.rs` runs, so tap counts, LODs and axes are the
//! reference's bit for bit.

use crate::arrays::{Each, build4};
use crate::sampler::Sampler;
use crate::sampler::lod::{AnisotropicPlan, plan_of_lanes};
use crate::sampler::lod_math::{self, Plan};
use wide::f32x4;

/// Four derivative vectors as lanes: `(du, dv)`.
pub(crate) type Derivatives4 = (f32x4, f32x4);

/// Four derivative vectors given as pairs, as lanes.
#[inline(always)]
pub(crate) fn derivatives4(d: [[f32; 2]; 4]) -> Derivatives4 {
    (f32x4::from(d.each(|v| v[0])), f32x4::from(d.each(|v| v[1])))
}

/// The squared footprint lengths of four samples (`rho_x^2`, `rho_y^2`).
#[inline(always)]
fn squared_lengths4(ddx: Derivatives4, ddy: Derivatives4, width: u32, height: u32) -> (f32x4, f32x4) {
    let (w, h) = (f32x4::splat(width as f32), f32x4::splat(height as f32));
    (lod_math::squared_length(ddx.0, ddx.1, w, h), lod_math::squared_length(ddy.0, ddy.1, w, h))
}

/// `lod::isotropic_lambda` of four samples' derivatives (clamped).
#[inline(always)]
pub(crate) fn isotropic_lambdas(s: &Sampler, ddx: Derivatives4, ddy: Derivatives4, width: u32, height: u32) -> f32x4 {
    let (rho_x2, rho_y2) = squared_lengths4(ddx, ddy, width, height);
    lod_math::isotropic_lambda(&s.lod_range(), rho_x2, rho_y2)
}

/// Four samples' footprints as a batch needs them (spec section 7): one
/// tap each, at these LODs, or their plans' lanes ([`plans_of_lanes`]).
pub(crate) enum Footprints4 {
    OneTap(f32x4),
    Taps(Plan<f32x4>),
}

/// The footprints of four samples. Trilinear (`max_anisotropy == 1`) makes
/// no plan: one tap at the isotropic LOD. So do footprints whose squared
/// lengths are within `2^-22` of each other: their `eta` is below
/// `1 + 2^-21` after every rounding, under the tap count's slack, so the
/// plan would be one tap at `0.5 * log2(max(rho_x^2, rho_y^2))`, the
/// isotropic LOD (the same bits).
#[inline(always)]
pub(crate) fn footprints4(
    s: &Sampler,
    ddx: Derivatives4,
    ddy: Derivatives4,
    width: u32,
    height: u32,
    levels: usize,
) -> Footprints4 {
    let (rho_x2, rho_y2) = squared_lengths4(ddx, ddy, width, height);
    let one_tap = || Footprints4::OneTap(lod_math::isotropic_lambda(&s.lod_range(), rho_x2, rho_y2));
    if s.max_anisotropy() <= 1.0 {
        return one_tap();
    }
    let near = f32x4::splat(1.0 + 1.0 / 4_194_304.0);
    if (rho_x2.simd_le(rho_y2 * near) & rho_y2.simd_le(rho_x2 * near)).all() {
        return one_tap();
    }
    let plans = plan_lanes(s, rho_x2, rho_y2, levels);
    if plans.taps.simd_le(f32x4::ONE).all() {
        return Footprints4::OneTap(plans.lambda);
    }
    Footprints4::Taps(plans)
}

/// `lod::anisotropic_plan` for four samples: lane `k` from `ddx[k]`, `ddy[k]`.
#[inline]
pub(crate) fn anisotropic_plans(
    s: &Sampler,
    ddx: [[f32; 2]; 4],
    ddy: [[f32; 2]; 4],
    width: u32,
    height: u32,
    levels: usize,
) -> [AnisotropicPlan; 4] {
    let (rho_x2, rho_y2) = squared_lengths4(derivatives4(ddx), derivatives4(ddy), width, height);
    plans_of_lanes(&plan_lanes(s, rho_x2, rho_y2, levels), ddx, ddy)
}

/// The plans' lanes from the squared lengths.
#[inline(always)]
fn plan_lanes(s: &Sampler, rho_x2: f32x4, rho_y2: f32x4, levels: usize) -> Plan<f32x4> {
    let last_level = levels.saturating_sub(1) as f32;
    lod_math::plan(&s.lod_range(), s.max_anisotropy(), last_level, s.uses_mips(), rho_x2, rho_y2)
}

/// Lane `k` of `plans` as the plan of the sample with `ddx[k]`, `ddy[k]`.
#[inline(always)]
pub(crate) fn plans_of_lanes(plans: &Plan<f32x4>, ddx: [[f32; 2]; 4], ddy: [[f32; 2]; 4]) -> [AnisotropicPlan; 4] {
    let (taps, lambda) = (plans.taps.to_array(), plans.lambda.to_array());
    let (x_major, finite) = (plans.x_major.to_array(), plans.finite.to_array());
    build4(|k: usize| {
        let k = k & 3;
        let lane = Plan::<f32> {
            taps: taps[k],
            lambda: lambda[k],
            x_major: x_major[k].to_bits() != 0,
            finite: finite[k].to_bits() != 0,
        };
        plan_of_lanes(&lane, ddx[k], ddy[k])
    })
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::sampler::lod::anisotropic_plan;
    use crate::sampler::{Anisotropy, MipMode};

    /// Every lane equals the scalar plan, over derivatives that are zero,
    /// subnormal, tiny, ordinary, huge, infinite and NaN, on samplers with
    /// every anisotropy cap, biases and LOD ranges, and several sizes.
    #[test]
    fn plans_equal_the_scalar_plan() {
        let values = [
            0.0,
            -0.0,
            f32::from_bits(3),
            1e-30,
            -3e-9,
            1.0 / 64.0,
            0.3,
            -0.7,
            1.0,
            17.0,
            1e20,
            -3e38,
            f32::INFINITY,
            f32::NEG_INFINITY,
            f32::NAN,
        ];
        let samplers = [
            Sampler::anisotropic(16.0),
            Sampler::anisotropic(4.0).with_lod_bias(-1.5),
            Sampler::anisotropic(2.5).with_lod_range(1.0, 3.0),
            Sampler::anisotropic(16.0).with_anisotropy(Anisotropy::Ewa),
            Sampler::TRILINEAR.with_mip_mode(MipMode::None),
            Sampler::anisotropic(8.0).with_mip_mode(MipMode::Nearest).with_lod_bias(0.75),
        ];
        let n = values.len();
        let mut checked = 0;
        for s in samplers {
            for (width, height) in [(1, 1), (3, 64), (4096, 4096), (65_536, 1)] {
                let levels = crate::level_count(width, height);
                for i in 0..n * n {
                    let d = |k: usize| values[(i * (k + 1) + k * 5) % n];
                    let ddx = [[d(0), d(1)], [d(1), d(2)], [values[i % n], 0.0], [values[i / n], values[i % n]]];
                    let ddy = [[d(2), d(3)], [d(4), d(0)], [0.0, values[i / n]], [values[i % n], -values[i / n]]];
                    let got = anisotropic_plans(&s, ddx, ddy, width, height, levels);
                    for k in 0..4 {
                        let want = anisotropic_plan(&s, ddx[k], ddy[k], width, height, levels);
                        assert_eq!(got[k].taps, want.taps, "{ddx:?} {ddy:?} lane {k}");
                        // A zero LOD may differ in sign (min and max of +0 and -0): no choice does.
                        assert!(got[k].lambda == want.lambda, "{ddx:?} {ddy:?} lane {k}: {got:?} vs {want:?}");
                        assert_eq!(got[k].major.map(f32::to_bits), want.major.map(f32::to_bits), "lane {k}");
                        checked += 1;
                    }
                }
            }
        }
        assert!(checked > 4000);
    }
}

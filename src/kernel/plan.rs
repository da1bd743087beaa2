//! The anisotropic plans of four samples at once (spec sections 5 and 7):
//! lane for lane what `lod::anisotropic_plan` computes, with `libm4`'s
//! `hypotf` and `log2f`, so the tap counts, LODs and axes are the
//! reference's. Scalar, the plan was most of a derivative sample's cost: a
//! chain of divisions, square roots and a logarithm per sample.

use super::libm4::{hypotf4, log2f4};
use crate::lod::{AnisotropicPlan, TAP_COUNT_SLACK};
use crate::sampler::Sampler;
use bytemuck::cast;
use wide::{f32x4, i32x4};

/// `Sampler::clamp_lambda` per lane.
#[inline(always)]
fn clamp_lambda4(s: &Sampler, lambda: f32x4) -> f32x4 {
    let lambda = lambda.is_nan().select(f32x4::splat(f32::INFINITY), lambda);
    // No NaN is left (the bias and the range are finite).
    (lambda + f32x4::splat(s.lod_bias())).fast_max(f32x4::splat(s.min_lod())).fast_min(f32x4::splat(s.max_lod()))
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
    let (w, h) = (f32x4::splat(width as f32), f32x4::splat(height as f32));
    let axis = |d: [[f32; 2]; 4], c: usize| f32x4::from(d.map(|v| v[c]));
    let rho_x = hypotf4(axis(ddx, 0) * w, axis(ddx, 1) * h);
    let rho_y = hypotf4(axis(ddy, 0) * w, axis(ddy, 1) * h);
    let x_major = rho_x.simd_ge(rho_y);
    let (p_max, p_min) = (x_major.select(rho_x, rho_y), x_major.select(rho_y, rho_x));
    let finite = rho_x.is_finite() & rho_y.is_finite();
    let max_aniso = f32x4::splat(s.max_anisotropy());
    // The lanes where p_min is 0 (the quotient inf or NaN) are replaced.
    let ratio = (p_max / p_min).fast_min(max_aniso);
    let eta = p_max.simd_eq(f32x4::ZERO).select(f32x4::ONE, p_min.simd_eq(f32x4::ZERO).select(max_aniso, ratio));
    // ceil(eta - eta * slack), for values in (0, 16]: truncate, then step up.
    let lowered = eta - eta * f32x4::splat(TAP_COUNT_SLACK);
    let truncated = lowered.fast_trunc_int();
    let went_down: i32x4 = cast(truncated.round_float().simd_lt(lowered));
    let taps = truncated - went_down; // the mask is -1 where truncation went down
    let single = taps.simd_le(i32x4::ONE);
    let eta = cast::<_, f32x4>(single).select(f32x4::ONE, eta);
    let rho = p_max / eta;
    let lambda = clamp_lambda4(s, rho.is_finite().select(log2f4(rho), f32x4::splat(f32::INFINITY)));
    let last_level = f32x4::splat(levels.saturating_sub(1) as f32);
    // Every tap would read the last level: one tap (as `anisotropic_plan`).
    let at_last: i32x4 = cast(lambda.simd_ge(last_level));
    let taps = if s.uses_mips() { at_last.select(i32x4::ONE, taps) } else { taps };
    let taps = taps.max(i32x4::ONE).min(i32x4::splat(16));
    // NaN or infinite footprints: one tap at the coarsest allowed level.
    let coarsest = clamp_lambda4(s, f32x4::splat(f32::INFINITY));
    let (finite, x_major): (i32x4, i32x4) = (cast(finite), cast(x_major));
    let (taps, lambda) =
        (finite.select(taps, i32x4::ONE).to_array(), cast::<_, f32x4>(finite).select(lambda, coarsest));
    let (lambda, finite, x_major) = (lambda.to_array(), finite.to_array(), x_major.to_array());
    [0, 1, 2, 3].map(|k: usize| {
        let k = k & 3;
        let major = if finite[k] == 0 {
            [0.0, 0.0]
        } else if x_major[k] != 0 {
            ddx[k]
        } else {
            ddy[k]
        };
        // 1 <= taps <= 16: the cast is exact.
        AnisotropicPlan { taps: taps[k] as u32, lambda: lambda[k], major }
    })
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::lod::anisotropic_plan;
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

//! Level of detail: from derivatives to a footprint (spec sections 5 and 7),
//! with the guards that keep degenerate input defined. The arithmetic is
//! `lod_math`'s, shared with the kernels' lanes.

use crate::sampler::lod_math;
use crate::sampler::{Filter, MipMode, Sampler};

/// The crate's own `log2` (spec section 5), used for every LOD: exponent bits
/// plus a fixed polynomial on the mantissa, as GPUs do. Exact at every power
/// of two, monotone, and within 2^-12 of the true `log2` (measured worst:
/// 2.3e-5, subnormals included); the same operations in every build and every path, so the
/// decisions it feeds never depend on the target's instructions.
/// `log2(0) = -inf`, `log2(inf) = inf`; NaN or a negative input gives NaN.
///
/// ```
/// use mipfilter::__testing::lod::log2;
/// assert_eq!(log2(8.0), 3.0);
/// assert_eq!(log2(0.25), -2.0);
/// assert!((log2(10.0) - 10f32.log2()).abs() < 1.0 / 4096.0);
/// assert_eq!(log2(0.0), f32::NEG_INFINITY);
/// ```
#[inline]
#[must_use]
pub fn log2(x: f32) -> f32 {
    lod_math::log2(x)
}

/// Texel-space footprint of a pixel: the squared lengths of the two
/// screen-axis derivative vectors in level-0 texels (spec section 5 works
/// with the squares: no square root before the `log2`).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Footprint {
    /// `(du/dx * W)^2 + (dv/dx * H)^2`.
    pub rho_x_squared: f32,
    /// `(du/dy * W)^2 + (dv/dy * H)^2`.
    pub rho_y_squared: f32,
}

/// What the anisotropic filter does for one sample (spec section 7).
///
/// ```
/// use mipfilter::{Sampler, __testing::lod::anisotropic_plan};
/// // A footprint 4 texels long and 1 across, 8x allowed: 4 taps at lambda 0.
/// let plan = anisotropic_plan(&Sampler::anisotropic(8.0), [4.0 / 64.0, 0.0], [0.0, 1.0 / 64.0], 64, 64, 7);
/// assert_eq!(plan.taps, 4);
/// assert_eq!(plan.lambda, 0.0);
/// assert_eq!(plan.major, [4.0 / 64.0, 0.0]);
/// ```
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct AnisotropicPlan {
    /// Tap count `N = ceil(eta)`, 1 to 16.
    pub taps: u32,
    /// The LOD of every tap, bias and clamps applied.
    pub lambda: f32,
    /// The major derivative vector in normalised `(u, v)`; the taps sit at
    /// `p + ((k + 0.5) / N - 0.5) * major`.
    pub major: [f32; 2],
}

impl Footprint {
    /// The footprint of derivatives `ddx = (du/dx, dv/dx)`, `ddy = (du/dy, dv/dy)`
    /// on a `width x height` level 0. A huge finite derivative can square to
    /// infinity: that reads the coarsest level, like an infinite one.
    ///
    /// ```
    /// use mipfilter::__testing::lod::Footprint;
    /// let f = Footprint::new([3.0 / 16.0, 4.0 / 16.0], [0.0, 0.0], 16, 16);
    /// assert_eq!((f.rho_x_squared, f.rho_y_squared), (25.0, 0.0));
    /// ```
    #[inline]
    #[must_use]
    pub fn new(ddx: [f32; 2], ddy: [f32; 2], width: u32, height: u32) -> Self {
        let (w, h) = (width as f32, height as f32);
        Footprint {
            rho_x_squared: lod_math::squared_length(ddx[0], ddx[1], w, h),
            rho_y_squared: lod_math::squared_length(ddy[0], ddy[1], w, h),
        }
    }

    /// Whether both squares are finite (a NaN, infinite or overflowing
    /// derivative is not).
    #[inline]
    #[must_use]
    pub fn is_finite(&self) -> bool {
        self.rho_x_squared.is_finite() && self.rho_y_squared.is_finite()
    }
}

/// Isotropic LOD of a footprint, bias and clamps applied (spec section 5):
/// `0.5 * log2(max(rho_x^2, rho_y^2))`, the coarsest allowed level for a
/// footprint that is not finite.
///
/// ```
/// use mipfilter::{Sampler, __testing::lod::{Footprint, isotropic_lambda}};
/// let f = Footprint { rho_x_squared: 16.0, rho_y_squared: 1.0 };
/// assert_eq!(isotropic_lambda(&Sampler::TRILINEAR, f), 2.0);
/// ```
#[inline]
#[must_use]
pub fn isotropic_lambda(sampler: &Sampler, footprint: Footprint) -> f32 {
    lod_math::isotropic_lambda(&sampler.lod_range(), footprint.rho_x_squared, footprint.rho_y_squared)
}

/// The anisotropic plan for derivatives on a `width x height` level 0 with
/// `levels` levels (spec section 7). `N = 1` (and the isotropic LOD of the
/// major axis clamped to `max_anisotropy`) when the footprint is isotropic,
/// degenerate, or so large that the taps would all read the last level (the
/// rule gives up, on purpose, the border that `N` taps around a 1x1 level
/// might have mixed in under `ClampToBorder`).
#[must_use]
pub fn anisotropic_plan(
    sampler: &Sampler,
    ddx: [f32; 2],
    ddy: [f32; 2],
    width: u32,
    height: u32,
    levels: usize,
) -> AnisotropicPlan {
    let footprint = Footprint::new(ddx, ddy, width, height);
    let plan = lod_math::plan(
        &sampler.lod_range(),
        sampler.max_anisotropy(),
        levels.saturating_sub(1) as f32,
        sampler.uses_mips(),
        footprint.rho_x_squared,
        footprint.rho_y_squared,
    );
    plan_of_lanes(&plan, ddx, ddy)
}

/// The public plan of one lane of the LOD math: the axis picked, the tap
/// count as an integer.
#[inline(always)]
pub(crate) fn plan_of_lanes(plan: &lod_math::Plan<f32>, ddx: [f32; 2], ddy: [f32; 2]) -> AnisotropicPlan {
    let major = match (plan.finite, plan.x_major) {
        (false, _) => [0.0, 0.0],
        (true, true) => ddx,
        (true, false) => ddy,
    };
    // 1 <= taps <= 16, a whole number: the cast is exact.
    AnisotropicPlan { taps: plan.taps as u32, lambda: plan.lambda, major }
}

/// Offset of tap `k` of `n` along the major axis, as a fraction of it:
/// `(k + 0.5) / n - 0.5`.
///
/// ```
/// assert_eq!(mipfilter::__testing::lod::tap_fraction(0, 4), -0.375);
/// assert_eq!(mipfilter::__testing::lod::tap_fraction(3, 4), 0.375);
/// ```
#[inline]
#[must_use]
pub fn tap_fraction(k: u32, n: u32) -> f32 {
    (k as f32 + 0.5) / n as f32 - 0.5
}

/// Which level(s) a clamped lambda reads, and with which filter.
///
/// ```
/// use mipfilter::{Filter, Sampler, __testing::lod::LevelChoice};
/// let c = LevelChoice::new(&Sampler::TRILINEAR, 1.25, 5);
/// assert_eq!((c.filter, c.level, c.next_weight), (Filter::Linear, 1, 0.25));
/// let c = LevelChoice::new(&Sampler::TRILINEAR, 9.0, 5); // past the last level
/// assert_eq!((c.level, c.next_weight), (4, 0.0));
/// ```
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct LevelChoice {
    /// The filter within a level (the mag filter when magnifying).
    pub filter: Filter,
    /// The (first) level read.
    pub level: usize,
    /// Weight of `level + 1` in the blend; 0 reads `level` alone.
    pub next_weight: f32,
}

impl LevelChoice {
    /// spec sections 5 and 6 for a lambda already biased and clamped.
    #[inline]
    #[must_use]
    pub fn new(sampler: &Sampler, lambda: f32, levels: usize) -> Self {
        let last = levels.saturating_sub(1);
        let one = |filter, level| LevelChoice { filter, level, next_weight: 0.0 };
        if lambda <= 0.0 || lambda.is_nan() {
            // lambda <= 0 (NaN cannot reach here, but would too): magnification.
            return one(sampler.mag_filter(), 0);
        }
        let filter = sampler.min_filter();
        match sampler.mip_mode() {
            MipMode::None => one(filter, 0),
            MipMode::Nearest => {
                // Vulkan's preferred rounding, ceil(lambda + 0.5) - 1, written
                // as floor(lambda) + (fraction > 0.5) so that no addition rounds
                // (lambda + 0.5 rounds to the tie a lambda one step above it);
                // 0 < lambda <= MAX_LOD keeps the cast exact.
                // The cast truncates: floor for lambda > 0 (a batch with a LOD a
                // sample makes this choice per sample; libm's floorf is a call
                // without SSE4.1). Above the integer range it saturates, and
                // the level is `last` either way.
                let whole = lambda as usize;
                let level = whole.saturating_add(usize::from(lambda - whole as f32 > 0.5));
                one(filter, level.min(last))
            }
            MipMode::Linear => {
                let d = lambda.min(last as f32);
                // 0 < d <= last: the truncating cast is floor, and exact back.
                let level = d as usize;
                let base = level as f32;
                if level >= last { one(filter, last) } else { LevelChoice { filter, level, next_weight: d - base } }
            }
        }
    }
}

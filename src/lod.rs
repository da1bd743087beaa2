//! Level of detail: from derivatives to a footprint (spec sections 5 and 7),
//! with the guards that keep degenerate input defined.

use crate::sampler::{Filter, MipMode, Sampler};

/// Relative rounding noise ignored when the tap count is rounded up.
pub(crate) const TAP_COUNT_SLACK: f32 = 1.0 / 1_048_576.0;

/// Texel-space footprint of a pixel: the lengths of the two screen-axis
/// derivative vectors in level-0 texels.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Footprint {
    /// `|(du/dx * W, dv/dx * H)|`.
    pub rho_x: f32,
    /// `|(du/dy * W, dv/dy * H)|`.
    pub rho_y: f32,
}

/// What the anisotropic filter does for one sample (spec section 7).
///
/// ```
/// use mipfilter::{Sampler, lod::anisotropic_plan};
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

/// `sqrt(x^2 + y^2)` without spurious overflow for large finite values.
#[inline]
fn length(x: f32, y: f32) -> f32 {
    libm::hypotf(x, y)
}

impl Footprint {
    /// The footprint of derivatives `ddx = (du/dx, dv/dx)`, `ddy = (du/dy, dv/dy)`
    /// on a `width x height` level 0.
    ///
    /// ```
    /// use mipfilter::lod::Footprint;
    /// let f = Footprint::new([3.0 / 16.0, 4.0 / 16.0], [0.0, 0.0], 16, 16);
    /// assert_eq!((f.rho_x, f.rho_y), (5.0, 0.0));
    /// ```
    #[inline]
    #[must_use]
    pub fn new(ddx: [f32; 2], ddy: [f32; 2], width: u32, height: u32) -> Self {
        let (w, h) = (width as f32, height as f32);
        Footprint { rho_x: length(ddx[0] * w, ddx[1] * h), rho_y: length(ddy[0] * w, ddy[1] * h) }
    }

    /// Whether both lengths are finite (a NaN or infinite derivative is not).
    #[inline]
    #[must_use]
    pub fn is_finite(&self) -> bool {
        self.rho_x.is_finite() && self.rho_y.is_finite()
    }
}

/// Unclamped LOD `log2(rho)`: `-inf` for 0, `+inf` for a non-finite rho (so a
/// NaN or infinite derivative reads the coarsest level, spec section 8, item 10).
///
/// ```
/// use mipfilter::lod::log2_rho;
/// assert_eq!(log2_rho(8.0), 3.0);
/// assert_eq!(log2_rho(0.0), f32::NEG_INFINITY);
/// assert_eq!(log2_rho(f32::NAN), f32::INFINITY);
/// ```
#[inline]
#[must_use]
pub fn log2_rho(rho: f32) -> f32 {
    if rho.is_finite() { libm::log2f(rho) } else { f32::INFINITY }
}

/// Isotropic LOD of a footprint, bias and clamps applied (spec section 5).
///
/// ```
/// use mipfilter::{Sampler, lod::{Footprint, isotropic_lambda}};
/// let f = Footprint { rho_x: 4.0, rho_y: 1.0 };
/// assert_eq!(isotropic_lambda(&Sampler::TRILINEAR, f), 2.0);
/// ```
#[inline]
#[must_use]
pub fn isotropic_lambda(sampler: &Sampler, footprint: Footprint) -> f32 {
    if !footprint.is_finite() {
        // `f32::max` would drop a NaN length: a NaN derivative is the coarsest level.
        return sampler.clamp_lambda(f32::INFINITY);
    }
    sampler.clamp_lambda(log2_rho(footprint.rho_x.max(footprint.rho_y)))
}

/// The anisotropic plan for derivatives on a `width x height` level 0 with
/// `levels` levels (spec section 7). `N = 1` (and the isotropic LOD of the
/// major axis clamped to `max_anisotropy`) when the footprint is isotropic,
/// degenerate, or so large that the taps would all read the last level.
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
    let (p_max, p_min, major) = if footprint.rho_x >= footprint.rho_y {
        (footprint.rho_x, footprint.rho_y, ddx)
    } else {
        (footprint.rho_y, footprint.rho_x, ddy)
    };
    let max_aniso = sampler.max_anisotropy();
    if !footprint.is_finite() {
        // NaN or infinity: one tap at the coarsest allowed level.
        return AnisotropicPlan { taps: 1, lambda: sampler.clamp_lambda(f32::INFINITY), major: [0.0, 0.0] };
    }
    let eta = if p_max == 0.0 {
        1.0
    } else if p_min == 0.0 {
        max_aniso
    } else {
        (p_max / p_min).min(max_aniso)
    };
    // N = ceil(eta), where eta within rounding noise (2^-20 relative) above an
    // integer counts as that integer: a rotated isotropic footprint whose two
    // lengths differ in the last bit costs one tap, and then eta is 1 too, so
    // the result is exactly the isotropic (trilinear) one.
    // eta is in [1, 16]: the cast is exact and N in 1..=16.
    let mut taps = libm::ceilf(eta - eta * TAP_COUNT_SLACK) as u32;
    let eta = if taps <= 1 { 1.0 } else { eta };
    let lambda = sampler.clamp_lambda(log2_rho(p_max / eta));
    let last_level = levels.saturating_sub(1) as f32;
    if lambda >= last_level && sampler.uses_mips() {
        // Every tap would read the last level: one tap, at the centre (spec
        // section 7). Under ClampToBorder the N taps might have mixed in the
        // border around a 1x1 level; the rule gives that up on purpose.
        taps = 1;
    }
    AnisotropicPlan { taps: taps.clamp(1, 16), lambda, major }
}

/// Offset of tap `k` of `n` along the major axis, as a fraction of it:
/// `(k + 0.5) / n - 0.5`.
///
/// ```
/// assert_eq!(mipfilter::lod::tap_fraction(0, 4), -0.375);
/// assert_eq!(mipfilter::lod::tap_fraction(3, 4), 0.375);
/// ```
#[inline]
#[must_use]
pub fn tap_fraction(k: u32, n: u32) -> f32 {
    (k as f32 + 0.5) / n as f32 - 0.5
}

/// Which level(s) a clamped lambda reads, and with which filter.
///
/// ```
/// use mipfilter::{Filter, Sampler, lod::LevelChoice};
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
                let whole = libm::floorf(lambda);
                let level = whole as usize + usize::from(lambda - whole > 0.5);
                one(filter, level.min(last))
            }
            MipMode::Linear => {
                let d = lambda.min(last as f32);
                let base = libm::floorf(d);
                let level = base as usize; // 0 <= base <= last
                if level >= last { one(filter, last) } else { LevelChoice { filter, level, next_weight: d - base } }
            }
        }
    }
}

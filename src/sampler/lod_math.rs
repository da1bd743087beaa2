//! The arithmetic of the level of detail (spec sections 5 and 7), written
//! once over a number type: `f32` for one sample (`lod.rs`, the reference)
//! and four lanes for the kernels' batches. Both instances run the same IEEE
//! operations in the same order, so every build (SSE2, SSE4.1, AVX2 + FMA:
//! no fused multiply-add is written here, and Rust never fuses on its own)
//! and every entry point make the same decisions bit for bit.
//!
//! Knows nothing of samplers or textures: callers pass the numbers.

use core::ops::{Add, BitAnd, BitOr, Div, Mul, Not, Sub};
use wide::{f32x4, i32x4};

/// What the LOD math needs of a number type: IEEE arithmetic, compares
/// giving masks, selects, and the bits of a float.
pub(crate) trait LodFloat:
    Copy + Add<Output = Self> + Sub<Output = Self> + Mul<Output = Self> + Div<Output = Self>
{
    /// A compare result (`bool` for one sample, all-bits lanes for four).
    type Mask: Copy + BitAnd<Output = Self::Mask> + BitOr<Output = Self::Mask> + Not<Output = Self::Mask>;
    fn splat(x: f32) -> Self;
    /// Correctly rounded square root.
    fn sqrt(self) -> Self;
    /// The smaller; neither operand is NaN where it is used.
    fn min(self, other: Self) -> Self;
    /// The larger; neither operand is NaN where it is used.
    fn max(self, other: Self) -> Self;
    fn lt(self, other: Self) -> Self::Mask;
    fn le(self, other: Self) -> Self::Mask;
    fn eq(self, other: Self) -> Self::Mask;
    fn is_nan(self) -> Self::Mask;
    fn is_finite(self) -> Self::Mask;
    /// `yes` where `mask` is set, else `no`.
    fn select(mask: Self::Mask, yes: Self, no: Self) -> Self;
    /// For a positive normal `x`: its unbiased exponent (as a float) and its
    /// mantissa `x / 2^exponent` in `[1, 2)`, both exact.
    fn exponent_and_mantissa(self) -> (Self, Self);
    /// Truncation towards zero, for `|x| < 2^23` (exact there).
    fn trunc_small(self) -> Self;
}

impl LodFloat for f32 {
    type Mask = bool;
    #[inline(always)]
    fn splat(x: f32) -> Self {
        x
    }
    #[inline(always)]
    fn sqrt(self) -> Self {
        libm::sqrtf(self)
    }
    // The lane instance's `minps` / `maxps` rule, so that even the sign of
    // a zero result agrees.
    #[inline(always)]
    fn min(self, other: Self) -> Self {
        if self < other { self } else { other }
    }
    #[inline(always)]
    fn max(self, other: Self) -> Self {
        if self > other { self } else { other }
    }
    #[inline(always)]
    fn lt(self, other: Self) -> bool {
        self < other
    }
    #[inline(always)]
    fn le(self, other: Self) -> bool {
        self <= other
    }
    #[inline(always)]
    fn eq(self, other: Self) -> bool {
        self == other
    }
    #[inline(always)]
    fn is_nan(self) -> bool {
        self.is_nan()
    }
    #[inline(always)]
    fn is_finite(self) -> bool {
        self.is_finite()
    }
    #[inline(always)]
    fn select(mask: bool, yes: Self, no: Self) -> Self {
        if mask { yes } else { no }
    }
    #[inline(always)]
    fn exponent_and_mantissa(self) -> (Self, Self) {
        let bits = self.to_bits();
        let exponent = ((bits >> 23) & 0xff) as i32 - 127;
        (exponent as f32, f32::from_bits((bits & 0x007f_ffff) | 0x3f80_0000))
    }
    #[inline(always)]
    fn trunc_small(self) -> Self {
        self as i32 as f32
    }
}

impl LodFloat for f32x4 {
    type Mask = f32x4;
    #[inline(always)]
    fn splat(x: f32) -> Self {
        f32x4::splat(x)
    }
    #[inline(always)]
    fn sqrt(self) -> Self {
        // One instruction where `wide` has one; elsewhere (the thumb
        // targets, 32-bit Arm) `wide` takes each lane's root in `f64`
        // (software doubles on an FPU-less or single-precision part), so
        // each lane goes through `libm::sqrtf` instead: both are correctly
        // rounded, so the bits are the same.
        #[cfg(any(
            target_feature = "sse",
            all(target_arch = "aarch64", target_feature = "neon"),
            target_feature = "simd128"
        ))]
        return f32x4::sqrt(self);
        #[cfg(not(any(
            target_feature = "sse",
            all(target_arch = "aarch64", target_feature = "neon"),
            target_feature = "simd128"
        )))]
        return f32x4::from(self.to_array().map(libm::sqrtf));
    }
    #[inline(always)]
    fn min(self, other: Self) -> Self {
        self.fast_min(other)
    }
    #[inline(always)]
    fn max(self, other: Self) -> Self {
        self.fast_max(other)
    }
    #[inline(always)]
    fn lt(self, other: Self) -> f32x4 {
        self.simd_lt(other)
    }
    #[inline(always)]
    fn le(self, other: Self) -> f32x4 {
        self.simd_le(other)
    }
    #[inline(always)]
    fn eq(self, other: Self) -> f32x4 {
        self.simd_eq(other)
    }
    #[inline(always)]
    fn is_nan(self) -> f32x4 {
        f32x4::is_nan(self)
    }
    #[inline(always)]
    fn is_finite(self) -> f32x4 {
        f32x4::is_finite(self)
    }
    #[inline(always)]
    fn select(mask: f32x4, yes: Self, no: Self) -> Self {
        mask.select(yes, no)
    }
    #[inline(always)]
    fn exponent_and_mantissa(self) -> (Self, Self) {
        let bits: i32x4 = bytemuck::cast(self);
        let exponent: i32x4 = ((bits >> 23) & i32x4::splat(0xff)) - i32x4::splat(127);
        let mantissa = (bits & i32x4::splat(0x007f_ffff)) | i32x4::splat(0x3f80_0000);
        (exponent.round_float(), bytemuck::cast(mantissa))
    }
    #[inline(always)]
    fn trunc_small(self) -> Self {
        self.fast_trunc_int().round_float()
    }
}

/// The polynomial of [`log2`] on the mantissa: `log2(1 + t) - t` for `t` in
/// `[0, 1)` is `t * g(t)`, `g(t) = G[0] + G[1] t + ... + G[4] t^4` (a
/// minimax fit; `G[0] + ... + G[4] = 0`, so the approximation is 1 at
/// `t = 1`, where the next exponent takes over). Written as `t + t g(t)`,
/// `g` in Estrin's order, the evaluated function is monotone over every
/// mantissa (checked exhaustively by the tests); a plain Horner form of
/// `log2(1 + t)` is not.
const G: [f32; 5] = [1.441_917_1 - 1.0, -0.709_096_4, 0.415_605_88, -0.193_575_52, 0.045_148_98];

/// The crate's `log2` (spec section 5): exact at every power of two,
/// monotone, within 2^-12 of the true `log2` (measured: 2.32e-5, about
/// 2^-15.4, over every 61st positive float: `cargo test --test suite log2:: --
/// --nocapture`). `log2(0) = -inf`, `log2(inf) = inf`, NaN and negative
/// inputs give NaN.
#[inline(always)]
pub(crate) fn log2<F: LodFloat>(x: F) -> F {
    let zero = F::splat(0.0);
    // Subnormals: scaled by 2^23 (exact) into the normal range first.
    let tiny = x.lt(F::splat(f32::MIN_POSITIVE));
    let scaled = F::select(tiny, x * F::splat(8_388_608.0), x);
    let (exponent, mantissa) = scaled.exponent_and_mantissa();
    let exponent = F::select(tiny, exponent - F::splat(23.0), exponent);
    let t = mantissa - F::splat(1.0);
    // Estrin's order (pairs, then t^2): a shorter dependency chain than
    // Horner's, which matters where one LOD gates a whole quad.
    let t2 = t * t;
    let low = F::splat(G[0]) + F::splat(G[1]) * t;
    let high = (F::splat(G[2]) + F::splat(G[3]) * t) + t2 * F::splat(G[4]);
    let g = low + t2 * high;
    let approximation = exponent + (t + t * g);
    let special = F::select(x.eq(zero), F::splat(f32::NEG_INFINITY), F::splat(f32::INFINITY));
    let invalid = x.is_nan() | x.lt(zero);
    F::select(invalid, F::splat(f32::NAN), F::select(x.is_finite() & !x.eq(zero), approximation, special))
}

/// `(x * w)^2 + (y * h)^2`: a derivative vector's squared length in texels.
#[inline(always)]
pub(crate) fn squared_length<F: LodFloat>(x: F, y: F, width: F, height: F) -> F {
    let (x, y) = (x * width, y * height);
    x * x + y * y
}

/// The LOD range and bias of a sampler, and what the plan needs of it.
#[derive(Clone, Copy, Debug)]
pub(crate) struct LodRange {
    pub bias: f32,
    pub min_lod: f32,
    pub max_lod: f32,
}

impl LodRange {
    /// `lambda + bias` clamped to the range; NaN reads as `+inf` (the
    /// coarsest allowed level, spec section 8, item 10).
    #[inline(always)]
    pub(crate) fn clamp<F: LodFloat>(&self, lambda: F) -> F {
        let lambda = F::select(lambda.is_nan(), F::splat(f32::INFINITY), lambda);
        // No NaN is left: the bias and the range are finite.
        (lambda + F::splat(self.bias)).max(F::splat(self.min_lod)).min(F::splat(self.max_lod))
    }
}

/// Relative rounding noise ignored when the tap count is rounded up: `eta`
/// within 2^-20 above an integer counts as that integer, so a rotated
/// isotropic footprint whose lengths differ in the last bit costs one tap.
pub(crate) const TAP_COUNT_SLACK: f32 = 1.0 / 1_048_576.0;

/// Spec section 5's isotropic LOD from the two squared lengths, bias and
/// clamps applied: `0.5 * log2(max(rho_x^2, rho_y^2))`; a NaN or infinite
/// square (a NaN, infinite or overflowing derivative) is the coarsest level.
#[inline(always)]
pub(crate) fn isotropic_lambda<F: LodFloat>(range: &LodRange, rho_x2: F, rho_y2: F) -> F {
    let finite = rho_x2.is_finite() & rho_y2.is_finite();
    let lambda = F::splat(0.5) * log2(rho_x2.max(rho_y2));
    range.clamp(F::select(finite, lambda, F::splat(f32::INFINITY)))
}

/// An anisotropic plan of spec section 7 (lanes of them for four samples).
#[derive(Clone, Copy)]
pub(crate) struct Plan<F: LodFloat> {
    /// `N`, 1 to 16, as a float (exact).
    pub taps: F,
    /// The LOD of every tap, bias and clamps applied.
    pub lambda: F,
    /// Where the major axis is the x derivative (else the y derivative).
    pub x_major: F::Mask,
    /// Where the footprint is finite (else one tap at the coarsest level,
    /// and no axis).
    pub finite: F::Mask,
}

/// Spec section 7 from the squared lengths: `eta = min(sqrt(P_max^2 /
/// P_min^2), max_aniso)` (1 for a zero footprint, `max_aniso` for a line),
/// `N = ceil(eta)` (within [`TAP_COUNT_SLACK`]; `eta = 1` when `N = 1`),
/// `lambda = 0.5 * log2(P_max^2 / eta^2)`. `N = 1` where every tap would read
/// the last level (`uses_mips`, `lambda >= last_level`) and for a NaN or
/// infinite footprint (then at the coarsest allowed level).
#[inline(always)]
pub(crate) fn plan<F: LodFloat>(
    range: &LodRange,
    max_aniso: f32,
    last_level: f32,
    uses_mips: bool,
    rho_x2: F,
    rho_y2: F,
) -> Plan<F> {
    let (zero, one) = (F::splat(0.0), F::splat(1.0));
    let x_major = rho_y2.le(rho_x2);
    let (p_max2, p_min2) = (F::select(x_major, rho_x2, rho_y2), F::select(x_major, rho_y2, rho_x2));
    let finite = rho_x2.is_finite() & rho_y2.is_finite();
    let max_aniso = F::splat(max_aniso);
    // Lanes where p_min2 is 0 (the quotient inf or NaN) are replaced, and
    // those where it is negative (no sum of squares is, but a NaN root
    // would reach `min`, whose NaN rule differs between SSE and NEON).
    let ratio = (p_max2 / p_min2).sqrt().min(max_aniso);
    let eta = F::select(p_max2.eq(zero), one, F::select(p_min2.le(zero), max_aniso, ratio));
    // ceil(eta - eta * slack) for eta in [1, 16]: truncate, then step up.
    let lowered = eta - eta * F::splat(TAP_COUNT_SLACK);
    let truncated = lowered.trunc_small();
    let taps = F::select(truncated.lt(lowered), truncated + one, truncated);
    let single = taps.le(one);
    let eta = F::select(single, one, eta);
    let lambda = range.clamp(F::splat(0.5) * log2(p_max2 / (eta * eta)));
    let at_last = lambda.lt(F::splat(last_level));
    let taps = if uses_mips { F::select(at_last, taps, one) } else { taps };
    let coarsest = range.clamp(F::splat(f32::INFINITY));
    Plan {
        taps: F::select(finite, taps.max(one).min(F::splat(16.0)), one),
        lambda: F::select(finite, lambda, coarsest),
        x_major,
        finite,
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// Every lane computes what the scalar instance computes, bit for bit,
    /// for `log2` and the plan, over specials and ordinary values.
    #[test]
    fn lanes_equal_the_scalar_instance() {
        let values = [
            0.0,
            f32::from_bits(1),
            f32::from_bits(0x007f_ffff),
            f32::MIN_POSITIVE,
            1e-30,
            0.3,
            1.0,
            1.5,
            2.0,
            17.0,
            1e20,
            3e38,
            f32::MAX,
            f32::INFINITY,
            f32::NAN,
            -1.0,
        ];
        let range = LodRange { bias: -0.5, min_lod: 0.25, max_lod: 9.0 };
        for (i, &a) in values.iter().enumerate() {
            for &b in &values {
                let lanes = f32x4::from([a, b, values[(i + 3) % values.len()], 1.0]);
                let got = log2(lanes).to_array();
                for (k, x) in lanes.to_array().into_iter().enumerate() {
                    assert_eq!(got[k].to_bits(), log2(x).to_bits(), "log2({x})");
                }
                let plan4 = plan(&range, 8.0, 6.0, true, f32x4::splat(a), f32x4::splat(b));
                let plan1 = plan(&range, 8.0, 6.0, true, a, b);
                assert_eq!(plan4.taps.to_array()[0], plan1.taps, "{a} {b}");
                assert!(plan4.lambda.to_array()[0] == plan1.lambda, "{a} {b}");
                assert_eq!(plan4.x_major.to_array()[0].to_bits() != 0, plan1.x_major, "{a} {b}");
                let iso4 = isotropic_lambda(&range, f32x4::splat(a), f32x4::splat(b));
                assert!(iso4.to_array()[0] == isotropic_lambda(&range, a, b), "{a} {b}");
            }
        }
    }

    /// The polynomial's evaluated values never decrease over all 2^23
    /// mantissas, and stay below 1 (the next binade's start).
    #[test]
    fn the_mantissa_polynomial_is_monotone() {
        let mut previous = f32::NEG_INFINITY;
        for m in 0..(1u32 << 23) {
            let x = f32::from_bits(0x3f80_0000 | m);
            let y = log2(x);
            assert!(y >= previous, "log2 decreases at {x}");
            assert!(y < 1.0, "{x}");
            previous = y;
        }
    }

    /// The lane square root off SIMD targets is `libm::sqrtf` per lane: it
    /// must be the correctly rounded root, as the SIMD instructions are
    /// (the host's `f32::sqrt`), so every target computes the same LODs.
    #[test]
    fn libm_sqrtf_is_correctly_rounded() {
        let mut state = 0x9e37_79b9u32;
        for k in 0..2_000_000u32 {
            state ^= state << 13;
            state ^= state >> 17;
            state ^= state << 5;
            // Every exponent (subnormals too), and the first million floats.
            let x = f32::from_bits(if k % 2 == 0 { state & 0x7fff_ffff } else { k / 2 });
            assert_eq!(libm::sqrtf(x).to_bits(), x.sqrt().to_bits(), "{x:e}");
        }
    }
}

//! Half floats (IEEE 754 binary16, Vulkan `R16G16B16A16_SFLOAT`) without a
//! dependency: the decode is exact (every half is an `f32`); the encode
//! and the level average round once, to nearest with ties to even, through
//! one rounding function on an exact ratio of integers.

use crate::arrays::Each;
use crate::format::texel::Texel;
use crate::mipgen::area::{AreaTaps, AxisWeights};
use crate::mipgen::average::AlphaMode;
use bytemuck::{Pod, Zeroable};
use wide::{f32x4, i32x4, i32x8, u16x8};

/// 16-bit float RGBA (half floats, HDR), each channel's IEEE binary16 bits.
/// Decodes exactly; encodes and averages levels rounding once, to nearest
/// with ties to even (overflow to infinity, NaN kept NaN).
///
/// ```
/// use mipfilter::{Rgba16F, Texel};
/// let texel = Rgba16F::from_linear([1.0, 0.5, -2.0, 65504.0]);
/// assert_eq!(texel.0, [0x3c00, 0x3800, 0xc000, 0x7bff]);
/// assert_eq!(texel.to_linear(), [1.0, 0.5, -2.0, 65504.0]);
/// assert_eq!(Rgba16F::from_linear([1e6, 0.0, 0.0, 1.0]).0[0], 0x7c00); // infinity
/// ```
#[derive(Clone, Copy, Debug, Default, PartialEq, Pod, Zeroable)]
#[repr(transparent)]
pub struct Rgba16F(pub [u16; 4]);

/// `2^-24`, the smallest subnormal half.
const MIN_SUBNORMAL: f32 = 1.0 / 16_777_216.0;

/// Four halves' bits (in the low 16 bits of each lane) decoded, exactly:
/// a normal half's exponent rebiased in the integer domain, a subnormal
/// one as its integer mantissa times 2^-24 (no subnormal `f32` arithmetic,
/// which some FPUs flush), infinities and NaNs with their payloads.
#[inline(always)]
fn decode4(bits: i32x4) -> f32x4 {
    let sign = (bits & i32x4::splat(0x8000)) << 16;
    let magnitude = bits & i32x4::splat(0x7fff);
    // Exponent bias 15 -> 127: add 112 to the exponent field; zero stays 0.
    let is_zero = magnitude.simd_eq(i32x4::ZERO);
    let normal = !is_zero & ((magnitude << 13) + i32x4::splat(112 << 23));
    // Most texels are normal or zero: one test, then the rare lanes.
    let rare =
        (magnitude - i32x4::ONE).simd_lt(i32x4::splat(0x3ff)) & !is_zero | magnitude.simd_gt(i32x4::splat(0x7bff));
    if !rare.any() {
        return bytemuck::cast(sign | normal);
    }
    let normal: f32x4 = bytemuck::cast(normal);
    let subnormal = magnitude.round_float() * f32x4::splat(MIN_SUBNORMAL);
    let special: f32x4 = bytemuck::cast(i32x4::splat(0x7f80_0000) | ((magnitude & i32x4::splat(0x3ff)) << 13));
    let is_subnormal: f32x4 = bytemuck::cast(magnitude.simd_lt(i32x4::splat(0x400)));
    let is_special: f32x4 = bytemuck::cast(magnitude.simd_gt(i32x4::splat(0x7bff)));
    let value = is_special.select(special, is_subnormal.select(subnormal, normal));
    bytemuck::cast::<i32x4, f32x4>(sign) | value
}

/// The half nearest to `numerator / denominator`, negated if `negative`:
/// ties to even, from 65520 on to infinity; a zero numerator (or
/// denominator) gives a signed zero. The one rounding of this module.
fn round_ratio(negative: bool, numerator: u128, denominator: u128) -> u16 {
    let sign = if negative { 0x8000 } else { 0 };
    if numerator == 0 || denominator == 0 {
        return sign;
    }
    // The exponent E with 2^E <= n / d < 2^(E + 1), from the bit lengths
    // (off by at most one, corrected below); subnormals share E = -14.
    let bits = |x: u128| 128 - x.leading_zeros() as i32;
    let mut exponent = bits(numerator) - bits(denominator);
    // n / d scaled by 2^(10 - E): its floor, and rounded to nearest with
    // ties to even.
    let scaled = |exponent: i32| {
        let shift = 10 - exponent;
        let (n, d) = if shift >= 0 { (numerator << shift, denominator) } else { (numerator, denominator << -shift) };
        let (q, r) = (n / d, n % d);
        (q, if r > d - r || (r == d - r && q % 2 == 1) { q + 1 } else { q })
    };
    loop {
        let e = exponent.clamp(-14, 16);
        // The exponent is right when the unrounded mantissa is in
        // [2^10, 2^11) (below it only at the subnormals' E = -14).
        let (floor, mantissa) = scaled(e);
        if floor >= 2048 && e < 16 {
            exponent = e + 1;
        } else if floor < 1024 && e > -14 {
            exponent = e - 1;
        } else if e >= 16 || (e == 15 && mantissa >= 2048) {
            return sign | 0x7c00;
        } else {
            // A mantissa that rounded up to 2048 carries into the exponent
            // field; below 1024 (only at E = -14) it is a subnormal
            // (exponent field 0). At most 30 * 1024 + 2048: fits 16 bits.
            return sign | (((e + 14) as u32 * 1024 + mantissa as u32) as u16);
        }
    }
}

/// An `f32` as the nearest half (ties to even; NaN stays NaN with the top
/// of its payload, infinities stay infinite).
fn from_f32(x: f32) -> u16 {
    let bits = x.to_bits();
    let sign = ((bits >> 16) & 0x8000) as u16;
    if x.is_nan() {
        // The payload's top ten bits, and the quiet bit if they are all 0.
        let payload = ((bits >> 13) & 0x3ff) as u16;
        return sign | 0x7c00 | if payload == 0 { 0x200 } else { payload };
    }
    if x.is_infinite() || x.abs() >= 65_536.0 {
        return sign | 0x7c00;
    }
    // Below 2^-48, far under half the smallest subnormal (2^-25), every
    // value rounds to zero; above it, |x| * 2^48 is an integer ratio small
    // enough for u128.
    let magnitude = x.abs();
    if magnitude < 1.0 / 281_474_976_710_656.0 {
        return sign;
    }
    let exponent = ((bits >> 23) & 0xff) as i32; // >= 127 - 48 > 0: normal
    let significand = u128::from((bits & 0x7f_ffff) | 0x80_0000);
    // |x| * 2^48 = significand * 2^(exponent - 127 - 23 + 48); the shift is
    // between -23 and +40 for 2^-48 <= |x| < 2^16.
    let shift = exponent - 102;
    let (numerator, denominator) =
        if shift >= 0 { (significand << shift, 1u128 << 48) } else { (significand, 1u128 << (48 - shift)) };
    round_ratio(sign != 0, numerator, denominator)
}

/// A half as an exact fixed-point integer: its value times 2^24 (the
/// smallest subnormal is 1), below 2^40 in magnitude; `None` for infinities
/// and NaN.
fn fixed_point(bits: u16) -> Option<i128> {
    let magnitude = i128::from(bits & 0x7fff);
    if magnitude >= 0x7c00 {
        return None;
    }
    let (exponent, mantissa) = (magnitude >> 10, magnitude & 0x3ff);
    let value = if exponent == 0 { mantissa } else { (mantissa | 0x400) << (exponent - 1) };
    Some(if bits & 0x8000 != 0 { -value } else { value })
}

/// The taps an area average reads, with their row and column.
fn used_taps<'a>(
    taps: &'a AreaTaps<Rgba16F>,
    wx: &AxisWeights,
    wy: &AxisWeights,
) -> impl Iterator<Item = (usize, usize, Rgba16F)> + 'a {
    let (rows, columns) = (wy.len.min(3), wx.len.min(3));
    taps.iter()
        .enumerate()
        .take(rows)
        .flat_map(move |(j, row)| row.iter().enumerate().take(columns).map(move |(i, tap)| (j, i, *tap)))
}

impl Rgba16F {
    /// One channel's exact area average (`weight(j, i)` the integer weight
    /// of tap `(i, j)`), rounded once to a half; with a non-finite tap, the
    /// `f32` arithmetic's non-finite result.
    fn average_channel(
        taps: &AreaTaps<Self>,
        wx: &AxisWeights,
        wy: &AxisWeights,
        channel: usize,
        weight: impl Fn(usize, usize) -> i128,
    ) -> u16 {
        let (mut sum, mut total, mut fallback, mut finite) = (0i128, 0i128, 0.0f32, true);
        for (j, i, tap) in used_taps(taps, wx, wy) {
            let (w, bits) = (weight(j, i), tap.0[channel & 3]);
            match fixed_point(bits) {
                // |value| < 2^40, w <= 2^54: far inside i128.
                Some(value) => sum += value * w,
                None => finite = false,
            }
            fallback += decode4(i32x4::splat(i32::from(bits))).to_array()[0] * w as f32;
            total += w;
        }
        if !finite {
            return from_f32(fallback);
        }
        // value = sum / (total * 2^24); total > 0 for crate-made weights.
        round_ratio(sum < 0, sum.unsigned_abs(), (total.max(1) as u128) << 24)
    }
}

impl Texel for Rgba16F {
    const CHANNELS: usize = 4;
    #[inline]
    fn to_linear(self) -> [f32; 4] {
        decode4(i32x4::from(self.0.each(i32::from))).to_array()
    }
    #[inline]
    fn to_raw_lanes(texels: [Self; 4]) -> [[f32; 4]; 4] {
        // Two texels (eight halves) widened at once, each texel's four
        // halves decoded together, then a transpose to channel-major.
        let [a, b, c, d] = texels;
        let widen = |first: Self, second: Self| -> [i32x4; 2] {
            let halves = u16x8::from([first.0, second.0].as_flattened().try_into().unwrap_or([0; 8]));
            bytemuck::cast(i32x8::from_u16x8(halves))
        };
        let ([ra, rb], [rc, rd]) = (widen(a, b), widen(c, d));
        f32x4::transpose([decode4(ra), decode4(rb), decode4(rc), decode4(rd)]).each(|channel| channel.to_array())
    }
    fn from_linear(linear: [f32; 4]) -> Self {
        Rgba16F(linear.each(from_f32))
    }
    fn area_average(taps: &AreaTaps<Self>, wx: &AxisWeights, wy: &AxisWeights, alpha: AlphaMode) -> Self {
        let area = |j: usize, i: usize| i128::from(wx.weights[i % 3]) * i128::from(wy.weights[j % 3]);
        let alpha_bits = Self::average_channel(taps, wx, wy, 3, area);
        // Straight alpha: colour weighted by the taps' alpha clamped to
        // [0, 1] (a non-finite alpha weighs 0), as exact fixed-point
        // integers (at most 2^24, which keeps every sum inside i128).
        let alpha_weight = |j: usize, i: usize| fixed_point(taps[j % 3][i % 3].0[3]).unwrap_or(0).clamp(0, 1 << 24);
        let weighted_total: i128 = used_taps(taps, wx, wy).map(|(j, i, _)| area(j, i) * alpha_weight(j, i)).sum();
        let colour = |c: usize| match alpha {
            AlphaMode::Straight if weighted_total > 0 => {
                Self::average_channel(taps, wx, wy, c, |j, i| area(j, i) * alpha_weight(j, i))
            }
            _ => Self::average_channel(taps, wx, wy, c, area),
        };
        Rgba16F([colour(0), colour(1), colour(2), alpha_bits])
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// The value of a half from its fields, in f64 (the textbook formula).
    fn value_of(bits: u16) -> f64 {
        let sign = if bits & 0x8000 != 0 { -1.0 } else { 1.0 };
        let (exponent, mantissa) = (i32::from((bits >> 10) & 0x1f), f64::from(bits & 0x3ff));
        match exponent {
            0 => sign * mantissa * 2f64.powi(-24),
            31 if mantissa == 0.0 => sign * f64::INFINITY,
            31 => f64::NAN,
            e => sign * (1.0 + mantissa / 1024.0) * 2f64.powi(e - 15),
        }
    }

    /// Every half decodes to its textbook value and encodes back to itself
    /// (NaNs to themselves, payload and all).
    #[test]
    fn every_half_round_trips() {
        for bits in 0..=u16::MAX {
            let x = decode4(i32x4::splat(i32::from(bits))).to_array()[0];
            let want = value_of(bits);
            if want.is_nan() {
                assert!(x.is_nan(), "{bits:#x}");
            } else {
                assert_eq!(f64::from(x), want, "{bits:#x}");
            }
            assert_eq!(from_f32(x), bits, "{bits:#x} -> {x:e}");
        }
    }

    /// Encoding rounds to the nearest half, ties to even: checked against
    /// the neighbours in f64 for floats between every pair of halves.
    #[test]
    fn encoding_rounds_to_nearest_even() {
        for bits in 0..0x7c00u16 {
            let (low, high) = (value_of(bits), value_of(bits + 1));
            for t in [0.25, 0.5, 0.75, 0.4999, 0.5001] {
                let x = (low + t * (high - low)) as f32;
                let (dl, dh) = ((f64::from(x) - low).abs(), (high - f64::from(x)).abs());
                let want = if dl < dh || (dl == dh && bits % 2 == 0) { bits } else { bits + 1 };
                assert_eq!(from_f32(x), want, "{x:e} between {bits:#x} and the next");
                assert_eq!(from_f32(-x), want | 0x8000);
            }
        }
        // Past the largest finite half, halfway to the next power: infinity.
        assert_eq!(from_f32(65_519.996), 0x7bff);
        assert_eq!(from_f32(65_520.0), 0x7c00);
        assert_eq!(from_f32(1e-30), 0);
        assert_eq!(from_f32(-1e-30), 0x8000);
        assert_eq!(from_f32(2f32.powi(-25)), 0); // the tie below the smallest subnormal
        assert_eq!(from_f32(2f32.powi(-25) * 1.0001), 1);
    }
}

//! sRGB transfer function as tables, built at compile time by `const fn`.
//!
//! Sampling decodes an sRGB byte with one table load (never a `powf` per
//! texel); mip generation encodes a linear value back to the nearest sRGB byte
//! with a branch-free binary search over the 255 decision thresholds, which is
//! exact (it is the rounding of the true curve) and also needs no `powf`.
//!
//! `core` has no `powf` in `const fn`, so the curve is evaluated here with
//! `f64` series for `ln` and `exp` (accurate to about 1e-15, far below the
//! `f32` results' own rounding); a test checks every entry against `libm`.

const LN_2: f64 = core::f64::consts::LN_2;

/// Natural log for `x > 0` (normal): `x = m * 2^e`, `ln m = 2 atanh((m-1)/(m+1))`.
const fn ln(x: f64) -> f64 {
    let bits = x.to_bits();
    let exponent = ((bits >> 52) & 0x7ff) as i64 - 1023;
    let mantissa = f64::from_bits((bits & 0x000f_ffff_ffff_ffff) | 0x3ff0_0000_0000_0000);
    let z = (mantissa - 1.0) / (mantissa + 1.0); // |z| <= 1/3
    let z2 = z * z;
    let mut term = z;
    let mut sum = 0.0;
    let mut k = 0;
    while k < 40 {
        sum += term / (2 * k + 1) as f64;
        term *= z2;
        k += 1;
    }
    2.0 * sum + exponent as f64 * LN_2
}

/// `e^y` for moderate `|y|` (here `-30 < y <= 0`).
pub(crate) const fn exp(y: f64) -> f64 {
    // y = k ln2 + r with |r| <= ln2; truncation toward zero is fine for the range.
    let k = (y / LN_2) as i64;
    let r = y - k as f64 * LN_2;
    let mut term = 1.0;
    let mut sum = 1.0;
    let mut n = 1;
    while n < 30 {
        term *= r / n as f64;
        sum += term;
        n += 1;
    }
    // Scale by 2^k through the exponent bits (k is within the normal range here).
    sum * f64::from_bits(((1023 + k) as u64) << 52)
}

/// The sRGB electro-optical transfer function on `[0, 1]` (IEC 61966-2-1).
const fn decode_exact(encoded: f64) -> f64 {
    if encoded <= 0.04045 { encoded / 12.92 } else { exp(2.4 * ln((encoded + 0.055) / 1.055)) }
}

const fn build_decode_table() -> [f32; 256] {
    let mut table = [0.0f32; 256];
    let mut i = 0;
    while i < 256 {
        table[i] = decode_exact(i as f64 / 255.0) as f32;
        i += 1;
    }
    table
}

/// `ENCODE_THRESHOLDS[k]` is the linear value whose sRGB encoding is `k + 0.5`
/// steps; the last entry is +infinity so the search table has 256 entries.
const fn build_encode_thresholds() -> [f32; 256] {
    let mut table = [f32::INFINITY; 256];
    let mut k = 0;
    while k < 255 {
        table[k] = decode_exact((k as f64 + 0.5) / 255.0) as f32;
        k += 1;
    }
    table
}

/// Linear value of each sRGB-encoded byte.
///
/// ```
/// assert_eq!(mipfilter::srgb::DECODE[0], 0.0);
/// assert_eq!(mipfilter::srgb::DECODE[255], 1.0);
/// assert!((mipfilter::srgb::DECODE[188] - 0.5029).abs() < 1e-4);
/// ```
pub static DECODE: [f32; 256] = build_decode_table();

/// Decision thresholds of [`encode`], in linear light.
pub static ENCODE_THRESHOLDS: [f32; 256] = build_encode_thresholds();

/// Decode one sRGB byte to linear light.
///
/// ```
/// assert_eq!(mipfilter::srgb::decode(255), 1.0);
/// ```
#[inline]
#[must_use]
pub fn decode(encoded: u8) -> f32 {
    DECODE[usize::from(encoded)]
}

/// Encode linear light to the nearest sRGB byte (NaN and values below 0 give 0,
/// values above 1 give 255).
///
/// ```
/// // Mid-grey in linear light is about 188 of 255 in sRGB, not 128.
/// assert_eq!(mipfilter::srgb::encode(0.5), 188);
/// assert_eq!(mipfilter::srgb::encode(f32::NAN), 0);
/// ```
#[inline]
#[must_use]
pub fn encode(linear: f32) -> u8 {
    // Count the thresholds at or below `linear`: a lower-bound search of 8 steps.
    // A NaN compares false everywhere and lands on 0.
    let mut index = 0usize;
    let mut step = 128usize;
    while step > 0 {
        // index + step - 1 <= 254 throughout, so `& 255` never changes it; it only
        // lets the compiler drop the bounds check.
        // Branch-free: on random data a branch here mispredicts half the time.
        index += step * usize::from(ENCODE_THRESHOLDS[(index + step - 1) & 255] <= linear);
        step /= 2;
    }
    // index <= 255: the last threshold is +inf and is only reachable through
    // step 1 from index 254 with linear == +inf; 255 is then the right answer.
    index.min(255) as u8
}

//! sRGB transfer function as tables, built at compile time by `const fn`.
//!
//! Sampling decodes an sRGB byte with one table load (never a `powf` per
//! texel); mip generation encodes a linear value back to the nearest sRGB byte
//! with a bucket table (exponent and top mantissa bits give the byte to within
//! one) and one comparison with that byte's decision threshold, which is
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

/// Linear value of each sRGB-encoded byte (`DECODE[188]` is 0.5029, the
/// unit tests check it).
pub(crate) static DECODE: [f32; 256] = build_decode_table();

/// Linear value of each sRGB-encoded byte as a 12-bit code (`0..=4095`,
/// rounded to nearest): the table of GPU precision (spec section 7a).
pub(crate) static DECODE_12: [u16; 256] = {
    let mut table = [0u16; 256];
    let mut i = 0;
    while i < 256 {
        // In [0, 4095.5): the cast truncates, so + 0.5 rounds to nearest.
        table[i] = (decode_exact(i as f64 / 255.0) * 4095.0 + 0.5) as u16;
        i += 1;
    }
    table
};

/// Decision thresholds of [`encode`], in linear light.
pub(crate) static ENCODE_THRESHOLDS: [f32; 256] = ENCODE_THRESHOLDS_TABLE;

/// The thresholds as a constant, for the `const fn` search that builds the
/// bucket table.
const ENCODE_THRESHOLDS_TABLE: [f32; 256] = build_encode_thresholds();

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

/// The lower-bound search over the thresholds: how many lie at or below
/// `linear` (8 dependent steps). The definition [`encode`] is held to; it
/// also builds the bucket table.
const fn encode_by_search(linear: f32) -> u8 {
    // A NaN compares false everywhere and lands on 0.
    let mut index = 0usize;
    let mut step = 128usize;
    while step > 0 {
        // index + step - 1 <= 254 throughout, so `& 255` never changes it; it only
        // lets the compiler drop the bounds check.
        // Branch-free: on random data a branch here mispredicts half the time.
        index += step * (ENCODE_THRESHOLDS_TABLE[(index + step - 1) & 255] <= linear) as usize;
        step /= 2;
    }
    // index <= 255: the last threshold is +inf and is only reachable through
    // step 1 from index 254 with linear == +inf; 255 is then the right answer.
    if index > 255 { 255 } else { index as u8 }
}

/// Below this every value encodes to 0 (the first threshold is about 2^-12.7).
const BUCKETS_FROM: f32 = 1.0 / 8192.0; // 2^-13
/// Buckets: the 13 binades from 2^-13 to 1, each cut in 128 by the top seven
/// mantissa bits.
const BUCKET_COUNT: usize = 13 * 128;

/// `ENCODE_BUCKETS[b]`: the byte of the lowest value of bucket `b`. Each
/// bucket holds at most one threshold (checked as the table is built: the
/// build fails otherwise), so a value's byte is its bucket's byte, or one more
/// past that single threshold.
static ENCODE_BUCKETS: [u8; BUCKET_COUNT] = {
    let mut table = [0u8; BUCKET_COUNT];
    let mut b = 0;
    while b < BUCKET_COUNT {
        let low = f32::from_bits(BUCKETS_FROM.to_bits() + ((b as u32) << 16));
        let high = f32::from_bits(BUCKETS_FROM.to_bits() + ((b as u32 + 1) << 16));
        table[b] = encode_by_search(low);
        // The last value of the bucket is at most one byte further.
        let last = f32::from_bits(high.to_bits() - 1);
        assert!(encode_by_search(last) - table[b] <= 1, "an sRGB bucket holds two thresholds");
        b += 1;
    }
    table
};

/// Encode linear light to the nearest sRGB byte (NaN and values below 0 give 0,
/// values above 1 give 255): the value's bucket (its exponent and top mantissa
/// bits) gives the byte up to one threshold, one comparison settles it.
///
/// ```
/// // Mid-grey in linear light is about 188 of 255 in sRGB, not 128.
/// assert_eq!(mipfilter::srgb::encode(0.5), 188);
/// assert_eq!(mipfilter::srgb::encode(f32::NAN), 0);
/// ```
#[inline]
#[must_use]
pub fn encode(linear: f32) -> u8 {
    // Compared as bits (positive floats order as their bits): no float
    // operation, so an FPU-less part pays no software float here. NaN and
    // everything with the sign bit (-0 included) are above +inf's bits.
    let bits = linear.to_bits();
    if bits > f32::INFINITY.to_bits() || bits < BUCKETS_FROM.to_bits() {
        return 0;
    }
    if bits >= 1.0f32.to_bits() {
        return 255;
    }
    // BUCKETS_FROM <= linear < 1, so the bucket is below BUCKET_COUNT.
    let bucket = ((bits - BUCKETS_FROM.to_bits()) >> 16) as usize;
    let byte = ENCODE_BUCKETS.get(bucket).copied().unwrap_or(255);
    // The thresholds are positive and finite.
    byte + u8::from(ENCODE_THRESHOLDS[usize::from(byte)].to_bits() <= bits)
}

/// The 2x2 box of mip generation (spec section 4) on RGBA8 sRGB,
/// premultiplied: colour decoded to linear light by table, averaged as
/// `((a + b) + (c + d)) / 4`, encoded back to the nearest byte; alpha
/// (linear) averaged exactly, ties to even. Here, beside the tables it
/// reads, so that `mipgen/` needs nothing from the formats.
pub(crate) fn box_2x2_rgba8(src: &[[u8; 4]], dst: &mut [[u8; 4]]) {
    for (out, group) in dst.iter_mut().zip(src.chunks_exact(4)) {
        let [a, b, c, d] = [group[0], group[1], group[2], group[3]];
        let colour = |k: usize| encode(((decode(a[k]) + decode(b[k])) + (decode(c[k]) + decode(d[k]))) / 4.0);
        let alpha_sum = u32::from(a[3]) + u32::from(b[3]) + u32::from(c[3]) + u32::from(d[3]);
        // Ties to even: (s + 1 + bit2(s)) / 4, at most 255.
        let alpha = ((alpha_sum + 1 + ((alpha_sum >> 2) & 1)) >> 2) as u8;
        *out = [colour(0), colour(1), colour(2), alpha];
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_tables_hold_the_transfer_at_its_ends_and_middle() {
        // sRGB 188/255 = 0.737255 decodes to ((0.737255 + 0.055) / 1.055)^2.4 = 0.502886.
        assert_eq!((DECODE[0], DECODE[255]), (0.0, 1.0));
        assert!((DECODE[188] - 0.502_886).abs() < 1e-6);
        // 0.502886 * 4095 = 2059.32.
        assert_eq!((DECODE_12[0], DECODE_12[255], DECODE_12[188]), (0, 4095, 2059));
    }

    /// The bucket lookup equals the threshold search: every bucket's first,
    /// second and last values, the thresholds and their neighbours, a stride
    /// through [0, 1.5], and the specials.
    #[test]
    fn encode_equals_the_search() {
        let mut checked = 0;
        let mut check = |x: f32| {
            assert_eq!(encode(x), encode_by_search(x), "{x:e} ({:#x})", x.to_bits());
            checked += 1;
        };
        for b in 0..=BUCKET_COUNT as u32 {
            let low = BUCKETS_FROM.to_bits() + (b << 16);
            for bits in [low.saturating_sub(1), low, low + 1, low + (1 << 16) - 1] {
                check(f32::from_bits(bits));
            }
        }
        for t in ENCODE_THRESHOLDS.iter().take(255) {
            for bits in [t.to_bits() - 1, t.to_bits(), t.to_bits() + 1] {
                check(f32::from_bits(bits));
            }
        }
        for bits in (0..1.5f32.to_bits()).step_by(9_973) {
            check(f32::from_bits(bits));
        }
        for x in [0.0, -0.0, -1.0, 1.0, 2.0, f32::INFINITY, f32::NEG_INFINITY, f32::NAN, f32::MIN_POSITIVE, f32::MAX] {
            check(x);
        }
        assert!(checked > 100_000);
    }
}

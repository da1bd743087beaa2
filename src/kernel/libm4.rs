//! `libm`'s `hypotf` and `log2f`, four lanes at a time, bit for bit.
//!
//! The footprint and LOD of spec sections 5 and 7 go through these two
//! functions (`lod.rs`). The kernels compute the plans of four samples at
//! once, and every decision (tap count, levels, weights) must be the
//! reference's, so these are not approximations: they are the same IEEE
//! operations in the same order as `libm` 0.2 (itself FreeBSD's / musl's),
//! with the branches turned into lane selects. Rust never fuses a multiply
//! and an add on its own, so the roundings are the same under `+fma` too.
//! Tests compare them with `libm` over many inputs, specials included.

use bytemuck::cast;
use wide::{f32x4, f64x4, i32x4};

/// `f32::from_bits` per lane.
#[inline(always)]
fn from_bits(bits: i32x4) -> f32x4 {
    cast(bits)
}

/// `f32::to_bits` per lane.
#[inline(always)]
fn to_bits(x: f32x4) -> i32x4 {
    cast(x)
}

/// `libm::hypotf` per lane.
#[inline]
pub(crate) fn hypotf4(x: f32x4, y: f32x4) -> f32x4 {
    let abs = i32x4::splat(0x7fff_ffff);
    let (ax, ay) = (to_bits(x) & abs, to_bits(y) & abs);
    // Order the magnitudes (as bit patterns: below 2^31, so signed compares work).
    let swap = ax.simd_lt(ay);
    let (ux, uy) = (swap.select(ay, ax), swap.select(ax, ay));
    let (x, y) = (from_bits(ux), from_bits(uy));
    let infinity = i32x4::splat(0x7f80_0000);
    // The early returns of libm, as masks: the smaller one infinite gives it
    // (infinity even beside a NaN); a NaN or infinite larger one, a zero
    // smaller one, or a ratio beyond 2^25 gives x + y.
    let smaller_infinite = uy.simd_eq(infinity);
    let plain_sum = ux.simd_ge(infinity) | uy.simd_eq(i32x4::ZERO) | (ux - uy).simd_ge(i32x4::splat(25 << 23));
    // Scale extreme magnitudes towards 1 so the squares stay normal.
    let big = ux.simd_ge(i32x4::splat((0x7f + 60) << 23));
    let small = !big & uy.simd_lt(i32x4::splat((0x7f - 60) << 23));
    let up = f32x4::splat(f32::from_bits(0x6c80_0000)); // 2^90
    let down = f32x4::splat(f32::from_bits(0x1280_0000)); // 2^-90
    let (big, small): (f32x4, f32x4) = (cast(big), cast(small));
    let z = big.select(up, small.select(down, f32x4::ONE));
    let scale = big.select(down, small.select(up, f32x4::ONE));
    let (x, y) = (x * scale, y * scale);
    // The sum of squares in f64 (exact squares, one rounding), then to f32.
    let wide = |v: f32x4| f64x4::from(v.to_array().map(f64::from));
    let (xd, yd) = (wide(x), wide(y));
    let sum = xd * xd + yd * yd;
    let sum = f32x4::from(sum.to_array().map(|s| s as f32));
    let result = z * sum.sqrt();
    let (smaller_infinite, plain_sum): (f32x4, f32x4) = (cast(smaller_infinite), cast(plain_sum));
    // x + y with the unscaled, ordered magnitudes.
    let (x0, y0) = (from_bits(ux), from_bits(uy));
    smaller_infinite.select(y0, plain_sum.select(x0 + y0, result))
}

const IVLN2HI: f32 = 1.442_871_1e+00; // 0x3fb8b000
const IVLN2LO: f32 = -1.760_528_5e-04; // 0xb9389ad4
const LG1: f32 = 0.666_666_6; // 0xaaaaaa.0p-24
const LG2: f32 = 0.400_009_72; // 0xccce13.0p-25
const LG3: f32 = 0.284_987_87; // 0x91e9ee.0p-25
const LG4: f32 = 0.242_790_79; // 0xf89e26.0p-26

/// `libm::log2f` per lane.
#[inline]
pub(crate) fn log2f4(x: f32x4) -> f32x4 {
    let bits = to_bits(x);
    let negative = bits.simd_lt(i32x4::ZERO);
    let zero = (bits << 1_i32).simd_eq(i32x4::ZERO);
    let subnormal = !negative & !zero & bits.simd_lt(i32x4::splat(0x0080_0000));
    let not_finite = !negative & bits.simd_ge(i32x4::splat(0x7f80_0000));
    let one = bits.simd_eq(i32x4::splat(0x3f80_0000));
    // Subnormals are scaled by 2^25 first.
    let scaled = x * f32x4::splat(f32::from_bits(0x4c00_0000));
    let ix = subnormal.select(to_bits(scaled), bits);
    let k0 = subnormal & i32x4::splat(-25);
    // Reduce x into [sqrt(2)/2, sqrt(2)].
    let ix = ix + i32x4::splat(0x3f80_0000 - 0x3f35_04f3);
    // ix is below 2^31 for every finite x >= 0 (the other lanes are replaced
    // below), so the arithmetic shift is libm's logical one.
    let k = k0 + (ix >> 23_i32) - i32x4::splat(0x7f);
    let ix = (ix & i32x4::splat(0x007f_ffff)) + i32x4::splat(0x3f35_04f3);
    let x_reduced = from_bits(ix);
    let f = x_reduced - f32x4::ONE;
    let s = f / (f32x4::splat(2.0) + f);
    let z = s * s;
    let w = z * z;
    let t1 = w * (f32x4::splat(LG2) + w * f32x4::splat(LG4));
    let t2 = z * (f32x4::splat(LG1) + w * f32x4::splat(LG3));
    let r = t2 + t1;
    let hfsq = f32x4::splat(0.5) * f * f;
    let hi = from_bits(to_bits(f - hfsq) & i32x4::splat(0xffff_f000_u32 as i32));
    let lo = f - hi - hfsq + s * (hfsq + r);
    let result =
        (lo + hi) * f32x4::splat(IVLN2LO) + lo * f32x4::splat(IVLN2HI) + hi * f32x4::splat(IVLN2HI) + k.round_float();
    // The special cases: log2(+-0) = -inf, log2(negative) = NaN, log2(inf or
    // NaN) = x, log2(1) = 0.
    let (zero, negative, not_finite, one): (f32x4, f32x4, f32x4, f32x4) =
        (cast(zero), cast(negative), cast(not_finite), cast(one));
    let result = one.select(f32x4::ZERO, result);
    let result = not_finite.select(x, result);
    let result = negative.select(f32x4::splat(f32::NAN), result);
    zero.select(f32x4::splat(f32::NEG_INFINITY), result)
}

#[cfg(test)]
mod tests {
    use super::*;

    /// Bit patterns across the whole range (a prime stride through all
    /// 2^32), plus the special values and the edges of libm's branches.
    fn inputs() -> impl Iterator<Item = f32> {
        let specials = [
            0.0,
            -0.0,
            1.0,
            -1.0,
            f32::MIN_POSITIVE,
            f32::MIN_POSITIVE / 2.0,
            f32::from_bits(1),
            f32::MAX,
            f32::INFINITY,
            f32::NEG_INFINITY,
            f32::NAN,
            f32::from_bits(0x3f35_04f3),
            f32::from_bits(0x3f35_04f2),
            f32::from_bits((0x7f + 60) << 23),
            f32::from_bits(((0x7f + 60) << 23) - 1),
            f32::from_bits((0x7f - 60) << 23),
            f32::from_bits(((0x7f - 60) << 23) - 1),
        ];
        let stride = (0..=u32::MAX).step_by(104_729).map(f32::from_bits);
        specials.into_iter().chain(stride)
    }

    fn same(a: f32, b: f32) -> bool {
        a.to_bits() == b.to_bits() || (a.is_nan() && b.is_nan())
    }

    /// Four inputs at a time (the last group padded with 1).
    fn fours() -> impl Iterator<Item = [f32; 4]> {
        let mut values = inputs().peekable();
        core::iter::from_fn(move || {
            values.peek()?;
            Some([0, 1, 2, 3].map(|_| values.next().unwrap_or(1.0)))
        })
    }

    #[test]
    fn log2f4_is_libm_log2f() {
        let mut checked = 0;
        for lanes in fours() {
            let got = log2f4(f32x4::from(lanes)).to_array();
            for k in 0..4 {
                let want = libm::log2f(lanes[k]);
                assert!(same(got[k], want), "log2f({:e}): {} vs {want}", lanes[k], got[k]);
                checked += 1;
            }
        }
        assert!(checked > 40_000);
    }

    #[test]
    fn hypotf4_is_libm_hypotf() {
        let mut checked = 0;
        // Each value against partners of very different magnitude, and itself.
        for (a, b) in fours().zip(fours().skip(1_234)) {
            for k in 0..4 {
                let x = a[k];
                let partners = [b[k], b[3 - k], x, -x];
                let got = hypotf4(f32x4::splat(x), f32x4::from(partners)).to_array();
                for (p, y) in partners.iter().enumerate() {
                    let want = libm::hypotf(x, *y);
                    assert!(same(got[p], want), "hypotf({x:e}, {y:e}): {} vs {want}", got[p]);
                    checked += 1;
                }
            }
        }
        assert!(checked > 100_000);
    }
}

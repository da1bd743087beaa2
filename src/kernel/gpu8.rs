//! GPU precision (spec section 7a), opt-in with [`Precision::Gpu8`] for the
//! 8-bit formats: what a GPU's texture unit computes instead of `f32`.
//!
//! * A texel is its integer codes ([`Texel::gpu8_codes`]): the bytes of
//!   `Rgba8` and `R8`; for `Rgba8Srgb`, colour through a table to 12-bit
//!   linear (`srgb::DECODE_12`) and the alpha byte.
//! * Bilinear weights are the texel-space fractions rounded to 8 bits
//!   (`0..=256`, 256 = 1); the blend is integer, RGBA of one sample in one
//!   register: `top = t00 (256 - a) + t10 a`, likewise `bottom`, then
//!   `top (256 - b) + bottom b`, so a level's value is its codes times 2^16.
//!   Nearest is the codes times 2^16.
//! * Trilinear blends the two levels' values with the LOD fraction rounded
//!   to 16 bits, in 64-bit integers, rounding once back to codes times
//!   2^16; a choice that reads one level keeps its value. (Eight bits there
//!   would add up to 1/512 to the bilinear weights' 1/256 and break the
//!   1/255 bound below; the fraction is not a sub-texel weight.)
//! * Anisotropic sums its `N` taps as integers and divides once, at the
//!   end, with the conversion to `f32`: `value / (max_code * 2^16 * N)`.
//! * The border colour is clamped to `[0, 1]` and rounded to the codes, as
//!   a GPU stores it for a unorm format.
//!
//! The functions here are the mode's definition and its one-sample path;
//! the kernels' batches (`kernel::gpu8_lanes`) compute the coordinates and
//! taps four at a time and call the same blends, and the AVX2 loop
//! (`kernel::hw_gather`) does the same integer steps eight samples at a
//! time in 16-bit lanes: both bit for bit the same.
//!
//! Coordinates, wraps, LODs and plans are the reference's, so only the
//! weights and the rounding differ. Rounding the bilinear weights moves each
//! by at most 1/512, and the bilinear value (a lerp of lerps of values in
//! `[0, 1]`) by at most `1/512 + 1/512 = 1/256`; the trilinear fraction adds
//! at most 2^-17: within 1/255 of the `f32` result per channel (plus, for
//! sRGB colour, the table's rounding, at most 1/8190). Every sum fits 32
//! bits: codes are at most 4095, a level's value at most `4095 * 2^16`, and
//! 16 of them less than 2^32. EWA stays `f32`.

use crate::arrays::{Each, build4};
use crate::format::texel::Texel;
use crate::sampler::lod::{LevelChoice, anisotropic_plan, tap_fraction};
use crate::sampler::wrap::texel_space;
use crate::sampler::{Anisotropy, Filter, Precision, Sampler};
use crate::storage::layout::Layout;
use crate::storage::texture::Texture;
use bytemuck::cast;
use wide::{f32x4, i16x8, i32x4, u32x4};

/// Weight 1 in 8 sub-texel bits.
const ONE: u32 = 256;

/// Weight 1 of the trilinear blend, 16 bits (see the module docs).
const LOD_ONE: u64 = 65_536;

/// Whether `s` on texels `T` takes this path at an explicit LOD.
#[inline(always)]
pub(crate) fn applies<T: Texel>(s: &Sampler) -> bool {
    s.precision() == Precision::Gpu8 && T::GPU8_MAX.is_some()
}

/// Whether `s` on texels `T` takes this path from derivatives (EWA does not).
#[inline(always)]
pub(crate) fn applies_to_derivatives<T: Texel>(s: &Sampler) -> bool {
    applies::<T>(s) && s.anisotropy() != Anisotropy::Ewa
}

/// `x` in `[0, 2^22]` rounded to the nearest integer, ties to even: adding
/// and taking away 2^23 leaves no fraction bits (the IEEE default rounding
/// does the work), the same two operations in a lane (`round_small4`) as in
/// a scalar, on every target.
#[inline(always)]
fn round_small(x: f32) -> f32 {
    const SHIFT: f32 = 8_388_608.0; // 2^23
    (x + SHIFT) - SHIFT
}

/// [`round_small`] lane-wise.
#[inline(always)]
pub(crate) fn round_small4(x: f32x4) -> f32x4 {
    let shift = f32x4::splat(8_388_608.0);
    (x + shift) - shift
}

/// A fraction in `[0, 1]` as an 8-bit weight, `0..=256`, rounded to nearest
/// (ties to even).
#[inline(always)]
fn weight8(fraction: f32) -> u32 {
    // An integer in [0, 256] for a fraction in [0, 1]: the cast is exact.
    round_small(fraction * ONE as f32) as u32
}

/// [`weight8`] of four fractions.
#[inline(always)]
pub(crate) fn weights8(fractions: f32x4) -> [u32; 4] {
    // As `weight8`: integers in [0, 256], so the conversion is exact.
    cast(round_small4(fractions * f32x4::splat(ONE as f32)).fast_trunc_int())
}

/// The trilinear blend weight of the next level, 16 bits (`0..=65536`).
#[inline(always)]
pub(crate) fn lod_weight(next_weight: f32) -> u64 {
    // An integer in [0, 65536] for a weight in [0, 1]: the cast is exact.
    round_small(next_weight * LOD_ONE as f32) as u64
}

/// The bilinear blend of the codes of `taps` (`t00`, `t10`, `t01`, `t11`)
/// with 8-bit weights `a` (across) and `b` (down): codes times 2^16.
#[inline(always)]
pub(crate) fn bilinear(taps: [u32x4; 4], a: u32, b: u32) -> u32x4 {
    let [t00, t10, t01, t11] = taps;
    // Each lerp is a dot product of 16-bit pairs (one `pmaddwd` on x86):
    // channel c of `pair(x, y)` holds `x[c], y[c]`, of `weights(w)`
    // `256 - w, w`. Codes (below 2^12) and weights (at most 256) fit.
    let pair = |first: u32x4, second: u32x4| cast::<u32x4, i16x8>(first | (second << 16));
    let weights = |w: u32| cast::<u32x4, i16x8>(u32x4::splat((ONE - w) | (w << 16)));
    let across = weights(a);
    let top: u32x4 = cast(pair(t00, t10).dot(across));
    let bottom: u32x4 = cast(pair(t01, t11).dot(across));
    // `top` and `bottom` are below 2^20: the lerp down is done on their
    // 10-bit halves, exactly (`high * 2^10 + low`, below 2^28).
    let down = weights(b);
    let low_bits = u32x4::splat(0x3ff);
    let high: u32x4 = cast(pair(top >> 10, bottom >> 10).dot(down));
    let low: u32x4 = cast(pair(top & low_bits, bottom & low_bits).dot(down));
    (high << 10) + low
}

/// Two levels' values (codes times 2^16) blended by a [`lod_weight`] `f`,
/// rounded once back to codes times 2^16: `(first (2^16 - f) + second f +
/// 2^15) >> 16`, exactly; `f == 0` keeps `first`.
#[inline(always)]
pub(crate) fn blend_levels(first: u32x4, second: u32x4, f: u64) -> u32x4 {
    if f == 0 {
        return first;
    }
    // That is `first + ((d f + 2^15) >> 16)` with `d = second - first`
    // (|d| < 2^28), in 16-bit dot products (`pmaddwd`): with
    // `d = dh 2^14 + dl` (0 <= dl < 2^14) and `f = fh 2^8 + fl`,
    // `d f = A 2^22 + B 2^14 + C 2^8 + D` for `A = dh fh`, `B = dh fl`,
    // `C = dl fh`, `D = dl fl` (each below 2^22 in magnitude), and the
    // shifted sum is `A 2^6 + ((B + ((C 2^8 + D + 2^15) >> 14)) >> 2)`
    // (floors of integer quotients nest; nothing leaves 32 bits).
    let d = cast::<u32x4, i32x4>(second) - cast::<u32x4, i32x4>(first);
    let (high, low) = (d >> 14, d & i32x4::splat(0x3fff));
    // Channel c of `halves` holds `low[c], high[c]`.
    let halves = cast::<i32x4, i16x8>(low | (high << 16));
    // In [0, 256]: the casts are exact.
    let (fh, fl) = ((f >> 8) as i32, (f & 0xff) as i32);
    let pair = |on_low: i32, on_high: i32| cast::<i32x4, i16x8>(i32x4::splat(on_low | (on_high << 16)));
    let (a, b) = (halves.dot(pair(0, fh)), halves.dot(pair(0, fl)));
    let (c, d) = (halves.dot(pair(fh, 0)), halves.dot(pair(fl, 0)));
    let shifted = (a << 6) + ((b + (((c << 8) + d + i32x4::splat(1 << 15)) >> 14)) >> 2);
    cast(cast::<u32x4, i32x4>(first) + shifted)
}

/// The border colour as codes: clamped to `[0, 1]`, rounded to nearest.
#[inline]
pub(crate) fn border_codes<T: Texel>(s: &Sampler) -> u32x4 {
    let max = T::GPU8_MAX.unwrap_or([255; 4]);
    let border = s.border();
    // In [0, max + 0.5): the cast truncates, so + 0.5 rounds to nearest.
    u32x4::from(build4(|c| (border[c].clamp(0.0, 1.0) * max[c] as f32 + 0.5) as u32))
}

/// One level of one sample, as codes times 2^16.
fn level_value<T: Texel, L: Layout>(
    s: &Sampler,
    t: &Texture<'_, T, L>,
    filter: Filter,
    index: usize,
    u: f32,
    v: f32,
    border: u32x4,
) -> u32x4 {
    let level = t.geometry().level_clamped(index);
    let (wrap_u, wrap_v) = s.wrap();
    let codes = |x: Option<u32>, y: Option<u32>| match (x, y) {
        (Some(x), Some(y)) => u32x4::from(t.fetch(level, x, y).gpu8_codes()),
        _ => border,
    };
    // The sampler's constant offset moves every tap (|index| <= 2^24 + 9).
    let [dx, dy] = s.offset();
    match filter {
        Filter::Nearest => {
            // texel_space clamps to ±2^24, so the casts to i32 are exact.
            let i = libm::floorf(texel_space(u, level.width, 0.0)) as i32 + dx;
            let j = libm::floorf(texel_space(v, level.height, 0.0)) as i32 + dy;
            codes(wrap_u.apply(i, level.width), wrap_v.apply(j, level.height)) << 16
        }
        Filter::Linear => {
            let x = texel_space(u, level.width, 0.5);
            let y = texel_space(v, level.height, 0.5);
            let (x0, y0) = (libm::floorf(x), libm::floorf(y));
            let (i0, j0) = (x0 as i32 + dx, y0 as i32 + dy);
            let (c0, c1) = wrap_u.apply_pair(i0, level.width);
            let (r0, r1) = wrap_v.apply_pair(j0, level.height);
            bilinear([codes(c0, r0), codes(c1, r0), codes(c0, r1), codes(c1, r1)], weight8(x - x0), weight8(y - y0))
        }
    }
}

/// One sample at a clamped lambda, as codes times 2^16.
fn at_lambda<T: Texel, L: Layout>(
    s: &Sampler,
    t: &Texture<'_, T, L>,
    u: f32,
    v: f32,
    lambda: f32,
    border: u32x4,
) -> u32x4 {
    let choice = LevelChoice::new(s, lambda, t.level_count());
    let first = level_value(s, t, choice.filter, choice.level, u, v, border);
    let f = lod_weight(choice.next_weight);
    if f == 0 {
        return first;
    }
    blend_levels(first, level_value(s, t, choice.filter, choice.level + 1, u, v, border), f)
}

/// `value / (max_code * 2^16 * taps)` per channel, in `f32`.
#[inline(always)]
pub(crate) fn finish<T: Texel>(value: u32x4, taps: u32) -> [f32; 4] {
    let max = T::GPU8_MAX.unwrap_or([255; 4]);
    // The value's nearest f32 (what `as f32` gives) in lanes: both halves
    // are exact, so their sum rounds once.
    let half = |bits: u32x4| cast::<u32x4, i32x4>(bits).round_float();
    let float = half(value >> 16) * f32x4::splat(65_536.0) + half(value & u32x4::splat(0xffff));
    // Every denominator is exact in f32 (a code of at most 12 bits times a
    // power of two times at most 16), so a constant channel is exactly 1.
    let scale = f32x4::from(max.each(|m| m as f32 * 65_536.0 * taps as f32));
    (float / scale).to_array()
}

/// `Sampler::sample` at an explicit LOD at GPU precision.
pub(crate) fn sample_lod<T: Texel, L: Layout>(
    s: &Sampler,
    t: &Texture<'_, T, L>,
    u: f32,
    v: f32,
    lod: f32,
) -> [f32; 4] {
    finish::<T>(at_lambda(s, t, u, v, s.clamp_lambda(lod), border_codes::<T>(s)), 1)
}

/// `Sampler::sample` with derivatives at GPU precision: the reference's plan, its taps
/// summed as integers.
pub(crate) fn sample_grad<T: Texel, L: Layout>(
    s: &Sampler,
    t: &Texture<'_, T, L>,
    u: f32,
    v: f32,
    ddx: [f32; 2],
    ddy: [f32; 2],
) -> [f32; 4] {
    let plan = anisotropic_plan(s, ddx, ddy, t.width(), t.height(), t.level_count());
    // Once per sample, not per tap.
    let border = border_codes::<T>(s);
    if plan.taps <= 1 {
        return finish::<T>(at_lambda(s, t, u, v, plan.lambda, border), 1);
    }
    let mut sum = u32x4::ZERO;
    for k in 0..plan.taps {
        let f = tap_fraction(k, plan.taps);
        sum += at_lambda(s, t, u + f * plan.major[0], v + f * plan.major[1], plan.lambda, border);
    }
    finish::<T>(sum, plan.taps)
}

#[cfg(test)]
mod tests {
    use super::*;

    /// The dot-product forms equal the plain integer formulas they stand
    /// for, over the extremes and random values of their ranges.
    #[test]
    fn blends_equal_the_integer_formulas() {
        let mut state = 0x9e37_79b9_7f4a_7c15u64;
        let mut next = |limit: u64| {
            state ^= state << 13;
            state ^= state >> 7;
            state ^= state << 17;
            state % (limit + 1)
        };
        for round in 0..200_000 {
            let edge = |x: u64, limit: u64| match round % 4 {
                0 => x,
                1 => limit,
                2 => 0,
                _ => limit - x.min(limit),
            };
            let (max_code, value) = (4095u64, 4095u64 << 16);
            let first = [0; 4].map(|_| edge(next(value), value) as u32);
            let second = [0; 4].map(|_| edge(next(value), value) as u32);
            let f = next(LOD_ONE);
            let got = blend_levels(u32x4::from(first), u32x4::from(second), f).to_array();
            for c in 0..4 {
                let want = if f == 0 {
                    first[c]
                } else {
                    ((u64::from(first[c]) * (LOD_ONE - f) + u64::from(second[c]) * f + LOD_ONE / 2) >> 16) as u32
                };
                assert_eq!(got[c], want, "{first:?} {second:?} f = {f}");
            }
            let taps = [0; 4].map(|_| u32x4::from([0; 4].map(|_| edge(next(max_code), max_code) as u32)));
            let (a, b) = (next(256) as u32, next(256) as u32);
            let got = bilinear(taps, a, b).to_array();
            for (c, got) in got.iter().enumerate() {
                let t = taps.map(|t| t.to_array()[c]);
                let top = t[0] * (256 - a) + t[1] * a;
                let bottom = t[2] * (256 - a) + t[3] * a;
                assert_eq!(*got, top * (256 - b) + bottom * b);
            }
        }
    }
}

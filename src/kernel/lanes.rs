//! Lane-wise building blocks of the SIMD data path: floor, texel space, wrap
//! modes and per-lane level parameters. Each one computes, per lane, exactly
//! what its scalar counterpart in `sampler/wrap.rs` / `reference` computes (the same
//! IEEE operations in the same order), so coordinates and tap indices are
//! bit-identical to the reference; only blending may round differently.

use crate::arrays::Each;
use crate::sampler::wrap::{COORD_LIMIT, Wrap};
use crate::storage::layout::{Geometry, Level};
use bytemuck::cast;
use wide::{f32x4, i32x4};

/// A tap index per lane, as an integer and as the same value in an `f32`
/// (exact: `|index| <= 2^24 + 1`, and the float is only read where rounding
/// the `+ 1` at 2^24 cannot matter, by clamping or comparing).
#[derive(Clone, Copy)]
pub(crate) struct Tap4 {
    pub int: i32x4,
    pub float: f32x4,
}

impl Tap4 {
    /// The tap `by` texels on (a constant offset, `|by| <= 8`).
    #[inline(always)]
    pub(crate) fn shifted(self, by: i32) -> Self {
        // Exact below 2^24; above, the float is within 1 of the integer,
        // which only clamps, compares and estimates quotients (corrected
        // exactly in integers) read.
        Tap4 { int: self.int + i32x4::splat(by), float: self.float + f32x4::splat(by as f32) }
    }

    /// The next tap, `index + 1`.
    #[inline(always)]
    pub(crate) fn next(self) -> Self {
        Tap4 { int: self.int + i32x4::ONE, float: self.float + f32x4::ONE }
    }
}

/// Pairs `[x0 y0 x1 y1]`, `[x2 y2 x3 y3]` as lanes `[x0 x1 x2 x3]`,
/// `[y0 y1 y2 y3]`: coordinates and derivatives as the batches store them,
/// in the lane form the kernels compute in. Four interleaves (`unpcklps`,
/// `unpckhps`); element moves instead cost five instructions a sample more
/// (`scripts/instruction-counts`).
#[inline(always)]
pub(crate) fn deinterleave(first: f32x4, second: f32x4) -> (f32x4, f32x4) {
    // [x0 x2 y0 y2], [x1 x3 y1 y3]
    let (low, high) = (first.interleave_low(second), first.interleave_high(second));
    (low.interleave_low(high), low.interleave_high(high))
}

/// `floor(x)` for finite `|x| <= 2^24` (what `texel_space4` gives): truncate,
/// then step down where truncation went up. Cheaper than `f32x4::floor`
/// without SSE4.1 and exact in this range.
#[inline(always)]
pub(crate) fn floor4(x: f32x4) -> Tap4 {
    let int = x.fast_trunc_int();
    let float = int.round_float();
    let went_up = float.simd_gt(x);
    // The mask is -1 (all bits) where truncation rounded up.
    Tap4 { int: int + cast::<f32x4, i32x4>(went_up), float: float - (went_up & f32x4::ONE) }
}

/// `floor(x)` for one finite `|x| <= 2^24`, the scalar twin of [`floor4`].
#[inline(always)]
pub(crate) fn floor_to_int1(x: f32) -> i32 {
    // The range makes the cast exact.
    let truncated = x as i32;
    truncated - i32::from(truncated as f32 > x)
}

/// Lane-wise `wrap::texel_space`: `u * size - offset`, NaN read as 0, clamped.
#[inline(always)]
pub(crate) fn texel_space4(u: f32x4, size: f32x4, offset: f32x4) -> f32x4 {
    let u = u.is_nan().select(f32x4::ZERO, u);
    // No NaN is left (size is finite and positive), so the plain min and max
    // instructions give the clamp.
    (u * size - offset).fast_max(f32x4::splat(-COORD_LIMIT)).fast_min(f32x4::splat(COORD_LIMIT))
}

/// One axis of the level each lane reads: its size in texels, and the
/// derived values the wrap modes need.
#[derive(Clone, Copy)]
pub(crate) struct Axis4 {
    pub size: i32x4,
    pub size_f: f32x4,
    pub last_f: f32x4,
    pub inv_size: f32x4,
}

impl Axis4 {
    /// Every lane `size` texels: splats, no per-lane conversions.
    #[inline(always)]
    fn splat(size: u32) -> Self {
        // Level sizes are at most 2^16: exact as i32 and f32.
        let size_f = size as f32;
        Axis4 {
            size: i32x4::splat(size as i32),
            size_f: f32x4::splat(size_f),
            last_f: f32x4::splat(size_f - 1.0),
            inv_size: f32x4::splat(1.0 / size_f),
        }
    }

    #[inline(always)]
    pub(crate) fn new(sizes: [u32; 4]) -> Self {
        // Level sizes are at most 2^16: exact as i32 and f32.
        let size_f = f32x4::from(sizes.each(|n| n as f32));
        Axis4 {
            size: i32x4::from(sizes.each(|n| n as i32)),
            size_f,
            last_f: size_f - f32x4::ONE,
            inv_size: f32x4::ONE / size_f,
        }
    }
}

/// `i mod n` for `|i| <= 2^24 + 1`, `1 <= n <= 2^17`, through a float
/// reciprocal: the quotient estimate is off by at most one, and one
/// correction each way makes the remainder exact.
#[inline(always)]
fn rem_euclid4(i: Tap4, n: i32x4, inv_n: f32x4) -> i32x4 {
    let quotient = floor4(i.float * inv_n).int;
    let r = i.int - quotient * n;
    let r = r + (n & r.simd_lt(i32x4::ZERO));
    r - (n & r.simd_ge(n))
}

/// `r + 1` for `0 <= r < n`, wrapped back to 0 at `n`.
#[inline(always)]
fn next_mod(r: i32x4, n: i32x4) -> i32x4 {
    let next = r + i32x4::ONE;
    !next.simd_eq(n) & next
}

/// A wrapped tap per lane: the in-range index, and a mask of the lanes that
/// read the border colour instead (spec section 2, Vulkan).
#[derive(Clone, Copy)]
pub(crate) struct Wrapped {
    pub index: i32x4,
    pub outside: i32x4,
}

/// Fold a remainder modulo `2n` into `[0, n)`, mirroring its upper half.
#[inline(always)]
fn fold(t: i32x4, n: i32x4) -> Wrapped {
    let mirrored = (n + n - i32x4::ONE) - t; // 2n - 1 - t
    Wrapped { index: t.simd_ge(n).select(mirrored, t), outside: i32x4::ZERO }
}

/// The clamp modes clamp in the float domain (`minps`/`maxps`; SSE2 has no
/// 32-bit integer min or max): the values are integers below 2^24 and the
/// clamped ones below 2^16, so it is exact.
#[inline(always)]
fn clamp_to_edge(tap: Tap4, axis: &Axis4) -> i32x4 {
    tap.float.fast_max(f32x4::ZERO).fast_min(axis.last_f).fast_trunc_int()
}

/// Tap `tap` wrapped on `axis` by `mode`.
#[inline(always)]
pub(crate) fn wrap4(mode: Wrap, tap: Tap4, axis: &Axis4) -> Wrapped {
    let inside = |index| Wrapped { index, outside: i32x4::ZERO };
    match mode {
        Wrap::Repeat => inside(rem_euclid4(tap, axis.size, axis.inv_size)),
        Wrap::MirroredRepeat => {
            fold(rem_euclid4(tap, axis.size + axis.size, axis.inv_size * f32x4::splat(0.5)), axis.size)
        }
        Wrap::ClampToEdge => inside(clamp_to_edge(tap, axis)),
        Wrap::ClampToBorder => {
            let outside = tap.float.simd_lt(f32x4::ZERO) | tap.float.simd_ge(axis.size_f);
            Wrapped { index: clamp_to_edge(tap, axis), outside: cast(outside) }
        }
        Wrap::MirrorClampToEdge => {
            // mirror(i) = i for i >= 0, -(1 + i) = !i otherwise.
            let mirrored = tap.int ^ (tap.int >> 31_i32);
            inside(mirrored.round_float().fast_min(axis.last_f).fast_trunc_int())
        }
    }
}

/// Taps `tap` and `tap + 1` wrapped on `axis` (a bilinear pair): the
/// periodic modes derive the second from the first's remainder, one
/// division for both (as `Wrap::apply_pair` does).
#[inline(always)]
pub(crate) fn wrap_pair4(mode: Wrap, tap: Tap4, axis: &Axis4) -> [Wrapped; 2] {
    let inside = |index| Wrapped { index, outside: i32x4::ZERO };
    match mode {
        Wrap::Repeat => {
            let first = rem_euclid4(tap, axis.size, axis.inv_size);
            [inside(first), inside(next_mod(first, axis.size))]
        }
        Wrap::MirroredRepeat => {
            let period = axis.size + axis.size;
            let first = rem_euclid4(tap, period, axis.inv_size * f32x4::splat(0.5));
            [fold(first, axis.size), fold(next_mod(first, period), axis.size)]
        }
        _ => [wrap4(mode, tap, axis), wrap4(mode, tap.next(), axis)],
    }
}

/// The parameters of the level each lane reads.
#[derive(Clone, Copy)]
pub(crate) struct LevelLanes {
    pub columns: Axis4,
    pub rows: Axis4,
    pub pitch: i32x4,
    pub offset: [usize; 4],
    /// The lanes whose level is stored row-major in a tiled chain (all bits set).
    pub row_major: i32x4,
    /// Whether any lane's level is.
    pub any_row_major: bool,
    /// Every lane reads the same level.
    pub shared: bool,
}

impl LevelLanes {
    /// Lane `k` reads `levels[k]`.
    #[inline(always)]
    pub(crate) fn new(levels: [&Level; 4], shared: bool) -> Self {
        LevelLanes {
            columns: Axis4::new(levels.each(|l| l.width)),
            rows: Axis4::new(levels.each(|l| l.height)),
            // Pitches are at most 2^16: exact as i32.
            pitch: i32x4::from(levels.each(|l| l.pitch as i32)),
            offset: levels.each(|l| l.offset),
            row_major: i32x4::from(levels.each(|l| -i32::from(l.row_major))),
            any_row_major: levels.iter().any(|l| l.row_major),
            shared,
        }
    }

    /// Every lane reads level `index` of `geometry` (clamped to the last).
    #[inline(always)]
    pub(crate) fn splat(geometry: &Geometry, index: usize) -> Self {
        let level = geometry.level_clamped(index);
        LevelLanes {
            columns: Axis4::splat(level.width),
            rows: Axis4::splat(level.height),
            pitch: i32x4::splat(level.pitch as i32),
            offset: [level.offset; 4],
            row_major: i32x4::splat(-i32::from(level.row_major)),
            any_row_major: level.row_major,
            shared: true,
        }
    }

    /// Lane `k` reads level `indices[k]` of `geometry` (each clamped).
    #[inline(always)]
    pub(crate) fn gather(geometry: &Geometry, indices: [usize; 4]) -> Self {
        if indices[1..].iter().all(|&i| i == indices[0]) {
            return Self::splat(geometry, indices[0]);
        }
        Self::new(indices.each(|i| geometry.level_clamped(i)), false)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// The float-reciprocal remainder equals `rem_euclid` everywhere the
    /// filters use it, including where the quotient estimate is off by one
    /// (large |i|, just below and above multiples of n).
    #[test]
    fn rem_euclid4_is_exact() {
        let sizes = [1, 2, 3, 5, 7, 12, 13, 255, 1000, 4097, 65_535, 65_536, 131_072];
        let limit = (1i64 << 24) + 9;
        for n in sizes {
            let mut checked = 0;
            let mut centres: [i64; 8] =
                [0, limit, -limit, limit / 2, -limit / 2, (limit / n) * n, -(limit / n) * n, 12_345_679];
            centres.sort();
            for centre in centres {
                for delta in -300i64..=300 {
                    let i = (centre + delta).clamp(-limit - 1, limit + 1) as i32;
                    let lanes = i32x4::from([i, i.saturating_add(1), i.saturating_sub(n as i32), -i]);
                    let inv = f32x4::splat(1.0 / n as f32);
                    let tap = Tap4 { int: lanes, float: lanes.round_float() };
                    let got = rem_euclid4(tap, i32x4::splat(n as i32), inv).to_array();
                    let want = lanes.to_array().map(|x| x.rem_euclid(n as i32));
                    assert_eq!(got, want, "n = {n}, lanes {:?}", lanes.to_array());
                    checked += 1;
                }
            }
            assert!(checked > 0);
        }
    }

    #[test]
    fn floor4_matches_floor() {
        for x in [
            -16_777_216.0f32,
            -2.5,
            -1.0,
            -0.5,
            -1e-30,
            0.0,
            1e-30,
            0.5,
            0.999_999_9,
            1.0,
            2.5,
            8_388_607.5,
            16_777_216.0,
        ] {
            let got = floor4(f32x4::splat(x));
            assert_eq!(got.int.to_array()[0], libm::floorf(x) as i32, "{x}");
            assert_eq!(got.float.to_array()[0], libm::floorf(x), "{x}");
            assert_eq!(floor_to_int1(x), libm::floorf(x) as i32, "{x}");
        }
    }
}

//! Lane-wise building blocks of the SIMD data path: floor, texel space, wrap
//! modes and per-lane level parameters. Each one computes, per lane, exactly
//! what its scalar counterpart in `wrap.rs` / `reference` computes (the same
//! IEEE operations in the same order), so coordinates and tap indices are
//! bit-identical to the reference; only blending may round differently.

use crate::layout::{Geometry, Level};
use crate::wrap::{COORD_LIMIT, Wrap};
use bytemuck::cast;
use wide::{f32x4, i32x4};

/// `floor(x)` as integers, for finite `|x| <= 2^24` (what `texel_space4`
/// gives): truncate, then step down where truncation went up. Cheaper than
/// `f32x4::floor` without SSE4.1 and exact in this range.
#[inline(always)]
pub(crate) fn floor_to_int(x: f32x4) -> i32x4 {
    let truncated = x.fast_trunc_int();
    let went_up: i32x4 = cast(truncated.round_float().simd_gt(x));
    truncated + went_up // the mask is -1 where truncation rounded up
}

/// `floor(x)` for one finite `|x| <= 2^24`, the scalar twin of [`floor_to_int`].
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
    (u * size - offset).max(f32x4::splat(-COORD_LIMIT)).min(f32x4::splat(COORD_LIMIT))
}

/// `i mod n` for `|i| <= 2^24 + 1`, `1 <= n <= 2^17`, through a float
/// reciprocal: the quotient estimate is off by at most one, and one
/// correction each way makes the remainder exact.
#[inline(always)]
fn rem_euclid4(i: i32x4, n: i32x4, inv_n: f32x4) -> i32x4 {
    let quotient = floor_to_int(i.round_float() * inv_n);
    let r = i - quotient * n;
    let r = r + (n & r.simd_lt(i32x4::ZERO));
    r - (n & r.simd_ge(n))
}

/// The wrapped index of tap `i` on axes of `n` texels, and a mask of the
/// lanes that read the border colour instead (SPEC section 2, Vulkan).
#[inline(always)]
pub(crate) fn wrap4(mode: Wrap, i: i32x4, n: i32x4, inv_n: f32x4) -> (i32x4, i32x4) {
    let last = n - i32x4::ONE;
    match mode {
        Wrap::Repeat => (rem_euclid4(i, n, inv_n), i32x4::ZERO),
        Wrap::MirroredRepeat => {
            let t = rem_euclid4(i, n + n, inv_n * f32x4::splat(0.5));
            let mirrored = (n + last) - t; // 2n - 1 - t
            (t.simd_ge(n).select(mirrored, t), i32x4::ZERO)
        }
        Wrap::ClampToEdge => (i.max(i32x4::ZERO).min(last), i32x4::ZERO),
        Wrap::ClampToBorder => {
            let outside = i.simd_lt(i32x4::ZERO) | i.simd_ge(n);
            (i.max(i32x4::ZERO).min(last), outside)
        }
        Wrap::MirrorClampToEdge => {
            // mirror(i) = i for i >= 0, -(1 + i) = !i otherwise.
            let mirrored: i32x4 = i ^ (i >> 31_i32);
            (mirrored.min(last), i32x4::ZERO)
        }
    }
}

/// The parameters of the level each lane reads.
#[derive(Clone, Copy)]
pub(crate) struct LevelLanes {
    pub width: i32x4,
    pub height: i32x4,
    pub width_f: f32x4,
    pub height_f: f32x4,
    pub inv_width: f32x4,
    pub inv_height: f32x4,
    pub pitch: i32x4,
    pub offset: [usize; 4],
}

impl LevelLanes {
    /// Lane `k` reads `levels[k]`.
    #[inline(always)]
    pub(crate) fn new(levels: [&Level; 4]) -> Self {
        // Level sizes are at most 2^16 and pitches at most 2^16: exact as i32/f32.
        let width = levels.map(|l| l.width as i32);
        let height = levels.map(|l| l.height as i32);
        let width_f = levels.map(|l| l.width as f32);
        let height_f = levels.map(|l| l.height as f32);
        LevelLanes {
            width: i32x4::from(width),
            height: i32x4::from(height),
            width_f: f32x4::from(width_f),
            height_f: f32x4::from(height_f),
            inv_width: f32x4::ONE / f32x4::from(width_f),
            inv_height: f32x4::ONE / f32x4::from(height_f),
            pitch: i32x4::from(levels.map(|l| l.pitch as i32)),
            offset: levels.map(|l| l.offset),
        }
    }

    /// Every lane reads level `index` of `geometry` (clamped to the last).
    #[inline(always)]
    pub(crate) fn splat(geometry: &Geometry, index: usize) -> Self {
        let level = geometry.level_clamped(index);
        Self::new([level; 4])
    }

    /// Lane `k` reads level `indices[k]` of `geometry` (each clamped).
    #[inline(always)]
    pub(crate) fn gather(geometry: &Geometry, indices: [usize; 4]) -> Self {
        if indices[1..].iter().all(|&i| i == indices[0]) {
            return Self::splat(geometry, indices[0]);
        }
        Self::new(indices.map(|i| geometry.level_clamped(i)))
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
        let limit = 1i64 << 24;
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
                    let got = rem_euclid4(lanes, i32x4::splat(n as i32), inv).to_array();
                    let want = lanes.to_array().map(|x| x.rem_euclid(n as i32));
                    assert_eq!(got, want, "n = {n}, lanes {:?}", lanes.to_array());
                    checked += 1;
                }
            }
            assert!(checked > 0);
        }
    }

    #[test]
    fn floor_to_int_matches_floor() {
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
            let got = floor_to_int(f32x4::splat(x)).to_array()[0];
            assert_eq!(got, libm::floorf(x) as i32, "{x}");
            assert_eq!(floor_to_int1(x), libm::floorf(x) as i32, "{x}");
        }
    }
}

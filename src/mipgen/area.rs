//! Exact area (box) weights of one downsampling step, per axis (spec section 4).
//!
//! A destination texel `i` of a level `dst = max(1, src / 2)` texels long covers
//! the source interval `[i * src / dst, (i + 1) * src / dst)`. For an even `src`
//! that is texels `2i` and `2i + 1`, weight 1 each. For an odd `src = 2m + 1` it
//! is `2i`, `2i + 1` and `2i + 2` with weights `m - i`, `m` and `i + 1` (over
//! `2m + 1`): the partly covered end texels get their covered fraction, so no
//! source texel is dropped and every level keeps the mean of the one above.
//! Weights are small integers so 8-bit formats can round exactly once.

/// The taps of one destination texel along one axis: up to three source texels
/// starting at `first`, with integer weights summing to `total`.
///
/// ```
/// use mipfilter::__testing::area::AxisWeights;
/// // A 5-texel row shrinks to 2: texel 0 covers source [0, 2.5).
/// let w = AxisWeights::new(5, 2, 0);
/// assert_eq!((w.first, w.weights, w.len, w.total), (0, [2, 2, 1], 3, 5));
/// ```
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct AxisWeights {
    /// Index of the first source texel.
    pub first: u32,
    /// Weight of source texels `first`, `first + 1`, `first + 2` (unused ones 0).
    pub weights: [u32; 3],
    /// How many of the three taps are used (1, 2 or 3).
    pub len: usize,
    /// Sum of the weights: the divisor of the average.
    pub total: u32,
}

impl AxisWeights {
    /// The taps of destination texel `i` when `src_len` texels shrink to
    /// `dst_len = max(1, src_len / 2)`. `i` is taken modulo nothing: callers
    /// pass `i < dst_len`.
    ///
    /// ```
    /// let w = mipfilter::__testing::area::AxisWeights::new(4, 2, 1);
    /// assert_eq!((w.first, w.weights, w.total), (2, [1, 1, 0], 2));
    /// ```
    #[inline]
    #[must_use]
    pub const fn new(src_len: u32, dst_len: u32, i: u32) -> Self {
        if src_len <= 1 {
            // A 1-texel axis stays 1 texel: the texel itself.
            AxisWeights { first: 0, weights: [1, 0, 0], len: 1, total: 1 }
        } else if src_len.is_multiple_of(2) {
            AxisWeights { first: 2 * i, weights: [1, 1, 0], len: 2, total: 2 }
        } else {
            // src_len = 2m + 1 with m = dst_len.
            let m = dst_len;
            AxisWeights { first: 2 * i, weights: [m - i, m, i + 1], len: 3, total: 2 * m + 1 }
        }
    }
}

/// `numerator / denominator` rounded to nearest, ties to even (spec section 4:
/// the one rounding rule that does not drift). A zero `denominator` gives 0
/// (no panic: it is only reachable with hand-made weights).
///
/// ```
/// use mipfilter::__testing::area::div_round_ties_even;
/// assert_eq!(div_round_ties_even(10, 4), 2); // 2.5 -> 2
/// assert_eq!(div_round_ties_even(14, 4), 4); // 3.5 -> 4
/// assert_eq!(div_round_ties_even(11, 4), 3); // 2.75 -> 3
/// ```
#[inline]
#[must_use]
pub const fn div_round_ties_even(numerator: u64, denominator: u64) -> u64 {
    if denominator == 0 {
        return 0;
    }
    let q = numerator / denominator;
    let r = numerator % denominator;
    // r < denominator, so 2r cannot overflow unless denominator > 2^63; then
    // compare without doubling.
    let above_half = r > denominator - r;
    let at_half = r == denominator - r;
    if above_half || (at_half && q % 2 == 1) { q + 1 } else { q }
}

/// The 3x3 neighbourhood of source texels one destination texel is averaged
/// from, `taps[row][column]`; only the first `wy.len` rows and `wx.len` columns
/// are meaningful.
pub type AreaTaps<T> = [[T; 3]; 3];

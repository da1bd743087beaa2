//! Wrap (address) modes on integer tap indices (spec section 2, Vulkan's
//! definitions), and the clamp that keeps texel coordinates integral-safe.

/// How an integer texel index outside `[0, size)` is brought back, per axis.
///
/// ```
/// use mipfilter::Wrap;
/// assert_eq!(Wrap::Repeat.apply(-1, 4), Some(3));
/// assert_eq!(Wrap::MirroredRepeat.apply(4, 4), Some(3));
/// assert_eq!(Wrap::ClampToEdge.apply(9, 4), Some(3));
/// assert_eq!(Wrap::ClampToBorder.apply(4, 4), None); // the border colour
/// assert_eq!(Wrap::MirrorClampToEdge.apply(-9, 4), Some(3));
/// ```
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq, Hash)]
pub enum Wrap {
    /// The texture tiles: index modulo size.
    #[default]
    Repeat,
    /// The texture tiles, every other copy mirrored.
    MirroredRepeat,
    /// Indices outside clamp to the edge texel.
    ClampToEdge,
    /// Indices outside read the sampler's border colour.
    ClampToBorder,
    /// Mirrored once around 0, then clamped to the edge.
    MirrorClampToEdge,
}

/// Texel-space coordinates are clamped to `±COORD_LIMIT` (2^24) before the
/// integer part is taken. Beyond it an `f32` has no fractional bits left, so
/// filtering there is already point sampling; the clamp keeps every tap index
/// (and index + 1) exact in an `i32`. NaN is mapped to 0 before this.
pub const COORD_LIMIT: f32 = 16_777_216.0;

/// Vulkan's `mirror(a)`: `a` for `a >= 0`, else `-(1 + a)`.
#[inline(always)]
fn mirror(i: i32) -> i32 {
    if i >= 0 { i } else { -(1 + i) }
}

impl Wrap {
    /// The in-range index for tap `i` on an axis of `size` texels, or `None`
    /// where the border colour is read. `size` is at least 1; `|i|` is at most
    /// `2^24 + 1` in the filters (any `i32` is accepted: no overflow).
    ///
    /// ```
    /// assert_eq!(mipfilter::Wrap::Repeat.apply(-5, 4), Some(3));
    /// ```
    #[inline]
    #[must_use]
    pub fn apply(self, i: i32, size: u32) -> Option<u32> {
        // size <= MAX_DIMENSION (2^16) in every texture, so it fits an i32;
        // the clamp keeps a hand-made zero from dividing by zero.
        let n = size.clamp(1, crate::MAX_DIMENSION) as i32;
        let index = match self {
            Wrap::Repeat => i.rem_euclid(n),
            Wrap::MirroredRepeat => {
                let t = i.rem_euclid(2 * n);
                if t >= n { 2 * n - 1 - t } else { t }
            }
            Wrap::ClampToEdge => i.clamp(0, n - 1),
            Wrap::ClampToBorder => {
                if i < 0 || i >= n {
                    return None;
                }
                i
            }
            Wrap::MirrorClampToEdge => mirror(i).clamp(0, n - 1),
        };
        // 0 <= index < n, so the cast is exact.
        Some(index as u32)
    }
}

/// `u` in normalised coordinates to texel space on an axis of `size` texels,
/// `u * size - offset` (offset 0.5 for linear filtering, 0 for nearest), with
/// NaN read as 0 and the result clamped to `±COORD_LIMIT`.
///
/// ```
/// use mipfilter::__testing::wrap::texel_space;
/// assert_eq!(texel_space(0.5, 4, 0.5), 1.5);
/// assert_eq!(texel_space(f32::NAN, 4, 0.5), -0.5);
/// assert_eq!(texel_space(f32::INFINITY, 4, 0.5), mipfilter::__testing::wrap::COORD_LIMIT);
/// ```
#[inline]
#[must_use]
pub fn texel_space(u: f32, size: u32, offset: f32) -> f32 {
    let u = if u.is_nan() { 0.0 } else { u };
    (u * size as f32 - offset).clamp(-COORD_LIMIT, COORD_LIMIT)
}

impl Wrap {
    /// The wrapped indices of the neighbouring taps `i` and `i + 1` (a bilinear
    /// pair), with one division instead of two; the same values as
    /// [`Wrap::apply`] on each (a property test holds them together).
    #[inline]
    #[must_use]
    pub(crate) fn apply_pair(self, i: i32, size: u32) -> (Option<u32>, Option<u32>) {
        let n = size.clamp(1, crate::MAX_DIMENSION) as i32;
        match self {
            Wrap::Repeat => {
                let first = i.rem_euclid(n);
                let second = if first + 1 == n { 0 } else { first + 1 };
                // Both are in [0, n): the casts are exact.
                (Some(first as u32), Some(second as u32))
            }
            Wrap::MirroredRepeat => {
                let t = i.rem_euclid(2 * n);
                let t1 = if t + 1 == 2 * n { 0 } else { t + 1 };
                let fold = |t: i32| (if t >= n { 2 * n - 1 - t } else { t }) as u32;
                (Some(fold(t)), Some(fold(t1)))
            }
            _ => (self.apply(i, size), self.apply(i.saturating_add(1), size)),
        }
    }
}

#[cfg(test)]
mod tests {
    use super::Wrap;

    /// `apply_pair` is a faster spelling of two `apply` calls: check every
    /// mode on every small size over indices far beyond both edges, and at the
    /// extremes of the clamped coordinate range.
    #[test]
    fn apply_pair_equals_apply_twice() {
        let modes =
            [Wrap::Repeat, Wrap::MirroredRepeat, Wrap::ClampToEdge, Wrap::ClampToBorder, Wrap::MirrorClampToEdge];
        for mode in modes {
            for size in [1u32, 2, 3, 4, 5, 7, 8, 13, 64, 65_536] {
                let far = 1 << 24;
                let indices = (-200..200).chain([-far - 1, -far, far - 1, far, far + 1]);
                for i in indices {
                    assert_eq!(
                        mode.apply_pair(i, size),
                        (mode.apply(i, size), mode.apply(i + 1, size)),
                        "{mode:?} {size} {i}"
                    );
                }
            }
        }
    }
}

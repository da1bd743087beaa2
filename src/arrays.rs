//! The crate's small fixed arrays (two to four lanes, channels, taps or
//! planes) mapped and built element by element, written out.
//!
//! `[T; N]::map` and `core::array::from_fn` are correct and, optimised,
//! as fast; but each call instantiates their general machinery (a drain
//! guard, a `Try` wrapper, a loop) for its closure, and the kernels are
//! generic over format and layout: that machinery was a sixth of the test
//! suite's LLVM input (most of it for closures in the kernels), slowing
//! every build that instantiates the kernels and every unoptimised one.
//! Written out as `[f(a), f(b), f(c), f(d)]` they are only the calls.

/// `map` for the crate's arrays of two, three and four elements:
/// `[1, 2, 3, 4].each(|x| x * 10)` is `[10, 20, 30, 40]`.
pub(crate) trait Each<T> {
    /// The same array shape holding `U`.
    type Out<U>;
    /// Each element through `f`, first to last.
    fn each<U>(self, f: impl FnMut(T) -> U) -> Self::Out<U>;
}

impl<T> Each<T> for [T; 2] {
    type Out<U> = [U; 2];
    #[inline(always)]
    fn each<U>(self, mut f: impl FnMut(T) -> U) -> [U; 2] {
        let [a, b] = self;
        [f(a), f(b)]
    }
}

impl<T> Each<T> for [T; 3] {
    type Out<U> = [U; 3];
    #[inline(always)]
    fn each<U>(self, mut f: impl FnMut(T) -> U) -> [U; 3] {
        let [a, b, c] = self;
        [f(a), f(b), f(c)]
    }
}

impl<T> Each<T> for [T; 4] {
    type Out<U> = [U; 4];
    #[inline(always)]
    fn each<U>(self, mut f: impl FnMut(T) -> U) -> [U; 4] {
        let [a, b, c, d] = self;
        [f(a), f(b), f(c), f(d)]
    }
}

/// `core::array::from_fn` for three elements: `[f(0), f(1), f(2)]`.
#[inline(always)]
pub(crate) fn build3<U>(mut f: impl FnMut(usize) -> U) -> [U; 3] {
    [f(0), f(1), f(2)]
}

/// `core::array::from_fn` for four elements: `[f(0), f(1), f(2), f(3)]`.
#[inline(always)]
pub(crate) fn build4<U>(mut f: impl FnMut(usize) -> U) -> [U; 4] {
    [f(0), f(1), f(2), f(3)]
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn each_maps_in_order_and_build_counts_up() {
        let mut seen = [0usize; 4];
        let mut at = 0;
        let out = [5, 6, 7, 8].each(|x| {
            seen[at] = x;
            at += 1;
            x * 10
        });
        assert_eq!((out, seen), ([50, 60, 70, 80], [5, 6, 7, 8]));
        assert_eq!([1u8, 2, 3].each(u32::from), [1, 2, 3]);
        assert_eq!([1.5f32, -2.0].each(|x| x * 2.0), [3.0, -4.0]);
        assert_eq!(build4(|k| k * k), [0, 1, 4, 9]);
        assert_eq!(build3(|k| k + 1), [1, 2, 3]);
    }
}

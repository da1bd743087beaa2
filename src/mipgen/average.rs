//! Level averaging: the exact area average of spec section 4 in each
//! format's own precision (integers rounded once, ties to even, for 8-bit
//! channels; a fixed order of `f32` operations otherwise), and the alpha
//! modes. The formats in `format/` call these from `Texel::area_average`;
//! nothing here knows the `Texel` trait (data flows from here to there).

use crate::mipgen::area::{AreaTaps, AxisWeights, div_round_ties_even};

/// How colour and alpha are averaged when mip levels are generated.
///
/// ```
/// use mipfilter::{AlphaMode, BuildOptions};
/// let options = BuildOptions::default().with_alpha(AlphaMode::Straight);
/// assert_ne!(options, BuildOptions::default());
/// ```
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq, Hash)]
pub enum AlphaMode {
    /// Colour is premultiplied by alpha (or there is no alpha): every channel is
    /// averaged on its own. The default.
    #[default]
    Premultiplied,
    /// Straight (unassociated) alpha: colour is averaged weighted by alpha, so
    /// fully transparent texels lend no colour; alpha itself is averaged plainly.
    /// Where all covered texels are transparent, colour is the plain average.
    Straight,
}

/// Weighted sum of one channel in a fixed order: each row left to right, then
/// the rows top to bottom, then one division. The SIMD generation repeats this
/// order, which is what makes it bit-identical.
#[inline]
pub(crate) fn weighted_mean_f32(value: impl Fn(usize, usize) -> f32, wx: &AxisWeights, wy: &AxisWeights) -> f32 {
    // Each sum starts from its first term (not from 0.0, which would turn a
    // -0.0 into +0.0), so a 2x2 box is exactly ((a + b) + (c + d)) / 4.
    // `len` is at most 3 for weights the crate makes; `min` keeps hand-made
    // ones in the arrays' bounds.
    let row = |j: usize| {
        let mut sum = wx.weights[0] as f32 * value(j, 0);
        for i in 1..wx.len.min(3) {
            sum += wx.weights[i] as f32 * value(j, i);
        }
        sum
    };
    let mut total = wy.weights[0] as f32 * row(0);
    for j in 1..wy.len.min(3) {
        total += wy.weights[j] as f32 * row(j);
    }
    total / (wx.total as f32 * wy.total as f32)
}

/// Weighted sum of one integer channel, exact.
#[inline]
pub(crate) fn weighted_sum_u64(value: impl Fn(usize, usize) -> u64, wx: &AxisWeights, wy: &AxisWeights) -> u64 {
    let mut total = 0u64;
    for (j, &weight_y) in wy.weights.iter().enumerate().take(wy.len) {
        for (i, &weight_x) in wx.weights.iter().enumerate().take(wx.len) {
            // Crate-made weights keep this far below 2^64; wrapping keeps
            // hand-made ones from panicking in debug builds.
            total = total.wrapping_add(u64::from(weight_x).wrapping_mul(u64::from(weight_y)).wrapping_mul(value(j, i)));
        }
    }
    total
}

/// Average linear RGBA taps, honouring the alpha mode (alpha in lane 3).
pub(crate) fn average_linear(
    taps: &AreaTaps<[f32; 4]>,
    wx: &AxisWeights,
    wy: &AxisWeights,
    alpha: AlphaMode,
) -> [f32; 4] {
    let plain = |c: usize| weighted_mean_f32(|j, i| taps[j][i][c], wx, wy);
    let alpha_mean = plain(3);
    match alpha {
        AlphaMode::Premultiplied => [plain(0), plain(1), plain(2), alpha_mean],
        AlphaMode::Straight => {
            if alpha_mean > 0.0 {
                let weighted = |c: usize| weighted_mean_f32(|j, i| taps[j][i][c] * taps[j][i][3], wx, wy) / alpha_mean;
                [weighted(0), weighted(1), weighted(2), alpha_mean]
            } else {
                [plain(0), plain(1), plain(2), alpha_mean]
            }
        }
    }
}

/// Exact area average of integer RGBA codes (unorm channels of any width up
/// to 16 bits, alpha code in lane 3), rounded once (ties to even). With
/// straight alpha, colour is weighted by the alpha code.
pub(crate) fn area_average_codes(
    taps: &AreaTaps<[u32; 4]>,
    wx: &AxisWeights,
    wy: &AxisWeights,
    alpha: AlphaMode,
) -> [u32; 4] {
    let denominator = u64::from(wx.total) * u64::from(wy.total);
    let sum = |c: usize| weighted_sum_u64(|j, i| u64::from(taps[j][i][c]), wx, wy);
    let alpha_sum = sum(3);
    // A mean of codes is at most the largest code: it fits the channel.
    let round = |s: u64, d: u64| div_round_ties_even(s, d) as u32;
    let colour = |c: usize| match alpha {
        AlphaMode::Straight if alpha_sum > 0 => {
            let weighted = weighted_sum_u64(|j, i| u64::from(taps[j][i][c]) * u64::from(taps[j][i][3]), wx, wy);
            round(weighted, alpha_sum)
        }
        _ => round(sum(c), denominator),
    };
    [colour(0), colour(1), colour(2), round(alpha_sum, denominator)]
}

/// The weights of the used taps of a 3D area average, `(z, y, x, weight)`.
fn volume_taps<'w>(
    wx: &'w AxisWeights,
    wy: &'w AxisWeights,
    wz: &'w AxisWeights,
) -> impl Iterator<Item = (usize, usize, usize, u128)> + 'w {
    // `len` is at most 3 for weights the crate makes; `min` keeps hand-made
    // ones in the arrays' bounds.
    (0..wz.len.min(3)).flat_map(move |z| {
        (0..wy.len.min(3)).flat_map(move |y| {
            (0..wx.len.min(3)).map(move |x| {
                let weight = u128::from(wx.weights[x]) * u128::from(wy.weights[y]) * u128::from(wz.weights[z]);
                (z, y, x, weight)
            })
        })
    })
}

/// `numerator / denominator` rounded to nearest, ties to even, in `u128`
/// (3D sums outgrow `u64`); a zero `denominator` gives 0.
fn div_round_ties_even_u128(numerator: u128, denominator: u128) -> u128 {
    if denominator == 0 {
        return 0;
    }
    let (q, r) = (numerator / denominator, numerator % denominator);
    let twice = r * 2; // r < denominator < 2^100 here: no overflow
    if twice > denominator || (twice == denominator && q % 2 == 1) { q + 1 } else { q }
}

/// The exact 3D area average of integer RGBA codes (spec section 16), as
/// [`area_average_codes`] does in 2D: rounded once, ties to even, colour
/// weighted by the alpha code under straight alpha.
pub(crate) fn volume_average_codes(
    planes: &[AreaTaps<[u32; 4]>; 3],
    wx: &AxisWeights,
    wy: &AxisWeights,
    wz: &AxisWeights,
    alpha: AlphaMode,
) -> [u32; 4] {
    let denominator = u128::from(wx.total) * u128::from(wy.total) * u128::from(wz.total);
    let sum = |value: &dyn Fn([u32; 4]) -> u128| {
        volume_taps(wx, wy, wz).map(|(z, y, x, w)| w * value(planes[z][y][x])).sum::<u128>()
    };
    let alpha_sum = sum(&|t| u128::from(t[3]));
    // A mean of codes is at most the largest code: it fits the channel.
    let colour = |c: usize| match alpha {
        AlphaMode::Straight if alpha_sum > 0 => {
            div_round_ties_even_u128(sum(&|t| u128::from(t[c]) * u128::from(t[3])), alpha_sum) as u32
        }
        _ => div_round_ties_even_u128(sum(&|t| u128::from(t[c])), denominator) as u32,
    };
    [colour(0), colour(1), colour(2), div_round_ties_even_u128(alpha_sum, denominator) as u32]
}

/// The 3D area average of linear RGBA taps in `f32`, in a fixed order (z,
/// then y, then x, one division), honouring the alpha mode.
pub(crate) fn volume_average_linear(
    planes: &[AreaTaps<[f32; 4]>; 3],
    wx: &AxisWeights,
    wy: &AxisWeights,
    wz: &AxisWeights,
    alpha: AlphaMode,
) -> [f32; 4] {
    let total = wx.total as f32 * wy.total as f32 * wz.total as f32;
    let mean = |value: &dyn Fn([f32; 4]) -> f32| {
        let mut taps = volume_taps(wx, wy, wz);
        // Start from the first term, so a -0.0 stays -0.0 (as in 2D).
        let first = taps.next().map_or(0.0, |(z, y, x, w)| w as f32 * value(planes[z][y][x]));
        taps.fold(first, |sum, (z, y, x, w)| sum + w as f32 * value(planes[z][y][x])) / total
    };
    let alpha_mean = mean(&|t| t[3]);
    match alpha {
        AlphaMode::Straight if alpha_mean > 0.0 => {
            let weighted = |c: usize| mean(&|t| t[c] * t[3]) / alpha_mean;
            [weighted(0), weighted(1), weighted(2), alpha_mean]
        }
        _ => [mean(&|t| t[0]), mean(&|t| t[1]), mean(&|t| t[2]), alpha_mean],
    }
}

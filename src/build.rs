//! Mip generation: each level from the one above with the exact area filter
//! (SPEC section 4), written straight into the layout.

use crate::area::AxisWeights;
use crate::layout::{Layout, Level};
use crate::texel::{AlphaMode, AreaTaps, Texel};

/// Options for generating mip levels.
///
/// ```
/// use mipfilter::{AlphaMode, BuildOptions};
/// assert_eq!(BuildOptions::default().alpha, AlphaMode::Premultiplied);
/// ```
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq, Hash)]
pub struct BuildOptions {
    /// How alpha takes part in averaging.
    pub alpha: AlphaMode,
}

/// Generate `dst` from `src`, both in layout `L`. `src` texels are read from
/// `src_texels`, `dst` texels written into `dst_texels` (whose index 0 is the
/// buffer index `dst_base`). This is the scalar generation: plain, and the
/// definition the fast generation is held to bit for bit.
pub(crate) fn generate_level_scalar<T: Texel, L: Layout>(
    src_texels: &[T],
    src: &Level,
    dst_texels: &mut [T],
    dst: &Level,
    dst_base: usize,
    options: BuildOptions,
) {
    for y in 0..dst.height {
        let wy = AxisWeights::new(src.height, dst.height, y);
        for x in 0..dst.width {
            let wx = AxisWeights::new(src.width, dst.width, x);
            let taps = gather_taps::<T, L>(src_texels, src, &wx, &wy);
            let value = T::area_average(&taps, &wx, &wy, options.alpha);
            if let Some(slot) = dst_texels.get_mut(L::texel_index(dst, x, y) - dst_base) {
                *slot = value;
            }
        }
    }
}

/// The (up to) 3x3 source texels of one destination texel; unused taps repeat
/// a used one, so every entry is a real texel.
fn gather_taps<T: Texel, L: Layout>(texels: &[T], src: &Level, wx: &AxisWeights, wy: &AxisWeights) -> AreaTaps<T> {
    let fallback = T::zeroed();
    let mut taps = [[fallback; 3]; 3];
    for (j, row) in taps.iter_mut().enumerate() {
        // Clamped to the level so an unused tap reads a real texel.
        let y = (wy.first + j.min(wy.len - 1) as u32).min(src.height - 1);
        for (i, tap) in row.iter_mut().enumerate() {
            let x = (wx.first + i.min(wx.len - 1) as u32).min(src.width - 1);
            *tap = texels.get(L::texel_index(src, x, y)).copied().unwrap_or(fallback);
        }
    }
    taps
}

/// Generate every level after the first, in place: level `k` from level `k - 1`.
pub(crate) fn generate_chain<T: Texel, L: Layout>(storage: &mut [T], levels: &[Level], options: BuildOptions) {
    for pair in levels.windows(2) {
        let (src, dst) = (&pair[0], &pair[1]);
        // Levels are stored in order, so everything before `dst.offset` (which
        // includes all of `src`) is read-only while `dst` is written.
        let split = dst.offset.min(storage.len());
        let (before, after) = storage.split_at_mut(split);
        generate_level_scalar::<T, L>(before, src, after, dst, dst.offset, options);
    }
}

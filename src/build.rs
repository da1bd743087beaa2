//! Mip generation: each level from the one above with the exact area filter
//! (spec section 4), written straight into the layout.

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

/// Generate every level after the first, in place: level `k` from level `k - 1`,
/// the 2x2 box through the fast paths wherever both dimensions are even.
pub(crate) fn generate_chain<T: Texel, L: Layout>(storage: &mut [T], levels: &[Level], options: BuildOptions) {
    for_each_level_pair(storage, levels, |before, src, after, dst| {
        let even = src.width >= 2 && src.height >= 2 && src.width.is_multiple_of(2) && src.height.is_multiple_of(2);
        if even && L::MORTON_TILES {
            generate_level_morton::<T, L>(before, src, after, dst, options);
        } else if even {
            generate_level_2x2::<T, L>(before, src, after, dst, dst.offset, options);
        } else {
            generate_level_scalar::<T, L>(before, src, after, dst, dst.offset, options);
        }
    });
}

/// The whole chain with the scalar generation only (the definition the fast
/// paths are held to).
pub(crate) fn generate_chain_scalar<T: Texel, L: Layout>(storage: &mut [T], levels: &[Level], options: BuildOptions) {
    for_each_level_pair(storage, levels, |before, src, after, dst| {
        generate_level_scalar::<T, L>(before, src, after, dst, dst.offset, options);
    });
}

/// Call `generate(before, src, after, dst)` for each level and the next, where
/// `before` is the storage up to `dst` (read-only, holding `src`) and `after`
/// the storage from `dst` on: levels are stored in order, so the split lets
/// one level be written while the one above is read.
fn for_each_level_pair<T>(
    storage: &mut [T],
    levels: &[Level],
    mut generate: impl FnMut(&[T], &Level, &mut [T], &Level),
) {
    for pair in levels.windows(2) {
        let (src, dst) = (&pair[0], &pair[1]);
        let split = dst.offset.min(storage.len());
        let (before, after) = storage.split_at_mut(split);
        generate(before, src, after, dst);
    }
}

/// The 2x2 box for Morton tiles, straight through memory: the footprints of
/// one quadrant of a destination tile are the consecutive groups of four
/// texels of one source tile, in the same order. Padding texels of partial
/// tiles are averaged too (harmlessly: they are never sampled).
fn generate_level_morton<T: Texel, L: Layout>(
    src_texels: &[T],
    src: &Level,
    dst_texels: &mut [T],
    dst: &Level,
    options: BuildOptions,
) {
    let tile_log2 = L::TILE_LOG2;
    let tile_len = 1usize << (2 * tile_log2);
    let quadrant_len = tile_len / 4;
    let tile = 1u32 << tile_log2;
    let (src_tiles_x, src_tiles_y) = (src.pitch as usize, src.height.div_ceil(tile) as usize);
    let (dst_tiles_x, dst_tiles_y) = (dst.pitch as usize, dst.height.div_ceil(tile) as usize);
    for ty in 0..dst_tiles_y {
        for tx in 0..dst_tiles_x {
            let dst_tile = (ty * dst_tiles_x + tx) * tile_len;
            // Quadrants 0 and 1 (2 and 3) of a destination tile are adjacent,
            // and so are their source tiles: one call covers both.
            for half in 0..2 {
                let (sx, sy) = (2 * tx, 2 * ty + half);
                if sy >= src_tiles_y {
                    continue; // beyond the source: all padding
                }
                let tiles = if sx + 1 < src_tiles_x { 2 } else { 1 };
                let src_start = src.offset + (sy * src_tiles_x + sx) * tile_len;
                let dst_start = dst_tile + 2 * half * quadrant_len;
                let source = src_texels.get(src_start..src_start + tiles * tile_len);
                let target = dst_texels.get_mut(dst_start..dst_start + tiles * quadrant_len);
                if let (Some(source), Some(target)) = (source, target) {
                    T::box_2x2(source, target, options.alpha);
                }
            }
        }
    }
}

/// The 2x2 box for any layout: footprints gathered through the layout into a
/// small buffer, averaged a batch at a time, scattered back.
fn generate_level_2x2<T: Texel, L: Layout>(
    src_texels: &[T],
    src: &Level,
    dst_texels: &mut [T],
    dst: &Level,
    dst_base: usize,
    options: BuildOptions,
) {
    const BATCH: usize = 16;
    let zero = T::zeroed();
    let read = |x: u32, y: u32| src_texels.get(L::texel_index(src, x, y)).copied().unwrap_or(zero);
    for y in 0..dst.height {
        let mut x0 = 0;
        while x0 < dst.width {
            let count = (dst.width - x0).min(BATCH as u32) as usize;
            let mut groups = [zero; 4 * BATCH];
            for (k, group) in groups.chunks_exact_mut(4).take(count).enumerate() {
                let (sx, sy) = (2 * (x0 + k as u32), 2 * y);
                group.copy_from_slice(&[read(sx, sy), read(sx + 1, sy), read(sx, sy + 1), read(sx + 1, sy + 1)]);
            }
            let mut averaged = [zero; BATCH];
            T::box_2x2(&groups[..4 * count], &mut averaged[..count], options.alpha);
            for (k, value) in averaged.iter().take(count).enumerate() {
                if let Some(slot) = dst_texels.get_mut(L::texel_index(dst, x0 + k as u32, y) - dst_base) {
                    *slot = *value;
                }
            }
            x0 += count as u32;
        }
    }
}

//! Mip generation: each level from the one above with the exact area filter
//! (spec section 4), written straight into the layout.

use crate::format::texel::Texel;
use crate::mipgen::area::AreaTaps;
use crate::mipgen::area::AxisWeights;
use crate::mipgen::average::AlphaMode;
use crate::storage::layout::{Geometry, Layout, Level, tiled_level_len};

/// Options for generating mip levels: how alpha takes part in averaging,
/// and how many levels the texture holds.
///
/// ```
/// use mipfilter::{AlphaMode, BuildOptions};
/// assert_eq!(BuildOptions::default().alpha, AlphaMode::Premultiplied);
/// assert_eq!(BuildOptions::default().level_count, None); // the full chain
/// let options = BuildOptions::default().with_alpha(AlphaMode::Straight).with_level_count(1);
/// assert_eq!((options.alpha, options.level_count), (AlphaMode::Straight, Some(1)));
/// ```
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq, Hash)]
pub struct BuildOptions {
    /// How alpha takes part in averaging.
    pub alpha: AlphaMode,
    /// How many levels the texture holds, level 0 first (Vulkan's
    /// `mipLevels`): `None` for the full chain down to 1x1 (the default),
    /// `Some(1)` for level 0 alone. The constructors that make a texture's
    /// shape from these options (`build`, `generate_in_place`, the owning
    /// textures' `new`, `image` conversions) reject 0 or more than the full
    /// chain with [`Error::LevelCount`](crate::Error::LevelCount) and need
    /// storage for these levels only (`required_len_partial`). [`Chain`](crate::Chain),
    /// which has its shape already, uses its own level count.
    pub level_count: Option<usize>,
}

impl BuildOptions {
    /// These options with alpha averaged as `alpha`.
    ///
    /// ```
    /// use mipfilter::{AlphaMode, BuildOptions};
    /// assert_eq!(BuildOptions::default().with_alpha(AlphaMode::Straight).alpha, AlphaMode::Straight);
    /// ```
    #[inline]
    #[must_use]
    pub const fn with_alpha(self, alpha: AlphaMode) -> Self {
        BuildOptions { alpha, ..self }
    }

    /// These options building the first `levels` levels only (see
    /// [`BuildOptions::level_count`]).
    ///
    /// ```
    /// use mipfilter::{BuildOptions, R8, Texture};
    /// // A shadow map or a UI image: level 0 alone, no storage for the rest.
    /// let mut storage = vec![R8(0); Texture::<R8>::required_len_partial(64, 64, 1)];
    /// assert_eq!(storage.len(), 64 * 64);
    /// let options = BuildOptions::default().with_level_count(1);
    /// let texture = Texture::build(&[R8(9); 64 * 64], 64, 64, 64, &mut storage, options)?;
    /// assert_eq!(texture.level_count(), 1);
    /// # Ok::<(), mipfilter::Error>(())
    /// ```
    #[inline]
    #[must_use]
    pub const fn with_level_count(self, levels: usize) -> Self {
        BuildOptions { level_count: Some(levels), ..self }
    }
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

/// The (up to) 3x3 source texels of one destination texel. Taps past the
/// weights' length are never weighted; clamped to the level, they still read
/// real texels.
fn gather_taps<T: Texel, L: Layout>(texels: &[T], src: &Level, wx: &AxisWeights, wy: &AxisWeights) -> AreaTaps<T> {
    let fallback = T::zeroed();
    let mut taps = [[fallback; 3]; 3];
    for (j, row) in (0u32..).zip(taps.iter_mut()) {
        let y = (wy.first + j).min(src.height - 1);
        for (i, tap) in (0u32..).zip(row.iter_mut()) {
            let x = (wx.first + i).min(src.width - 1);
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
        if even && L::MORTON_TILES && !src.row_major && !dst.row_major {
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
/// tiles are averaged too (harmlessly: they are never sampled); a packed
/// tail level is read and written within its own span only.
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
    // Both fit usize: they are parts of a chain whose length does.
    let src_len = tiled_level_len(src.width, src.height, tile_log2) as usize;
    let dst_len = tiled_level_len(dst.width, dst.height, tile_log2) as usize;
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
                // A packed tail level (one tile, spec section 4a) is shorter
                // than a tile: read and write only its own span, whose length
                // is a multiple of 4 for even sizes.
                let dst_end = (dst_start + tiles * quadrant_len).min(dst_len).max(dst_start);
                let src_end = (src_start + 4 * (dst_end - dst_start)).min(src.offset + src_len);
                let source = src_texels.get(src_start..src_end);
                let target = dst_texels.get_mut(dst_start..dst_end);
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

/// Lay a row-major base (rows `stride` texels apart) into level 0 of
/// `storage` and generate every level below it.
pub(crate) fn build_chain<T: Texel, L: Layout>(
    base: &[T],
    stride: usize,
    storage: &mut [T],
    geometry: &Geometry,
    options: BuildOptions,
) {
    let levels = geometry.levels();
    match levels {
        // Whole 16x16 tiles: level 1 from each level-0 tile while it is
        // in cache, so the base is read once, not laid out and read again.
        [level0, level1, ..]
            if L::TILE_LOG2 == 4
                && level0.width.is_multiple_of(16)
                && level0.height.is_multiple_of(16)
                && !level1.row_major =>
        {
            lay_out_level0_with_level1::<T, L>(base, stride, storage, level0, level1, options);
            generate_chain::<T, L>(storage, &levels[1..], options);
        }
        _ => {
            if let Some(level0) = geometry.level(0) {
                lay_out_level::<T, L>(base, stride, storage, level0, |_, _, _| {});
            }
            generate_chain::<T, L>(storage, levels, options);
        }
    }
}

/// Copy a row-major image (rows `stride` texels apart) into `level` of
/// `storage` in layout `L`. Morton tiles are filled one tile at a time, each
/// of its rows as pairs of texels (x = 2k, 2k + 1 are neighbours in Morton
/// order), so the writes sweep each tile's bytes once, in order. Each whole
/// 16x16 tile, once filled, is handed to `tile_done(tile_x, tile_y, tile)`
/// while it is still in cache.
fn lay_out_level<T: Texel, L: Layout>(
    base: &[T],
    stride: usize,
    storage: &mut [T],
    level: &Level,
    mut tile_done: impl FnMut(usize, usize, &[T]),
) {
    let (width, height) = (level.width as usize, level.height as usize);
    let row = |y: usize| base.get(y * stride..y * stride + width);
    if !L::MORTON_TILES {
        for y in 0..height {
            let (Some(row), row_base) = (row(y), level.offset + L::row_offset(level.pitch, y as u32)) else { return };
            for (x, texel) in (0u32..).zip(row) {
                if let Some(slot) = storage.get_mut(row_base + L::column_offset(x)) {
                    *slot = *texel;
                }
            }
        }
        return;
    }
    let tile = 1usize << L::TILE_LOG2;
    for tile_y in (0..height).step_by(tile) {
        for tile_x in (0..width).step_by(tile) {
            let tile_base = level.offset + L::row_offset(level.pitch, tile_y as u32) + L::column_offset(tile_x as u32);
            let whole = tile_x + tile <= width && tile_y + tile <= height;
            let segment = |r: usize| row(tile_y + r).and_then(|row| row.get(tile_x..tile_x + tile));
            if whole
                && L::TILE_LOG2 == 3
                && let Some(Ok(dst)) = storage.get_mut(tile_base..tile_base + 64).map(<&mut [T; 64]>::try_from)
            {
                fill_tile_8x8(dst, segment);
                continue;
            }
            if whole
                && L::TILE_LOG2 == 4
                && let Some(Ok(dst)) = storage.get_mut(tile_base..tile_base + 256).map(<&mut [T; 256]>::try_from)
            {
                fill_tile_16x16(dst, segment);
                tile_done(tile_x, tile_y, dst);
                continue;
            }
            for y in tile_y..(tile_y + tile).min(height) {
                let Some(row) = row(y) else { return };
                // Within the tile: the row's Morton bits (the tile's own offset removed).
                let row_in_tile =
                    tile_base + L::row_offset(level.pitch, y as u32) - L::row_offset(level.pitch, tile_y as u32);
                let end = (tile_x + tile).min(width);
                let segment = row.get(tile_x..end).unwrap_or(&[]);
                let mut pairs = segment.chunks_exact(2);
                for (k, pair) in (&mut pairs).enumerate() {
                    let at = row_in_tile + L::column_offset(2 * k as u32);
                    if let Some(slot) = storage.get_mut(at..at + 2) {
                        slot.copy_from_slice(pair);
                    }
                }
                if let ([last], Some(slot)) =
                    (pairs.remainder(), storage.get_mut(row_in_tile + L::column_offset((end - tile_x - 1) as u32)))
                {
                    *slot = *last;
                }
            }
        }
    }
}

/// [`lay_out_level`] for a level 0 of whole 16x16 Morton tiles, making level
/// 1 as it goes: each tile, once filled, is boxed into its quadrant of a
/// level-1 tile (Morton order keeps both contiguous), exactly what the
/// level-by-level generation computes from it.
fn lay_out_level0_with_level1<T: Texel, L: Layout>(
    base: &[T],
    stride: usize,
    storage: &mut [T],
    level0: &Level,
    level1: &Level,
    options: BuildOptions,
) {
    // Level 0 lies before level 1: level 1 is written while level 0 is filled.
    let (before, after) = storage.split_at_mut(level1.offset.min(storage.len()));
    lay_out_level::<T, L>(base, stride, before, level0, |tile_x, tile_y, tile| {
        // Quadrant (x, y) of the level-1 tile holding this tile's 8x8 box.
        let (x1, y1) = ((tile_x / 32 * 16) as u32, (tile_y / 32 * 16) as u32);
        let quadrant = (tile_x / 16 % 2) + 2 * (tile_y / 16 % 2);
        let at = L::row_offset(level1.pitch, y1) + L::column_offset(x1) + 64 * quadrant;
        if let Some(target) = after.get_mut(at..at + 64) {
            T::box_2x2(tile, target, options.alpha);
        }
    });
}

/// Fill one whole Morton tile of `$edge` texels square from its row segments,
/// one 4x4 block (one 64-byte line of RGBA8) at a time: Morton order stores a
/// block as its four 2x2 quads, each quad's texels together (`(x, y)`,
/// `(x + 1, y)`, `(x, y + 1)`, `(x + 1, y + 1)`), so the tile is written front
/// to back, each block read from four rows. Fixed-size arrays and masked
/// coordinates let the compiler drop the bounds checks. A tile with a row
/// missing (never, for a checked base) is left as it is.
macro_rules! fill_tile {
    ($name:ident, $edge:literal) => {
        #[inline(always)]
        fn $name<'b, T: Texel>(dst: &mut [T; $edge * $edge], row: impl Fn(usize) -> Option<&'b [T]>) {
            // BLOCKS[b]: the top-left texel of 4x4 block b (Morton order), (x, y).
            const BLOCKS: [(u8, u8); $edge * $edge / 16] = {
                let mut blocks = [(0, 0); $edge * $edge / 16];
                let mut b = 0;
                while b < blocks.len() {
                    let (mut x, mut y, mut bit) = (0, 0, 0);
                    while bit < 4 {
                        x |= ((b >> (2 * bit)) & 1) << bit;
                        y |= ((b >> (2 * bit + 1)) & 1) << bit;
                        bit += 1;
                    }
                    blocks[b] = (4 * x as u8, 4 * y as u8);
                    b += 1;
                }
                blocks
            };
            let Some(Ok(first)) = row(0).map(<&[T; $edge]>::try_from) else { return };
            let mut rows: [&[T; $edge]; $edge] = [first; $edge];
            for (r, slot) in rows.iter_mut().enumerate().skip(1) {
                match row(r).map(<&[T; $edge]>::try_from) {
                    Some(Ok(segment)) => *slot = segment,
                    _ => return,
                }
            }
            for (block, &(x, y)) in dst.chunks_exact_mut(16).zip(BLOCKS.iter()) {
                let (x, y) = (x as usize & ($edge - 4), y as usize & ($edge - 4));
                let [r0, r1, r2, r3] = [rows[y], rows[y + 1], rows[y + 2], rows[y + 3]];
                block.copy_from_slice(&[
                    r0[x],
                    r0[x + 1],
                    r1[x],
                    r1[x + 1],
                    r0[x + 2],
                    r0[x + 3],
                    r1[x + 2],
                    r1[x + 3],
                    r2[x],
                    r2[x + 1],
                    r3[x],
                    r3[x + 1],
                    r2[x + 2],
                    r2[x + 3],
                    r3[x + 2],
                    r3[x + 3],
                ]);
            }
        }
    };
}
fill_tile!(fill_tile_8x8, 8);
fill_tile!(fill_tile_16x16, 16);

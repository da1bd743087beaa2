//! Where texel `(level, x, y)` lives in the one storage buffer.
//!
//! Level geometry (spec section 4): level `k` of a `w x h` base is
//! `max(1, w >> k) x max(1, h >> k)`, and there are `floor(log2(max(w, h))) + 1`
//! levels. Levels are stored one after another, level 0 first. In a tiled
//! layout level 0 is padded to whole tiles; a later level is tiled only
//! where that costs nothing (whole tiles, or a level inside one tile whose
//! Morton span is exactly its texels) and stored row-major otherwise, so a
//! tiled chain needs at most `Linear`'s storage plus level 0's padding.
//!
//! Two layouts implement [`Layout`]:
//! * [`Linear`]: each level row-major, no padding. The baseline.
//! * [`Tiled`] (= [`TiledN<4>`]): levels cut into 16x16-texel tiles stored
//!   row-major, texels inside a tile in Morton (Z) order. A bilinear footprint
//!   then touches one tile (rarely two or four) instead of two rows that are a
//!   whole level-width apart, and a tile is 1 KiB of contiguous RGBA8: a
//!   rotated or minified walk stays in few cache lines and pages. The tile
//!   size was picked by measurement (BENCHMARKS.md, "Sampling on Tiled vs
//!   Linear"): on a 4096x4096 texture read from memory, 16x16 tiles made the
//!   rotated-minified walk about 1.4-1.6x faster than row-major, 8x8 and 4x4
//!   tiles less; no tile size helps the compute-bound patterns (magnified,
//!   ground plane), where the Morton index math costs a few percent.
//!
//! Storage in texels (`cargo run --example storage_table`). Square powers of
//! two cost exactly what `Linear` costs; other sizes pay level 0's padding
//! to whole tiles and no more (the "bound" column), which is most for thin
//! textures (a 64x4 level 0 takes a 64x16 strip of tiles):
//!
//! | size | Linear | Tiled (16x16) | Tiled / Linear | bound: Linear + level-0 padding | TiledN<2> (4x4) |
//! |---|---|---|---|---|---|
//! | 1x1 | 1 | 1 | 1.000 | 256 | 1 |
//! | 4x4 | 21 | 21 | 1.000 | 261 | 21 |
//! | 16x16 | 341 | 341 | 1.000 | 341 | 341 |
//! | 32x32 | 1365 | 1365 | 1.000 | 1365 | 1365 |
//! | 64x64 | 5461 | 5461 | 1.000 | 5461 | 5461 |
//! | 100x100 | 13315 | 15859 | 1.191 | 15859 | 13315 |
//! | 256x256 | 87381 | 87381 | 1.000 | 87381 | 87381 |
//! | 1000x1000 | 1333214 | 1349278 | 1.012 | 1349278 | 1333214 |
//! | 1024x1024 | 1398101 | 1398101 | 1.000 | 1398101 | 1398101 |
//! | 4096x4096 | 22369621 | 22369621 | 1.000 | 22369621 | 22369621 |
//! | 256x64 | 21847 | 21847 | 1.000 | 21847 | 21847 |
//! | 64x4 | 351 | 1119 | 3.188 | 1119 | 351 |
//! | 1x256 | 511 | 4351 | 8.515 | 4351 | 1279 |

use crate::error::Error;
use wide::{i16x8, i32x4};

/// The largest width or height supported (17 levels).
pub const MAX_DIMENSION: u32 = 1 << 16;

/// The most levels a chain can have (`log2(MAX_DIMENSION) + 1`).
pub const MAX_LEVELS: usize = 17;

/// One mip level's size and place in the buffer.
///
/// ```
/// use mipfilter::{Geometry, Layout, Linear};
/// let geometry = Geometry::new::<Linear>(5, 3).unwrap();
/// let level = geometry.level(1).unwrap();
/// assert_eq!((level.width, level.height), (2, 1));
/// assert_eq!(Linear::texel_index(level, 0, 0), 15); // after level 0's 15 texels
/// ```
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq, Hash)]
pub struct Level {
    /// Width in texels.
    pub width: u32,
    /// Height in texels.
    pub height: u32,
    /// Index of the level's first texel in the buffer.
    pub(crate) offset: usize,
    /// Layout-defined row pitch: texels per row for `Linear` and for a
    /// row-major level of a tiled chain, tiles per tile-row for `Tiled`.
    pub(crate) pitch: u32,
    /// A level after the first of a tiled chain that is stored row-major
    /// (pitch = width) because whole tiles would pad it: see the module docs.
    pub(crate) row_major: bool,
}

pub(crate) mod sealed {
    use wide::i32x4;

    /// The lane-wise index math of the kernels (four columns or rows at
    /// once). Implemented by the crate's layouts only, which seals
    /// [`Layout`](super::Layout): the fast build and the kernels trust its
    /// invariants (Morton tiles are whole, indices additive).
    pub trait LayoutLanes {
        /// `Layout::column_offset` of four columns (lanes are `u32` values;
        /// a level holds at most 2^32 texels, so wrapping never wraps).
        fn column_offset4(x: i32x4) -> i32x4;
        /// `Layout::row_offset` of four rows, each with its own pitch.
        fn row_offset4(pitch: i32x4, y: i32x4) -> i32x4;
    }
}

/// How the texels of a level are ordered in memory.
///
/// The texture and the filters are generic over it; the results do not depend
/// on it (spec section 8, item 9), only the speed does.
///
/// Sealed: the crate's layouts are [`Linear`] and [`TiledN`] ([`Tiled`]).
///
/// ```
/// use mipfilter::{Geometry, Layout, Linear, Tiled};
/// let level = *Geometry::new::<Tiled>(32, 32).unwrap().level(0).unwrap();
/// assert_eq!(Tiled::texel_index(&level, 1, 1), 3);   // Morton: (1,1) is the 4th texel
/// assert_eq!(Tiled::texel_index(&level, 16, 0), 256); // the second tile
/// let level = *Geometry::new::<Linear>(32, 32).unwrap().level(0).unwrap();
/// assert_eq!(Linear::texel_index(&level, 1, 1), 33);
/// ```
pub trait Layout: sealed::LayoutLanes + Copy + Default + core::fmt::Debug + Send + Sync + 'static {
    /// Log2 of the tile edge in texels (0 for row-major).
    const TILE_LOG2: u32;

    /// Whether levels are whole tiles stored one after another, row-major,
    /// texels inside a tile in Morton order. Mip generation then reads each
    /// 2x2 footprint as four consecutive texels.
    const MORTON_TILES: bool = false;

    /// The pitch of a level `width` texels wide.
    #[must_use]
    fn pitch(width: u32) -> u32 {
        pitch_of(width, Self::TILE_LOG2)
    }

    /// Where column `x` of a level starts, relative to the level's offset.
    /// A layout's index is additive: `offset + column_offset(x) + row_offset(pitch, y)`,
    /// which lets a bilinear footprint compute two of each instead of four indices.
    #[must_use]
    fn column_offset(x: u32) -> usize;

    /// Where row `y` of a level with `pitch` starts, relative to the level's offset.
    #[must_use]
    fn row_offset(pitch: u32, y: u32) -> usize;

    /// Index in the buffer of texel `(x, y)` of `level`; `x < width`, `y < height`.
    #[inline(always)]
    #[must_use]
    fn texel_index(level: &Level, x: u32, y: u32) -> usize {
        if level.row_major {
            level.offset + Linear::column_offset(x) + Linear::row_offset(level.pitch, y)
        } else {
            level.offset + Self::column_offset(x) + Self::row_offset(level.pitch, y)
        }
    }
}

/// Row-major levels, no padding: the baseline layout.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq, Hash)]
pub struct Linear;

/// Tiles of `2^TILE_LOG2` texels square, row-major; Morton order inside a tile.
/// Use the [`Tiled`] alias unless you are measuring tile sizes.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq, Hash)]
pub struct TiledN<const TILE_LOG2: u32>;

/// The default layout: 16x16 Morton tiles (chosen by measurement, see the module docs).
pub type Tiled = TiledN<4>;

/// Tiles across a level (texels across for tile log2 0).
const fn pitch_of(width: u32, tile_log2: u32) -> u32 {
    let tile = 1u32 << tile_log2;
    width.div_ceil(tile)
}

/// Texels a level occupies when it is tiled with tiles of `2^tile_log2`,
/// padding included. A level wider or taller than one tile takes whole
/// tiles. A level that fits in one tile is packed: it takes only the Morton
/// span of its texels, `morton(w - 1, h - 1) + 1` (exactly `w h` for a square
/// power of two), and the next level follows right after it. The index math
/// is the same either way: a level inside one tile is tile (0, 0).
pub(crate) const fn tiled_level_len(width: u32, height: u32, tile_log2: u32) -> u64 {
    let tile = 1u64 << tile_log2;
    if tile_log2 > 0 && width as u64 <= tile && height as u64 <= tile {
        return morton(width - 1, height - 1) as u64 + 1;
    }
    let tiles_x = (width as u64).div_ceil(tile);
    let tiles_y = (height as u64).div_ceil(tile);
    tiles_x * tiles_y * tile * tile
}

/// How level `index` (`width x height`) of a chain is stored with tiles of
/// `2^tile_log2`: its length in texels and whether it is row-major. Level 0
/// is always tiled (its padding is the one cost a tiled chain pays); a later
/// level is tiled only where that costs nothing (whole tiles, or a packed
/// tail level whose Morton span is exactly its texels) and row-major
/// otherwise, so a chain never needs more than `Linear`'s storage plus level
/// 0's padding to whole tiles.
pub(crate) const fn level_storage(width: u32, height: u32, index: usize, tile_log2: u32) -> (u64, bool) {
    let tiled = tiled_level_len(width, height, tile_log2);
    let texels = width as u64 * height as u64;
    if tile_log2 == 0 || index == 0 || tiled == texels { (tiled, false) } else { (texels, true) }
}

/// Number of levels of a `width x height` chain: `floor(log2(max)) + 1`.
///
/// ```
/// assert_eq!(mipfilter::level_count(256, 256), 9);
/// assert_eq!(mipfilter::level_count(5, 3), 3);
/// assert_eq!(mipfilter::level_count(1, 1), 1);
/// ```
#[must_use]
pub const fn level_count(width: u32, height: u32) -> usize {
    let largest = if width > height { width } else { height };
    if largest == 0 { 0 } else { (32 - largest.leading_zeros()) as usize }
}

/// Size of level `level` of a `width x height` chain.
///
/// ```
/// assert_eq!(mipfilter::level_size(5, 3, 1), (2, 1));
/// assert_eq!(mipfilter::level_size(5, 3, 2), (1, 1));
/// ```
#[must_use]
pub const fn level_size(width: u32, height: u32, level: usize) -> (u32, u32) {
    let shift = if level > 31 { 31 } else { level as u32 };
    let w = width >> shift;
    let h = height >> shift;
    (if w == 0 { 1 } else { w }, if h == 0 { 1 } else { h })
}

/// Validate a size: both dimensions in `1..=MAX_DIMENSION`.
pub(crate) const fn check_size(width: u32, height: u32) -> Result<(), Error> {
    if width == 0 || height == 0 {
        Err(Error::ZeroDimension { width, height })
    } else if width > MAX_DIMENSION || height > MAX_DIMENSION {
        Err(Error::TooLarge { width, height, max: MAX_DIMENSION })
    } else {
        Ok(())
    }
}

/// Texels the whole chain needs in a layout with tiles of `2^tile_log2`.
pub(crate) const fn chain_len(width: u32, height: u32, tile_log2: u32) -> Result<usize, Error> {
    prefix_len(width, height, tile_log2, None)
}

/// Texels the first `levels` levels of the chain need (`None`: all of them).
pub(crate) const fn prefix_len(width: u32, height: u32, tile_log2: u32, levels: Option<usize>) -> Result<usize, Error> {
    match prefix_shape(width, height, tile_log2, levels) {
        Ok((_, len)) => Ok(len),
        Err(e) => Err(e),
    }
}

/// The level count a chain of `max` levels holds when asked for `levels`
/// (`None`: all of them): from 1 to `max`, else [`Error::LevelCount`]. The
/// one rule for every texture kind's level count.
pub(crate) const fn checked_level_count(levels: Option<usize>, max: usize) -> Result<usize, Error> {
    let count = match levels {
        Some(levels) => levels,
        None => max,
    };
    if count == 0 || count > max { Err(Error::LevelCount { levels: count, max }) } else { Ok(count) }
}

/// How many levels, and how many texels, the first `levels` levels of a
/// `width x height` chain are (`None`: the full chain). A partial chain
/// (Vulkan's `mipLevels`) is a prefix of the full chain's storage: levels
/// are stored level 0 first. The size is checked before the level count.
const fn prefix_shape(width: u32, height: u32, tile_log2: u32, levels: Option<usize>) -> Result<(usize, usize), Error> {
    if let Err(e) = check_size(width, height) {
        return Err(e);
    }
    let count = match checked_level_count(levels, level_count(width, height)) {
        Ok(count) => count,
        Err(e) => return Err(e),
    };
    let mut total = 0u64;
    let mut level = 0;
    while level < count {
        let (w, h) = level_size(width, height, level);
        total += level_storage(w, h, level, tile_log2).0;
        level += 1;
    }
    // total < 2^36 here, so u64 holds it; usize may not (32-bit targets).
    if total > usize::MAX as u64 { Err(Error::SizeOverflow { width, height }) } else { Ok((count, total as usize)) }
}

pub(crate) const fn len_or_zero(result: Result<usize, Error>) -> usize {
    match result {
        Ok(len) => len,
        Err(_) => 0,
    }
}

impl Linear {
    /// Texels a `width x height` chain needs in this layout; 0 for a size the
    /// crate rejects (see [`Linear::try_required_len`] for the reason).
    ///
    /// ```
    /// use mipfilter::Linear;
    /// const LEN: usize = Linear::required_len(4, 4);
    /// assert_eq!(LEN, 16 + 4 + 1);
    /// ```
    #[must_use]
    pub const fn required_len(width: u32, height: u32) -> usize {
        len_or_zero(chain_len(width, height, 0))
    }

    /// Like [`Linear::required_len`], with the reason a size is rejected.
    ///
    /// ```
    /// use mipfilter::{Error, Linear};
    /// assert_eq!(Linear::try_required_len(0, 4), Err(Error::ZeroDimension { width: 0, height: 4 }));
    /// ```
    pub const fn try_required_len(width: u32, height: u32) -> Result<usize, Error> {
        chain_len(width, height, 0)
    }
}

impl<const TILE_LOG2: u32> TiledN<TILE_LOG2> {
    /// Texels a `width x height` chain needs in this layout (level 0 padded
    /// to whole tiles, later levels tiled where that costs nothing and
    /// row-major elsewhere); 0 for a size the crate rejects.
    ///
    /// ```
    /// use mipfilter::Tiled;
    /// const LEN: usize = Tiled::required_len(16, 16);
    /// assert_eq!(LEN, 256 + 64 + 16 + 4 + 1); // one tile, then the packed tail
    /// // 40x24 pads to 3x2 tiles; 20x12, 10x6, 5x3, 2x1 and 1x1 are row-major.
    /// assert_eq!(Tiled::required_len(40, 24), 6 * 256 + 240 + 60 + 15 + 2 + 1);
    /// ```
    #[must_use]
    pub const fn required_len(width: u32, height: u32) -> usize {
        len_or_zero(chain_len(width, height, TILE_LOG2))
    }

    /// Like [`TiledN::required_len`], with the reason a size is rejected.
    ///
    /// ```
    /// use mipfilter::{Error, Tiled};
    /// assert!(matches!(Tiled::try_required_len(70_000, 4), Err(Error::TooLarge { .. })));
    /// ```
    pub const fn try_required_len(width: u32, height: u32) -> Result<usize, Error> {
        chain_len(width, height, TILE_LOG2)
    }
}

impl Layout for Linear {
    const TILE_LOG2: u32 = 0;
    #[inline(always)]
    fn column_offset(x: u32) -> usize {
        x as usize
    }
    #[inline(always)]
    fn row_offset(pitch: u32, y: u32) -> usize {
        y as usize * pitch as usize
    }
}

impl sealed::LayoutLanes for Linear {
    #[inline(always)]
    fn column_offset4(x: i32x4) -> i32x4 {
        x
    }
    #[inline(always)]
    fn row_offset4(pitch: i32x4, y: i32x4) -> i32x4 {
        y * pitch
    }
}

/// The low 4 bits of each lane spread to the even bit positions (Morton).
#[inline(always)]
fn spread4(v: i32x4) -> i32x4 {
    let v = (v | (v << 2)) & i32x4::splat(0x33);
    (v | (v << 1)) & i32x4::splat(0x55)
}

/// `MORTON_SPREAD[v]` has the bits of `v` (4 bits) spread to the even positions.
const MORTON_SPREAD: [u32; 16] = {
    let mut table = [0u32; 16];
    let mut v = 0;
    while v < 16 {
        table[v] = ((v & 1) | ((v & 2) << 1) | ((v & 4) << 2) | ((v & 8) << 3)) as u32;
        v += 1;
    }
    table
};

/// Morton index of `(x, y)` inside a tile (x in the even bits, y in the odd).
#[inline(always)]
pub(crate) const fn morton(x: u32, y: u32) -> u32 {
    MORTON_SPREAD[(x & 15) as usize] | (MORTON_SPREAD[(y & 15) as usize] << 1)
}

impl<const TILE_LOG2: u32> Layout for TiledN<TILE_LOG2> {
    // Tiles up to 16x16 (the Morton table's reach); larger fail to compile.
    const TILE_LOG2: u32 = {
        assert!(TILE_LOG2 <= 4, "tiles larger than 16x16 are not supported");
        TILE_LOG2
    };
    const MORTON_TILES: bool = TILE_LOG2 >= 1;
    #[inline(always)]
    fn column_offset(x: u32) -> usize {
        let log2 = <Self as Layout>::TILE_LOG2;
        let mask = (1u32 << log2) - 1;
        (((x >> log2) as usize) << (2 * log2)) + morton(x & mask, 0) as usize
    }
    #[inline(always)]
    fn row_offset(pitch: u32, y: u32) -> usize {
        let log2 = <Self as Layout>::TILE_LOG2;
        let mask = (1u32 << log2) - 1;
        (((y >> log2) as usize * pitch as usize) << (2 * log2)) + morton(0, y & mask) as usize
    }
}

impl<const TILE_LOG2: u32> sealed::LayoutLanes for TiledN<TILE_LOG2> {
    #[inline(always)]
    fn column_offset4(x: i32x4) -> i32x4 {
        let log2 = <Self as Layout>::TILE_LOG2;
        // x is a wrapped index, 0 <= x < 2^16: the arithmetic shift is exact.
        ((x >> log2) << (2 * log2)) | spread4(x & i32x4::splat((1 << log2) - 1))
    }
    #[inline(always)]
    fn row_offset4(pitch: i32x4, y: i32x4) -> i32x4 {
        let log2 = <Self as Layout>::TILE_LOG2;
        let tile_row = y >> log2;
        // From 4x4 tiles up, the tile row and the pitch (in tiles) are at
        // most 2^14, so they fit the low 16-bit half of each lane (the high
        // half is 0) and one multiply-add (`pmaddwd`) gives the product:
        // SSE2 has no 32-bit multiply.
        let tiles_before =
            if log2 >= 2 { i16x8::dot(bytemuck::cast(tile_row), bytemuck::cast(pitch)) } else { tile_row * pitch };
        (tiles_before << (2 * log2)) | (spread4(y & i32x4::splat((1 << log2) - 1)) << 1)
    }
}

/// The geometry of a whole chain in one layout: every level's size and offset.
///
/// ```
/// use mipfilter::{Geometry, Tiled};
/// let geometry = Geometry::new::<Tiled>(256, 256).unwrap();
/// assert_eq!(geometry.level_count(), 9);
/// assert_eq!(geometry.len(), Tiled::required_len(256, 256));
/// ```
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub struct Geometry {
    levels: [Level; MAX_LEVELS],
    count: usize,
    len: usize,
}

impl Geometry {
    /// The chain of a `width x height` base in layout `L`.
    pub fn new<L: Layout>(width: u32, height: u32) -> Result<Self, Error> {
        Self::of_levels::<L>(width, height, None)
    }

    /// The first `levels` levels of that chain (a partial chain, Vulkan's
    /// `mipLevels`): from 1 (level 0 alone) to the full chain's
    /// [`level_count`], else [`Error::LevelCount`]. Its levels sit where
    /// the full chain's do, so its storage is a prefix of the full chain's.
    ///
    /// ```
    /// use mipfilter::{Error, Geometry, Linear};
    /// let one = Geometry::with_level_count::<Linear>(8, 8, 1)?;
    /// assert_eq!((one.level_count(), one.len()), (1, 64));
    /// assert_eq!(Geometry::with_level_count::<Linear>(8, 8, 5), Err(Error::LevelCount { levels: 5, max: 4 }));
    /// # Ok::<(), Error>(())
    /// ```
    pub fn with_level_count<L: Layout>(width: u32, height: u32, levels: usize) -> Result<Self, Error> {
        Self::of_levels::<L>(width, height, Some(levels))
    }

    /// The first `levels` levels of the chain, `None` for all of them.
    pub(crate) fn of_levels<L: Layout>(width: u32, height: u32, levels: Option<usize>) -> Result<Self, Error> {
        let (count, len) = prefix_shape(width, height, L::TILE_LOG2, levels)?;
        let mut geometry = Geometry { levels: [Level::default(); MAX_LEVELS], count, len };
        let mut offset = 0usize;
        for (k, slot) in geometry.levels.iter_mut().enumerate().take(count) {
            let (w, h) = level_size(width, height, k);
            let (stored, row_major) = level_storage(w, h, k, L::TILE_LOG2);
            let pitch = if row_major { w } else { L::pitch(w) };
            *slot = Level { width: w, height: h, offset, pitch, row_major };
            // Fits: the sum of these levels is `len`, which fits usize.
            offset += stored as usize;
        }
        Ok(geometry)
    }

    /// Number of levels.
    ///
    /// ```
    /// assert_eq!(mipfilter::Geometry::new::<mipfilter::Linear>(8, 2).unwrap().level_count(), 4);
    /// ```
    #[inline]
    #[must_use]
    pub fn level_count(&self) -> usize {
        self.count
    }

    /// Texels the whole chain occupies.
    ///
    /// ```
    /// assert_eq!(mipfilter::Geometry::new::<mipfilter::Linear>(2, 2).unwrap().len(), 5);
    /// ```
    #[inline]
    #[must_use]
    #[allow(clippy::len_without_is_empty)] // a chain always has at least one texel
    pub fn len(&self) -> usize {
        self.len
    }

    /// Level `k`, if it exists.
    ///
    /// ```
    /// let g = mipfilter::Geometry::new::<mipfilter::Linear>(2, 2).unwrap();
    /// assert_eq!(g.level(1).map(|l| (l.width, l.height)), Some((1, 1)));
    /// assert!(g.level(2).is_none());
    /// ```
    #[inline]
    #[must_use]
    pub fn level(&self, k: usize) -> Option<&Level> {
        self.levels[..self.count].get(k)
    }

    /// Level `k` clamped to the last one (the filters' rule for LODs past the end).
    ///
    /// ```
    /// let g = mipfilter::Geometry::new::<mipfilter::Linear>(2, 2).unwrap();
    /// assert_eq!(g.level_clamped(9).width, 1);
    /// ```
    #[inline]
    #[must_use]
    pub fn level_clamped(&self, k: usize) -> &Level {
        // count >= 1 for every constructed geometry, so the index is in bounds.
        &self.levels[k.min(self.count.saturating_sub(1)).min(MAX_LEVELS - 1)]
    }

    /// All levels, level 0 first.
    ///
    /// ```
    /// let g = mipfilter::Geometry::new::<mipfilter::Linear>(4, 1).unwrap();
    /// assert_eq!(g.levels().iter().map(|l| l.width).collect::<Vec<_>>(), [4, 2, 1]);
    /// ```
    #[inline]
    #[must_use]
    pub fn levels(&self) -> &[Level] {
        &self.levels[..self.count]
    }
}

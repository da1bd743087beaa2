//! `Texture`: a borrowed buffer holding a whole mip chain, plus its geometry.

use crate::build::{BuildOptions, generate_chain};
use crate::error::Error;
use crate::layout::{Geometry, Layout, Level, Tiled};
use crate::texel::Texel;
use core::marker::PhantomData;

/// A texture and all its mip levels, in one buffer the caller owns.
///
/// Build one from a row-major image with [`Texture::build`], wrap levels made
/// elsewhere with [`Texture::from_levels`], or write level 0 into the buffer
/// yourself and call [`Texture::generate_in_place`]. Sample it with a
/// [`Sampler`](crate::Sampler).
///
/// ```
/// use mipfilter::{BuildOptions, Rgba8, Texture, Tiled};
/// let base = [Rgba8([255, 0, 0, 255]); 4 * 4];
/// let mut storage = [Rgba8::default(); Tiled::required_len(4, 4)];
/// let texture = Texture::<Rgba8>::build(&base, 4, 4, 4, &mut storage, BuildOptions::default()).unwrap();
/// assert_eq!(texture.level_count(), 3);
/// ```
#[derive(Debug)]
pub struct Texture<'a, T: Texel, L: Layout = Tiled> {
    texels: &'a [T],
    geometry: Geometry,
    layout: PhantomData<L>,
}

impl<T: Texel, L: Layout> Clone for Texture<'_, T, L> {
    fn clone(&self) -> Self {
        *self
    }
}
impl<T: Texel, L: Layout> Copy for Texture<'_, T, L> {}

/// Check a row-major base image: stride, and that every row is there.
fn check_base<T>(base: &[T], width: u32, height: u32, stride: usize) -> Result<(), Error> {
    let width_texels = width as usize;
    if stride < width_texels {
        return Err(Error::StrideTooSmall { stride, width });
    }
    let needed =
        stride.checked_mul(height as usize - 1).and_then(|rows| rows.checked_add(width_texels)).unwrap_or(usize::MAX);
    if base.len() < needed {
        return Err(Error::BaseTooShort { needed, got: base.len() });
    }
    Ok(())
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

impl<'a, T: Texel, L: Layout> Texture<'a, T, L> {
    /// Geometry checked against a storage length.
    fn geometry_for(width: u32, height: u32, storage_len: usize) -> Result<Geometry, Error> {
        let geometry = Geometry::new::<L>(width, height)?;
        if storage_len < geometry.len() {
            return Err(Error::StorageTooShort { needed: geometry.len(), got: storage_len });
        }
        Ok(geometry)
    }

    /// Lay a row-major `width x height` base image (rows `stride` texels apart)
    /// into `storage` and generate every mip level.
    ///
    /// `storage` needs [`Tiled::required_len`] (or the layout's) texels; any
    /// beyond are left alone.
    ///
    /// ```
    /// use mipfilter::{BuildOptions, R8, Texture, Linear};
    /// let base = [R8(0), R8(255), R8(255), R8(0)];
    /// let mut storage = [R8(0); Linear::required_len(2, 2)];
    /// let texture = Texture::<R8, Linear>::build(&base, 2, 2, 2, &mut storage, BuildOptions::default()).unwrap();
    /// assert_eq!(texture.texel(1, 0, 0), Some(R8(128))); // 127.5 rounds to even
    /// ```
    pub fn build(
        base: &[T],
        width: u32,
        height: u32,
        stride: usize,
        storage: &'a mut [T],
        options: BuildOptions,
    ) -> Result<Self, Error> {
        let geometry = Self::geometry_for(width, height, storage.len())?;
        check_base(base, width, height, stride)?;
        let levels = geometry.levels();
        match levels {
            // Whole 16x16 tiles: level 1 from each level-0 tile while it is
            // in cache, so the base is read once, not laid out and read again.
            [level0, level1, ..] if L::TILE_LOG2 == 4 && width.is_multiple_of(16) && height.is_multiple_of(16) => {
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
        Ok(Texture { texels: storage, geometry, layout: PhantomData })
    }

    /// Generate levels 1 and below from a level 0 the caller already wrote into
    /// `storage` in layout `L` (at the indices [`Layout::texel_index`] gives for
    /// level 0 of [`Geometry::new`]): the fast path when decoding straight
    /// into the buffer.
    ///
    /// ```
    /// use mipfilter::{BuildOptions, Geometry, Layout, R32F, Texture, Tiled};
    /// let mut storage = vec![R32F(0.0); Tiled::required_len(2, 2)];
    /// let geometry = Geometry::new::<Tiled>(2, 2).unwrap();
    /// let level0 = *geometry.level(0).unwrap();
    /// storage[Tiled::texel_index(&level0, 1, 1)] = R32F(4.0);
    /// let texture = Texture::<R32F>::generate_in_place(&mut storage, 2, 2, BuildOptions::default()).unwrap();
    /// assert_eq!(texture.texel(1, 0, 0), Some(R32F(1.0)));
    /// ```
    pub fn generate_in_place(
        storage: &'a mut [T],
        width: u32,
        height: u32,
        options: BuildOptions,
    ) -> Result<Self, Error> {
        let geometry = Self::geometry_for(width, height, storage.len())?;
        generate_chain::<T, L>(storage, geometry.levels(), options);
        Ok(Texture { texels: storage, geometry, layout: PhantomData })
    }

    /// Wrap a buffer that already holds every level in layout `L` (mips made
    /// elsewhere, or a chain built earlier). Nothing is generated.
    ///
    /// ```
    /// use mipfilter::{R8, Texture, Linear};
    /// let chain = [R8(10), R8(20), R8(30), R8(40), R8(25)]; // 2x2, then 1x1
    /// let texture = Texture::<R8, Linear>::from_levels(&chain, 2, 2).unwrap();
    /// assert_eq!(texture.texel(1, 0, 0), Some(R8(25)));
    /// ```
    pub fn from_levels(storage: &'a [T], width: u32, height: u32) -> Result<Self, Error> {
        let geometry = Self::geometry_for(width, height, storage.len())?;
        Ok(Texture { texels: storage, geometry, layout: PhantomData })
    }

    /// Width of level 0.
    #[inline]
    #[must_use]
    pub fn width(&self) -> u32 {
        self.geometry.level_clamped(0).width
    }

    /// Height of level 0.
    ///
    /// ```
    /// # use mipfilter::*;
    /// # let base = [R32F(0.0), R32F(1.0), R32F(2.0), R32F(3.0)];
    /// # let mut storage = [R32F(0.0); Linear::required_len(2, 2)];
    /// # let t = Texture::<R32F, Linear>::build(&base, 2, 2, 2, &mut storage, BuildOptions::default()).unwrap();
    /// assert_eq!((t.width(), t.height()), (2, 2));
    /// ```
    #[inline]
    #[must_use]
    pub fn height(&self) -> u32 {
        self.geometry.level_clamped(0).height
    }

    /// Number of mip levels.
    ///
    /// ```
    /// # use mipfilter::*;
    /// # let base = [R32F(0.0), R32F(1.0), R32F(2.0), R32F(3.0)];
    /// # let mut storage = [R32F(0.0); Linear::required_len(2, 2)];
    /// # let t = Texture::<R32F, Linear>::build(&base, 2, 2, 2, &mut storage, BuildOptions::default()).unwrap();
    /// assert_eq!(t.level_count(), 2);
    /// ```
    #[inline]
    #[must_use]
    pub fn level_count(&self) -> usize {
        self.geometry.level_count()
    }

    /// The chain's geometry.
    ///
    /// ```
    /// # use mipfilter::*;
    /// # let base = [R32F(0.0), R32F(1.0), R32F(2.0), R32F(3.0)];
    /// # let mut storage = [R32F(0.0); Linear::required_len(2, 2)];
    /// # let t = Texture::<R32F, Linear>::build(&base, 2, 2, 2, &mut storage, BuildOptions::default()).unwrap();
    /// assert_eq!(t.geometry().len(), 5);
    /// ```
    #[inline]
    #[must_use]
    pub fn geometry(&self) -> &Geometry {
        &self.geometry
    }

    /// The whole buffer, in layout order.
    ///
    /// ```
    /// # use mipfilter::*;
    /// # let base = [R32F(0.0), R32F(1.0), R32F(2.0), R32F(3.0)];
    /// # let mut storage = [R32F(0.0); Linear::required_len(2, 2)];
    /// # let t = Texture::<R32F, Linear>::build(&base, 2, 2, 2, &mut storage, BuildOptions::default()).unwrap();
    /// assert_eq!(t.texels()[4], R32F(1.5)); // the 1x1 level
    /// ```
    #[inline]
    #[must_use]
    pub fn texels(&self) -> &'a [T] {
        self.texels
    }

    /// Texel `(x, y)` of `level`, if it exists.
    ///
    /// ```
    /// # use mipfilter::*;
    /// # let base = [R32F(0.0), R32F(1.0), R32F(2.0), R32F(3.0)];
    /// # let mut storage = [R32F(0.0); Linear::required_len(2, 2)];
    /// # let t = Texture::<R32F, Linear>::build(&base, 2, 2, 2, &mut storage, BuildOptions::default()).unwrap();
    /// assert_eq!(t.texel(0, 1, 1), Some(R32F(3.0)));
    /// assert_eq!(t.texel(0, 2, 0), None);
    /// ```
    #[inline]
    #[must_use]
    pub fn texel(&self, level: usize, x: u32, y: u32) -> Option<T> {
        let level = self.geometry.level(level)?;
        if x >= level.width || y >= level.height {
            return None;
        }
        self.texels.get(L::texel_index(level, x, y)).copied()
    }

    /// Texel `(x, y)` of a level whose coordinates are already in range; reads
    /// zero if they are not (never panics).
    #[inline(always)]
    pub(crate) fn fetch(&self, level: &Level, x: u32, y: u32) -> T {
        self.texels.get(L::texel_index(level, x, y)).copied().unwrap_or_else(T::zeroed)
    }

    /// Copy `level` out as row-major texels (`width * height` of them) into `out`.
    ///
    /// ```
    /// use mipfilter::{BuildOptions, R8, Texture};
    /// let base = [R8(0), R8(4), R8(8), R8(12)];
    /// let mut storage = [R8(0); mipfilter::Tiled::required_len(2, 2)];
    /// let texture = Texture::<R8>::build(&base, 2, 2, 2, &mut storage, BuildOptions::default()).unwrap();
    /// let mut out = [R8(0); 4];
    /// texture.read_level(0, &mut out).unwrap();
    /// assert_eq!(out, base);
    /// ```
    pub fn read_level(&self, level: usize, out: &mut [T]) -> Result<(), Error> {
        let levels = self.level_count();
        let info = *self.geometry.level(level).ok_or(Error::LevelOutOfRange { level, levels })?;
        let needed = info.width as usize * info.height as usize;
        if out.len() < needed {
            return Err(Error::OutputTooShort { needed, got: out.len() });
        }
        for (index, slot) in out.iter_mut().take(needed).enumerate() {
            // index < width * height <= 2^32, so both fit u32.
            let (x, y) = ((index % info.width as usize) as u32, (index / info.width as usize) as u32);
            *slot = self.fetch(&info, x, y);
        }
        Ok(())
    }
}

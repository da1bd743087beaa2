//! 3D textures (spec section 16): `W x H x D` volumes and their mip chains,
//! each level's depth slices stored one after another, every slice laid out
//! like the 2D level of its size (so [`Tiled`] volumes are tiled slice by
//! slice), and the exact area average of eight to twenty-seven texels.

use crate::arrays::build3;
use crate::error::Error;
use crate::format::texel::Texel;
use crate::mipgen::area::AxisWeights;
use crate::mipgen::average::AlphaMode;
use crate::storage::build::BuildOptions;
use crate::storage::layout::{Layout, Level, Tiled, checked_level_count, level_storage};
use crate::storage::texture::check_stacked_base;
use core::marker::PhantomData;

/// The largest width, height or depth of a 3D texture (Vulkan's
/// `maxImageDimension3D` minimum).
pub const MAX_VOLUME_DIMENSION: u32 = 2048;

/// The most levels a volume chain has (`log2(MAX_VOLUME_DIMENSION) + 1`).
pub const MAX_VOLUME_LEVELS: usize = 12;

/// One level of a volume: its size and where its slices are.
///
/// ```
/// use mipfilter::{VolumeGeometry, Linear};
/// let g = VolumeGeometry::new::<Linear>(4, 2, 3).unwrap();
/// let level = g.level(1).unwrap();
/// assert_eq!((level.width, level.height, level.depth), (2, 1, 1));
/// ```
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq, Hash)]
pub struct VolumeLevel {
    /// Width in texels.
    pub width: u32,
    /// Height in texels.
    pub height: u32,
    /// Depth in texels (slices).
    pub depth: u32,
    /// Slice 0 as a 2D level (its offset is the level's first texel).
    pub(crate) slice: Level,
    /// Texels from one slice to the next.
    pub(crate) slice_len: usize,
}

impl VolumeLevel {
    /// Index of texel `(x, y, z)` (in range) in the buffer.
    #[inline(always)]
    pub(crate) fn index<L: Layout>(&self, x: u32, y: u32, z: u32) -> usize {
        L::texel_index(&self.slice, x, y) + z as usize * self.slice_len
    }
}

/// Size of level `level` of a `width x height x depth` volume: each axis
/// halved `level` times, at least 1.
const fn volume_level_size(size: [u32; 3], level: usize) -> [u32; 3] {
    let (w, h) = crate::storage::layout::level_size(size[0], size[1], level);
    let (d, _) = crate::storage::layout::level_size(size[2], 1, level);
    [w, h, d]
}

/// `floor(log2(max(w, h, d))) + 1`.
const fn volume_level_count(size: [u32; 3]) -> usize {
    let mut largest = size[0];
    if size[1] > largest {
        largest = size[1];
    }
    if size[2] > largest {
        largest = size[2];
    }
    if largest == 0 { 0 } else { (32 - largest.leading_zeros()) as usize }
}

const fn check_volume_size(width: u32, height: u32, depth: u32) -> Result<(), Error> {
    const fn bad(n: u32) -> bool {
        n == 0 || n > MAX_VOLUME_DIMENSION
    }
    if bad(width) || bad(height) || bad(depth) {
        return Err(Error::VolumeSize { width, height, depth, max: MAX_VOLUME_DIMENSION });
    }
    Ok(())
}

/// How many levels, and how many texels, the first `levels` levels of a
/// volume chain are (`None`: all) in a layout with tiles of `2^tile_log2`;
/// the size is checked first.
const fn volume_shape(
    width: u32,
    height: u32,
    depth: u32,
    tile_log2: u32,
    levels: Option<usize>,
) -> Result<(usize, usize), Error> {
    if let Err(e) = check_volume_size(width, height, depth) {
        return Err(e);
    }
    let size = [width, height, depth];
    let count = match checked_level_count(levels, volume_level_count(size)) {
        Ok(count) => count,
        Err(e) => return Err(e),
    };
    let mut total = 0u64;
    let mut level = 0;
    while level < count {
        let [w, h, d] = volume_level_size(size, level);
        total += level_storage(w, h, level, tile_log2).0 * d as u64;
        level += 1;
    }
    // At most about 2^34 * 8 / 7 texels: u64 holds it, usize may not.
    if total > usize::MAX as u64 { Err(Error::SizeOverflow { width, height }) } else { Ok((count, total as usize)) }
}

/// The geometry of a volume's chain in one layout.
///
/// ```
/// use mipfilter::{VolumeGeometry, Linear};
/// let g = VolumeGeometry::new::<Linear>(4, 4, 4).unwrap();
/// assert_eq!((g.level_count(), g.len()), (3, 64 + 8 + 1));
/// ```
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub struct VolumeGeometry {
    levels: [VolumeLevel; MAX_VOLUME_LEVELS],
    count: usize,
    len: usize,
}

impl VolumeGeometry {
    /// The chain of a `width x height x depth` volume in layout `L`.
    pub fn new<L: Layout>(width: u32, height: u32, depth: u32) -> Result<Self, Error> {
        Self::partial::<L>(width, height, depth, None)
    }

    /// The first `levels` levels of that chain (a partial chain, Vulkan's
    /// `mipLevels`): from 1 to the full chain's `floor(log2(max(w, h, d))) + 1`,
    /// else [`Error::LevelCount`].
    ///
    /// ```
    /// use mipfilter::{Error, VolumeGeometry, Linear};
    /// let g = VolumeGeometry::with_level_count::<Linear>(4, 4, 4, 2)?;
    /// assert_eq!((g.level_count(), g.len()), (2, 64 + 8));
    /// assert!(matches!(VolumeGeometry::with_level_count::<Linear>(4, 4, 4, 0), Err(Error::LevelCount { max: 3, .. })));
    /// # Ok::<(), Error>(())
    /// ```
    pub fn with_level_count<L: Layout>(width: u32, height: u32, depth: u32, levels: usize) -> Result<Self, Error> {
        Self::partial::<L>(width, height, depth, Some(levels))
    }

    pub(crate) fn partial<L: Layout>(
        width: u32,
        height: u32,
        depth: u32,
        levels: Option<usize>,
    ) -> Result<Self, Error> {
        let (count, len) = volume_shape(width, height, depth, L::TILE_LOG2, levels)?;
        let size = [width, height, depth];
        let mut levels = [VolumeLevel::default(); MAX_VOLUME_LEVELS];
        let mut offset = 0usize;
        for (k, slot) in levels.iter_mut().enumerate().take(count) {
            let [w, h, d] = volume_level_size(size, k);
            let (stored, row_major) = level_storage(w, h, k, L::TILE_LOG2);
            let pitch = if row_major { w } else { L::pitch(w) };
            let slice = Level { width: w, height: h, offset, pitch, row_major };
            // The whole chain fits usize (checked above), so every part does.
            *slot = VolumeLevel { width: w, height: h, depth: d, slice, slice_len: stored as usize };
            offset += stored as usize * d as usize;
        }
        Ok(VolumeGeometry { levels, count, len })
    }

    /// Number of levels.
    #[inline]
    #[must_use]
    pub fn level_count(&self) -> usize {
        self.count
    }

    /// Texels the whole chain needs.
    #[inline]
    #[must_use]
    pub fn len(&self) -> usize {
        self.len
    }

    /// Never true (a volume has at least one texel); for clippy's sake.
    #[inline]
    #[must_use]
    pub fn is_empty(&self) -> bool {
        self.len == 0
    }

    /// Level `k`, if it exists.
    #[inline]
    #[must_use]
    pub fn level(&self, k: usize) -> Option<&VolumeLevel> {
        self.levels[..self.count].get(k)
    }

    /// Level `k`, or the last level for `k` past it.
    #[inline]
    #[must_use]
    pub fn level_clamped(&self, k: usize) -> &VolumeLevel {
        &self.levels[k.min(self.count.saturating_sub(1)).min(MAX_VOLUME_LEVELS - 1)]
    }

    /// Where texel `(x, y, z)` of level `level` lives in a buffer of this
    /// geometry, made for layout `L` (the layout passed to
    /// [`VolumeGeometry::new`]); `None` outside the level.
    ///
    /// ```
    /// use mipfilter::{VolumeGeometry, Linear};
    /// let g = VolumeGeometry::new::<Linear>(2, 2, 2).unwrap();
    /// assert_eq!(g.texel_index::<Linear>(0, 1, 0, 1), Some(5));
    /// assert_eq!(g.texel_index::<Linear>(1, 0, 0, 0), Some(8));
    /// assert_eq!(g.texel_index::<Linear>(1, 1, 0, 0), None);
    /// ```
    #[must_use]
    pub fn texel_index<L: Layout>(&self, level: usize, x: u32, y: u32, z: u32) -> Option<usize> {
        let info = self.level(level)?;
        (x < info.width && y < info.height && z < info.depth).then(|| info.index::<L>(x, y, z))
    }

    /// Every level, finest first.
    #[inline]
    #[must_use]
    pub fn levels(&self) -> &[VolumeLevel] {
        &self.levels[..self.count]
    }
}

/// A 3D texture and its mip chain in one buffer the caller owns. Sample it
/// with [`Sampler::sample`](crate::Sampler::sample) and the other operations.
///
/// ```
/// use mipfilter::{BuildOptions, Lod, R32F, Sampler, Volume};
/// // A 2x2x2 volume: slice 0 zeros, slice 1 ones.
/// let base = [R32F(0.0), R32F(0.0), R32F(0.0), R32F(0.0), R32F(1.0), R32F(1.0), R32F(1.0), R32F(1.0)];
/// let mut storage = vec![R32F(0.0); Volume::<R32F>::required_len(2, 2, 2)];
/// let volume = Volume::<R32F>::build(&base, 2, 2, 2, 2, &mut storage, BuildOptions::default())?;
/// assert_eq!(volume.texel(1, 0, 0, 0), Some(R32F(0.5))); // the 1x1x1 level
/// let s = Sampler::BILINEAR.with_wrap(mipfilter::Wrap::ClampToEdge, mipfilter::Wrap::ClampToEdge).with_wrap_w(mipfilter::Wrap::ClampToEdge);
/// assert_eq!(s.sample(&volume, [0.5, 0.5, 0.5], Lod::Base)[0], 0.5); // halfway between the slices
/// # Ok::<(), mipfilter::Error>(())
/// ```
pub struct Volume<'a, T: Texel, L: Layout = Tiled> {
    texels: &'a [T],
    geometry: VolumeGeometry,
    layout: PhantomData<L>,
}

impl<T: Texel, L: Layout> Clone for Volume<'_, T, L> {
    fn clone(&self) -> Self {
        *self
    }
}
impl<T: Texel, L: Layout> Copy for Volume<'_, T, L> {}

impl<T: Texel, L: Layout> core::fmt::Debug for Volume<'_, T, L> {
    /// A summary (size, levels), never the texels.
    fn fmt(&self, f: &mut core::fmt::Formatter<'_>) -> core::fmt::Result {
        let level0 = self.geometry.level_clamped(0);
        write!(
            f,
            "Volume {{ {}x{}x{}, {} levels, {} texels }}",
            level0.width,
            level0.height,
            level0.depth,
            self.geometry.level_count(),
            self.geometry.len()
        )
    }
}

impl<'a, T: Texel> Volume<'a, T> {
    /// [`Volume::build_with_layout`] in the default layout, [`Tiled`].
    ///
    /// ```
    /// use mipfilter::{BuildOptions, R8, Volume};
    /// let mut storage = vec![R8(0); 64]; // more than the chain needs: the rest is left alone
    /// let volume = Volume::build(&[R8(60); 8], 2, 2, 2, 2, &mut storage, BuildOptions::default())?;
    /// assert_eq!(volume.texel(1, 0, 0, 0), Some(R8(60)));
    /// # Ok::<(), mipfilter::Error>(())
    /// ```
    pub fn build(
        base: &[T],
        width: u32,
        height: u32,
        depth: u32,
        stride: usize,
        storage: &'a mut [T],
        options: BuildOptions,
    ) -> Result<Self, Error> {
        Self::build_with_layout(base, width, height, depth, stride, storage, options)
    }

    /// [`Volume::from_levels_with_layout`] in the default layout, [`Tiled`].
    ///
    /// ```
    /// use mipfilter::{R8, Volume};
    /// let texels = vec![R8(3); 64];
    /// let volume = Volume::from_levels(&texels, 2, 2, 1)?;
    /// assert_eq!(volume.level_count(), 2);
    /// # Ok::<(), mipfilter::Error>(())
    /// ```
    pub fn from_levels(storage: &'a [T], width: u32, height: u32, depth: u32) -> Result<Self, Error> {
        Self::from_levels_with_layout(storage, width, height, depth)
    }

    /// [`Volume::from_partial_levels_with_layout`] in the default layout, [`Tiled`].
    ///
    /// ```
    /// use mipfilter::{R8, Volume};
    /// let texels = vec![R8(3); Volume::<R8>::required_len_partial(16, 16, 4, 2)];
    /// let volume = Volume::from_partial_levels(&texels, 16, 16, 4, 2)?;
    /// assert_eq!(volume.level_count(), 2);
    /// # Ok::<(), mipfilter::Error>(())
    /// ```
    pub fn from_partial_levels(
        storage: &'a [T],
        width: u32,
        height: u32,
        depth: u32,
        levels: usize,
    ) -> Result<Self, Error> {
        Self::from_partial_levels_with_layout(storage, width, height, depth, levels)
    }
}

impl<'a, T: Texel, L: Layout> Volume<'a, T, L> {
    /// Texels a `width x height x depth` volume chain needs (0 for a size
    /// the crate rejects).
    ///
    /// ```
    /// use mipfilter::{R8, Volume, Linear};
    /// assert_eq!(Volume::<R8, Linear>::required_len(2, 2, 2), 9);
    /// assert_eq!(Volume::<R8, Linear>::required_len(4096, 1, 1), 0);
    /// ```
    #[must_use]
    pub const fn required_len(width: u32, height: u32, depth: u32) -> usize {
        match volume_shape(width, height, depth, L::TILE_LOG2, None) {
            Ok((_, len)) => len,
            Err(_) => 0,
        }
    }

    /// Texels the first `levels` levels of a `width x height x depth`
    /// volume chain need (0 for a size or a level count the crate rejects).
    ///
    /// ```
    /// use mipfilter::{R8, Volume, Linear};
    /// assert_eq!(Volume::<R8, Linear>::required_len_partial(2, 2, 2, 1), 8);
    /// assert_eq!(Volume::<R8, Linear>::required_len_partial(2, 2, 2, 3), 0);
    /// ```
    #[must_use]
    pub const fn required_len_partial(width: u32, height: u32, depth: u32, levels: usize) -> usize {
        match volume_shape(width, height, depth, L::TILE_LOG2, Some(levels)) {
            Ok((_, len)) => len,
            Err(_) => 0,
        }
    }

    fn geometry_for(
        width: u32,
        height: u32,
        depth: u32,
        levels: Option<usize>,
        storage_len: usize,
    ) -> Result<VolumeGeometry, Error> {
        let geometry = VolumeGeometry::partial::<L>(width, height, depth, levels)?;
        if storage_len < geometry.len() {
            return Err(Error::StorageTooShort { needed: geometry.len(), got: storage_len });
        }
        Ok(geometry)
    }

    /// Lay a row-major volume (rows `stride` texels apart, slice `z` at
    /// `z * stride * height`) into `storage` and generate every level by the
    /// exact area average of spec section 16, in layout `L`
    /// ([`Volume::build`] in the default layout).
    ///
    /// ```
    /// use mipfilter::{BuildOptions, Error, R8, Volume};
    /// let mut storage = vec![R8(0); 64];
    /// let bad = Volume::<R8>::build(&[R8(0); 8], 2, 2, 0, 2, &mut storage, BuildOptions::default());
    /// assert!(matches!(bad, Err(Error::VolumeSize { depth: 0, .. })));
    /// ```
    pub fn build_with_layout(
        base: &[T],
        width: u32,
        height: u32,
        depth: u32,
        stride: usize,
        storage: &'a mut [T],
        options: BuildOptions,
    ) -> Result<Self, Error> {
        let geometry = Self::geometry_for(width, height, depth, options.level_count, storage.len())?;
        let slice = check_stacked_base(base, width, height, depth, stride)?;
        let level0 = geometry.level_clamped(0);
        for z in 0..depth {
            for y in 0..height {
                for x in 0..width {
                    let from = z as usize * slice + y as usize * stride + x as usize;
                    storage[level0.index::<L>(x, y, z)] = base[from];
                }
            }
        }
        generate_volume::<T, L>(storage, &geometry, options.alpha);
        Ok(Volume { texels: storage, geometry, layout: PhantomData })
    }

    /// Wrap a buffer that already holds every level, in layout `L`.
    pub fn from_levels_with_layout(storage: &'a [T], width: u32, height: u32, depth: u32) -> Result<Self, Error> {
        let geometry = Self::geometry_for(width, height, depth, None, storage.len())?;
        Ok(Volume { texels: storage, geometry, layout: PhantomData })
    }

    /// Wrap a buffer that holds the first `levels` levels of the chain, in
    /// layout `L` (a partial chain, Vulkan's `mipLevels`): from 1 to the
    /// full chain, else [`Error::LevelCount`]; the storage needs
    /// [`Volume::required_len_partial`] texels.
    ///
    /// ```
    /// use mipfilter::{R8, Volume, Linear};
    /// let texels = [R8(4); 8]; // 2x2x2, level 0 alone
    /// let volume = Volume::<R8, Linear>::from_partial_levels_with_layout(&texels, 2, 2, 2, 1)?;
    /// assert_eq!((volume.level_count(), volume.texel(1, 0, 0, 0)), (1, None));
    /// # Ok::<(), mipfilter::Error>(())
    /// ```
    pub fn from_partial_levels_with_layout(
        storage: &'a [T],
        width: u32,
        height: u32,
        depth: u32,
        levels: usize,
    ) -> Result<Self, Error> {
        let geometry = Self::geometry_for(width, height, depth, Some(levels), storage.len())?;
        Ok(Volume { texels: storage, geometry, layout: PhantomData })
    }

    /// A view of `texels` with `geometry` (checked by the caller: the
    /// owning volume's own buffer).
    #[cfg(feature = "alloc")]
    pub(crate) fn from_parts(texels: &'a [T], geometry: VolumeGeometry) -> Self {
        Volume { texels, geometry, layout: PhantomData }
    }

    /// The chain's geometry.
    #[inline]
    #[must_use]
    pub fn geometry(&self) -> &VolumeGeometry {
        &self.geometry
    }

    /// Width of level 0.
    #[inline]
    #[must_use]
    pub fn width(&self) -> u32 {
        self.geometry.level_clamped(0).width
    }

    /// Height of level 0.
    #[inline]
    #[must_use]
    pub fn height(&self) -> u32 {
        self.geometry.level_clamped(0).height
    }

    /// Depth of level 0.
    #[inline]
    #[must_use]
    pub fn depth(&self) -> u32 {
        self.geometry.level_clamped(0).depth
    }

    /// Number of levels.
    #[inline]
    #[must_use]
    pub fn level_count(&self) -> usize {
        self.geometry.level_count()
    }

    /// The whole buffer.
    #[inline]
    #[must_use]
    pub fn texels(&self) -> &'a [T] {
        self.texels
    }

    /// Texel `(x, y, z)` of `level`, if it exists.
    #[must_use]
    pub fn texel(&self, level: usize, x: u32, y: u32, z: u32) -> Option<T> {
        let level = self.geometry.level(level)?;
        if x >= level.width || y >= level.height || z >= level.depth {
            return None;
        }
        self.texels.get(level.index::<L>(x, y, z)).copied()
    }

    /// Texel `(x, y, z)` (in range) of `level`; zero past the buffer's end.
    #[inline(always)]
    pub(crate) fn fetch(&self, level: &VolumeLevel, x: u32, y: u32, z: u32) -> T {
        self.texels.get(level.index::<L>(x, y, z)).copied().unwrap_or_else(T::zeroed)
    }
}

/// Generate levels 1 and below of a volume from level 0: each destination
/// texel the area average of its 2 to 3 source texels per axis
/// ([`AxisWeights`]), rounded once ([`Texel::volume_average`]).
pub(crate) fn generate_volume<T: Texel, L: Layout>(storage: &mut [T], geometry: &VolumeGeometry, alpha: AlphaMode) {
    for k in 1..geometry.level_count() {
        let (src, dst) = (*geometry.level_clamped(k - 1), *geometry.level_clamped(k));
        for z in 0..dst.depth {
            let wz = AxisWeights::new(src.depth, dst.depth, z);
            for y in 0..dst.height {
                let wy = AxisWeights::new(src.height, dst.height, y);
                for x in 0..dst.width {
                    let wx = AxisWeights::new(src.width, dst.width, x);
                    // Unused taps repeat the first (their weight is 0).
                    let tap = |dz: usize, dy: usize, dx: usize| {
                        let at = |w: &AxisWeights, d: usize| w.first + if d < w.len { d as u32 } else { 0 };
                        let index = src.index::<L>(at(&wx, dx), at(&wy, dy), at(&wz, dz));
                        storage.get(index).copied().unwrap_or_else(T::zeroed)
                    };
                    let planes = build3(|dz| build3(|dy| build3(|dx| tap(dz, dy, dx))));
                    let value = T::volume_average(&planes, &wx, &wy, &wz, alpha);
                    if let Some(slot) = storage.get_mut(dst.index::<L>(x, y, z)) {
                        *slot = value;
                    }
                }
            }
        }
    }
}

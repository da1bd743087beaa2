//! `Texture`: a borrowed buffer holding a whole mip chain, plus its geometry.

use crate::error::Error;
use crate::format::texel::Texel;
use crate::storage::build::{BuildOptions, build_chain, generate_chain};
use crate::storage::layout::{Geometry, Layout, Level, Tiled};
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
pub(crate) fn check_base<T>(base: &[T], width: u32, height: u32, stride: usize) -> Result<(), Error> {
    check_stacked_base(base, width, height, 1, stride).map(|_| ())
}

/// Check `count` row-major images stacked in `base` (image `k`'s rows at
/// `k * stride * height`, rows `stride` texels apart; the layers of an
/// array, the faces of a cube map, the slices of a volume): the stride,
/// then that every row of every image is there. Returns the images'
/// spacing, `stride * height` (`usize::MAX` for one image whose spacing
/// would overflow: it is never used).
pub(crate) fn check_stacked_base<T>(
    base: &[T],
    width: u32,
    height: u32,
    count: u32,
    stride: usize,
) -> Result<usize, Error> {
    let width_texels = width as usize;
    if stride < width_texels {
        return Err(Error::StrideTooSmall { stride, width });
    }
    let spacing = stride.checked_mul(height as usize);
    let before_last = match count {
        0 | 1 => Some(0),
        _ => spacing.and_then(|spacing| spacing.checked_mul(count as usize - 1)),
    };
    let needed = stride
        .checked_mul(height as usize - 1)
        .and_then(|rows| rows.checked_add(width_texels))
        .and_then(|last| last.checked_add(before_last?))
        .unwrap_or(usize::MAX);
    if base.len() < needed {
        return Err(Error::BaseTooShort { needed, got: base.len() });
    }
    Ok(spacing.unwrap_or(usize::MAX))
}

impl<T: Texel, L: Layout> core::fmt::Debug for Texture<'_, T, L> {
    /// A summary (size, format, layout, levels), never the texels.
    fn fmt(&self, f: &mut core::fmt::Formatter<'_>) -> core::fmt::Result {
        summary::<T, L>(f, "Texture", &self.geometry)
    }
}

/// The `Debug` text of a texture: size, format, layout and level count.
pub(crate) fn summary<T, L>(f: &mut core::fmt::Formatter<'_>, name: &str, geometry: &Geometry) -> core::fmt::Result {
    let level0 = geometry.level_clamped(0);
    let short = |full: &'static str| full.rsplit("::").next().unwrap_or(full);
    // The name the user writes: `Tiled` is an alias of `TiledN<4>`.
    let layout = match short(core::any::type_name::<L>()) {
        "TiledN<4>" => "Tiled",
        other => other,
    };
    write!(
        f,
        "{name}<{}, {}> {{ {}x{}, {} levels, {} texels }}",
        short(core::any::type_name::<T>()),
        layout,
        level0.width,
        level0.height,
        geometry.level_count(),
        geometry.len()
    )
}

/// The shape of a mip chain for one format and layout, without its storage:
/// size the buffer from it, build into the buffer, and view the buffer as a
/// [`Texture`] whenever needed. Nothing stays borrowed between the steps, so
/// an engine can keep the buffer and the chain side by side in one struct.
///
/// ```
/// use mipfilter::{BuildOptions, Chain, Lod, R8, Sampler, Tiled};
/// struct Material { chain: Chain<R8, Tiled>, storage: Vec<R8> }
/// let chain = Chain::<R8, Tiled>::new(4, 4)?;
/// let mut material = Material { chain, storage: vec![R8(0); chain.required_len()] };
/// material.chain.build(&[R8(200); 16], 4, &mut material.storage, BuildOptions::default())?;
/// let value = Sampler::TRILINEAR.sample(&material.chain.texture(&material.storage), [0.5, 0.5], Lod::Base);
/// assert!((value[0] - 200.0 / 255.0).abs() < 1e-6);
/// # Ok::<(), mipfilter::Error>(())
/// ```
pub struct Chain<T: Texel, L: Layout = Tiled> {
    geometry: Geometry,
    marker: PhantomData<(fn() -> T, L)>,
}

impl<T: Texel, L: Layout> Clone for Chain<T, L> {
    fn clone(&self) -> Self {
        *self
    }
}
impl<T: Texel, L: Layout> Copy for Chain<T, L> {}

impl<T: Texel, L: Layout> core::fmt::Debug for Chain<T, L> {
    fn fmt(&self, f: &mut core::fmt::Formatter<'_>) -> core::fmt::Result {
        summary::<T, L>(f, "Chain", &self.geometry)
    }
}

impl<T: Texel> Chain<T> {
    /// [`Chain::new_with_layout`] in the default layout, [`Tiled`] (the texel
    /// type from the storage it builds, or named).
    ///
    /// ```
    /// use mipfilter::{BuildOptions, Chain, R8, Tiled};
    /// let chain = Chain::new(4, 4)?;
    /// let mut storage = vec![R8(0); chain.required_len()];
    /// chain.build(&[R8(9); 16], 4, &mut storage, BuildOptions::default())?;
    /// assert_eq!(chain.required_len(), Tiled::required_len(4, 4));
    /// # Ok::<(), mipfilter::Error>(())
    /// ```
    pub fn new(width: u32, height: u32) -> Result<Self, Error> {
        Self::new_with_layout(width, height)
    }
}

impl<T: Texel, L: Layout> Chain<T, L> {
    /// The chain of a `width x height` base in layout `L`; an `Error` for a
    /// size the crate rejects.
    ///
    /// ```
    /// assert_eq!(mipfilter::Chain::<mipfilter::R8, mipfilter::Linear>::new_with_layout(2, 2).unwrap().required_len(), 5);
    /// ```
    pub fn new_with_layout(width: u32, height: u32) -> Result<Self, Error> {
        Ok(Chain { geometry: Geometry::new::<L>(width, height)?, marker: PhantomData })
    }

    /// This chain cut to its first `levels` levels (a partial chain,
    /// Vulkan's `mipLevels`): from 1 to [`Geometry::level_count`], else
    /// [`Error::LevelCount`]. [`Chain::build`] and [`Chain::generate`]
    /// then write these levels only, whatever the options' level count.
    ///
    /// ```
    /// use mipfilter::{Chain, Linear, R8};
    /// let chain = Chain::<R8, Linear>::new_with_layout(4, 4)?.with_level_count(2)?;
    /// assert_eq!((chain.geometry().level_count(), chain.required_len()), (2, 16 + 4));
    /// # Ok::<(), mipfilter::Error>(())
    /// ```
    pub fn with_level_count(self, levels: usize) -> Result<Self, Error> {
        let level0 = self.geometry.level_clamped(0);
        let geometry = Geometry::with_level_count::<L>(level0.width, level0.height, levels)?;
        Ok(Chain { geometry, marker: PhantomData })
    }

    /// The chain of its first `levels` levels (`None`: all); the size is
    /// checked before the level count.
    pub(crate) fn of_levels(width: u32, height: u32, levels: Option<usize>) -> Result<Self, Error> {
        Ok(Chain { geometry: Geometry::of_levels::<L>(width, height, levels)?, marker: PhantomData })
    }

    /// Texels the storage needs.
    #[inline]
    #[must_use]
    pub fn required_len(&self) -> usize {
        self.geometry.len()
    }

    /// The chain's geometry.
    ///
    /// ```
    /// assert_eq!(mipfilter::Chain::<mipfilter::R8>::new(8, 2).unwrap().geometry().level_count(), 4);
    /// ```
    #[inline]
    #[must_use]
    pub fn geometry(&self) -> &Geometry {
        &self.geometry
    }

    /// Lay a row-major base (rows `stride` texels apart) into `storage` and
    /// generate every level, as [`Texture::build`] does, keeping no borrow.
    pub fn build(&self, base: &[T], stride: usize, storage: &mut [T], options: BuildOptions) -> Result<(), Error> {
        let level0 = self.geometry.level_clamped(0);
        let (width, height) = (level0.width, level0.height);
        if storage.len() < self.geometry.len() {
            return Err(Error::StorageTooShort { needed: self.geometry.len(), got: storage.len() });
        }
        check_base(base, width, height, stride)?;
        build_chain::<T, L>(base, stride, storage, &self.geometry, options);
        Ok(())
    }

    /// Regenerate levels 1 and below of `storage` from its level 0 (after
    /// editing level 0 in place, at the indices [`Chain::texel_index`] gives).
    ///
    /// ```
    /// use mipfilter::{BuildOptions, Chain, R32F, Linear};
    /// let chain = Chain::<R32F, Linear>::new_with_layout(2, 1)?;
    /// let mut storage = vec![R32F(0.0); chain.required_len()];
    /// storage[chain.texel_index(1, 0).unwrap()] = R32F(4.0);
    /// chain.generate(&mut storage, BuildOptions::default())?;
    /// assert_eq!(chain.texture(&storage).texel(1, 0, 0), Some(R32F(2.0)));
    /// # Ok::<(), mipfilter::Error>(())
    /// ```
    pub fn generate(&self, storage: &mut [T], options: BuildOptions) -> Result<(), Error> {
        if storage.len() < self.geometry.len() {
            return Err(Error::StorageTooShort { needed: self.geometry.len(), got: storage.len() });
        }
        generate_chain::<T, L>(storage, self.geometry.levels(), options);
        Ok(())
    }

    /// Where texel `(x, y)` of level 0 lives in the storage, if it is inside.
    #[must_use]
    pub fn texel_index(&self, x: u32, y: u32) -> Option<usize> {
        let level0 = self.geometry.level(0)?;
        (x < level0.width && y < level0.height).then(|| L::texel_index(level0, x, y))
    }

    /// The storage viewed as a texture of this chain. Never fails: pass the
    /// buffer built into; texels past the end of a shorter one read as zero.
    #[inline]
    #[must_use]
    pub fn texture<'a>(&self, storage: &'a [T]) -> Texture<'a, T, L> {
        Texture { texels: storage, geometry: self.geometry, layout: PhantomData }
    }
}

impl<'a, T: Texel> Texture<'a, T> {
    /// [`Texture::build_with_layout`] in the default layout, [`Tiled`]: the
    /// texel type comes from the buffers, so nothing needs annotating.
    ///
    /// ```
    /// use mipfilter::{BuildOptions, Lod, Rgba8, Sampler, Texture, Tiled};
    /// let base = vec![Rgba8([200, 100, 50, 255]); 8 * 8];
    /// let mut storage = vec![Rgba8::default(); Tiled::required_len(8, 8)];
    /// let texture = Texture::build(&base, 8, 8, 8, &mut storage, BuildOptions::default())?;
    /// assert_eq!(Sampler::TRILINEAR.sample(&texture, [0.5, 0.5], Lod::At(2.0))[0], 200.0 / 255.0);
    /// # Ok::<(), mipfilter::Error>(())
    /// ```
    pub fn build(
        base: &[T],
        width: u32,
        height: u32,
        stride: usize,
        storage: &'a mut [T],
        options: BuildOptions,
    ) -> Result<Self, Error> {
        Self::build_with_layout(base, width, height, stride, storage, options)
    }

    /// [`Texture::generate_in_place_with_layout`] in the default layout, [`Tiled`].
    ///
    /// ```
    /// use mipfilter::{BuildOptions, Geometry, Layout, R32F, Texture, Tiled};
    /// let mut storage = vec![R32F(0.0); Tiled::required_len(2, 2)];
    /// let level0 = *Geometry::new::<Tiled>(2, 2)?.level(0).unwrap();
    /// storage[Tiled::texel_index(&level0, 1, 1)] = R32F(4.0);
    /// let texture = Texture::generate_in_place(&mut storage, 2, 2, BuildOptions::default())?;
    /// assert_eq!(texture.texel(1, 0, 0), Some(R32F(1.0)));
    /// # Ok::<(), mipfilter::Error>(())
    /// ```
    pub fn generate_in_place(
        storage: &'a mut [T],
        width: u32,
        height: u32,
        options: BuildOptions,
    ) -> Result<Self, Error> {
        Self::generate_in_place_with_layout(storage, width, height, options)
    }

    /// [`Texture::from_levels_with_layout`] in the default layout, [`Tiled`].
    ///
    /// ```
    /// use mipfilter::{R8, Texture, Tiled};
    /// let chain = vec![R8(7); Tiled::required_len(2, 2)];
    /// let texture = Texture::from_levels(&chain, 2, 2)?;
    /// assert_eq!(texture.texel(1, 0, 0), Some(R8(7)));
    /// # Ok::<(), mipfilter::Error>(())
    /// ```
    pub fn from_levels(storage: &'a [T], width: u32, height: u32) -> Result<Self, Error> {
        Self::from_levels_with_layout(storage, width, height)
    }

    /// [`Texture::from_partial_levels_with_layout`] in the default layout, [`Tiled`].
    ///
    /// ```
    /// use mipfilter::{Lod, R8, Sampler, Texture};
    /// // A 16x16 shadow-map-like image without mips: level 0 alone.
    /// let level0 = vec![R8(51); 16 * 16];
    /// let texture = Texture::from_partial_levels(&level0, 16, 16, 1)?;
    /// // A LOD past the last level reads the last level.
    /// assert_eq!(Sampler::TRILINEAR.sample(&texture, [0.3, 0.6], Lod::At(3.0))[0], 0.2);
    /// # Ok::<(), mipfilter::Error>(())
    /// ```
    pub fn from_partial_levels(storage: &'a [T], width: u32, height: u32, levels: usize) -> Result<Self, Error> {
        Self::from_partial_levels_with_layout(storage, width, height, levels)
    }
}

impl<'a, T: Texel, L: Layout> Texture<'a, T, L> {
    /// Texels a `width x height` chain of this texture type needs (0 for a
    /// size the crate rejects): asked of the type that will use the storage,
    /// so sizing and building cannot disagree on the layout.
    ///
    /// ```
    /// use mipfilter::{R8, Texture, Tiled, Linear};
    /// assert_eq!(Texture::<R8, Linear>::required_len(4, 4), 21);
    /// assert_eq!(Texture::<R8>::required_len(4, 4), Tiled::required_len(4, 4));
    /// ```
    #[must_use]
    pub const fn required_len(width: u32, height: u32) -> usize {
        crate::storage::layout::len_or_zero(crate::storage::layout::chain_len(width, height, L::TILE_LOG2))
    }

    /// Texels the first `levels` levels of a `width x height` chain need (0
    /// for a size or a level count the crate rejects): the storage of a
    /// texture built with [`BuildOptions::with_level_count`] or wrapped by
    /// [`Texture::from_partial_levels`].
    ///
    /// ```
    /// use mipfilter::{Linear, R8, Texture};
    /// assert_eq!(Texture::<R8, Linear>::required_len_partial(4, 4, 1), 16);
    /// assert_eq!(Texture::<R8, Linear>::required_len_partial(4, 4, 3), Texture::<R8, Linear>::required_len(4, 4));
    /// assert_eq!(Texture::<R8, Linear>::required_len_partial(4, 4, 4), 0); // a 4x4 chain has 3 levels
    /// ```
    #[must_use]
    pub const fn required_len_partial(width: u32, height: u32, levels: usize) -> usize {
        crate::storage::layout::len_or_zero(crate::storage::layout::prefix_len(
            width,
            height,
            L::TILE_LOG2,
            Some(levels),
        ))
    }

    /// Geometry of the first `levels` levels (`None`: all), checked against
    /// a storage length.
    fn geometry_for(width: u32, height: u32, levels: Option<usize>, storage_len: usize) -> Result<Geometry, Error> {
        let geometry = Geometry::of_levels::<L>(width, height, levels)?;
        if storage_len < geometry.len() {
            return Err(Error::StorageTooShort { needed: geometry.len(), got: storage_len });
        }
        Ok(geometry)
    }

    /// Lay a row-major `width x height` base image (rows `stride` texels apart)
    /// into `storage` and generate every mip level, in layout `L` (name it:
    /// [`Texture::build`] is this in the default layout).
    ///
    /// `storage` needs [`Tiled::required_len`] (or the layout's) texels; any
    /// beyond are left alone.
    ///
    /// ```
    /// use mipfilter::{BuildOptions, R8, Texture, Linear};
    /// let base = [R8(0), R8(255), R8(255), R8(0)];
    /// let mut storage = [R8(0); Linear::required_len(2, 2)];
    /// let texture = Texture::<R8, Linear>::build_with_layout(&base, 2, 2, 2, &mut storage, BuildOptions::default()).unwrap();
    /// assert_eq!(texture.texel(1, 0, 0), Some(R8(128))); // 127.5 rounds to even
    /// ```
    pub fn build_with_layout(
        base: &[T],
        width: u32,
        height: u32,
        stride: usize,
        storage: &'a mut [T],
        options: BuildOptions,
    ) -> Result<Self, Error> {
        let geometry = Self::geometry_for(width, height, options.level_count, storage.len())?;
        check_base(base, width, height, stride)?;
        build_chain::<T, L>(base, stride, storage, &geometry, options);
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
    pub fn generate_in_place_with_layout(
        storage: &'a mut [T],
        width: u32,
        height: u32,
        options: BuildOptions,
    ) -> Result<Self, Error> {
        let geometry = Self::geometry_for(width, height, options.level_count, storage.len())?;
        generate_chain::<T, L>(storage, geometry.levels(), options);
        Ok(Texture { texels: storage, geometry, layout: PhantomData })
    }

    /// Wrap a buffer that already holds every level in layout `L` (mips made
    /// elsewhere, or a chain built earlier). Nothing is generated.
    ///
    /// ```
    /// use mipfilter::{R8, Texture, Linear};
    /// let chain = [R8(10), R8(20), R8(30), R8(40), R8(25)]; // 2x2, then 1x1
    /// let texture = Texture::<R8, Linear>::from_levels_with_layout(&chain, 2, 2).unwrap();
    /// assert_eq!(texture.texel(1, 0, 0), Some(R8(25)));
    /// ```
    pub fn from_levels_with_layout(storage: &'a [T], width: u32, height: u32) -> Result<Self, Error> {
        let geometry = Self::geometry_for(width, height, None, storage.len())?;
        Ok(Texture { texels: storage, geometry, layout: PhantomData })
    }

    /// Wrap a buffer that holds the first `levels` levels of the chain in
    /// layout `L` (a partial chain, Vulkan's `mipLevels`; 1 for level 0
    /// alone): from 1 to [`level_count`](crate::level_count)`(width, height)`,
    /// else [`Error::LevelCount`]; the storage needs
    /// [`Texture::required_len_partial`] texels. Sampling never reads past
    /// the last level: LODs beyond it read it, as for a full chain.
    ///
    /// ```
    /// use mipfilter::{R8, Texture, Linear};
    /// let level0 = [R8(10), R8(20), R8(30), R8(40)];
    /// let texture = Texture::<R8, Linear>::from_partial_levels_with_layout(&level0, 2, 2, 1)?;
    /// assert_eq!((texture.level_count(), texture.texel(1, 0, 0)), (1, None));
    /// # Ok::<(), mipfilter::Error>(())
    /// ```
    pub fn from_partial_levels_with_layout(
        storage: &'a [T],
        width: u32,
        height: u32,
        levels: usize,
    ) -> Result<Self, Error> {
        let geometry = Self::geometry_for(width, height, Some(levels), storage.len())?;
        Ok(Texture { texels: storage, geometry, layout: PhantomData })
    }

    /// Level-0 texel-space `[x, y]` (texel `(i, j)`'s value at the point
    /// `(i, j)`, no half-texel offset) as the normalised `[u, v]` the
    /// [`Sampler`](crate::Sampler) takes: `((x + 0.5) / W, (y + 0.5) / H)`.
    ///
    /// ```
    /// use mipfilter::{BuildOptions, Lod, R32F, Sampler, Texture, Tiled};
    /// let mut storage = [R32F(0.0); Tiled::required_len(2, 1)];
    /// let texture = Texture::<R32F>::build(&[R32F(0.0), R32F(10.0)], 2, 1, 2, &mut storage, BuildOptions::default())?;
    /// assert_eq!(texture.to_uv([0.25, 0.0]), [0.375, 0.5]);
    /// assert_eq!(Sampler::BILINEAR.sample(&texture, texture.to_uv([0.25, 0.0]), Lod::Base)[0], 2.5);
    /// # Ok::<(), mipfilter::Error>(())
    /// ```
    #[inline]
    #[must_use]
    pub fn to_uv(&self, [x, y]: [f32; 2]) -> [f32; 2] {
        [(x + 0.5) / self.width() as f32, (y + 0.5) / self.height() as f32]
    }

    /// A derivative in level-0 texels per pixel as one in `[u, v]` per
    /// pixel: `(dx / W, dy / H)` (for [`Lod::Grad`](crate::Lod::Grad) at a
    /// [`Texture::to_uv`] point).
    ///
    /// ```
    /// # use mipfilter::{BuildOptions, R32F, Texture, Tiled};
    /// # let mut storage = [R32F(0.0); Tiled::required_len(2, 1)];
    /// # let texture = Texture::<R32F>::build(&[R32F(0.0), R32F(10.0)], 2, 1, 2, &mut storage, BuildOptions::default())?;
    /// assert_eq!(texture.to_uv_derivative([2.0, 1.0]), [1.0, 1.0]); // 2x1 texels
    /// # Ok::<(), mipfilter::Error>(())
    /// ```
    #[inline]
    #[must_use]
    pub fn to_uv_derivative(&self, [dx, dy]: [f32; 2]) -> [f32; 2] {
        [dx / self.width() as f32, dy / self.height() as f32]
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
    /// # let t = Texture::<R32F, Linear>::build_with_layout(&base, 2, 2, 2, &mut storage, BuildOptions::default()).unwrap();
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
    /// # let t = Texture::<R32F, Linear>::build_with_layout(&base, 2, 2, 2, &mut storage, BuildOptions::default()).unwrap();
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
    /// # let t = Texture::<R32F, Linear>::build_with_layout(&base, 2, 2, 2, &mut storage, BuildOptions::default()).unwrap();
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
    /// # let t = Texture::<R32F, Linear>::build_with_layout(&base, 2, 2, 2, &mut storage, BuildOptions::default()).unwrap();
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
    /// # let t = Texture::<R32F, Linear>::build_with_layout(&base, 2, 2, 2, &mut storage, BuildOptions::default()).unwrap();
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

//! Texture arrays (spec section 14): `layers` mip chains of one size, one
//! after another in one buffer. A layer is a [`Texture`], so every filter
//! and entry point of the 2D API samples it; the array only adds the layer
//! coordinate's rule ([`layer_index`]) and the batches whose samples pick
//! their own layers.

use crate::error::Error;
use crate::format::texel::Texel;
use crate::storage::build::BuildOptions;
use crate::storage::layout::{Geometry, Layout, Tiled, level_count};
use crate::storage::texture::{Chain, Texture, check_stacked_base, summary};

/// The most layers an array holds (Vulkan's `maxImageArrayLayers` minimum).
pub const MAX_LAYERS: u32 = 2048;

/// The layer a layer coordinate selects (Vulkan, "Texel Coordinate
/// Systems"): `clamp(round_ties_even(coordinate), 0, layers - 1)`; a NaN
/// coordinate selects layer 0, infinities the first or last layer.
///
/// ```
/// use mipfilter::layer_index;
/// assert_eq!(layer_index(1.5, 4), 2); // ties to even
/// assert_eq!(layer_index(2.5, 4), 2);
/// assert_eq!(layer_index(-3.0, 4), 0);
/// assert_eq!(layer_index(f32::INFINITY, 4), 3);
/// assert_eq!(layer_index(f32::NAN, 4), 0);
/// ```
#[inline]
#[must_use]
pub fn layer_index(coordinate: f32, layers: u32) -> u32 {
    let last = layers.saturating_sub(1);
    let rounded = libm::rintf(coordinate);
    if rounded >= last as f32 {
        last
    } else if rounded > 0.0 {
        // 0 < rounded < last <= 2^32: exact and in range.
        rounded as u32
    } else {
        // Negative, zero or NaN.
        0
    }
}

/// `layers * per_layer` texels, or `Error::SizeOverflow` (32-bit targets).
fn array_len(per_layer: usize, layers: u32, width: u32, height: u32) -> Result<usize, Error> {
    per_layer.checked_mul(layers as usize).ok_or(Error::SizeOverflow { width, height })
}

/// The layer count checked against 1..=[`MAX_LAYERS`].
pub(crate) fn check_layers(layers: u32) -> Result<(), Error> {
    if layers == 0 || layers > MAX_LAYERS {
        return Err(Error::LayerCount { layers, max: MAX_LAYERS });
    }
    Ok(())
}

/// A texture array: `layers` mip chains of one `width x height` size, layer
/// `k`'s chain at texels `k * layer_len ..`, in one buffer the caller owns.
///
/// ```
/// use mipfilter::{BuildOptions, Lod, Lods, R8, Sampler, TextureArray, Tiled};
/// // Two 2x2 layers, stacked: layer 0 black, layer 1 white.
/// let base = [[R8(0); 4], [R8(255); 4]].concat();
/// let mut storage = vec![R8(0); TextureArray::<R8, Tiled>::required_len(2, 2, 2)];
/// let array = TextureArray::<R8>::build(&base, 2, 2, 2, 2, &mut storage, BuildOptions::default())?;
/// // Any 2D entry point samples the layer a coordinate selects.
/// assert_eq!(Sampler::BILINEAR.sample(&array.layer_at(0.7), [0.5, 0.5], Lod::Base)[0], 1.0);
/// let mut out = [[0.0; 4]; 2];
/// Sampler::BILINEAR.sample_batch(&array, &[[0.5, 0.5, 0.0], [0.5, 0.5, 1.0]], Lods::Base, &mut out)?;
/// assert_eq!((out[0][0], out[1][0]), (0.0, 1.0));
/// # Ok::<(), mipfilter::Error>(())
/// ```
pub struct TextureArray<'a, T: Texel, L: Layout = Tiled> {
    texels: &'a [T],
    chain: Chain<T, L>,
    layers: u32,
}

impl<T: Texel, L: Layout> Clone for TextureArray<'_, T, L> {
    fn clone(&self) -> Self {
        *self
    }
}
impl<T: Texel, L: Layout> Copy for TextureArray<'_, T, L> {}

impl<T: Texel, L: Layout> core::fmt::Debug for TextureArray<'_, T, L> {
    /// A summary (size, format, layout, levels, layers), never the texels.
    fn fmt(&self, f: &mut core::fmt::Formatter<'_>) -> core::fmt::Result {
        summary::<T, L>(f, "TextureArray", self.chain.geometry())?;
        write!(f, " x {} layers", self.layers)
    }
}

/// The shape of an array without its storage: a chain and a layer count,
/// checked. Shared by the borrowed and owning arrays and the cube maps.
#[derive(Clone, Copy)]
pub(crate) struct ArrayShape<T: Texel, L: Layout> {
    pub(crate) chain: Chain<T, L>,
    pub(crate) layers: u32,
    pub(crate) len: usize,
}

impl<T: Texel, L: Layout> ArrayShape<T, L> {
    /// The shape of `layers` chains of their first `levels` levels (`None`:
    /// the full chain); the size is checked first, then the level count,
    /// then the layer count.
    pub(crate) fn new(width: u32, height: u32, layers: u32, levels: Option<usize>) -> Result<Self, Error> {
        let chain = Chain::<T, L>::of_levels(width, height, levels)?;
        check_layers(layers)?;
        let len = array_len(chain.required_len(), layers, width, height)?;
        Ok(ArrayShape { chain, layers, len })
    }

    /// Texels of one layer's chain.
    #[inline]
    pub(crate) fn layer_len(&self) -> usize {
        self.chain.required_len()
    }

    /// The stacked base images checked ([`check_stacked_base`]); returns
    /// how far apart the layers' images are.
    pub(crate) fn check_base(&self, base: &[T], stride: usize) -> Result<usize, Error> {
        let level0 = self.chain.geometry().level_clamped(0);
        check_stacked_base(base, level0.width, level0.height, self.layers, stride)
    }

    /// Check the storage and the base, then build every layer.
    pub(crate) fn build(
        &self,
        base: &[T],
        stride: usize,
        storage: &mut [T],
        options: BuildOptions,
    ) -> Result<(), Error> {
        self.check_storage(storage.len())?;
        let layer_base = self.check_base(base, stride)?;
        for (k, layer) in storage.chunks_exact_mut(self.layer_len()).take(self.layers as usize).enumerate() {
            self.chain.build(&base[k * layer_base..], stride, layer, options)?;
        }
        Ok(())
    }

    /// Regenerate every layer's levels below 0 from its level 0.
    pub(crate) fn generate(&self, storage: &mut [T], options: BuildOptions) -> Result<(), Error> {
        self.check_storage(storage.len())?;
        for layer in storage.chunks_exact_mut(self.layer_len()).take(self.layers as usize) {
            self.chain.generate(layer, options)?;
        }
        Ok(())
    }

    pub(crate) fn check_storage(&self, got: usize) -> Result<(), Error> {
        if got < self.len {
            return Err(Error::StorageTooShort { needed: self.len, got });
        }
        Ok(())
    }

    pub(crate) fn view<'a>(&self, texels: &'a [T]) -> TextureArray<'a, T, L> {
        TextureArray { texels, chain: self.chain, layers: self.layers }
    }
}

impl<'a, T: Texel> TextureArray<'a, T> {
    /// [`TextureArray::build_with_layout`] in the default layout, [`Tiled`].
    ///
    /// ```
    /// use mipfilter::{BuildOptions, R8, TextureArray, Tiled};
    /// let layers = [R8(10), R8(10), R8(10), R8(10), R8(90), R8(90), R8(90), R8(90)]; // two 2x2
    /// let mut storage = vec![R8(0); 2 * Tiled::required_len(2, 2)]; // two layers' chains
    /// let array = TextureArray::build(&layers, 2, 2, 2, 2, &mut storage, BuildOptions::default())?;
    /// assert_eq!(array.layer(1).unwrap().texel(1, 0, 0), Some(R8(90)));
    /// # Ok::<(), mipfilter::Error>(())
    /// ```
    pub fn build(
        base: &[T],
        width: u32,
        height: u32,
        layers: u32,
        stride: usize,
        storage: &'a mut [T],
        options: BuildOptions,
    ) -> Result<Self, Error> {
        Self::build_with_layout(base, width, height, layers, stride, storage, options)
    }

    /// [`TextureArray::generate_in_place_with_layout`] in the default layout, [`Tiled`].
    ///
    /// ```
    /// use mipfilter::{BuildOptions, R8, TextureArray, Tiled};
    /// let mut storage = vec![R8(50); 3 * Tiled::required_len(2, 2)];
    /// let array = TextureArray::generate_in_place(&mut storage, 2, 2, 3, BuildOptions::default())?;
    /// assert_eq!(array.layer(2).unwrap().texel(1, 0, 0), Some(R8(50)));
    /// # Ok::<(), mipfilter::Error>(())
    /// ```
    pub fn generate_in_place(
        storage: &'a mut [T],
        width: u32,
        height: u32,
        layers: u32,
        options: BuildOptions,
    ) -> Result<Self, Error> {
        Self::generate_in_place_with_layout(storage, width, height, layers, options)
    }

    /// [`TextureArray::from_levels_with_layout`] in the default layout, [`Tiled`].
    ///
    /// ```
    /// use mipfilter::{R8, TextureArray};
    /// let texels = [R8(10), R8(20)]; // two 1x1 layers
    /// let array = TextureArray::from_levels(&texels, 1, 1, 2)?;
    /// assert_eq!(array.layer(1).unwrap().texel(0, 0, 0), Some(R8(20)));
    /// # Ok::<(), mipfilter::Error>(())
    /// ```
    pub fn from_levels(storage: &'a [T], width: u32, height: u32, layers: u32) -> Result<Self, Error> {
        Self::from_levels_with_layout(storage, width, height, layers)
    }

    /// [`TextureArray::from_partial_levels_with_layout`] in the default layout, [`Tiled`].
    ///
    /// ```
    /// use mipfilter::{R8, TextureArray};
    /// let texels = [[R8(10); 256], [R8(20); 256]].concat(); // two 16x16 layers, level 0 alone
    /// let array = TextureArray::from_partial_levels(&texels, 16, 16, 2, 1)?;
    /// assert_eq!(array.layer(1).unwrap().texel(0, 3, 3), Some(R8(20)));
    /// # Ok::<(), mipfilter::Error>(())
    /// ```
    pub fn from_partial_levels(
        storage: &'a [T],
        width: u32,
        height: u32,
        layers: u32,
        levels: usize,
    ) -> Result<Self, Error> {
        Self::from_partial_levels_with_layout(storage, width, height, layers, levels)
    }
}

impl<'a, T: Texel, L: Layout> TextureArray<'a, T, L> {
    /// Texels an array of `layers` `width x height` chains needs (0 for a
    /// size or layer count the crate rejects).
    ///
    /// ```
    /// use mipfilter::{R8, TextureArray, Linear};
    /// assert_eq!(TextureArray::<R8, Linear>::required_len(4, 4, 3), 3 * 21);
    /// assert_eq!(TextureArray::<R8, Linear>::required_len(4, 4, 0), 0);
    /// ```
    #[must_use]
    pub const fn required_len(width: u32, height: u32, layers: u32) -> usize {
        Self::required_len_partial(width, height, layers, level_count(width, height))
    }

    /// Texels an array of `layers` chains of their first `levels` levels
    /// needs (0 for a size, layer count or level count the crate rejects).
    ///
    /// ```
    /// use mipfilter::{R8, TextureArray, Linear};
    /// assert_eq!(TextureArray::<R8, Linear>::required_len_partial(4, 4, 3, 1), 3 * 16);
    /// assert_eq!(TextureArray::<R8, Linear>::required_len_partial(4, 4, 3, 0), 0);
    /// ```
    #[must_use]
    pub const fn required_len_partial(width: u32, height: u32, layers: u32, levels: usize) -> usize {
        if layers == 0 || layers > MAX_LAYERS {
            return 0;
        }
        match Texture::<T, L>::required_len_partial(width, height, levels).checked_mul(layers as usize) {
            Some(len) => len,
            None => 0,
        }
    }

    /// Lay `layers` row-major base images into `storage` and generate every
    /// level of every layer, in layout `L` ([`TextureArray::build`] in the
    /// default layout). Layer `k`'s image starts at texel
    /// `k * stride * height` of `base` (the images stacked), rows `stride`
    /// texels apart.
    ///
    /// ```
    /// use mipfilter::{BuildOptions, Error, R8, TextureArray};
    /// let mut storage = vec![R8(0); 64];
    /// let none = TextureArray::<R8>::build(&[], 2, 2, 0, 2, &mut storage, BuildOptions::default());
    /// assert!(matches!(none, Err(Error::LayerCount { layers: 0, .. })));
    /// ```
    pub fn build_with_layout(
        base: &[T],
        width: u32,
        height: u32,
        layers: u32,
        stride: usize,
        storage: &'a mut [T],
        options: BuildOptions,
    ) -> Result<Self, Error> {
        let shape = ArrayShape::<T, L>::new(width, height, layers, options.level_count)?;
        shape.build(base, stride, storage, options)?;
        Ok(shape.view(storage))
    }

    /// Generate levels 1 and below of every layer from the level 0 the
    /// caller wrote into each layer's chain (layer `k` at texel
    /// `k * layer_len()`, indices as [`Chain::texel_index`] gives them).
    pub fn generate_in_place_with_layout(
        storage: &'a mut [T],
        width: u32,
        height: u32,
        layers: u32,
        options: BuildOptions,
    ) -> Result<Self, Error> {
        let shape = ArrayShape::<T, L>::new(width, height, layers, options.level_count)?;
        shape.generate(storage, options)?;
        Ok(shape.view(storage))
    }

    /// Wrap a buffer that already holds every level of every layer.
    ///
    /// ```
    /// use mipfilter::{R8, TextureArray, Linear};
    /// let texels = [R8(10), R8(20)]; // two 1x1 layers
    /// let array = TextureArray::<R8, Linear>::from_levels_with_layout(&texels, 1, 1, 2)?;
    /// assert_eq!(array.layer(1).unwrap().texel(0, 0, 0), Some(R8(20)));
    /// # Ok::<(), mipfilter::Error>(())
    /// ```
    pub fn from_levels_with_layout(storage: &'a [T], width: u32, height: u32, layers: u32) -> Result<Self, Error> {
        let shape = ArrayShape::<T, L>::new(width, height, layers, None)?;
        shape.check_storage(storage.len())?;
        Ok(shape.view(storage))
    }

    /// Wrap a buffer that holds the first `levels` levels of every layer's
    /// chain (a partial chain, Vulkan's `mipLevels`; layer `k` at texel
    /// `k * layer_len()`): from 1 to the full chain, else
    /// [`Error::LevelCount`]; the storage needs
    /// [`TextureArray::required_len_partial`] texels.
    ///
    /// ```
    /// use mipfilter::{R8, TextureArray, Linear};
    /// let texels = [[R8(10); 4], [R8(20); 4]].concat(); // two 2x2 layers, level 0 alone
    /// let array = TextureArray::<R8, Linear>::from_partial_levels_with_layout(&texels, 2, 2, 2, 1)?;
    /// assert_eq!((array.level_count(), array.layer(1).unwrap().texel(0, 1, 1)), (1, Some(R8(20))));
    /// # Ok::<(), mipfilter::Error>(())
    /// ```
    pub fn from_partial_levels_with_layout(
        storage: &'a [T],
        width: u32,
        height: u32,
        layers: u32,
        levels: usize,
    ) -> Result<Self, Error> {
        let shape = ArrayShape::<T, L>::new(width, height, layers, Some(levels))?;
        shape.check_storage(storage.len())?;
        Ok(shape.view(storage))
    }

    /// How many layers.
    #[inline]
    #[must_use]
    pub fn layers(&self) -> u32 {
        self.layers
    }

    /// Width of level 0.
    #[inline]
    #[must_use]
    pub fn width(&self) -> u32 {
        self.chain.geometry().level_clamped(0).width
    }

    /// Height of level 0.
    #[inline]
    #[must_use]
    pub fn height(&self) -> u32 {
        self.chain.geometry().level_clamped(0).height
    }

    /// Levels of each layer's chain.
    #[inline]
    #[must_use]
    pub fn level_count(&self) -> usize {
        self.chain.geometry().level_count()
    }

    /// One layer's chain geometry (every layer has the same).
    #[inline]
    #[must_use]
    pub fn geometry(&self) -> &Geometry {
        self.chain.geometry()
    }

    /// Texels of one layer's chain: layer `k` starts at `k * layer_len()`.
    #[inline]
    #[must_use]
    pub fn layer_len(&self) -> usize {
        self.chain.required_len()
    }

    /// The whole buffer.
    #[inline]
    #[must_use]
    pub fn texels(&self) -> &'a [T] {
        self.texels
    }

    /// Layer `index` as a texture, `None` past the last layer.
    ///
    /// ```
    /// # use mipfilter::{R8, TextureArray, Linear};
    /// # let array = TextureArray::<R8, Linear>::from_levels_with_layout(&[R8(1), R8(2)], 1, 1, 2).unwrap();
    /// assert!(array.layer(2).is_none());
    /// ```
    #[inline]
    #[must_use]
    pub fn layer(&self, index: u32) -> Option<Texture<'a, T, L>> {
        (index < self.layers).then(|| self.layer_unchecked(index))
    }

    /// The layer a layer coordinate selects ([`layer_index`]) as a texture:
    /// pass it to any [`Sampler`](crate::Sampler) entry point.
    ///
    /// ```
    /// # use mipfilter::{R8, TextureArray, Linear};
    /// # let array = TextureArray::<R8, Linear>::from_levels_with_layout(&[R8(1), R8(2)], 1, 1, 2).unwrap();
    /// assert_eq!(array.layer_at(0.5).texel(0, 0, 0), Some(R8(1))); // 0.5 rounds to 0
    /// assert_eq!(array.layer_at(9.0).texel(0, 0, 0), Some(R8(2)));
    /// ```
    #[inline]
    #[must_use]
    pub fn layer_at(&self, coordinate: f32) -> Texture<'a, T, L> {
        self.layer_unchecked(layer_index(coordinate, self.layers))
    }

    /// `layers` layers of `like`'s chain over `texels` (a sub-range of
    /// `like`'s buffer: its shape is already checked).
    pub(crate) fn from_parts(texels: &'a [T], like: Self, layers: u32) -> Self {
        TextureArray { texels, chain: like.chain, layers }
    }

    /// Texel `(x, y)` (in range) of `level` of layer `layer`; zero past the
    /// buffer's end (never a panic).
    #[inline]
    pub(crate) fn texel_of_layer(&self, layer: u32, level: &crate::storage::layout::Level, x: u32, y: u32) -> T {
        let index = (layer as usize).saturating_mul(self.layer_len()).saturating_add(L::texel_index(level, x, y));
        self.texels.get(index).copied().unwrap_or_else(T::zeroed)
    }

    /// Layer `index < layers` (a shorter buffer than checked at construction
    /// cannot exist; texels past its end would read as zero).
    #[inline]
    pub(crate) fn layer_unchecked(&self, index: u32) -> Texture<'a, T, L> {
        let len = self.layer_len();
        let start = (index as usize).saturating_mul(len).min(self.texels.len());
        let end = start.saturating_add(len).min(self.texels.len());
        self.chain.texture(&self.texels[start..end])
    }
}

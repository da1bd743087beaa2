//! `Sampler`: a small `Copy` description of how to filter. The settings only:
//! the sampling entry points are in `sample/`, above the kernels, so that
//! the level-of-detail code below them can read these settings.

use crate::sampler::lod_math::LodRange;
use crate::sampler::wrap::Wrap;
use wide::f32x4;

/// Filter within one level.
///
/// ```
/// assert_ne!(mipfilter::Filter::Nearest, mipfilter::Filter::Linear);
/// ```
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq, Hash)]
pub enum Filter {
    /// The texel containing the point.
    Nearest,
    /// Bilinear: the four nearest texels, weighted (spec section 3).
    #[default]
    Linear,
}

/// How levels are chosen and combined when minifying (GL's mip modes).
///
/// ```
/// assert_eq!(mipfilter::MipMode::default(), mipfilter::MipMode::Linear);
/// ```
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq, Hash)]
pub enum MipMode {
    /// No mipmapping: level 0 always.
    None,
    /// The one nearest level (`ceil(lambda + 0.5) - 1`, Vulkan's rounding).
    Nearest,
    /// Blend the two nearest levels by the fraction of lambda: with
    /// `Filter::Linear` this is trilinear.
    #[default]
    Linear,
}

/// What `sample_grad` does with an anisotropic footprint.
///
/// ```
/// use mipfilter::{Anisotropy, Sampler};
/// let s = Sampler::anisotropic(16.0).with_anisotropy(Anisotropy::Ewa);
/// assert_eq!(s.anisotropy(), Anisotropy::Ewa);
/// ```
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq, Hash)]
pub enum Anisotropy {
    /// Vulkan's formulation (spec section 7): `N` trilinear taps along the
    /// major axis, `N` adapting to the footprint up to `max_anisotropy`.
    #[default]
    Footprint,
    /// Elliptical weighted average (Heckbert 1989, as in pbrt): a Gaussian
    /// over the footprint ellipse on the two nearest levels. Slower, smoother.
    Ewa,
}

/// The arithmetic of the filters (spec section 7a).
///
/// ```
/// use mipfilter::{Precision, Sampler};
/// assert_eq!(Sampler::TRILINEAR.precision(), Precision::F32);
/// let gpu = Sampler::TRILINEAR.with_precision(Precision::Gpu8);
/// assert_eq!(gpu.precision(), Precision::Gpu8);
/// ```
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq, Hash)]
pub enum Precision {
    /// `f32` weights and blends: the reference's arithmetic (the default).
    #[default]
    F32,
    /// What GPUs compute for the 8-bit formats (`Rgba8`, `Rgba8Srgb`, `R8`):
    /// bilinear weights and the trilinear blend weight quantised to 8 bits,
    /// integer blending (sRGB colour decoded through a table to 12-bit
    /// linear), the border clamped to `[0, 1]`. Within 1/255 of the `f32`
    /// result per channel (plus the sRGB table's rounding). Other formats,
    /// and EWA, ignore it.
    Gpu8,
}

/// How to filter a texture: filters, mip mode, wrap per axis, border colour,
/// anisotropy and LOD controls. Small and `Copy`; build one with the presets
/// and the `with_*` methods, which sanitise every value (NaN settings become
/// the defaults, out-of-range ones are clamped), so any `Sampler` is valid.
///
/// ```
/// use mipfilter::{Sampler, Wrap, Filter};
/// let sampler = Sampler::TRILINEAR.with_wrap(Wrap::ClampToEdge, Wrap::Repeat).with_lod_bias(-0.5);
/// assert_eq!(sampler.wrap(), (Wrap::ClampToEdge, Wrap::Repeat));
/// assert_eq!(sampler.min_filter(), Filter::Linear);
/// assert_eq!(sampler.lod_bias(), -0.5);
/// ```
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Sampler {
    mag_filter: Filter,
    min_filter: Filter,
    mip_mode: MipMode,
    wrap_u: Wrap,
    wrap_v: Wrap,
    wrap_w: Wrap,
    border: [f32; 4],
    max_anisotropy: f32,
    anisotropy: Anisotropy,
    lod_bias: f32,
    min_lod: f32,
    max_lod: f32,
    precision: Precision,
    offset: [i8; 3],
    compare: CompareOp,
}

/// The largest LOD bias and |LOD clamp| accepted (Vulkan's `maxSamplerLodBias`
/// is typically 15; levels never exceed 17).
pub const MAX_LOD: f32 = 1000.0;

/// A depth comparison (Vulkan `VkCompareOp`): `passes(reference, depth)` is
/// `reference OP depth`, IEEE comparisons (so a NaN on either side passes
/// only `NotEqual` and `Always`).
///
/// ```
/// use mipfilter::CompareOp;
/// assert!(CompareOp::LessOrEqual.passes(0.5, 0.5));
/// assert!(!CompareOp::Less.passes(0.5, 0.5));
/// assert!(CompareOp::NotEqual.passes(f32::NAN, 0.5));
/// ```
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq, Hash)]
pub enum CompareOp {
    /// Never passes (0).
    Never,
    /// `reference < depth`.
    Less,
    /// `reference == depth`.
    Equal,
    /// `reference <= depth` (the default: lit where the reference is not
    /// behind the stored depth).
    #[default]
    LessOrEqual,
    /// `reference > depth`.
    Greater,
    /// `reference != depth`.
    NotEqual,
    /// `reference >= depth`.
    GreaterOrEqual,
    /// Always passes (1).
    Always,
}

impl CompareOp {
    /// Every operator, in Vulkan's order.
    ///
    /// ```
    /// assert_eq!(mipfilter::CompareOp::ALL.len(), 8);
    /// ```
    pub const ALL: [CompareOp; 8] = [
        CompareOp::Never,
        CompareOp::Less,
        CompareOp::Equal,
        CompareOp::LessOrEqual,
        CompareOp::Greater,
        CompareOp::NotEqual,
        CompareOp::GreaterOrEqual,
        CompareOp::Always,
    ];

    /// Whether `reference OP depth` holds.
    ///
    /// ```
    /// assert!(mipfilter::CompareOp::Greater.passes(0.7, 0.2));
    /// ```
    #[inline]
    #[must_use]
    pub fn passes(self, reference: f32, depth: f32) -> bool {
        self.test(reference, depth)
    }

    /// `reference OP depth` for one value or four lanes: the operator table,
    /// written once for the reference and the kernels.
    #[inline(always)]
    pub(crate) fn test<F: Comparisons>(self, reference: F, depth: F) -> F::Mask {
        match self {
            CompareOp::Never => F::never(),
            CompareOp::Less => reference.lt(depth),
            CompareOp::Equal => reference.eq(depth),
            CompareOp::LessOrEqual => reference.le(depth),
            CompareOp::Greater => reference.gt(depth),
            CompareOp::NotEqual => reference.ne(depth),
            CompareOp::GreaterOrEqual => reference.ge(depth),
            CompareOp::Always => F::always(),
        }
    }
}

/// The IEEE comparisons [`CompareOp`] is made of, for one `f32` (a `bool`)
/// and for four lanes (an all-bits mask per lane).
pub(crate) trait Comparisons: Copy {
    type Mask;
    fn never() -> Self::Mask;
    fn always() -> Self::Mask;
    fn lt(self, other: Self) -> Self::Mask;
    fn le(self, other: Self) -> Self::Mask;
    fn eq(self, other: Self) -> Self::Mask;
    fn ne(self, other: Self) -> Self::Mask;
    fn gt(self, other: Self) -> Self::Mask;
    fn ge(self, other: Self) -> Self::Mask;
}

impl Comparisons for f32 {
    type Mask = bool;
    #[inline(always)]
    fn never() -> bool {
        false
    }
    #[inline(always)]
    fn always() -> bool {
        true
    }
    #[inline(always)]
    fn lt(self, other: f32) -> bool {
        self < other
    }
    #[inline(always)]
    fn le(self, other: f32) -> bool {
        self <= other
    }
    #[inline(always)]
    fn eq(self, other: f32) -> bool {
        self == other
    }
    #[inline(always)]
    fn ne(self, other: f32) -> bool {
        self != other
    }
    #[inline(always)]
    fn gt(self, other: f32) -> bool {
        self > other
    }
    #[inline(always)]
    fn ge(self, other: f32) -> bool {
        self >= other
    }
}

impl Comparisons for f32x4 {
    type Mask = f32x4;
    #[inline(always)]
    fn never() -> f32x4 {
        f32x4::ZERO
    }
    #[inline(always)]
    fn always() -> f32x4 {
        f32x4::splat(f32::from_bits(u32::MAX))
    }
    #[inline(always)]
    fn lt(self, other: f32x4) -> f32x4 {
        self.simd_lt(other)
    }
    #[inline(always)]
    fn le(self, other: f32x4) -> f32x4 {
        self.simd_le(other)
    }
    #[inline(always)]
    fn eq(self, other: f32x4) -> f32x4 {
        self.simd_eq(other)
    }
    #[inline(always)]
    fn ne(self, other: f32x4) -> f32x4 {
        self.simd_ne(other)
    }
    #[inline(always)]
    fn gt(self, other: f32x4) -> f32x4 {
        self.simd_gt(other)
    }
    #[inline(always)]
    fn ge(self, other: f32x4) -> f32x4 {
        self.simd_ge(other)
    }
}

/// The smallest constant texel offset (Vulkan's `minTexelOffset` is at most -8).
pub const MIN_TEXEL_OFFSET: i32 = -8;

/// The largest constant texel offset (Vulkan's `maxTexelOffset` is at least 7).
pub const MAX_TEXEL_OFFSET: i32 = 7;

/// The largest magnitude of a border colour channel; keeps `0 * border` finite.
pub const MAX_BORDER: f32 = 1.0e18;

impl Default for Sampler {
    fn default() -> Self {
        Sampler::TRILINEAR
    }
}

/// A texel offset clamped to `MIN_TEXEL_OFFSET..=MAX_TEXEL_OFFSET`.
const fn clamp_offset(d: i32) -> i8 {
    // In -8..=7 after the clamp: the cast is exact.
    (if d < MIN_TEXEL_OFFSET {
        MIN_TEXEL_OFFSET
    } else if d > MAX_TEXEL_OFFSET {
        MAX_TEXEL_OFFSET
    } else {
        d
    }) as i8
}

/// `x` if it is not NaN, else `fallback`, then clamped to `[lo, hi]`.
#[inline]
const fn sanitize(x: f32, fallback: f32, lo: f32, hi: f32) -> f32 {
    if x.is_nan() { fallback } else { x.max(lo).min(hi) }
}

impl Sampler {
    /// Nearest within level 0, no mipmapping, repeat.
    pub const NEAREST: Sampler = Sampler::new(Filter::Nearest, Filter::Nearest, MipMode::None);
    /// Bilinear within level 0, no mipmapping, repeat.
    pub const BILINEAR: Sampler = Sampler::new(Filter::Linear, Filter::Linear, MipMode::None);
    /// Trilinear: bilinear within levels, blended between the two nearest.
    pub const TRILINEAR: Sampler = Sampler::new(Filter::Linear, Filter::Linear, MipMode::Linear);

    /// A sampler with these filters, repeat on both axes, transparent black
    /// border, no anisotropy, no bias, LOD unclamped (`[0, MAX_LOD]`).
    ///
    /// ```
    /// use mipfilter::{Filter, MipMode, Sampler};
    /// const S: Sampler = Sampler::new(Filter::Linear, Filter::Nearest, MipMode::Nearest);
    /// assert_eq!(S.mip_mode(), MipMode::Nearest);
    /// ```
    #[must_use]
    pub const fn new(mag_filter: Filter, min_filter: Filter, mip_mode: MipMode) -> Self {
        Sampler {
            mag_filter,
            min_filter,
            mip_mode,
            wrap_u: Wrap::Repeat,
            wrap_v: Wrap::Repeat,
            wrap_w: Wrap::Repeat,
            border: [0.0; 4],
            max_anisotropy: 1.0,
            anisotropy: Anisotropy::Footprint,
            lod_bias: 0.0,
            min_lod: 0.0,
            max_lod: MAX_LOD,
            precision: Precision::F32,
            offset: [0, 0, 0],
            compare: CompareOp::LessOrEqual,
        }
    }

    /// Trilinear with anisotropic filtering up to `max_anisotropy` (1 to 16).
    /// Every builder is a `const fn`, so a configured sampler can be a `const`.
    ///
    /// Bit-identical across entry points: `sample` and `sample_batch` with
    /// derivatives, `quad` and `quad_batch` sum one footprint's taps in the
    /// same order (docs/spec.md section 7), so the same point and
    /// derivatives give the same bits through each, in every build.
    ///
    /// ```
    /// use mipfilter::{Sampler, Wrap};
    /// const TERRAIN: Sampler = Sampler::anisotropic(8.0).with_wrap(Wrap::Repeat, Wrap::ClampToEdge).with_lod_bias(-0.25);
    /// assert_eq!(TERRAIN.max_anisotropy(), 8.0);
    /// assert_eq!(mipfilter::Sampler::anisotropic(32.0).max_anisotropy(), 16.0);
    /// ```
    #[must_use]
    pub const fn anisotropic(max_anisotropy: f32) -> Self {
        Sampler::TRILINEAR.with_max_anisotropy(max_anisotropy)
    }

    /// Set the magnification and minification filters.
    ///
    /// ```
    /// use mipfilter::{Filter, Sampler};
    /// let s = Sampler::TRILINEAR.with_filters(Filter::Nearest, Filter::Linear);
    /// assert_eq!(s.mag_filter(), Filter::Nearest);
    /// ```
    #[must_use]
    pub const fn with_filters(mut self, mag_filter: Filter, min_filter: Filter) -> Self {
        self.mag_filter = mag_filter;
        self.min_filter = min_filter;
        self
    }

    /// Set the mip mode.
    ///
    /// ```
    /// use mipfilter::{MipMode, Sampler};
    /// assert_eq!(Sampler::BILINEAR.with_mip_mode(MipMode::Nearest).mip_mode(), MipMode::Nearest);
    /// ```
    #[must_use]
    pub const fn with_mip_mode(mut self, mip_mode: MipMode) -> Self {
        self.mip_mode = mip_mode;
        self
    }

    /// Set the wrap mode of each axis.
    ///
    /// ```
    /// use mipfilter::{Sampler, Wrap};
    /// assert_eq!(Sampler::BILINEAR.with_wrap(Wrap::ClampToBorder, Wrap::Repeat).wrap().0, Wrap::ClampToBorder);
    /// ```
    #[must_use]
    pub const fn with_wrap(mut self, wrap_u: Wrap, wrap_v: Wrap) -> Self {
        self.wrap_u = wrap_u;
        self.wrap_v = wrap_v;
        self
    }

    /// Set the border colour (linear RGBA) read under `ClampToBorder`. NaN
    /// channels become 0; magnitudes are clamped to [`MAX_BORDER`].
    ///
    /// ```
    /// let s = mipfilter::Sampler::BILINEAR.with_border([1.0, f32::NAN, 0.0, 1.0]);
    /// assert_eq!(s.border(), [1.0, 0.0, 0.0, 1.0]);
    /// ```
    #[must_use]
    pub const fn with_border(mut self, border: [f32; 4]) -> Self {
        let mut channel = 0;
        while channel < 4 {
            self.border[channel] = sanitize(border[channel], 0.0, -MAX_BORDER, MAX_BORDER);
            channel += 1;
        }
        self
    }

    /// Set the maximum anisotropy, clamped to `[1, 16]` (NaN gives 1).
    ///
    /// ```
    /// assert_eq!(mipfilter::Sampler::TRILINEAR.with_max_anisotropy(f32::NAN).max_anisotropy(), 1.0);
    /// ```
    #[must_use]
    pub const fn with_max_anisotropy(mut self, max_anisotropy: f32) -> Self {
        self.max_anisotropy = sanitize(max_anisotropy, 1.0, 1.0, 16.0);
        self
    }

    /// Choose the anisotropic method.
    ///
    /// ```
    /// use mipfilter::{Anisotropy, Sampler};
    /// assert_eq!(Sampler::TRILINEAR.with_anisotropy(Anisotropy::Ewa).anisotropy(), Anisotropy::Ewa);
    /// ```
    #[must_use]
    pub const fn with_anisotropy(mut self, anisotropy: Anisotropy) -> Self {
        self.anisotropy = anisotropy;
        self
    }

    /// Choose the filters' arithmetic ([`Precision::Gpu8`] is opt-in).
    ///
    /// ```
    /// use mipfilter::{Precision, Sampler};
    /// const GPU: Sampler = Sampler::BILINEAR.with_precision(Precision::Gpu8);
    /// assert_eq!(GPU.precision(), Precision::Gpu8);
    /// ```
    #[must_use]
    pub const fn with_precision(mut self, precision: Precision) -> Self {
        self.precision = precision;
        self
    }

    /// The filters' arithmetic.
    ///
    /// ```
    /// assert_eq!(mipfilter::Sampler::NEAREST.precision(), mipfilter::Precision::F32);
    /// ```
    #[inline]
    #[must_use]
    pub const fn precision(&self) -> Precision {
        self.precision
    }

    /// A constant texel offset `[dx, dy]` (Vulkan's `ConstOffset`, GLSL's
    /// `textureOffset`): every tap of every filter reads texel `(i + dx,
    /// j + dy)` of its level instead of `(i, j)`, before wrapping; so do
    /// gather and texel fetch. Each component is clamped to
    /// [`MIN_TEXEL_OFFSET`]`..=`[`MAX_TEXEL_OFFSET`] (-8 to 7), the range
    /// every Vulkan device supports; an offset outside it is never an error.
    ///
    /// ```
    /// use mipfilter::Sampler;
    /// const LEFT: Sampler = Sampler::NEAREST.with_offset([-1, 0]);
    /// assert_eq!(LEFT.offset(), [-1, 0]);
    /// assert_eq!(Sampler::NEAREST.with_offset([100, -100]).offset(), [7, -8]);
    /// ```
    #[must_use]
    pub const fn with_offset(mut self, offset: [i32; 2]) -> Self {
        self.offset = [clamp_offset(offset[0]), clamp_offset(offset[1]), self.offset[2]];
        self
    }

    /// The constant texel offset along `w` for 3D textures (`with_offset`
    /// sets `u` and `v`), clamped to -8..=7 like them.
    ///
    /// ```
    /// assert_eq!(mipfilter::Sampler::NEAREST.with_offset_w(-20).offset_w(), -8);
    /// ```
    #[must_use]
    pub const fn with_offset_w(mut self, offset: i32) -> Self {
        self.offset[2] = clamp_offset(offset);
        self
    }

    /// The constant texel offset along `w`, 0 unless set.
    #[inline]
    #[must_use]
    pub const fn offset_w(&self) -> i32 {
        self.offset[2] as i32
    }

    /// Set the wrap mode of the third axis (`w`, Vulkan's `r`) of 3D
    /// textures; [`Sampler::with_wrap`] sets `u` and `v`.
    ///
    /// ```
    /// use mipfilter::{Sampler, Wrap};
    /// assert_eq!(Sampler::TRILINEAR.with_wrap_w(Wrap::ClampToEdge).wrap_w(), Wrap::ClampToEdge);
    /// assert_eq!(Sampler::TRILINEAR.wrap_w(), Wrap::Repeat);
    /// ```
    #[must_use]
    pub const fn with_wrap_w(mut self, wrap_w: Wrap) -> Self {
        self.wrap_w = wrap_w;
        self
    }

    /// The wrap mode of the third axis of 3D textures.
    #[inline]
    #[must_use]
    pub const fn wrap_w(&self) -> Wrap {
        self.wrap_w
    }

    /// The constant texel offset, `[0, 0]` unless set.
    ///
    /// ```
    /// assert_eq!(mipfilter::Sampler::TRILINEAR.offset(), [0, 0]);
    /// ```
    #[inline]
    #[must_use]
    pub const fn offset(&self) -> [i32; 2] {
        [self.offset[0] as i32, self.offset[1] as i32]
    }

    /// The depth comparison of the `*_compare` entry points (default
    /// [`CompareOp::LessOrEqual`]).
    ///
    /// ```
    /// use mipfilter::{CompareOp, Sampler};
    /// const SHADOW: Sampler = Sampler::BILINEAR.with_compare(CompareOp::Less);
    /// assert_eq!(SHADOW.compare_op(), CompareOp::Less);
    /// ```
    #[must_use]
    pub const fn with_compare(mut self, op: CompareOp) -> Self {
        self.compare = op;
        self
    }

    /// The depth comparison.
    ///
    /// ```
    /// assert_eq!(mipfilter::Sampler::BILINEAR.compare_op(), mipfilter::CompareOp::LessOrEqual);
    /// ```
    #[inline]
    #[must_use]
    pub const fn compare_op(&self) -> CompareOp {
        self.compare
    }

    /// Set the LOD bias, clamped to `±MAX_LOD` (NaN gives 0).
    ///
    /// ```
    /// assert_eq!(mipfilter::Sampler::TRILINEAR.with_lod_bias(1.5).lod_bias(), 1.5);
    /// ```
    #[must_use]
    pub const fn with_lod_bias(mut self, lod_bias: f32) -> Self {
        self.lod_bias = sanitize(lod_bias, 0.0, -MAX_LOD, MAX_LOD);
        self
    }

    /// Set the LOD clamp range. NaN bounds take the defaults (0 and `MAX_LOD`);
    /// a `max_lod` below `min_lod` is raised to it.
    ///
    /// ```
    /// let s = mipfilter::Sampler::TRILINEAR.with_lod_range(2.0, 1.0);
    /// assert_eq!((s.min_lod(), s.max_lod()), (2.0, 2.0));
    /// ```
    #[must_use]
    pub const fn with_lod_range(mut self, min_lod: f32, max_lod: f32) -> Self {
        self.min_lod = sanitize(min_lod, 0.0, -MAX_LOD, MAX_LOD);
        self.max_lod = sanitize(max_lod, MAX_LOD, -MAX_LOD, MAX_LOD).max(self.min_lod);
        self
    }

    /// The magnification filter.
    #[inline]
    #[must_use]
    pub const fn mag_filter(&self) -> Filter {
        self.mag_filter
    }
    /// The minification filter.
    ///
    /// ```
    /// assert_eq!(mipfilter::Sampler::NEAREST.min_filter(), mipfilter::Filter::Nearest);
    /// ```
    #[inline]
    #[must_use]
    pub const fn min_filter(&self) -> Filter {
        self.min_filter
    }
    /// The mip mode.
    ///
    /// ```
    /// assert_eq!(mipfilter::Sampler::BILINEAR.mip_mode(), mipfilter::MipMode::None);
    /// ```
    #[inline]
    #[must_use]
    pub const fn mip_mode(&self) -> MipMode {
        self.mip_mode
    }
    /// The wrap modes `(u, v)`.
    ///
    /// ```
    /// assert_eq!(mipfilter::Sampler::TRILINEAR.wrap().0, mipfilter::Wrap::Repeat);
    /// ```
    #[inline]
    #[must_use]
    pub const fn wrap(&self) -> (Wrap, Wrap) {
        (self.wrap_u, self.wrap_v)
    }
    /// The border colour.
    ///
    /// ```
    /// assert_eq!(mipfilter::Sampler::TRILINEAR.border(), [0.0; 4]);
    /// ```
    #[inline]
    #[must_use]
    pub const fn border(&self) -> [f32; 4] {
        self.border
    }
    /// The maximum anisotropy (1 to 16).
    ///
    /// ```
    /// assert_eq!(mipfilter::Sampler::anisotropic(8.0).max_anisotropy(), 8.0);
    /// ```
    #[inline]
    #[must_use]
    pub const fn max_anisotropy(&self) -> f32 {
        self.max_anisotropy
    }
    /// The anisotropic method.
    ///
    /// ```
    /// assert_eq!(mipfilter::Sampler::TRILINEAR.anisotropy(), mipfilter::Anisotropy::Footprint);
    /// ```
    #[inline]
    #[must_use]
    pub const fn anisotropy(&self) -> Anisotropy {
        self.anisotropy
    }
    /// The LOD bias.
    ///
    /// ```
    /// assert_eq!(mipfilter::Sampler::TRILINEAR.lod_bias(), 0.0);
    /// ```
    #[inline]
    #[must_use]
    pub const fn lod_bias(&self) -> f32 {
        self.lod_bias
    }
    /// The lower LOD clamp.
    ///
    /// ```
    /// assert_eq!(mipfilter::Sampler::TRILINEAR.with_lod_range(1.0, 3.0).min_lod(), 1.0);
    /// ```
    #[inline]
    #[must_use]
    pub const fn min_lod(&self) -> f32 {
        self.min_lod
    }
    /// The upper LOD clamp.
    ///
    /// ```
    /// assert_eq!(mipfilter::Sampler::TRILINEAR.with_lod_range(1.0, 3.0).max_lod(), 3.0);
    /// ```
    #[inline]
    #[must_use]
    pub const fn max_lod(&self) -> f32 {
        self.max_lod
    }

    /// Whether minification reads levels other than 0.
    ///
    /// ```
    /// assert!(!mipfilter::Sampler::BILINEAR.uses_mips() && mipfilter::Sampler::TRILINEAR.uses_mips());
    /// ```
    #[inline]
    #[must_use]
    pub const fn uses_mips(&self) -> bool {
        !matches!(self.mip_mode, MipMode::None)
    }

    /// spec section 5: `clamp(lambda + bias, min_lod, max_lod)`; a NaN lambda
    /// reads as +infinity (the coarsest allowed level). The suite reaches it
    /// through `__testing::clamp_lambda`.
    #[inline]
    #[must_use]
    pub(crate) fn clamp_lambda(&self, lambda: f32) -> f32 {
        self.lod_range().clamp(lambda)
    }

    /// The bias and LOD range, for the LOD math.
    #[inline]
    pub(crate) fn lod_range(&self) -> LodRange {
        LodRange { bias: self.lod_bias, min_lod: self.min_lod, max_lod: self.max_lod }
    }
}

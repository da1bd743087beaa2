//! The executable specification: one plain scalar function per filter,
//! written to be read beside docs/spec.md, section by section.
//!
//! Every fast path behind [`Sampler`] is held to these functions by
//! property tests (spec section 8, item 8). They are public so users can check
//! their own expectations against them; they are slower than the kernels.
//!
//! Some of them are also the production path, where no kernel exists yet:
//! EWA ([`ewa`]), the single-sample depth comparison, cube-map samples
//! whose footprint reaches a face's edge ([`sample_cube_lod`] and
//! relatives) and 3D textures' levels of detail. Those paths are therefore
//! not only held to themselves: the suite checks them against models
//! written in the tests, in `f64`, straight from docs/spec.md (EWA in
//! `tests/suite/oracles.rs`, cube edges, cube derivatives and volumes in
//! `tests/suite/texture_kinds.rs`, comparison as filtering of 0/1 results
//! in `tests/suite/depth_compare.rs`).
//!
//! ```
//! use mipfilter::{reference, BuildOptions, R32F, Sampler, Texture, Linear};
//! let base = [R32F(0.0), R32F(1.0), R32F(2.0), R32F(3.0)];
//! let mut storage = [R32F(0.0); Linear::required_len(2, 2)];
//! let texture = Texture::<R32F, Linear>::build_with_layout(&base, 2, 2, 2, &mut storage, BuildOptions::default()).unwrap();
//! // The middle of the texture: all four texels weighted 1/4.
//! assert_eq!(reference::sample(&Sampler::BILINEAR, &texture, 0.5, 0.5)[0], 1.5);
//! ```

mod cube;
mod direct;
mod ewa;
mod volume;

pub use cube::{CubeFaceSource, gather_cube, sample_cube, sample_cube_grad, sample_cube_lod};
pub(crate) use cube::{cube_grad, cube_lod};
pub use direct::{fetch, gather};
pub use volume::{
    sample_volume, sample_volume_at_lambda, sample_volume_grad, sample_volume_lod, volume_fetch, volume_lambda,
    volume_linear, volume_nearest, volume_texel,
};

pub(crate) use ewa::EwaAxes;

/// Level 0's width.
#[inline]
fn width_of<S: Source + ?Sized>(texture: &S) -> u32 {
    texture.geometry().level_clamped(0).width
}

/// Level 0's height.
#[inline]
fn height_of<S: Source + ?Sized>(texture: &S) -> u32 {
    texture.geometry().level_clamped(0).height
}
pub use ewa::ewa;

use crate::arrays::build4;
use crate::error::Error;
use crate::format::texel::Texel;
use crate::sampler::lod::{AnisotropicPlan, LevelChoice, anisotropic_plan, tap_fraction};
use crate::sampler::wrap::texel_space;
use crate::sampler::{Anisotropy, CompareOp, Filter, Sampler};
use crate::storage::build::BuildOptions;
use crate::storage::layout::{Geometry, Layout, Level};
use crate::storage::texture::Texture;

/// Texel `(i, j)` of `level`, moved by the sampler's constant offset, after
/// wrapping (spec section 2): the border colour where `ClampToBorder` sends
/// a tap outside. Every filter of the reference reads its texels here,
/// through its [`Source`] (a texture, or a texture's depth comparisons),
/// except nearest, which reads [`Source::read_nearest`] (the same but on a
/// cube-map face).
///
/// ```
/// # use mipfilter::*;
/// # let base = [R32F(0.0), R32F(1.0), R32F(2.0), R32F(3.0)];
/// # let mut storage = [R32F(0.0); Linear::required_len(2, 2)];
/// # let t = Texture::<R32F, Linear>::build_with_layout(&base, 2, 2, 2, &mut storage, BuildOptions::default()).unwrap();
/// let level = *t.geometry().level(0).unwrap();
/// assert_eq!(reference::wrapped_texel(&Sampler::BILINEAR, &t, &level, -1, 0)[0], 1.0); // repeat: column 1
/// ```
#[inline]
#[must_use]
pub fn wrapped_texel<S: Source + ?Sized>(sampler: &Sampler, texture: &S, level: &Level, i: i32, j: i32) -> [f32; 4] {
    texture.read(sampler, level, i, j)
}

/// The 2D rule of [`wrapped_texel`]: the offset, then each axis's wrap.
#[inline]
fn offset_and_wrap<S: Source + ?Sized>(sampler: &Sampler, texture: &S, level: &Level, i: i32, j: i32) -> [f32; 4] {
    let (wrap_u, wrap_v) = sampler.wrap();
    let [dx, dy] = sampler.offset();
    // |i|, |j| <= 2^24 + 1 from the filters; any i32 is safe here.
    let (i, j) = (i.saturating_add(dx), j.saturating_add(dy));
    match (wrap_u.apply(i, level.width), wrap_v.apply(j, level.height)) {
        (Some(x), Some(y)) => texture.stored(level, x, y),
        _ => texture.border(sampler),
    }
}

/// What the reference's filters read (sealed): a chain's geometry and its
/// texels decoded to linear RGBA. A [`Texture`] reads its texels;
/// [`Compared`] reads each texel's depth comparison instead (docs/spec.md
/// section 13), so every filter becomes its percentage-closer form.
///
/// ```
/// # use mipfilter::*;
/// # let base = [R32F(0.0), R32F(1.0), R32F(2.0), R32F(3.0)];
/// # let mut storage = [R32F(0.0); Linear::required_len(2, 2)];
/// # let t = Texture::<R32F, Linear>::build_with_layout(&base, 2, 2, 2, &mut storage, BuildOptions::default()).unwrap();
/// use mipfilter::reference::{Compared, Source};
/// let level = *t.geometry().level(0).unwrap();
/// assert_eq!(t.stored(&level, 1, 1), [3.0, 0.0, 0.0, 1.0]);
/// // Compared with 2.5 by `Less`: 2.5 < 3 holds.
/// assert_eq!(Compared::new(&t, CompareOp::Less, 2.5).stored(&level, 1, 1)[0], 1.0);
/// ```
pub trait Source: source::Sealed {
    /// The chain's geometry.
    fn geometry(&self) -> &Geometry;
    /// Texel `(x, y)` of `level` (in range), decoded.
    fn stored(&self, level: &Level, x: u32, y: u32) -> [f32; 4];
    /// What a tap outside the level reads under `ClampToBorder` (through
    /// the default [`Source::read`]): the sampler's colour; a depth
    /// comparison compares it instead.
    #[inline]
    fn border(&self, sampler: &Sampler) -> [f32; 4] {
        sampler.border()
    }
    /// Texel `(i, j)` of `level`, any integers: for a 2D chain the
    /// sampler's offset and wrap, then [`Source::stored`] (or the border);
    /// a cube-map face reads across its edges instead ([`CubeFaceSource`]).
    #[inline]
    fn read(&self, sampler: &Sampler, level: &Level, i: i32, j: i32) -> [f32; 4] {
        offset_and_wrap(sampler, self, level, i, j)
    }
    /// The texel a nearest filter reads at `(i, j)`: [`Source::read`]'s,
    /// except on a cube-map face, which clamps to its edges (Vulkan: cube
    /// maps ignore the wrap modes, and nearest filtering within a level
    /// uses `CLAMP_TO_EDGE` there; only linear filtering reads across).
    #[inline]
    fn read_nearest(&self, sampler: &Sampler, level: &Level, i: i32, j: i32) -> [f32; 4] {
        self.read(sampler, level, i, j)
    }
}

mod source {
    /// Implemented for [`Texture`](crate::Texture), [`Compared`](super::Compared) and
    /// [`CubeFaceSource`](super::CubeFaceSource) only.
    pub trait Sealed {}
}

impl<T: Texel, L: Layout> source::Sealed for Texture<'_, T, L> {}

impl<T: Texel, L: Layout> Source for Texture<'_, T, L> {
    #[inline]
    fn geometry(&self) -> &Geometry {
        Texture::geometry(self)
    }
    #[inline]
    fn stored(&self, level: &Level, x: u32, y: u32) -> [f32; 4] {
        self.fetch(level, x, y).to_linear()
    }
}

/// A texture read through a depth comparison (docs/spec.md section 13):
/// each texel's first channel `D` (and the border colour's red) gives
/// `[1, 0, 0, 1]` where `reference OP D` holds and `[0, 0, 0, 1]` where it
/// does not; the reference depth is clamped to `[0, 1]` for unorm formats.
/// Any reference filter on it is compare-then-filter (percentage-closer
/// filtering for bilinear).
///
/// ```
/// use mipfilter::{reference::{self, Compared}, BuildOptions, CompareOp, D32F, Linear, Sampler, Texture};
/// let base = [D32F(0.2), D32F(0.6)];
/// let mut storage = [D32F(0.0); Linear::required_len(2, 1)];
/// let t = Texture::<D32F, Linear>::build_with_layout(&base, 2, 1, 2, &mut storage, BuildOptions::default()).unwrap();
/// // Lit (1) where 0.5 <= D: only the second texel; halfway between them, half lit.
/// let shadow = Compared::new(&t, CompareOp::LessOrEqual, 0.5);
/// let s = Sampler::BILINEAR.with_wrap(mipfilter::Wrap::ClampToEdge, mipfilter::Wrap::ClampToEdge);
/// assert_eq!(reference::sample(&s, &shadow, 0.5, 0.5)[0], 0.5);
/// ```
#[derive(Clone, Copy, Debug)]
pub struct Compared<'t, 'a, T: Texel, L: Layout> {
    texture: &'t Texture<'a, T, L>,
    op: CompareOp,
    reference: f32,
}

impl<'t, 'a, T: Texel, L: Layout> Compared<'t, 'a, T, L> {
    /// `texture` compared against `reference` by `op`.
    #[must_use]
    pub fn new(texture: &'t Texture<'a, T, L>, op: CompareOp, reference: f32) -> Self {
        Compared { texture, op, reference: compare_reference::<T>(reference) }
    }

    /// The comparison of depth `depth` as a texel value.
    #[inline]
    fn texel_of(&self, depth: f32) -> [f32; 4] {
        [if self.op.passes(self.reference, depth) { 1.0 } else { 0.0 }, 0.0, 0.0, 1.0]
    }
}

/// The reference depth as a comparison with texels of `T` reads it:
/// clamped to `[0, 1]` for unorm formats (Vulkan), NaN kept.
#[inline]
#[must_use]
pub(crate) fn compare_reference<T: Texel>(reference: f32) -> f32 {
    if T::UNIT_RANGE { clamp_keeping_nan(reference, 0.0, 1.0) } else { reference }
}

impl<T: Texel, L: Layout> source::Sealed for Compared<'_, '_, T, L> {}

impl<T: Texel, L: Layout> Source for Compared<'_, '_, T, L> {
    #[inline]
    fn geometry(&self) -> &Geometry {
        self.texture.geometry()
    }
    #[inline]
    fn stored(&self, level: &Level, x: u32, y: u32) -> [f32; 4] {
        self.texel_of(self.texture.fetch(level, x, y).to_linear()[0])
    }
    #[inline]
    fn border(&self, sampler: &Sampler) -> [f32; 4] {
        self.texel_of(sampler.border()[0])
    }
}

/// `x` kept inside `[low, high]`, except that a NaN `x` stays NaN: a NaN
/// texel is data and must reach the result (spec section 8, item 11), which
/// `f32::max` / `f32::min` would silently drop.
#[inline]
pub(crate) fn clamp_keeping_nan(x: f32, low: f32, high: f32) -> f32 {
    if x < low {
        low
    } else if x > high {
        high
    } else {
        x
    }
}

/// `a + t (b - a)`, kept inside `[min(a, b), max(a, b)]` so rounding can
/// never leave the convex hull (spec section 8, item 2) and `a == b` gives
/// `a` exactly. A NaN or infinite `a` or `b` makes the result non-finite,
/// whatever `t` is (item 11).
///
/// ```
/// assert_eq!(mipfilter::reference::lerp(1.0, 3.0, 0.25), 1.5);
/// assert!(mipfilter::reference::lerp(1.0, f32::NAN, 0.0).is_nan());
/// ```
#[inline]
#[must_use]
pub fn lerp(a: f32, b: f32, t: f32) -> f32 {
    clamp_keeping_nan(a + t * (b - a), a.min(b), a.max(b))
}

/// Channel-wise [`lerp`].
///
/// ```
/// assert_eq!(mipfilter::reference::lerp4([0.0; 4], [2.0; 4], 0.5), [1.0; 4]);
/// ```
#[inline]
#[must_use]
pub fn lerp4(a: [f32; 4], b: [f32; 4], t: f32) -> [f32; 4] {
    [lerp(a[0], b[0], t), lerp(a[1], b[1], t), lerp(a[2], b[2], t), lerp(a[3], b[3], t)]
}

/// Nearest on one level (spec section 1): texel `(floor(u W), floor(v H))`, wrapped.
///
/// ```
/// # use mipfilter::*;
/// # let base = [R32F(0.0), R32F(1.0), R32F(2.0), R32F(3.0)];
/// # let mut storage = [R32F(0.0); Linear::required_len(2, 2)];
/// # let t = Texture::<R32F, Linear>::build_with_layout(&base, 2, 2, 2, &mut storage, BuildOptions::default()).unwrap();
/// assert_eq!(reference::nearest(&Sampler::NEAREST, &t, 0, 0.9, 0.1)[0], 1.0);
/// ```
#[must_use]
pub fn nearest<S: Source + ?Sized>(sampler: &Sampler, texture: &S, level: usize, u: f32, v: f32) -> [f32; 4] {
    let level = texture.geometry().level_clamped(level);
    // texel_space clamps to ±2^24, so the casts to i32 are exact.
    let i = libm::floorf(texel_space(u, level.width, 0.0)) as i32;
    let j = libm::floorf(texel_space(v, level.height, 0.0)) as i32;
    texture.read_nearest(sampler, level, i, j)
}

/// Bilinear on one level at texel-space `(x, y)`, where texel `(i, j)`'s value
/// sits at the integer point `(i, j)` (spec section 3):
///
/// ```text
/// i0 = floor(x), a = x - i0        j0 = floor(y), b = y - j0
/// I = (1-a)(1-b) T[i0,j0] + a(1-b) T[i0+1,j0] + (1-a) b T[i0,j0+1] + a b T[i0+1,j0+1]
/// ```
///
/// **Correction to the textbook formula** (spec section 3): a common
/// statement of it gives the texel containing the point (its Q) the weight
/// `frac u * frac v` and the diagonally opposite one (T)
/// `(1 - frac u)(1 - frac v)`. That is reversed: each weight belongs to the
/// texel diagonally opposite the one it names. At its example point (2.65, 2.23) the weights are Q = (2,2): 0.35 * 0.77,
/// R = (3,2): 0.65 * 0.77, S = (2,3): 0.35 * 0.23, T = (3,3): 0.65 * 0.23.
///
/// Computed as two lerps along x and one along y, which is the same sum.
#[must_use]
pub fn bilinear_texel_space<S: Source + ?Sized>(
    sampler: &Sampler,
    texture: &S,
    level: usize,
    x: f32,
    y: f32,
) -> [f32; 4] {
    let level = texture.geometry().level_clamped(level);
    let limit = crate::sampler::wrap::COORD_LIMIT;
    let x = if x.is_nan() { 0.0 } else { x.max(-limit).min(limit) };
    let y = if y.is_nan() { 0.0 } else { y.max(-limit).min(limit) };
    let (x0, y0) = (libm::floorf(x), libm::floorf(y));
    let (a, b) = (x - x0, y - y0);
    // |x0|, |y0| <= 2^24: exact in i32, and + 1 cannot overflow.
    let (i0, j0) = (x0 as i32, y0 as i32);
    let texel = |i, j| wrapped_texel(sampler, texture, level, i, j);
    let top = lerp4(texel(i0, j0), texel(i0 + 1, j0), a);
    let bottom = lerp4(texel(i0, j0 + 1), texel(i0 + 1, j0 + 1), a);
    lerp4(top, bottom, b)
}

/// Bilinear on one level at normalised `(u, v)`: texel space `x = u W - 0.5`,
/// `y = v H - 0.5` (spec section 1), then [`bilinear_texel_space`].
///
/// ```
/// # use mipfilter::*;
/// # let base = [R32F(0.0), R32F(1.0), R32F(2.0), R32F(3.0)];
/// # let mut storage = [R32F(0.0); Linear::required_len(2, 2)];
/// # let t = Texture::<R32F, Linear>::build_with_layout(&base, 2, 2, 2, &mut storage, BuildOptions::default()).unwrap();
/// assert_eq!(reference::bilinear(&Sampler::BILINEAR, &t, 0, 0.5, 0.5)[0], 1.5);
/// ```
#[must_use]
pub fn bilinear<S: Source + ?Sized>(sampler: &Sampler, texture: &S, level: usize, u: f32, v: f32) -> [f32; 4] {
    let info = texture.geometry().level_clamped(level);
    let x = texel_space(u, info.width, 0.5);
    let y = texel_space(v, info.height, 0.5);
    bilinear_texel_space(sampler, texture, level, x, y)
}

/// One level with the given filter.
///
/// ```
/// # use mipfilter::*;
/// # let base = [R32F(0.0), R32F(1.0), R32F(2.0), R32F(3.0)];
/// # let mut storage = [R32F(0.0); Linear::required_len(2, 2)];
/// # let t = Texture::<R32F, Linear>::build_with_layout(&base, 2, 2, 2, &mut storage, BuildOptions::default()).unwrap();
/// assert_eq!(reference::filter_level(&Sampler::TRILINEAR, &t, Filter::Nearest, 1, 0.2, 0.2)[0], 1.5);
/// ```
#[inline]
#[must_use]
pub fn filter_level<S: Source + ?Sized>(
    sampler: &Sampler,
    texture: &S,
    filter: Filter,
    level: usize,
    u: f32,
    v: f32,
) -> [f32; 4] {
    match filter {
        Filter::Nearest => nearest(sampler, texture, level, u, v),
        Filter::Linear => bilinear(sampler, texture, level, u, v),
    }
}

/// Filter at a lambda already biased and clamped (spec sections 5 and 6):
/// magnification below or at 0; otherwise the mip mode picks one level or
/// blends two by `f = lambda - floor(lambda)` (trilinear, with linear filters).
///
/// ```
/// # use mipfilter::*;
/// # let base = [R32F(0.0), R32F(1.0), R32F(2.0), R32F(3.0)];
/// # let mut storage = [R32F(0.0); Linear::required_len(2, 2)];
/// # let t = Texture::<R32F, Linear>::build_with_layout(&base, 2, 2, 2, &mut storage, BuildOptions::default()).unwrap();
/// // Halfway between level 0 (bilinear 1.5 at the centre) and level 1 (1.5).
/// assert_eq!(reference::sample_at_lambda(&Sampler::TRILINEAR, &t, 0.5, 0.5, 0.5)[0], 1.5);
/// ```
#[must_use]
pub fn sample_at_lambda<S: Source + ?Sized>(sampler: &Sampler, texture: &S, u: f32, v: f32, lambda: f32) -> [f32; 4] {
    let choice = LevelChoice::new(sampler, lambda, texture.geometry().level_count());
    let first = filter_level(sampler, texture, choice.filter, choice.level, u, v);
    if choice.next_weight == 0.0 {
        return first;
    }
    let second = filter_level(sampler, texture, choice.filter, choice.level + 1, u, v);
    lerp4(first, second, choice.next_weight)
}

/// The textbook `(u, v, d)` query: filter at LOD `lod` (bias and clamps applied;
/// NaN reads as the coarsest allowed level).
///
/// ```
/// # use mipfilter::*;
/// # let base = [R32F(0.0), R32F(1.0), R32F(2.0), R32F(3.0)];
/// # let mut storage = [R32F(0.0); Linear::required_len(2, 2)];
/// # let t = Texture::<R32F, Linear>::build_with_layout(&base, 2, 2, 2, &mut storage, BuildOptions::default()).unwrap();
/// assert_eq!(reference::sample_lod(&Sampler::TRILINEAR, &t, 0.25, 0.25, 1.0)[0], 1.5);
/// ```
#[must_use]
pub fn sample_lod<S: Source + ?Sized>(sampler: &Sampler, texture: &S, u: f32, v: f32, lod: f32) -> [f32; 4] {
    sample_at_lambda(sampler, texture, u, v, sampler.clamp_lambda(lod))
}

/// Filter at LOD 0: level 0 unless a bias or `min_lod` says otherwise.
///
/// ```
/// # use mipfilter::*;
/// # let base = [R32F(0.0), R32F(1.0), R32F(2.0), R32F(3.0)];
/// # let mut storage = [R32F(0.0); Linear::required_len(2, 2)];
/// # let t = Texture::<R32F, Linear>::build_with_layout(&base, 2, 2, 2, &mut storage, BuildOptions::default()).unwrap();
/// assert_eq!(reference::sample(&Sampler::NEAREST, &t, 0.75, 0.75)[0], 3.0);
/// ```
#[must_use]
pub fn sample<S: Source + ?Sized>(sampler: &Sampler, texture: &S, u: f32, v: f32) -> [f32; 4] {
    sample_lod(sampler, texture, u, v, 0.0)
}

/// The anisotropic filter of spec section 7 for a plan: `N` taps at the
/// plan's lambda along its major axis, averaged with weights `1/N`, the result
/// kept inside the taps' range.
/// Hidden from the docs: its plan is the crate's own LOD type (the suite
/// reaches both through `__testing`); [`sample_grad`] is the public form.
///
/// ```
/// # use mipfilter::*;
/// # let base = [R32F(0.0), R32F(1.0), R32F(2.0), R32F(3.0)];
/// # let mut storage = [R32F(0.0); Linear::required_len(2, 2)];
/// # let t = Texture::<R32F, Linear>::build_with_layout(&base, 2, 2, 2, &mut storage, BuildOptions::default()).unwrap();
/// let s = Sampler::anisotropic(16.0);
/// let plan = __testing::lod::anisotropic_plan(&s, [0.5, 0.0], [0.0, 0.25], 2, 2, 2);
/// assert_eq!(plan.taps, 2);
/// let c = reference::anisotropic_taps(&s, &t, 0.5, 0.5, &plan);
/// assert!(c[0] >= 0.0 && c[0] <= 3.0);
/// ```
#[doc(hidden)]
#[must_use]
pub fn anisotropic_taps<S: Source + ?Sized>(
    sampler: &Sampler,
    texture: &S,
    u: f32,
    v: f32,
    plan: &AnisotropicPlan,
) -> [f32; 4] {
    if plan.taps <= 1 {
        return sample_at_lambda(sampler, texture, u, v, plan.lambda);
    }
    let mut sum = [0.0f32; 4];
    let mut low = [f32::INFINITY; 4];
    let mut high = [f32::NEG_INFINITY; 4];
    for k in 0..plan.taps {
        let t = tap_fraction(k, plan.taps);
        let tap = sample_at_lambda(sampler, texture, u + t * plan.major[0], v + t * plan.major[1], plan.lambda);
        for c in 0..4 {
            sum[c] += tap[c];
            low[c] = low[c].min(tap[c]);
            high[c] = high[c].max(tap[c]);
        }
    }
    let inv = 1.0 / plan.taps as f32;
    build4(|c| clamp_keeping_nan(sum[c] * inv, low[c], high[c]))
}

/// Filter with LOD (and anisotropy) from the screen-space derivatives
/// `ddx = (du/dx, dv/dx)`, `ddy = (du/dy, dv/dy)`: spec section 5 when
/// `max_anisotropy` is 1, section 7 above it, EWA when the sampler asks.
///
/// ```
/// # use mipfilter::*;
/// # let base = [R32F(0.0), R32F(1.0), R32F(2.0), R32F(3.0)];
/// # let mut storage = [R32F(0.0); Linear::required_len(2, 2)];
/// # let t = Texture::<R32F, Linear>::build_with_layout(&base, 2, 2, 2, &mut storage, BuildOptions::default()).unwrap();
/// // A footprint of 2 texels: LOD 1, the 1x1 level.
/// assert_eq!(reference::sample_grad(&Sampler::TRILINEAR, &t, 0.3, 0.3, [1.0, 0.0], [0.0, 1.0])[0], 1.5);
/// ```
#[must_use]
pub fn sample_grad<S: Source + ?Sized>(
    sampler: &Sampler,
    texture: &S,
    u: f32,
    v: f32,
    ddx: [f32; 2],
    ddy: [f32; 2],
) -> [f32; 4] {
    if sampler.anisotropy() == Anisotropy::Ewa {
        return ewa(sampler, texture, u, v, ddx, ddy);
    }
    // With max_anisotropy 1 the plan is one tap at log2(P_max): spec section 5.
    let plan =
        anisotropic_plan(sampler, ddx, ddy, width_of(texture), height_of(texture), texture.geometry().level_count());
    anisotropic_taps(sampler, texture, u, v, &plan)
}

/// Mip generation as the spec states it (spec section 4), one texel at a time
/// through [`Texel::area_average`]: generate levels 1 and below of `storage`
/// (level 0 already in place, layout `L`). [`Texture::build`] and
/// [`Texture::generate_in_place`] produce the same texels, faster.
///
/// ```
/// use mipfilter::{reference, BuildOptions, Linear, R8, Texture};
/// let mut chain = [R8(0), R8(255), R8(255), R8(0), R8(0)];
/// reference::generate_levels::<R8, Linear>(&mut chain, 2, 2, BuildOptions::default()).unwrap();
/// assert_eq!(chain[4], R8(128)); // 127.5, ties to even
/// ```
pub fn generate_levels<T: Texel, L: Layout>(
    storage: &mut [T],
    width: u32,
    height: u32,
    options: BuildOptions,
) -> Result<(), Error> {
    let geometry = Geometry::of_levels::<L>(width, height, options.level_count)?;
    if storage.len() < geometry.len() {
        return Err(Error::StorageTooShort { needed: geometry.len(), got: storage.len() });
    }
    crate::storage::build::generate_chain_scalar::<T, L>(storage, geometry.levels(), options);
    Ok(())
}

//! One level, four samples: where the taps are (lane-wise index math) and
//! what they blend to. Four samples travel as structure of arrays: `Raw4[c]`
//! holds channel `c` of the four samples, in the texel format's raw units
//! (`Texel::to_raw_lanes`); `finish4` divides them by the format's unorm
//! maxima (`Texel::RAW_DIVISOR`: the one correctly rounded decode of spec
//! section 4b, so a texel read with weight 1 is exactly its decoded value),
//! clamps the 8-bit formats to [0, 1], and transposes to one RGBA per sample.

use super::lanes::{LevelLanes, Wrapped, floor4, texel_space4, wrap_pair4, wrap4};
use crate::arrays::{Each, build4};
use crate::format::texel::Texel;
use crate::sampler::Sampler;
use crate::sampler::wrap::Wrap;
use crate::storage::layout::sealed::LayoutLanes as _;
use crate::storage::layout::{Layout, Linear};
use bytemuck::cast;
use wide::{f32x4, i32x4};

/// Four samples' results, channel-major: `raw[c]` lane `k` is channel `c` of sample `k`.
pub(crate) type Raw4 = [f32x4; 4];

/// The border colour in raw units of `T`.
#[inline(always)]
pub(crate) fn raw_border<T: Texel>(sampler: &Sampler) -> f32x4 {
    f32x4::from(sampler.border()) * f32x4::from(T::RAW_DIVISOR)
}

/// Whether raw units are linear already (every divisor 1): the float
/// formats, whose results skip the division.
#[inline(always)]
fn raw_is_linear<T: Texel>() -> bool {
    T::RAW_DIVISOR == [1.0; 4]
}

/// Where results may lie: for the 8-bit formats, `[0, 1]` widened to the
/// border colour when a wrap mode can read it (the convex hull of anything
/// the filters can touch). Clamping there keeps blend rounding from ever
/// leaving it; other formats are not clamped.
#[derive(Clone, Copy)]
pub(crate) struct Bounds(Option<(f32x4, f32x4)>);

impl Bounds {
    #[inline(always)]
    pub(crate) fn of<T: Texel>(sampler: &Sampler) -> Self {
        let (wrap_u, wrap_v) = sampler.wrap();
        Self::with_border::<T>(sampler, wrap_u == Wrap::ClampToBorder || wrap_v == Wrap::ClampToBorder)
    }

    /// The bounds when the border colour can (`reads_border`) or cannot be read.
    #[inline(always)]
    pub(crate) fn with_border<T: Texel>(sampler: &Sampler, reads_border: bool) -> Self {
        if !T::UNIT_RANGE {
            return Bounds(None);
        }
        let (low, high) = (f32x4::ZERO, f32x4::ONE);
        if reads_border {
            let border = f32x4::from(sampler.border());
            return Bounds(Some((low.min(border), high.max(border))));
        }
        Bounds(Some((low, high)))
    }

    /// Channel `c`'s bounds, splatted.
    #[inline(always)]
    fn channel(&self, c: usize) -> Option<(f32x4, f32x4)> {
        self.0.map(|(low, high)| (f32x4::splat(low.as_array()[c & 3]), f32x4::splat(high.as_array()[c & 3])))
    }
}

/// Raw units of one sample to linear light (`raw / RAW_DIVISOR`, one
/// correctly rounded division per channel), within `bounds`.
#[inline(always)]
pub(crate) fn finish<T: Texel>(raw: f32x4, bounds: Bounds) -> [f32; 4] {
    let linear = if raw_is_linear::<T>() { raw } else { raw / f32x4::from(T::RAW_DIVISOR) };
    match bounds.0 {
        Some((low, high)) => linear.fast_max(low).fast_min(high).to_array(),
        None => linear.to_array(),
    }
}

/// [`finish`] for four samples: divide, clamp, and transpose to one RGBA each.
#[inline(always)]
pub(crate) fn finish4<T: Texel>(raw: Raw4, bounds: Bounds) -> [f32x4; 4] {
    let divisor = T::RAW_DIVISOR;
    let mut channels = [f32x4::ZERO; 4];
    for c in 0..4 {
        let linear = if divisor[c] == 1.0 { raw[c] } else { raw[c] / f32x4::splat(divisor[c]) };
        channels[c] = match bounds.channel(c) {
            Some((low, high)) => linear.fast_max(low).fast_min(high),
            None => linear,
        };
    }
    f32x4::transpose(channels)
}

/// Put one sample's raw RGBA into lane `k` of a `Raw4`.
#[inline(always)]
pub(crate) fn set_lane(raw: &mut Raw4, k: usize, value: f32x4) {
    let value = value.to_array();
    for c in 0..4 {
        raw[c].as_mut_array()[k & 3] = value[c];
    }
}

/// The wrapped taps of one axis for four lanes: the layout offset of the
/// column (or row) and the lanes that read the border instead.
#[derive(Clone, Copy)]
pub(crate) struct AxisTaps {
    offset: i32x4,
    outside: i32x4,
}

impl AxisTaps {
    /// `other`'s taps in the lanes set in `mask`, these elsewhere.
    #[inline(always)]
    fn or_where(&self, mask: i32x4, other: &AxisTaps) -> AxisTaps {
        AxisTaps { offset: mask.select(other.offset, self.offset), outside: mask.select(other.outside, self.outside) }
    }
}

/// `$f::<A, MIXED>($args)` with the addressing of `$levels`: `A = $layout`
/// when no lane's level is row-major, `Linear` when every lane reads one
/// row-major level, and per-lane selects (`MIXED`) otherwise. Each is its
/// own monomorphisation, so the common case carries no select.
macro_rules! addressed {
    ($layout:ty, $levels:expr, $f:ident($($args:expr),*)) => {
        if !$levels.any_row_major {
            $f::<$layout, false>($($args),*)
        } else if $levels.shared {
            $f::<Linear, false>($($args),*)
        } else {
            $f::<$layout, true>($($args),*)
        }
    };
}

/// The column offsets of four lanes in layout `L`; with `MIXED`, a lane
/// whose level is row-major (in a tiled chain) takes `Linear`'s. Callers
/// choose through [`addressed`], so chains without row-major levels pay
/// nothing.
#[inline(always)]
fn columns<L: Layout, const MIXED: bool>(levels: &LevelLanes, x: Wrapped) -> AxisTaps {
    let mut offset = L::column_offset4(x.index);
    if MIXED {
        offset = levels.row_major.select(Linear::column_offset4(x.index), offset);
    }
    AxisTaps { offset, outside: x.outside }
}

/// The row offsets of four lanes, as [`columns`].
#[inline(always)]
fn rows<L: Layout, const MIXED: bool>(levels: &LevelLanes, y: Wrapped) -> AxisTaps {
    let mut offset = L::row_offset4(levels.pitch, y.index);
    if MIXED {
        offset = levels.row_major.select(Linear::row_offset4(levels.pitch, y.index), offset);
    }
    AxisTaps { offset, outside: y.outside }
}

/// Where four lanes read their texels, by offset within their level.
pub(crate) trait Source<T> {
    fn texel(&self, lane: usize, local: u32) -> T;
}

/// Every lane reads one level: the storage from that level's first texel on,
/// so a tap is one bounds-checked load with no per-lane offset.
#[derive(Clone, Copy)]
pub(crate) struct OneLevel<'a, T>(&'a [T]);

impl<'a, T> OneLevel<'a, T> {
    /// The level whose first texel is `texels[offset]`.
    #[inline(always)]
    pub(crate) fn new(texels: &'a [T], offset: usize) -> Self {
        OneLevel(texels.get(offset..).unwrap_or(&[]))
    }
}

impl<T: Texel> Source<T> for OneLevel<'_, T> {
    #[inline(always)]
    fn texel(&self, _lane: usize, local: u32) -> T {
        // In bounds for every texture the crate builds or wraps (a wrapped
        // texel of a level inside the checked storage); zero otherwise.
        self.0.get(local as usize).copied().unwrap_or_else(T::zeroed)
    }
}

/// Each lane reads its own level (`offsets[k]` is lane `k`'s first texel).
#[derive(Clone, Copy)]
pub(crate) struct LaneLevels<'a, T> {
    pub texels: &'a [T],
    pub offsets: [usize; 4],
}

impl<T: Texel> Source<T> for LaneLevels<'_, T> {
    #[inline(always)]
    fn texel(&self, lane: usize, local: u32) -> T {
        // As for `OneLevel`.
        self.texels.get(self.offsets[lane & 3] + local as usize).copied().unwrap_or_else(T::zeroed)
    }
}

/// Run `$body` with `$source` bound to the cheapest [`Source`] for the lanes'
/// levels, and the const `$border` to whether a wrap mode can read the
/// border colour: one monomorphised copy each, so the common case carries
/// neither per-lane level offsets nor border selects.
macro_rules! with_source {
    ($texture:expr, $levels:expr, $border_colour:expr, |$source:ident, $border:ident| $body:expr) => {{
        let levels: &LevelLanes = $levels;
        let texels = $texture.texels();
        let shared = $crate::kernel::taps::OneLevel::new(texels, levels.offset[0]);
        let lanes = $crate::kernel::taps::LaneLevels { texels, offsets: levels.offset };
        match (levels.shared, $border_colour.is_some()) {
            (true, false) => {
                const $border: bool = false;
                let $source = shared;
                $body
            }
            (true, true) => {
                const $border: bool = true;
                let $source = shared;
                $body
            }
            (false, false) => {
                const $border: bool = false;
                let $source = lanes;
                $body
            }
            (false, true) => {
                const $border: bool = true;
                let $source = lanes;
                $body
            }
        }
    }};
}
pub(crate) use with_source;

/// The raw texels at column `x`, row `y` of the lanes' levels, channel-major;
/// lanes outside the texture (ClampToBorder) read `border`.
#[inline(always)]
fn fetch4<T: Texel, const BORDER: bool>(
    source: &impl Source<T>,
    x: &AxisTaps,
    y: &AxisTaps,
    border: Option<f32x4>,
) -> Raw4 {
    // Local offsets are u32 values (a level holds at most 2^32 texels).
    let local = (x.offset + y.offset).to_array();
    let texel = |k: usize| source.texel(k, local[k] as u32);
    let raw = T::to_raw_lanes([texel(0), texel(1), texel(2), texel(3)]).each(f32x4::from);
    match border {
        Some(border) if BORDER => {
            let outside: f32x4 = cast(x.outside | y.outside);
            let colour = border.to_array();
            build4(|c| outside.select(f32x4::splat(colour[c]), raw[c]))
        }
        _ => raw,
    }
}

/// The border colour in raw units if either wrap mode can read it.
#[inline(always)]
pub(crate) fn border_of<T: Texel>(sampler: &Sampler) -> Option<f32x4> {
    let (wrap_u, wrap_v) = sampler.wrap();
    (wrap_u == Wrap::ClampToBorder || wrap_v == Wrap::ClampToBorder).then(|| raw_border::<T>(sampler))
}

/// The nearest taps of four samples (spec section 1): texel `floor(u W), floor(v H)`.
#[inline(always)]
fn nearest_taps<L: Layout, const MIXED: bool>(
    sampler: &Sampler,
    levels: &LevelLanes,
    u: f32x4,
    v: f32x4,
) -> (AxisTaps, AxisTaps) {
    let (wrap_u, wrap_v) = sampler.wrap();
    let [dx, dy] = sampler.offset();
    let i = floor4(texel_space4(u, levels.columns.size_f, f32x4::ZERO)).shifted(dx);
    let j = floor4(texel_space4(v, levels.rows.size_f, f32x4::ZERO)).shifted(dy);
    (
        columns::<L, MIXED>(levels, wrap4(wrap_u, i, &levels.columns)),
        rows::<L, MIXED>(levels, wrap4(wrap_v, j, &levels.rows)),
    )
}

/// The two column and two row taps of four bilinear footprints.
#[inline(always)]
fn footprint_taps<L: Layout, const MIXED: bool>(
    levels: &LevelLanes,
    x_pair: [Wrapped; 2],
    y_pair: [Wrapped; 2],
) -> ([AxisTaps; 2], [AxisTaps; 2]) {
    (x_pair.each(|w| columns::<L, MIXED>(levels, w)), y_pair.each(|w| rows::<L, MIXED>(levels, w)))
}

/// The column and row offsets of texels `(x, y)` (in range) of the lanes' levels.
#[inline(always)]
fn texel_axes<L: Layout, const MIXED: bool>(levels: &LevelLanes, x: i32x4, y: i32x4) -> (AxisTaps, AxisTaps) {
    let inside = |index| Wrapped { index, outside: i32x4::ZERO };
    (columns::<L, MIXED>(levels, inside(x)), rows::<L, MIXED>(levels, inside(y)))
}

/// The layout offsets of texels `(x, y)` (each in range) within the lanes'
/// levels.
#[inline(always)]
pub(crate) fn texel_offsets4<L: Layout>(levels: &LevelLanes, x: i32x4, y: i32x4) -> [u32; 4] {
    let (x, y) = addressed!(L, levels, texel_axes(levels, x, y));
    // Local offsets are u32 values (a level holds at most 2^32 texels).
    cast(x.offset + y.offset)
}

/// Nearest on the lanes' levels, channel-major.
#[inline(always)]
pub(crate) fn nearest4<T: Texel, L: Layout, const BORDER: bool>(
    sampler: &Sampler,
    source: &impl Source<T>,
    levels: &LevelLanes,
    u: f32x4,
    v: f32x4,
    border: Option<f32x4>,
) -> Raw4 {
    let (x, y) = addressed!(L, levels, nearest_taps(sampler, levels, u, v));
    fetch4::<T, BORDER>(source, &x, &y, border)
}

/// [`nearest4`] for four samples of one level, one RGBA `f32x4` (raw) per
/// sample: no blend, so no channel-major detour and no transpose.
#[inline(always)]
pub(crate) fn nearest4_by_sample<T: Texel, L: Layout, const BORDER: bool>(
    sampler: &Sampler,
    source: &impl Source<T>,
    levels: &LevelLanes,
    u: f32x4,
    v: f32x4,
    border: Option<f32x4>,
) -> [f32x4; 4] {
    let (local, outside) = nearest_tap4::<L>(sampler, levels, u, v);
    let texel = |k: usize| match border {
        Some(colour) if BORDER && outside[k] != 0 => colour,
        _ => f32x4::from(source.texel(k, local[k]).to_raw()),
    };
    [texel(0), texel(1), texel(2), texel(3)]
}

/// The nearest texels of four samples: their layout offsets within the
/// lanes' levels, and the lanes that read the border colour instead (all
/// bits set).
#[inline(always)]
pub(crate) fn nearest_tap4<L: Layout>(
    sampler: &Sampler,
    levels: &LevelLanes,
    u: f32x4,
    v: f32x4,
) -> ([u32; 4], [i32; 4]) {
    let (x, y) = addressed!(L, levels, nearest_taps(sampler, levels, u, v));
    // Local offsets are u32 values (a level holds at most 2^32 texels).
    (cast(x.offset + y.offset), cast(x.outside | y.outside))
}

/// Four bilinear footprints: their two column and two row taps and their
/// fractions across (`a`) and down (`b`).
#[derive(Clone, Copy)]
pub(crate) struct Footprint4 {
    pub x: [AxisTaps; 2],
    pub y: [AxisTaps; 2],
    pub a: f32x4,
    pub b: f32x4,
}

impl Footprint4 {
    /// The layout offsets of tap `(i, j)` of each lane within its level
    /// (`x[i] + y[j]`), and the lanes that read the border colour there
    /// (all bits set).
    #[inline(always)]
    pub(crate) fn tap(&self, i: usize, j: usize) -> ([u32; 4], [i32; 4]) {
        let (x, y) = (&self.x[i & 1], &self.y[j & 1]);
        // Local offsets are u32 values (a level holds at most 2^32 texels).
        (cast(x.offset + y.offset), cast(x.outside | y.outside))
    }
}

/// The bilinear footprints of four samples on the lanes' levels (spec
/// section 3). Lanes set in `nearest` (all bits) take the nearest texel
/// instead: offset 0, all four taps on that texel, fractions 0.
#[inline(always)]
pub(crate) fn footprint4<L: Layout>(
    sampler: &Sampler,
    levels: &LevelLanes,
    u: f32x4,
    v: f32x4,
    nearest: f32x4,
) -> Footprint4 {
    let (wrap_u, wrap_v) = sampler.wrap();
    let offset = nearest.select(f32x4::ZERO, f32x4::splat(0.5));
    let x = texel_space4(u, levels.columns.size_f, offset);
    let y = texel_space4(v, levels.rows.size_f, offset);
    let (i0, j0) = (floor4(x), floor4(y));
    // Fractions exactly as the reference: x - floor(x).
    let a = nearest.select(f32x4::ZERO, x - i0.float);
    let b = nearest.select(f32x4::ZERO, y - j0.float);
    // The sampler's constant offset moves every tap.
    let [dx, dy] = sampler.offset();
    let (i0, j0) = (i0.shifted(dx), j0.shifted(dy));
    let (x_pair, y_pair) = (wrap_pair4(wrap_u, i0, &levels.columns), wrap_pair4(wrap_v, j0, &levels.rows));
    let ([x0, x1], [y0, y1]) = addressed!(L, levels, footprint_taps(levels, x_pair, y_pair));
    // A nearest lane reads its one texel four times, not its neighbours with
    // weight 0: a NaN neighbour must not reach it (spec section 8, item 11).
    // With no nearest lane (a constant zero mask) this folds away.
    let nearest_lanes: i32x4 = cast(nearest);
    let (x1, y1) = (x1.or_where(nearest_lanes, &x0), y1.or_where(nearest_lanes, &y0));
    Footprint4 { x: [x0, x1], y: [y0, y1], a, b }
}

/// Bilinear on the lanes' levels (spec section 3). Lanes set in `nearest`
/// (all bits) take the nearest texel instead: offset 0, all four taps on
/// that texel, which is how a batch mixes the mag and min filters.
#[inline(always)]
pub(crate) fn bilinear4<T: Texel, L: Layout, const BORDER: bool>(
    sampler: &Sampler,
    source: &impl Source<T>,
    levels: &LevelLanes,
    u: f32x4,
    v: f32x4,
    nearest: f32x4,
    border: Option<f32x4>,
) -> Raw4 {
    blend_footprint4::<T, BORDER>(source, &footprint4::<L>(sampler, levels, u, v, nearest), border)
}

/// The bilinear blend of four lanes' footprint read from `source`: the
/// second half of [`bilinear4`], for callers that read one footprint from
/// several sources (the two depth slices of a 3D texture).
#[inline(always)]
pub(crate) fn blend_footprint4<T: Texel, const BORDER: bool>(
    source: &impl Source<T>,
    footprint: &Footprint4,
    border: Option<f32x4>,
) -> Raw4 {
    let Footprint4 { x: [x0, x1], y: [y0, y1], a, b } = *footprint;
    let t00 = fetch4::<T, BORDER>(source, &x0, &y0, border);
    let t10 = fetch4::<T, BORDER>(source, &x1, &y0, border);
    let t01 = fetch4::<T, BORDER>(source, &x0, &y1, border);
    let t11 = fetch4::<T, BORDER>(source, &x1, &y1, border);
    // Single-channel formats without a border keep their constant channels.
    let blended = if T::CHANNELS == 1 && !BORDER { 1 } else { 4 };
    let mut out = t00;
    for c in 0..blended {
        let top = a.mul_add(t10[c] - t00[c], t00[c]);
        let bottom = a.mul_add(t11[c] - t01[c], t01[c]);
        out[c] = b.mul_add(bottom - top, top);
    }
    out
}

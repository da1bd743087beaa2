//! One level, four samples: where the taps are (lane-wise index math) and
//! what they blend to. Four samples travel as structure of arrays: `Raw4[c]`
//! holds channel `c` of the four samples, in the texel format's raw units
//! (`Texel::to_raw_lanes`); `finish4` scales them to linear light, clamps the
//! 8-bit formats to [0, 1], and transposes to one RGBA per sample.

use super::lanes::{LevelLanes, floor_to_int, texel_space4, wrap4};
use crate::layout::Layout;
use crate::sampler::Sampler;
use crate::texel::Texel;
use crate::texture::Texture;
use crate::wrap::Wrap;
use bytemuck::cast;
use wide::{f32x4, i32x4};

/// Four samples' results, channel-major: `raw[c]` lane `k` is channel `c` of sample `k`.
pub(crate) type Raw4 = [f32x4; 4];

/// The border colour in raw units of `T`.
#[inline(always)]
fn raw_border<T: Texel>(sampler: &Sampler) -> f32x4 {
    f32x4::from(sampler.border()) / f32x4::from(T::RAW_SCALE)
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
        if !T::UNIT_RANGE {
            return Bounds(None);
        }
        let (wrap_u, wrap_v) = sampler.wrap();
        let (low, high) = (f32x4::ZERO, f32x4::ONE);
        if wrap_u == Wrap::ClampToBorder || wrap_v == Wrap::ClampToBorder {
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

/// Raw units of one sample to linear light, within `bounds`.
#[inline(always)]
pub(crate) fn finish<T: Texel>(raw: f32x4, bounds: Bounds) -> [f32; 4] {
    let linear = raw * f32x4::from(T::RAW_SCALE);
    match bounds.0 {
        Some((low, high)) => linear.max(low).min(high).to_array(),
        None => linear.to_array(),
    }
}

/// [`finish`] for four samples: scale, clamp, and transpose to one RGBA each.
#[inline(always)]
pub(crate) fn finish4<T: Texel>(raw: Raw4, bounds: Bounds) -> [f32x4; 4] {
    let scale = T::RAW_SCALE;
    let mut channels = [f32x4::ZERO; 4];
    for c in 0..4 {
        let linear = raw[c] * f32x4::splat(scale[c]);
        channels[c] = match bounds.channel(c) {
            Some((low, high)) => linear.max(low).min(high),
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
struct AxisTaps {
    offset: i32x4,
    outside: i32x4,
}

#[inline(always)]
fn column_taps<L: Layout>(mode: Wrap, levels: &LevelLanes, i: i32x4) -> AxisTaps {
    let (x, outside) = wrap4(mode, i, levels.width, levels.inv_width);
    AxisTaps { offset: L::column_offset4(x), outside }
}

#[inline(always)]
fn row_taps<L: Layout>(mode: Wrap, levels: &LevelLanes, j: i32x4) -> AxisTaps {
    let (y, outside) = wrap4(mode, j, levels.height, levels.inv_height);
    AxisTaps { offset: L::row_offset4(levels.pitch, y), outside }
}

/// The raw texels at column `x`, row `y` of the lanes' levels, channel-major;
/// lanes outside the texture (ClampToBorder) read `border`.
#[inline(always)]
fn fetch4<T: Texel, L: Layout>(
    texture: &Texture<'_, T, L>,
    levels: &LevelLanes,
    x: &AxisTaps,
    y: &AxisTaps,
    border: Option<f32x4>,
) -> Raw4 {
    // Local offsets are u32 values (a level holds at most 2^32 texels).
    let local = (x.offset + y.offset).to_array();
    let texels = texture.texels();
    let texel = |k: usize| {
        // In bounds for every texture the crate builds or wraps (a wrapped
        // texel of a level inside the checked storage); zero otherwise.
        texels.get(levels.offset[k] + local[k] as u32 as usize).copied().unwrap_or_else(T::zeroed)
    };
    let raw = T::to_raw_lanes([texel(0), texel(1), texel(2), texel(3)]);
    match border {
        None => raw,
        Some(border) => {
            let outside: f32x4 = cast(x.outside | y.outside);
            let colour = border.to_array();
            [0, 1, 2, 3].map(|c| outside.select(f32x4::splat(colour[c]), raw[c]))
        }
    }
}

/// The border colour in raw units if either wrap mode can read it.
#[inline(always)]
pub(crate) fn border_of<T: Texel>(sampler: &Sampler) -> Option<f32x4> {
    let (wrap_u, wrap_v) = sampler.wrap();
    (wrap_u == Wrap::ClampToBorder || wrap_v == Wrap::ClampToBorder).then(|| raw_border::<T>(sampler))
}

/// Nearest on the lanes' levels (SPEC section 1): texel `floor(u W), floor(v H)`.
#[inline(always)]
pub(crate) fn nearest4<T: Texel, L: Layout>(
    sampler: &Sampler,
    texture: &Texture<'_, T, L>,
    levels: &LevelLanes,
    u: f32x4,
    v: f32x4,
    border: Option<f32x4>,
) -> Raw4 {
    let (wrap_u, wrap_v) = sampler.wrap();
    let i = floor_to_int(texel_space4(u, levels.width_f, f32x4::ZERO));
    let j = floor_to_int(texel_space4(v, levels.height_f, f32x4::ZERO));
    let x = column_taps::<L>(wrap_u, levels, i);
    let y = row_taps::<L>(wrap_v, levels, j);
    fetch4(texture, levels, &x, &y, border)
}

/// [`nearest4`] for four samples of one level, one RGBA `f32x4` (raw) per
/// sample: no blend, so no channel-major detour and no transpose.
#[inline(always)]
pub(crate) fn nearest4_by_sample<T: Texel, L: Layout>(
    sampler: &Sampler,
    texture: &Texture<'_, T, L>,
    levels: &LevelLanes,
    u: f32x4,
    v: f32x4,
    border: Option<f32x4>,
) -> [f32x4; 4] {
    let (wrap_u, wrap_v) = sampler.wrap();
    let i = floor_to_int(texel_space4(u, levels.width_f, f32x4::ZERO));
    let j = floor_to_int(texel_space4(v, levels.height_f, f32x4::ZERO));
    let x = column_taps::<L>(wrap_u, levels, i);
    let y = row_taps::<L>(wrap_v, levels, j);
    let local = (x.offset + y.offset).to_array();
    let outside = (x.outside | y.outside).to_array();
    let texels = texture.texels();
    let texel = |k: usize| match border {
        Some(colour) if outside[k] != 0 => colour,
        // In bounds for every texture the crate builds or wraps; zero otherwise.
        _ => texels.get(levels.offset[k] + local[k] as u32 as usize).copied().unwrap_or_else(T::zeroed).to_raw(),
    };
    [texel(0), texel(1), texel(2), texel(3)]
}

/// Bilinear on the lanes' levels (SPEC section 3). Lanes set in `nearest`
/// (all bits) take the nearest texel instead: offset 0, weights 0, which is
/// how a batch mixes the mag and min filters.
#[inline(always)]
pub(crate) fn bilinear4<T: Texel, L: Layout>(
    sampler: &Sampler,
    texture: &Texture<'_, T, L>,
    levels: &LevelLanes,
    u: f32x4,
    v: f32x4,
    nearest: f32x4,
    border: Option<f32x4>,
) -> Raw4 {
    let (wrap_u, wrap_v) = sampler.wrap();
    let offset = nearest.select(f32x4::ZERO, f32x4::splat(0.5));
    let x = texel_space4(u, levels.width_f, offset);
    let y = texel_space4(v, levels.height_f, offset);
    let (i0, j0) = (floor_to_int(x), floor_to_int(y));
    // Fractions exactly as the reference: x - floor(x).
    let a = nearest.select(f32x4::ZERO, x - i0.round_float());
    let b = nearest.select(f32x4::ZERO, y - j0.round_float());
    let x0 = column_taps::<L>(wrap_u, levels, i0);
    let x1 = column_taps::<L>(wrap_u, levels, i0 + i32x4::ONE);
    let y0 = row_taps::<L>(wrap_v, levels, j0);
    let y1 = row_taps::<L>(wrap_v, levels, j0 + i32x4::ONE);
    let t00 = fetch4(texture, levels, &x0, &y0, border);
    let t10 = fetch4(texture, levels, &x1, &y0, border);
    let t01 = fetch4(texture, levels, &x0, &y1, border);
    let t11 = fetch4(texture, levels, &x1, &y1, border);
    // Single-channel formats without a border keep their constant channels.
    let blended = if T::CHANNELS == 1 && border.is_none() { 1 } else { 4 };
    let mut out = t00;
    for c in 0..blended {
        let top = a.mul_add(t10[c] - t00[c], t00[c]);
        let bottom = a.mul_add(t11[c] - t01[c], t01[c]);
        out[c] = b.mul_add(bottom - top, top);
    }
    out
}

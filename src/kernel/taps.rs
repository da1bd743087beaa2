//! One level, four samples: where the taps are (lane-wise index math) and
//! what they blend to. Results are in the texel format's raw units
//! (`Texel::to_raw`); `finish` scales them to linear light once per sample.

use super::lanes::{LevelLanes, floor_to_int, texel_space4, wrap4};
use crate::layout::Layout;
use crate::sampler::Sampler;
use crate::texel::Texel;
use crate::texture::Texture;
use bytemuck::cast;
use wide::{f32x4, i32x4};

/// Four samples' results, one `f32x4` (RGBA, raw units) per sample.
pub(crate) type Raw4 = [f32x4; 4];

/// The border colour in raw units of `T`.
#[inline(always)]
pub(crate) fn raw_border<T: Texel>(sampler: &Sampler) -> f32x4 {
    f32x4::from(sampler.border()) / f32x4::from(T::RAW_SCALE)
}

/// Raw units to linear light; 8-bit formats clamped to `[0, 1]` so rounding
/// in the blend can never leave the range.
#[inline(always)]
pub(crate) fn finish<T: Texel>(raw: f32x4) -> [f32; 4] {
    let linear = raw * f32x4::from(T::RAW_SCALE);
    if T::UNIT_RANGE { linear.max(f32x4::ZERO).min(f32x4::ONE).to_array() } else { linear.to_array() }
}

/// Buffer indices of one tap of four samples, plus a bit per lane that reads
/// the border colour instead.
#[derive(Clone, Copy)]
struct Tap4 {
    index: [usize; 4],
    border: u32,
}

/// Tap `(i, j)` (integer texel indices per lane) on the lanes' levels.
#[inline(always)]
fn tap4<L: Layout>(sampler: &Sampler, levels: &LevelLanes, i: i32x4, j: i32x4) -> Tap4 {
    let (wrap_u, wrap_v) = sampler.wrap();
    let (x, outside_x) = wrap4(wrap_u, i, levels.width, levels.inv_width);
    let (y, outside_y) = wrap4(wrap_v, j, levels.height, levels.inv_height);
    let local = L::local_index4(levels.pitch, x, y).to_array();
    let border = cast::<i32x4, wide::f32x4>(outside_x | outside_y).to_bitmask();
    // Local indices are u32 values (a level has at most 2^32 texels).
    let index = core::array::from_fn(|k| levels.offset[k] + local[k] as u32 as usize);
    Tap4 { index, border }
}

/// The texel of lane `k` of `tap`, raw: the border colour where wrapping said so.
#[inline(always)]
fn fetch<T: Texel, L: Layout>(texture: &Texture<'_, T, L>, tap: &Tap4, k: usize, border: f32x4) -> f32x4 {
    if tap.border & (1 << k) != 0 {
        return border;
    }
    // In bounds for every texture built or wrapped by the crate: the index is
    // a wrapped texel of a level inside the checked storage; zero otherwise.
    texture.texels().get(tap.index[k]).copied().unwrap_or_else(T::zeroed).to_raw()
}

/// Red channel of lane `k` of `tap` (single-channel formats, no border).
#[inline(always)]
fn fetch_red<T: Texel, L: Layout>(texture: &Texture<'_, T, L>, tap: &Tap4, k: usize) -> f32 {
    texture.texels().get(tap.index[k]).copied().unwrap_or_else(T::zeroed).to_raw().to_array()[0]
}

/// Nearest on the lanes' levels (SPEC section 1): texel `floor(u W), floor(v H)`.
#[inline(always)]
pub(crate) fn nearest4<T: Texel, L: Layout>(
    sampler: &Sampler,
    texture: &Texture<'_, T, L>,
    levels: &LevelLanes,
    u: f32x4,
    v: f32x4,
) -> Raw4 {
    let i = floor_to_int(texel_space4(u, levels.width_f, f32x4::ZERO));
    let j = floor_to_int(texel_space4(v, levels.height_f, f32x4::ZERO));
    let tap = tap4::<L>(sampler, levels, i, j);
    let border = raw_border::<T>(sampler);
    core::array::from_fn(|k| fetch(texture, &tap, k, border))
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
) -> Raw4 {
    let offset = nearest.select(f32x4::ZERO, f32x4::splat(0.5));
    let x = texel_space4(u, levels.width_f, offset);
    let y = texel_space4(v, levels.height_f, offset);
    let (i0, j0) = (floor_to_int(x), floor_to_int(y));
    // Fractions exactly as the reference: x - floor(x).
    let a = nearest.select(f32x4::ZERO, x - i0.round_float());
    let b = nearest.select(f32x4::ZERO, y - j0.round_float());
    let (i1, j1) = (i0 + i32x4::ONE, j0 + i32x4::ONE);
    let taps = [
        tap4::<L>(sampler, levels, i0, j0),
        tap4::<L>(sampler, levels, i1, j0),
        tap4::<L>(sampler, levels, i0, j1),
        tap4::<L>(sampler, levels, i1, j1),
    ];
    let (a, b) = (a.to_array(), b.to_array());
    let any_border = taps.iter().any(|t| t.border != 0);
    if T::CHANNELS == 1 && !any_border {
        // Single channel: blend the four samples lane-wise (structure of arrays).
        let corner = |c: usize| f32x4::from(core::array::from_fn::<f32, 4, _>(|k| fetch_red(texture, &taps[c], k)));
        let (a4, b4) = (f32x4::from(a), f32x4::from(b));
        let top = a4.mul_add(corner(1) - corner(0), corner(0));
        let bottom = a4.mul_add(corner(3) - corner(2), corner(2));
        let red = b4.mul_add(bottom - top, top).to_array();
        return red.map(|r| f32x4::from([r, 0.0, 0.0, 1.0]));
    }
    let border = raw_border::<T>(sampler);
    core::array::from_fn(|k| {
        let texel = |c: usize| fetch(texture, &taps[c], k, border);
        let (t00, t10, t01, t11) = (texel(0), texel(1), texel(2), texel(3));
        let (ak, bk) = (f32x4::splat(a[k]), f32x4::splat(b[k]));
        let top = ak.mul_add(t10 - t00, t00);
        let bottom = ak.mul_add(t11 - t01, t01);
        bk.mul_add(bottom - top, top)
    })
}

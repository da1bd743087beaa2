//! One sample at a time: scalar index math (one division per axis), the RGBA
//! channels blended together in one `f32x4`.

use super::lanes::floor_to_int1;
use super::taps::border_of;
use crate::layout::{Layout, Level};
use crate::sampler::{Filter, Sampler};
use crate::texel::Texel;
use crate::texture::Texture;
use crate::wrap::texel_space;
use wide::f32x4;

/// Texel `(x, y)` of `level` in raw units, or the border colour for `None`
/// (wrapping gives `None` only under `ClampToBorder`, where `border` is set).
#[inline(always)]
fn texel<T: Texel, L: Layout>(
    texture: &Texture<'_, T, L>,
    level: &Level,
    x: Option<u32>,
    y: Option<u32>,
    border: Option<f32x4>,
) -> f32x4 {
    match (x, y) {
        (Some(x), Some(y)) => texture.fetch(level, x, y).to_raw(),
        _ => border.unwrap_or(f32x4::ZERO),
    }
}

/// Nearest or bilinear on one level, raw units.
#[inline]
pub(crate) fn filter_level1<T: Texel, L: Layout>(
    sampler: &Sampler,
    texture: &Texture<'_, T, L>,
    filter: Filter,
    level: usize,
    u: f32,
    v: f32,
) -> f32x4 {
    let level = texture.geometry().level_clamped(level);
    let (wrap_u, wrap_v) = sampler.wrap();
    // The border in raw units costs a division: only where it can be read.
    let border = border_of::<T>(sampler);
    match filter {
        Filter::Nearest => {
            let i = floor_to_int1(texel_space(u, level.width, 0.0));
            let j = floor_to_int1(texel_space(v, level.height, 0.0));
            texel(texture, level, wrap_u.apply(i, level.width), wrap_v.apply(j, level.height), border)
        }
        Filter::Linear => {
            let x = texel_space(u, level.width, 0.5);
            let y = texel_space(v, level.height, 0.5);
            let (i0, j0) = (floor_to_int1(x), floor_to_int1(y));
            let (a, b) = (f32x4::splat(x - i0 as f32), f32x4::splat(y - j0 as f32));
            let (x0, x1) = wrap_u.apply_pair(i0, level.width);
            let (y0, y1) = wrap_v.apply_pair(j0, level.height);
            let t00 = texel(texture, level, x0, y0, border);
            let t10 = texel(texture, level, x1, y0, border);
            let t01 = texel(texture, level, x0, y1, border);
            let t11 = texel(texture, level, x1, y1, border);
            let top = a.mul_add(t10 - t00, t00);
            let bottom = a.mul_add(t11 - t01, t01);
            b.mul_add(bottom - top, top)
        }
    }
}

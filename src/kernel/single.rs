//! One sample at a time: scalar index math (one division per axis), the RGBA
//! channels blended together in one `f32x4`.

use super::lanes::floor_to_int1;
use super::taps::border_of;
use crate::format::texel::Texel;
use crate::sampler::wrap::texel_space;
use crate::sampler::{Filter, Sampler};
use crate::storage::layout::{Layout, Linear};
use crate::storage::texture::Texture;
use wide::f32x4;

/// The texel at layout offsets `column + row` of a level (`texels` starts
/// at the level) in raw units, or the border colour where wrapping gave
/// `None` (only under `ClampToBorder`, where `border` is set).
#[inline(always)]
fn texel<T: Texel>(texels: &[T], column: Option<usize>, row: Option<usize>, border: Option<f32x4>) -> f32x4 {
    match (column, row) {
        // In bounds for every texture the crate builds or wraps; zero otherwise.
        (Some(c), Some(r)) => f32x4::from(texels.get(c + r).copied().unwrap_or_else(T::zeroed).to_raw()),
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
    let texels = texture.texels().get(level.offset..).unwrap_or(&[]);
    // A layout index is a column offset plus a row offset: two of each for
    // the four taps of a footprint.
    let column =
        |x: Option<u32>| x.map(|x| if level.row_major { Linear::column_offset(x) } else { L::column_offset(x) });
    let row = |y: Option<u32>| {
        y.map(|y| if level.row_major { Linear::row_offset(level.pitch, y) } else { L::row_offset(level.pitch, y) })
    };
    // The sampler's constant offset moves every tap (|index| <= 2^24 + 9).
    let [dx, dy] = sampler.offset();
    match filter {
        Filter::Nearest => {
            let i = floor_to_int1(texel_space(u, level.width, 0.0)) + dx;
            let j = floor_to_int1(texel_space(v, level.height, 0.0)) + dy;
            texel(texels, column(wrap_u.apply(i, level.width)), row(wrap_v.apply(j, level.height)), border)
        }
        Filter::Linear => {
            let x = texel_space(u, level.width, 0.5);
            let y = texel_space(v, level.height, 0.5);
            let (i0, j0) = (floor_to_int1(x), floor_to_int1(y));
            let (a, b) = (f32x4::splat(x - i0 as f32), f32x4::splat(y - j0 as f32));
            let (x0, x1) = wrap_u.apply_pair(i0 + dx, level.width);
            let (y0, y1) = wrap_v.apply_pair(j0 + dy, level.height);
            let (c0, c1, r0, r1) = (column(x0), column(x1), row(y0), row(y1));
            let t00 = texel(texels, c0, r0, border);
            let t10 = texel(texels, c1, r0, border);
            let t01 = texel(texels, c0, r1, border);
            let t11 = texel(texels, c1, r1, border);
            let top = a.mul_add(t10 - t00, t00);
            let bottom = a.mul_add(t11 - t01, t01);
            b.mul_add(bottom - top, top)
        }
    }
}

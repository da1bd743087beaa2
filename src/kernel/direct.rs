//! The batch forms of the reads that do not filter (the reference's
//! `fetch` and `gather`): the layout offsets four at a time with the
//! filters' lane-wise index math, one scalar load and decode a texel.
//! Results equal the reference's bit for bit.

use super::lanes::LevelLanes;
use super::taps::{OneLevel, Source, border_of, footprint4, texel_offsets4};
use super::{lanes_of, pairs4};
use crate::layout::Layout;
use crate::sampler::Sampler;
use crate::texel::Texel;
use crate::texture::Texture;
use wide::{f32x4, i32x4};

/// `Sampler::fetch_batch`: `out[k]` from `xy[k]` (lengths checked by the caller).
pub(crate) fn fetch_batch<T: Texel, L: Layout>(
    s: &Sampler,
    t: &Texture<'_, T, L>,
    xy: &[[i32; 2]],
    level: u32,
    out: &mut [[f32; 4]],
) {
    let Some(info) = usize::try_from(level).ok().and_then(|k| t.geometry().level(k)) else {
        out.fill([0.0; 4]);
        return;
    };
    let levels = LevelLanes::splat(t.geometry(), level as usize);
    let source = OneLevel::new(t.texels(), info.offset);
    let [dx, dy] = s.offset();
    // Level sizes are at most 2^16: exact as i32.
    let (width, height) = (i32x4::splat(info.width as i32), i32x4::splat(info.height as i32));
    for (chunk, results) in out.chunks_mut(4).enumerate() {
        let four = lanes_of(xy, chunk * 4, [0, 0]);
        // A wrapping add: a coordinate near i32::MAX wraps negative, outside
        // like the reference's saturated one.
        let x = i32x4::from(four.map(|p| p[0])) + i32x4::splat(dx);
        let y = i32x4::from(four.map(|p| p[1])) + i32x4::splat(dy);
        let inside = !x.simd_lt(i32x4::ZERO) & x.simd_lt(width) & !y.simd_lt(i32x4::ZERO) & y.simd_lt(height);
        // Lanes outside read texel (0, 0) and are replaced by zero.
        let local = texel_offsets4::<L>(&levels, inside & x, inside & y);
        let inside = inside.to_array();
        for (k, slot) in results.iter_mut().enumerate() {
            *slot = if inside[k & 3] != 0 { source.texel(k, local[k & 3]).to_linear() } else { [0.0; 4] };
        }
    }
}

/// `Sampler::gather_batch`: `out[k]` from `uv[k]` (lengths checked by the caller).
pub(crate) fn gather_batch<T: Texel, L: Layout>(
    s: &Sampler,
    t: &Texture<'_, T, L>,
    uv: &[[f32; 2]],
    component: usize,
    out: &mut [[f32; 4]],
) {
    let levels = LevelLanes::splat(t.geometry(), 0);
    let source = OneLevel::new(t.texels(), levels.offset[0]);
    let c = component.min(3);
    let border = border_of::<T>(s).map(|_| s.border()[c]);
    for (chunk, results) in out.chunks_mut(4).enumerate() {
        let (u, v) = pairs4(uv, chunk * 4);
        let footprint = footprint4::<L>(s, &levels, u, v, f32x4::ZERO);
        // Vulkan's order: (i0, j1), (i1, j1), (i1, j0), (i0, j0).
        let taps = [footprint.tap(0, 1), footprint.tap(1, 1), footprint.tap(1, 0), footprint.tap(0, 0)];
        for (k, slot) in results.iter_mut().enumerate() {
            let k = k & 3;
            *slot = taps.map(|(local, outside)| match border {
                Some(colour) if outside[k] != 0 => colour,
                _ => source.texel(k, local[k]).to_linear()[c],
            });
        }
    }
}

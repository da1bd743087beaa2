//! The reads that do not filter (docs/spec.md, "Texel fetch" and "Gather"):
//! one stored texel by integer coordinates, and the four texels of a
//! bilinear footprint.

use super::{Source, wrapped_texel};
use crate::format::texel::Texel;
use crate::sampler::Sampler;
use crate::sampler::wrap::texel_space;
use crate::storage::layout::Layout;
use crate::storage::texture::Texture;

/// Texel fetch (Vulkan `OpImageFetch`, GLSL `texelFetch`): texel `(x, y)`
/// of `level`, moved by the sampler's constant offset, decoded; no filter,
/// no wrap, no border. Outside the level, or at a level the texture does
/// not have, the result is `[0, 0, 0, 0]`.
///
/// ```
/// # use mipfilter::*;
/// # let base = [R32F(0.0), R32F(1.0), R32F(2.0), R32F(3.0)];
/// # let mut storage = [R32F(0.0); Linear::required_len(2, 2)];
/// # let t = Texture::<R32F, Linear>::build_with_layout(&base, 2, 2, 2, &mut storage, BuildOptions::default()).unwrap();
/// assert_eq!(reference::fetch(&Sampler::NEAREST, &t, 1, 1, 0), [3.0, 0.0, 0.0, 1.0]);
/// assert_eq!(reference::fetch(&Sampler::NEAREST, &t, 2, 0, 0), [0.0; 4]); // outside
/// assert_eq!(reference::fetch(&Sampler::NEAREST.with_offset([1, 0]), &t, 0, 0, 0)[0], 1.0);
/// ```
#[must_use]
pub fn fetch<T: Texel, L: Layout>(
    sampler: &Sampler,
    texture: &Texture<'_, T, L>,
    x: i32,
    y: i32,
    level: u32,
) -> [f32; 4] {
    let [dx, dy] = sampler.offset();
    let (x, y) = (x.saturating_add(dx), y.saturating_add(dy));
    match (u32::try_from(x), u32::try_from(y), usize::try_from(level)) {
        (Ok(x), Ok(y), Ok(level)) => texture.texel(level, x, y).map_or([0.0; 4], Texel::to_linear),
        _ => [0.0; 4],
    }
}

/// Gather (Vulkan "Texel Gathering", GLSL `textureGather`): component
/// `component` (0 red ... 3 alpha; larger reads alpha) of the four texels
/// a bilinear footprint at `(u, v)` reads on level 0, in Vulkan's order
/// `(i0, j1), (i1, j1), (i1, j0), (i0, j0)`; wrapped, offset and bordered
/// as the filters read them. Missing channels read as their substitutes.
/// On a [`Compared`](super::Compared) texture: the four comparisons.
///
/// ```
/// # use mipfilter::*;
/// # let base = [R32F(0.0), R32F(1.0), R32F(2.0), R32F(3.0)];
/// # let mut storage = [R32F(0.0); Linear::required_len(2, 2)];
/// # let t = Texture::<R32F, Linear>::build_with_layout(&base, 2, 2, 2, &mut storage, BuildOptions::default()).unwrap();
/// // The middle: i0 = j0 = 0, i1 = j1 = 1.
/// assert_eq!(reference::gather(&Sampler::BILINEAR, &t, 0.5, 0.5, 0), [2.0, 3.0, 1.0, 0.0]);
/// ```
#[must_use]
pub fn gather<S: Source + ?Sized>(sampler: &Sampler, texture: &S, u: f32, v: f32, component: usize) -> [f32; 4] {
    let level = texture.geometry().level_clamped(0);
    let x = texel_space(u, level.width, 0.5);
    let y = texel_space(v, level.height, 0.5);
    // texel_space clamps to ±2^24, so the casts to i32 are exact.
    let (i0, j0) = (libm::floorf(x) as i32, libm::floorf(y) as i32);
    let c = component.min(3);
    let texel = |i, j| wrapped_texel(sampler, texture, level, i, j)[c];
    [texel(i0, j0 + 1), texel(i0 + 1, j0 + 1), texel(i0 + 1, j0), texel(i0, j0)]
}

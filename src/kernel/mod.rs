//! The fast paths. Until the SIMD kernels land these forward to the reference.

use crate::layout::Layout;
use crate::reference;
use crate::sampler::Sampler;
use crate::texel::Texel;
use crate::texture::Texture;

#[inline]
pub(crate) fn sample_lod<T: Texel, L: Layout>(
    s: &Sampler,
    t: &Texture<'_, T, L>,
    u: f32,
    v: f32,
    lod: f32,
) -> [f32; 4] {
    reference::sample_lod(s, t, u, v, lod)
}

#[inline]
pub(crate) fn sample_grad<T: Texel, L: Layout>(
    s: &Sampler,
    t: &Texture<'_, T, L>,
    u: f32,
    v: f32,
    ddx: [f32; 2],
    ddy: [f32; 2],
) -> [f32; 4] {
    reference::sample_grad(s, t, u, v, ddx, ddy)
}

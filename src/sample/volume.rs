//! The 3D kind: [`Volume`] (and the owning `OwnedVolume`) with coordinates
//! `[u, v, w]`, through the four-wide kernel of `kernel/volume.rs` for every
//! sample (a single sample is a batch of one). 3D textures filter in `f32`
//! (GPU precision does not apply) and isotropically (Vulkan has no
//! anisotropy for them: [`reference::volume_lambda`]); they take no depth
//! comparison and no gather (a compile error), and fetch by `[x, y, z]`.

use crate::format::texel::Texel;
use crate::kernel::sample_volume_batch;
use crate::reference::{self, volume_lambda};
use crate::sample::query::{FetchKind, Many, One, Sealed, TextureKind};
use crate::sampler::Sampler;
use crate::storage::layout::Layout;
use crate::storage::volume::Volume;

/// A point difference: the derivative of a quad.
#[inline]
fn difference(a: [f32; 3], b: [f32; 3]) -> [f32; 3] {
    [b[0] - a[0], b[1] - a[1], b[2] - a[2]]
}

impl<T: Texel, L: Layout> Sealed for Volume<'_, T, L> {}

impl<T: Texel, L: Layout> TextureKind for Volume<'_, T, L> {
    type Coord = [f32; 3];
    type Deriv = [f32; 3];

    #[inline]
    fn sample_one(&self, sampler: &Sampler, uvw: [f32; 3], lod: One<[f32; 3]>) -> [f32; 4] {
        let lambda = match lod {
            One::Lod(lod) => sampler.clamp_lambda(lod),
            One::Grad(ddx, ddy) => volume_lambda(sampler, self, ddx, ddy),
        };
        let mut out = [[0.0; 4]];
        sample_volume_batch(sampler, self, &[uvw], |_| lambda, &mut out);
        out[0]
    }

    fn sample_many(&self, sampler: &Sampler, uvw: &[[f32; 3]], lods: Many<'_, [f32; 3]>, out: &mut [[f32; 4]]) {
        match lods {
            Many::Lod(lod) => {
                let lambda = sampler.clamp_lambda(lod);
                sample_volume_batch(sampler, self, uvw, |_| lambda, out);
            }
            Many::PerSample(lod) => sample_volume_batch(sampler, self, uvw, |k| sampler.clamp_lambda(lod[k]), out),
            Many::Grad(ddx, ddy) => {
                sample_volume_batch(sampler, self, uvw, |k| volume_lambda(sampler, self, ddx[k], ddy[k]), out);
            }
        }
    }

    #[inline]
    fn quad_derivatives(quad: &[[f32; 3]; 4]) -> ([f32; 3], [f32; 3]) {
        (difference(quad[0], quad[1]), difference(quad[0], quad[2]))
    }
}

impl<T: Texel, L: Layout> FetchKind for Volume<'_, T, L> {
    type Texel = [i32; 3];

    #[inline]
    fn fetch_one(&self, sampler: &Sampler, [x, y, z]: [i32; 3], level: u32) -> [f32; 4] {
        reference::volume_fetch(sampler, self, x, y, z, level)
    }

    fn fetch_many(&self, sampler: &Sampler, texels: &[[i32; 3]], level: u32, out: &mut [[f32; 4]]) {
        for (&texel, slot) in texels.iter().zip(out.iter_mut()) {
            *slot = self.fetch_one(sampler, texel, level);
        }
    }
}

#[cfg(feature = "alloc")]
mod owned {
    use super::*;
    use crate::sample::texture::through_view;
    use crate::storage::owned::OwnedVolume;
    through_view!(sample OwnedVolume, volume, Volume, [f32; 3], [f32; 3]);
    through_view!(fetch OwnedVolume, volume, [i32; 3]);
}

//! The 2D kind: [`Texture`] (and the owning `OwnedTexture`, through its
//! view) as a [`TextureKind`], [`CompareKind`], [`GatherKind`] and
//! [`FetchKind`], over the 2D kernels and the reference.

use crate::format::texel::Texel;
use crate::kernel::{self, Gathered, Lods};
use crate::reference;
use crate::sample::query::{CompareKind, FetchKind, GatherKind, GatherOne, Many, One, Sealed, TextureKind};
use crate::sampler::Sampler;
use crate::storage::layout::Layout;
use crate::storage::texture::Texture;

impl<T: Texel, L: Layout> Sealed for Texture<'_, T, L> {}

impl<T: Texel, L: Layout> TextureKind for Texture<'_, T, L> {
    type Coord = [f32; 2];
    type Deriv = [f32; 2];

    #[inline]
    fn sample_one(&self, sampler: &Sampler, [u, v]: [f32; 2], lod: One<[f32; 2]>) -> [f32; 4] {
        match lod {
            One::Lod(lod) => kernel::sample_lod(sampler, self, u, v, lod),
            One::Grad(ddx, ddy) => kernel::sample_grad(sampler, self, u, v, ddx, ddy),
        }
    }

    fn sample_many(&self, sampler: &Sampler, uv: &[[f32; 2]], lods: Many<'_, [f32; 2]>, out: &mut [[f32; 4]]) {
        let lods = match lods {
            Many::Lod(lod) => Lods::Uniform(lod),
            Many::PerSample(lods) => Lods::PerSample(lods),
            Many::Grad(ddx, ddy) => Lods::Gradients(ddx, ddy),
        };
        kernel::sample_batch(sampler, self, uv, lods, out);
    }

    #[inline]
    fn quad_derivatives(uv: &[[f32; 2]; 4]) -> ([f32; 2], [f32; 2]) {
        kernel::quad_derivatives(uv)
    }

    #[inline]
    fn quad_one(&self, sampler: &Sampler, quad: [[f32; 2]; 4]) -> [[f32; 4]; 4] {
        kernel::sample_quad(sampler, self, quad)
    }

    fn quad_many(&self, sampler: &Sampler, quads: &[[[f32; 2]; 4]], out: &mut [[[f32; 4]; 4]]) {
        kernel::sample_quad_batch(sampler, self, quads, out);
    }
}

impl<T: Texel, L: Layout> CompareKind for Texture<'_, T, L> {
    fn compare_one(&self, sampler: &Sampler, [u, v]: [f32; 2], reference: f32, lod: One<[f32; 2]>) -> f32 {
        let compared = reference::Compared::new(self, sampler.compare_op(), reference);
        match lod {
            One::Lod(lod) => reference::sample_lod(sampler, &compared, u, v, lod)[0],
            One::Grad(ddx, ddy) => reference::sample_grad(sampler, &compared, u, v, ddx, ddy)[0],
        }
    }

    fn compare_many(
        &self,
        sampler: &Sampler,
        uv: &[[f32; 2]],
        references: &[f32],
        lods: Many<'_, [f32; 2]>,
        out: &mut [f32],
    ) {
        match lods {
            // One LOD: percentage-closer filtering in lanes.
            Many::Lod(lod) => kernel::compare_batch(sampler, self, uv, references, lod, out),
            _ => {
                for (k, slot) in out.iter_mut().enumerate() {
                    *slot = self.compare_one(sampler, uv[k], references[k], lods.at(k));
                }
            }
        }
    }
}

impl<T: Texel, L: Layout> GatherKind for Texture<'_, T, L> {
    #[inline]
    fn gather_one(&self, sampler: &Sampler, [u, v]: [f32; 2], what: GatherOne) -> [f32; 4] {
        match what {
            GatherOne::Component(c) => reference::gather(sampler, self, u, v, c),
            GatherOne::Compared(r) => {
                reference::gather(sampler, &reference::Compared::new(self, sampler.compare_op(), r), u, v, 0)
            }
        }
    }

    fn gather_many(&self, sampler: &Sampler, uv: &[[f32; 2]], what: Gathered<'_>, out: &mut [[f32; 4]]) {
        kernel::gather_batch(sampler, self, uv, what, out);
    }
}

impl<T: Texel, L: Layout> FetchKind for Texture<'_, T, L> {
    type Texel = [i32; 2];

    #[inline]
    fn fetch_one(&self, sampler: &Sampler, [x, y]: [i32; 2], level: u32) -> [f32; 4] {
        reference::fetch(sampler, self, x, y, level)
    }

    fn fetch_many(&self, sampler: &Sampler, xy: &[[i32; 2]], level: u32, out: &mut [[f32; 4]]) {
        kernel::fetch_batch(sampler, self, xy, level, out);
    }
}

/// A kind trait of an owning texture, through its borrowed view (the
/// method `$view`, of type `$kind`): one definition of each operation per
/// kind.
#[cfg(feature = "alloc")]
macro_rules! through_view {
    (sample $owned:ident, $view:ident, $kind:ident, $coord:ty, $deriv:ty) => {
        impl<T: Texel, L: Layout> Sealed for $owned<T, L> {}

        impl<T: Texel, L: Layout> TextureKind for $owned<T, L> {
            type Coord = $coord;
            type Deriv = $deriv;
            #[inline]
            fn sample_one(&self, sampler: &Sampler, coord: $coord, lod: One<$deriv>) -> [f32; 4] {
                self.$view().sample_one(sampler, coord, lod)
            }
            #[inline]
            fn sample_many(&self, sampler: &Sampler, coords: &[$coord], lods: Many<'_, $deriv>, out: &mut [[f32; 4]]) {
                self.$view().sample_many(sampler, coords, lods, out)
            }
            #[inline]
            fn quad_derivatives(quad: &[$coord; 4]) -> ($deriv, $deriv) {
                <$kind<'_, T, L> as TextureKind>::quad_derivatives(quad)
            }
            #[inline]
            fn quad_one(&self, sampler: &Sampler, quad: [$coord; 4]) -> [[f32; 4]; 4] {
                self.$view().quad_one(sampler, quad)
            }
            #[inline]
            fn quad_many(&self, sampler: &Sampler, quads: &[[$coord; 4]], out: &mut [[[f32; 4]; 4]]) {
                self.$view().quad_many(sampler, quads, out)
            }
        }
    };
    (compare $owned:ident, $view:ident) => {
        impl<T: Texel, L: Layout> CompareKind for $owned<T, L> {
            #[inline]
            fn compare_one(&self, sampler: &Sampler, coord: Self::Coord, reference: f32, lod: One<Self::Deriv>) -> f32 {
                self.$view().compare_one(sampler, coord, reference, lod)
            }
            #[inline]
            fn compare_many(
                &self,
                sampler: &Sampler,
                coords: &[Self::Coord],
                references: &[f32],
                lods: Many<'_, Self::Deriv>,
                out: &mut [f32],
            ) {
                self.$view().compare_many(sampler, coords, references, lods, out)
            }
        }
    };
    (gather $owned:ident, $view:ident) => {
        impl<T: Texel, L: Layout> GatherKind for $owned<T, L> {
            #[inline]
            fn gather_one(&self, sampler: &Sampler, coord: Self::Coord, what: GatherOne) -> [f32; 4] {
                self.$view().gather_one(sampler, coord, what)
            }
            #[inline]
            fn gather_many(&self, sampler: &Sampler, coords: &[Self::Coord], what: Gathered<'_>, out: &mut [[f32; 4]]) {
                self.$view().gather_many(sampler, coords, what, out)
            }
        }
    };
    (fetch $owned:ident, $view:ident, $texel:ty) => {
        impl<T: Texel, L: Layout> FetchKind for $owned<T, L> {
            type Texel = $texel;
            #[inline]
            fn fetch_one(&self, sampler: &Sampler, texel: $texel, level: u32) -> [f32; 4] {
                self.$view().fetch_one(sampler, texel, level)
            }
            #[inline]
            fn fetch_many(&self, sampler: &Sampler, texels: &[$texel], level: u32, out: &mut [[f32; 4]]) {
                self.$view().fetch_many(sampler, texels, level, out)
            }
        }
    };
}
#[cfg(feature = "alloc")]
pub(crate) use through_view;

#[cfg(feature = "alloc")]
mod owned {
    use super::*;
    use crate::storage::owned::OwnedTexture;
    through_view!(sample OwnedTexture, texture, Texture, [f32; 2], [f32; 2]);
    through_view!(compare OwnedTexture, texture);
    through_view!(gather OwnedTexture, texture);
    through_view!(fetch OwnedTexture, texture, [i32; 2]);
}

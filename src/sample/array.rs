//! The array kind: [`TextureArray`] (and the owning `OwnedTextureArray`)
//! with coordinates `[u, v, layer]`. Each sample picks its layer
//! ([`layer_index`]); a single sample is the 2D operation on that layer,
//! and every run of batch samples on one layer goes through the 2D batch on
//! it, so runs cost what 2D batches cost.

use crate::arrays::Each;
use crate::format::texel::Texel;
use crate::kernel::Gathered;
use crate::sample::query::{CompareKind, FetchKind, GatherKind, GatherOne, Many, One, Sealed, TextureKind};
use crate::sampler::Sampler;
use crate::storage::array::{TextureArray, layer_index};
use crate::storage::layout::Layout;
use crate::storage::texture::Texture;
use core::ops::Range;

/// Runs of at most this many samples are split off and handed to the
/// per-layer batches with their coordinates' filtered parts copied out.
const RUN: usize = 64;

/// `run(layer, samples, parts)` for each maximal run (of at most [`RUN`])
/// of consecutive samples whose layer coordinates (`layer_of`, rounded by
/// [`layer_index`] over `layers`) select one layer, with `part` of each
/// sample's coordinate: an array's `[u, v]`, a cube array's direction.
pub(crate) fn for_each_layer_run<C: Copy, P: Copy + Default>(
    coords: &[C],
    layers: u32,
    layer_of: impl Fn(&C) -> f32,
    part: impl Fn(&C) -> P,
    mut run: impl FnMut(u32, Range<usize>, &[P]),
) {
    let mut parts = [P::default(); RUN];
    let mut start = 0;
    while start < coords.len() {
        let layer = layer_index(layer_of(&coords[start]), layers);
        // The same coordinate (the common case) selects the same layer
        // without rounding it again.
        let first = layer_of(&coords[start]).to_bits();
        let mut end = start;
        while end < coords.len() && end - start < RUN {
            let l = layer_of(&coords[end]);
            if l.to_bits() != first && layer_index(l, layers) != layer {
                break;
            }
            parts[end - start] = part(&coords[end]);
            end += 1;
        }
        run(layer, start..end, &parts[..end - start]);
        start = end;
    }
}

/// [`for_each_layer_run`] over an array's layers.
fn layer_runs<'a, T: Texel, L: Layout>(
    array: &TextureArray<'a, T, L>,
    coords: &[[f32; 3]],
    mut run: impl FnMut(&Texture<'a, T, L>, Range<usize>, &[[f32; 2]]),
) {
    let layer_of = |c: &[f32; 3]| c[2];
    let uv = |c: &[f32; 3]| [c[0], c[1]];
    for_each_layer_run(coords, array.layers(), layer_of, uv, |layer, samples, uv| {
        run(&array.layer_unchecked(layer), samples, uv)
    });
}

impl<T: Texel, L: Layout> TextureArray<'_, T, L> {
    /// The layer `coord`'s layer coordinate selects, and its `[u, v]`.
    #[inline]
    fn split(&self, [u, v, layer]: [f32; 3]) -> (Texture<'_, T, L>, [f32; 2]) {
        (self.layer_at(layer), [u, v])
    }
}

impl<T: Texel, L: Layout> Sealed for TextureArray<'_, T, L> {}

impl<T: Texel, L: Layout> TextureKind for TextureArray<'_, T, L> {
    type Coord = [f32; 3];
    type Deriv = [f32; 2];

    #[inline]
    fn sample_one(&self, sampler: &Sampler, coord: [f32; 3], lod: One<[f32; 2]>) -> [f32; 4] {
        let (layer, uv) = self.split(coord);
        layer.sample_one(sampler, uv, lod)
    }

    fn sample_many(&self, sampler: &Sampler, coords: &[[f32; 3]], lods: Many<'_, [f32; 2]>, out: &mut [[f32; 4]]) {
        layer_runs(self, coords, |layer, run, uv| {
            layer.sample_many(sampler, uv, lods.slice(run.clone()), &mut out[run]);
        });
    }

    #[inline]
    fn quad_derivatives(quad: &[[f32; 3]; 4]) -> ([f32; 2], [f32; 2]) {
        let [a, b, c, _] = quad.each(|[u, v, _]| [u, v]);
        ([b[0] - a[0], b[1] - a[1]], [c[0] - a[0], c[1] - a[1]])
    }
}

impl<T: Texel, L: Layout> CompareKind for TextureArray<'_, T, L> {
    #[inline]
    fn compare_one(&self, sampler: &Sampler, coord: [f32; 3], reference: f32, lod: One<[f32; 2]>) -> f32 {
        let (layer, uv) = self.split(coord);
        layer.compare_one(sampler, uv, reference, lod)
    }

    fn compare_many(
        &self,
        sampler: &Sampler,
        coords: &[[f32; 3]],
        references: &[f32],
        lods: Many<'_, [f32; 2]>,
        out: &mut [f32],
    ) {
        layer_runs(self, coords, |layer, run, uv| {
            layer.compare_many(sampler, uv, &references[run.clone()], lods.slice(run.clone()), &mut out[run]);
        });
    }
}

impl<T: Texel, L: Layout> GatherKind for TextureArray<'_, T, L> {
    #[inline]
    fn gather_one(&self, sampler: &Sampler, coord: [f32; 3], what: GatherOne) -> [f32; 4] {
        let (layer, uv) = self.split(coord);
        layer.gather_one(sampler, uv, what)
    }

    fn gather_many(&self, sampler: &Sampler, coords: &[[f32; 3]], what: Gathered<'_>, out: &mut [[f32; 4]]) {
        layer_runs(self, coords, |layer, run, uv| {
            let what = match what {
                Gathered::Component(c) => Gathered::Component(c),
                Gathered::Compared(references) => Gathered::Compared(&references[run.clone()]),
            };
            layer.gather_many(sampler, uv, what, &mut out[run]);
        });
    }
}

impl<T: Texel, L: Layout> FetchKind for TextureArray<'_, T, L> {
    type Texel = [i32; 3];

    /// A layer the array does not have reads zero, as a texel outside it.
    #[inline]
    fn fetch_one(&self, sampler: &Sampler, [x, y, layer]: [i32; 3], level: u32) -> [f32; 4] {
        match u32::try_from(layer).ok().and_then(|layer| self.layer(layer)) {
            Some(layer) => layer.fetch_one(sampler, [x, y], level),
            None => [0.0; 4],
        }
    }

    fn fetch_many(&self, sampler: &Sampler, texels: &[[i32; 3]], level: u32, out: &mut [[f32; 4]]) {
        let mut start = 0;
        let mut xy = [[0; 2]; RUN];
        while start < texels.len() {
            let layer = texels[start][2];
            let mut end = start;
            while end < texels.len() && end - start < RUN && texels[end][2] == layer {
                xy[end - start] = [texels[end][0], texels[end][1]];
                end += 1;
            }
            match u32::try_from(layer).ok().and_then(|layer| self.layer(layer)) {
                Some(texture) => texture.fetch_many(sampler, &xy[..end - start], level, &mut out[start..end]),
                None => out[start..end].fill([0.0; 4]),
            }
            start = end;
        }
    }
}

#[cfg(feature = "alloc")]
mod owned {
    use super::*;
    use crate::sample::texture::through_view;
    use crate::storage::owned::OwnedTextureArray;
    through_view!(sample OwnedTextureArray, array, TextureArray, [f32; 3], [f32; 2]);
    through_view!(compare OwnedTextureArray, array);
    through_view!(gather OwnedTextureArray, array);
    through_view!(fetch OwnedTextureArray, array, [i32; 3]);
}

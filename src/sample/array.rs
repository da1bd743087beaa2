//! The batch entry points of texture arrays, as methods of [`Sampler`]: each
//! sample picks its layer, and every run of samples on one layer goes
//! through the 2D batch on that layer (one-sample entry points need nothing
//! of their own: [`TextureArray::layer_at`] hands any of them the layer).

use crate::error::Error;
use crate::format::texel::Texel;
use crate::sample::texture::check_batch;
use crate::sampler::Sampler;
use crate::storage::array::{TextureArray, layer_index};
use crate::storage::layout::Layout;
use crate::storage::texture::Texture;
use core::ops::Range;

/// `run(layer, samples)` for each maximal run of consecutive samples whose
/// layer coordinates select one layer.
fn for_each_layer_run<'a, T: Texel, L: Layout>(
    array: &TextureArray<'a, T, L>,
    layers: &[f32],
    mut run: impl FnMut(&Texture<'a, T, L>, Range<usize>) -> Result<(), Error>,
) -> Result<(), Error> {
    let count = array.layers();
    let mut start = 0;
    while start < layers.len() {
        let layer = layer_index(layers[start], count);
        // The same coordinate (the common case) selects the same layer
        // without rounding it again.
        let first = layers[start].to_bits();
        let end = layers[start..]
            .iter()
            .position(|&l| l.to_bits() != first && layer_index(l, count) != layer)
            .map_or(layers.len(), |n| start + n);
        run(&array.layer_unchecked(layer), start..end)?;
        start = end;
    }
    Ok(())
}

impl Sampler {
    /// [`Sampler::sample_batch`] on an array: sample `k` at `uv[k]` on the
    /// layer `layers[k]` selects ([`layer_index`]). Runs of samples on one
    /// layer cost what a 2D batch costs.
    ///
    /// ```
    /// use mipfilter::{BuildOptions, R8, Sampler, TextureArray};
    /// let base = [R8(0), R8(51), R8(102)]; // three 1x1 layers
    /// let mut storage = vec![R8(0); TextureArray::<R8>::required_len(1, 1, 3)];
    /// let array = TextureArray::<R8>::build(&base, 1, 1, 3, 1, &mut storage, BuildOptions::default())?;
    /// // Layer 2 (102), layer 0 (clamped), layer 0 (0.5 rounds to even).
    /// let mut out = [[0.0; 4]; 3];
    /// Sampler::NEAREST.sample_array_batch(&array, &[[0.5, 0.5]; 3], &[2.0, -1.0, 0.5], &mut out)?;
    /// assert_eq!(out.map(|c| (c[0] * 255.0).round()), [102.0, 0.0, 0.0]);
    /// # Ok::<(), mipfilter::Error>(())
    /// ```
    pub fn sample_array_batch<T: Texel, L: Layout>(
        &self,
        array: &TextureArray<'_, T, L>,
        uv: &[[f32; 2]],
        layers: &[f32],
        out: &mut [[f32; 4]],
    ) -> Result<(), Error> {
        check_batch(uv.len(), &[layers.len()], out.len())?;
        for_each_layer_run(array, layers, |layer, run| self.sample_batch(layer, &uv[run.clone()], &mut out[run]))
    }

    /// [`Sampler::sample_lod_batch`] on an array (a LOD and a layer per sample).
    ///
    /// ```
    /// use mipfilter::{BuildOptions, R32F, Sampler, TextureArray};
    /// let base = [R32F(0.0), R32F(2.0), R32F(4.0), R32F(6.0)]; // two 2x1 layers
    /// let mut storage = vec![R32F(0.0); TextureArray::<R32F>::required_len(2, 1, 2)];
    /// let array = TextureArray::<R32F>::build(&base, 2, 1, 2, 2, &mut storage, BuildOptions::default())?;
    /// let mut out = [[0.0; 4]; 2];
    /// Sampler::TRILINEAR.sample_array_lod_batch(&array, &[[0.25, 0.5]; 2], &[0.0, 1.0], &[1.0, 1.0], &mut out)?;
    /// assert_eq!((out[0][0], out[1][0]), (1.0, 5.0)); // the 1x1 levels
    /// # Ok::<(), mipfilter::Error>(())
    /// ```
    pub fn sample_array_lod_batch<T: Texel, L: Layout>(
        &self,
        array: &TextureArray<'_, T, L>,
        uv: &[[f32; 2]],
        layers: &[f32],
        lod: &[f32],
        out: &mut [[f32; 4]],
    ) -> Result<(), Error> {
        check_batch(uv.len(), &[layers.len(), lod.len()], out.len())?;
        for_each_layer_run(array, layers, |layer, run| {
            self.sample_lod_batch(layer, &uv[run.clone()], &lod[run.clone()], &mut out[run])
        })
    }

    /// [`Sampler::sample_grad_batch`] on an array (derivatives and a layer
    /// per sample; the layer coordinate has no derivative, as in Vulkan).
    ///
    /// ```
    /// use mipfilter::{BuildOptions, R32F, Sampler, TextureArray};
    /// let base = [R32F(0.0), R32F(2.0), R32F(4.0), R32F(6.0)];
    /// let mut storage = vec![R32F(0.0); TextureArray::<R32F>::required_len(2, 1, 2)];
    /// let array = TextureArray::<R32F>::build(&base, 2, 1, 2, 2, &mut storage, BuildOptions::default())?;
    /// let mut out = [[0.0; 4]; 1];
    /// // A two-texel footprint: LOD 1, the 1x1 level of layer 1.
    /// Sampler::TRILINEAR.sample_array_grad_batch(&array, &[[0.25, 0.5]], &[1.0], &[[1.0, 0.0]], &[[0.0, 1.0]], &mut out)?;
    /// assert_eq!(out[0][0], 5.0);
    /// # Ok::<(), mipfilter::Error>(())
    /// ```
    pub fn sample_array_grad_batch<T: Texel, L: Layout>(
        &self,
        array: &TextureArray<'_, T, L>,
        uv: &[[f32; 2]],
        layers: &[f32],
        ddx: &[[f32; 2]],
        ddy: &[[f32; 2]],
        out: &mut [[f32; 4]],
    ) -> Result<(), Error> {
        check_batch(uv.len(), &[layers.len(), ddx.len(), ddy.len()], out.len())?;
        for_each_layer_run(array, layers, |layer, run| {
            self.sample_grad_batch(layer, &uv[run.clone()], &ddx[run.clone()], &ddy[run.clone()], &mut out[run])
        })
    }
}

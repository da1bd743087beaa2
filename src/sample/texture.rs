//! The 2D entry points, as methods of [`Sampler`] (above the kernels and the
//! reference they call; the settings live in `sampler/settings.rs`, below
//! both), and the batch-argument checks every kind's entry points share.

use crate::error::Error;
use crate::kernel::{Gathered, Lods};
use crate::reference;
use crate::sampler::Sampler;
use crate::storage::texture::AsTexture;

/// Batch lengths: every input as long as `uv`, the output at least as long.
pub(crate) fn check_batch(expected: usize, others: &[usize], out: usize) -> Result<(), Error> {
    if let Some(&got) = others.iter().find(|&&len| len != expected) {
        return Err(Error::LengthMismatch { expected, got });
    }
    if out < expected {
        return Err(Error::OutputTooShort { needed: expected, got: out });
    }
    Ok(())
}

/// Texel-space `x` (texel `i` at `x = i`) to normalised `u` on `size` texels.
#[inline]
fn texel_to_normalised(x: f32, size: u32) -> f32 {
    (x + 0.5) / size as f32
}

impl Sampler {
    /// Filter at LOD 0 (level 0 unless a bias or `min_lod` moves it).
    /// Returns linear RGBA.
    ///
    /// ```
    /// use mipfilter::{BuildOptions, Rgba8, Sampler, Texture, Tiled};
    /// let base = [Rgba8([0, 0, 0, 255]), Rgba8([255, 255, 255, 255])];
    /// let mut storage = [Rgba8::default(); Tiled::required_len(2, 1)];
    /// let texture = Texture::<Rgba8>::build(&base, 2, 1, 2, &mut storage, BuildOptions::default()).unwrap();
    /// let grey = Sampler::BILINEAR.sample(&texture, 0.5, 0.5);
    /// assert_eq!(grey, [0.5, 0.5, 0.5, 1.0]);
    /// ```
    #[inline]
    #[must_use]
    pub fn sample(&self, texture: &impl AsTexture, u: f32, v: f32) -> [f32; 4] {
        texture.with_texture(|texture| self.sample_lod(texture, u, v, 0.0))
    }

    /// The textbook `(u, v, d)` query: filter at LOD `lod` (bias and clamps apply;
    /// a NaN LOD reads the coarsest allowed level).
    ///
    /// ```
    /// use mipfilter::{BuildOptions, R32F, Sampler, Texture, Tiled};
    /// let base = [R32F(0.0), R32F(2.0), R32F(4.0), R32F(6.0)];
    /// let mut storage = [R32F(0.0); Tiled::required_len(2, 2)];
    /// let texture = Texture::<R32F>::build(&base, 2, 2, 2, &mut storage, BuildOptions::default()).unwrap();
    /// // LOD 1 is the 1x1 level, the mean 3.0; LOD 0.5 blends it with level 0.
    /// assert_eq!(Sampler::TRILINEAR.sample_lod(&texture, 0.25, 0.25, 1.0)[0], 3.0);
    /// assert_eq!(Sampler::TRILINEAR.sample_lod(&texture, 0.25, 0.25, 0.5)[0], 1.5);
    /// ```
    #[inline]
    #[must_use]
    pub fn sample_lod(&self, texture: &impl AsTexture, u: f32, v: f32, lod: f32) -> [f32; 4] {
        texture.with_texture(|texture| crate::kernel::sample_lod(self, texture, u, v, lod))
    }

    /// Filter with the LOD, and anisotropy, from screen-space derivatives
    /// `ddx = (du/dx, dv/dx)` and `ddy = (du/dy, dv/dy)`.
    ///
    /// ```
    /// use mipfilter::{BuildOptions, R32F, Sampler, Texture, Tiled};
    /// let base = [R32F(1.0); 16];
    /// let mut storage = [R32F(0.0); Tiled::required_len(4, 4)];
    /// let texture = Texture::<R32F>::build(&base, 4, 4, 4, &mut storage, BuildOptions::default()).unwrap();
    /// let value = Sampler::anisotropic(16.0).sample_grad(&texture, 0.3, 0.7, [0.5, 0.0], [0.0, 0.05]);
    /// assert_eq!(value[0], 1.0);
    /// ```
    #[inline]
    #[must_use]
    pub fn sample_grad(&self, texture: &impl AsTexture, u: f32, v: f32, ddx: [f32; 2], ddy: [f32; 2]) -> [f32; 4] {
        texture.with_texture(|texture| crate::kernel::sample_grad(self, texture, u, v, ddx, ddy))
    }

    /// [`Sampler::sample`] at level-0 texel-space `(x, y)`: texel `(i, j)`'s
    /// value sits at the point `(i, j)`, with no half-texel offset.
    ///
    /// ```
    /// use mipfilter::{BuildOptions, R32F, Sampler, Texture, Tiled};
    /// let base = [R32F(0.0), R32F(10.0)];
    /// let mut storage = [R32F(0.0); Tiled::required_len(2, 1)];
    /// let texture = Texture::<R32F>::build(&base, 2, 1, 2, &mut storage, BuildOptions::default()).unwrap();
    /// assert_eq!(Sampler::BILINEAR.sample_texel(&texture, 0.25, 0.0)[0], 2.5);
    /// ```
    #[inline]
    #[must_use]
    pub fn sample_texel(&self, texture: &impl AsTexture, x: f32, y: f32) -> [f32; 4] {
        texture.with_texture(|texture| self.sample_texel_lod(texture, x, y, 0.0))
    }

    /// [`Sampler::sample_lod`] at level-0 texel-space `(x, y)`.
    ///
    /// ```
    /// # use mipfilter::{BuildOptions, R32F, Sampler, Texture, Tiled};
    /// # let base = [R32F(0.0), R32F(10.0)];
    /// # let mut storage = [R32F(0.0); Tiled::required_len(2, 1)];
    /// # let texture = Texture::<R32F>::build(&base, 2, 1, 2, &mut storage, BuildOptions::default()).unwrap();
    /// assert_eq!(Sampler::TRILINEAR.sample_texel_lod(&texture, 0.0, 0.0, 1.0)[0], 5.0);
    /// ```
    #[inline]
    #[must_use]
    pub fn sample_texel_lod(&self, texture: &impl AsTexture, x: f32, y: f32, lod: f32) -> [f32; 4] {
        texture.with_texture(|texture| {
            let u = texel_to_normalised(x, texture.width());
            let v = texel_to_normalised(y, texture.height());
            self.sample_lod(texture, u, v, lod)
        })
    }

    /// [`Sampler::sample_grad`] at level-0 texel-space `(x, y)`, derivatives in
    /// level-0 texels per pixel.
    ///
    /// ```
    /// # use mipfilter::{BuildOptions, R32F, Sampler, Texture, Tiled};
    /// # let base = [R32F(0.0), R32F(10.0)];
    /// # let mut storage = [R32F(0.0); Tiled::required_len(2, 1)];
    /// # let texture = Texture::<R32F>::build(&base, 2, 1, 2, &mut storage, BuildOptions::default()).unwrap();
    /// // A 2-texel footprint is LOD 1: the 1x1 level.
    /// assert_eq!(Sampler::TRILINEAR.sample_texel_grad(&texture, 0.0, 0.0, [2.0, 0.0], [0.0, 2.0])[0], 5.0);
    /// ```
    #[inline]
    #[must_use]
    pub fn sample_texel_grad(
        &self,
        texture: &impl AsTexture,
        x: f32,
        y: f32,
        ddx: [f32; 2],
        ddy: [f32; 2],
    ) -> [f32; 4] {
        texture.with_texture(|texture| {
            let (w, h) = (texture.width() as f32, texture.height() as f32);
            let u = texel_to_normalised(x, texture.width());
            let v = texel_to_normalised(y, texture.height());
            self.sample_grad(texture, u, v, [ddx[0] / w, ddx[1] / h], [ddy[0] / w, ddy[1] / h])
        })
    }

    /// [`Sampler::sample`] for many samples: `out[k]` gets the sample at
    /// `uv[k] = [u, v]`. Any length; four samples are filtered at a time; no
    /// allocation.
    ///
    /// Every batch entry point takes the same shapes: points and derivative
    /// vectors as `[f32; 2]` (`[u, v]`, `[du, dv]`), one slice per quantity,
    /// all as long as `uv`; results into `out`, which may be longer (its
    /// tail is left alone). Mismatched lengths are an `Error`, never a panic.
    ///
    /// ```
    /// use mipfilter::{BuildOptions, R32F, Sampler, Texture, Tiled};
    /// let base = [R32F(0.0), R32F(10.0)];
    /// let mut storage = [R32F(0.0); Tiled::required_len(2, 1)];
    /// let texture = Texture::<R32F>::build(&base, 2, 1, 2, &mut storage, BuildOptions::default()).unwrap();
    /// let uv = [[0.25, 0.5], [0.5, 0.5], [0.75, 0.5]];
    /// let mut out = [[0.0; 4]; 3];
    /// Sampler::BILINEAR.sample_batch(&texture, &uv, &mut out).unwrap();
    /// assert_eq!(out.map(|c| c[0]), [0.0, 5.0, 10.0]); // repeat wrap blends the edges
    /// # assert_eq!(out[1], Sampler::BILINEAR.sample(&texture, 0.5, 0.5));
    /// ```
    pub fn sample_batch(&self, texture: &impl AsTexture, uv: &[[f32; 2]], out: &mut [[f32; 4]]) -> Result<(), Error> {
        self.sample_batch_at_lod(texture, uv, 0.0, out)
    }

    /// [`Sampler::sample_lod`] for many samples sharing one LOD: the level
    /// choice is made once for the whole batch (the fastest form).
    ///
    /// ```
    /// # use mipfilter::{BuildOptions, R32F, Sampler, Texture, Tiled};
    /// # let base = [R32F(0.0), R32F(10.0)];
    /// # let mut storage = [R32F(0.0); Tiled::required_len(2, 1)];
    /// # let texture = Texture::<R32F>::build(&base, 2, 1, 2, &mut storage, BuildOptions::default()).unwrap();
    /// let mut out = [[0.0; 4]; 2];
    /// Sampler::TRILINEAR.sample_batch_at_lod(&texture, &[[0.25, 0.5], [0.75, 0.5]], 1.0, &mut out).unwrap();
    /// assert_eq!((out[0][0], out[1][0]), (5.0, 5.0)); // the 1x1 level
    /// ```
    pub fn sample_batch_at_lod(
        &self,
        texture: &impl AsTexture,
        uv: &[[f32; 2]],
        lod: f32,
        out: &mut [[f32; 4]],
    ) -> Result<(), Error> {
        texture.with_texture(|texture| {
            check_batch(uv.len(), &[], out.len())?;
            crate::kernel::sample_batch(self, texture, uv, Lods::Uniform(lod), &mut out[..uv.len()]);
            Ok(())
        })
    }

    /// [`Sampler::sample_lod`] for many samples, one LOD each.
    ///
    /// ```
    /// # use mipfilter::{BuildOptions, R32F, Sampler, Texture, Tiled};
    /// # let base = [R32F(0.0), R32F(10.0)];
    /// # let mut storage = [R32F(0.0); Tiled::required_len(2, 1)];
    /// # let texture = Texture::<R32F>::build(&base, 2, 1, 2, &mut storage, BuildOptions::default()).unwrap();
    /// let mut out = [[0.0; 4]; 2];
    /// Sampler::TRILINEAR.sample_lod_batch(&texture, &[[0.25, 0.5], [0.25, 0.5]], &[0.0, 1.0], &mut out).unwrap();
    /// assert_eq!((out[0][0], out[1][0]), (0.0, 5.0));
    /// ```
    pub fn sample_lod_batch(
        &self,
        texture: &impl AsTexture,
        uv: &[[f32; 2]],
        lod: &[f32],
        out: &mut [[f32; 4]],
    ) -> Result<(), Error> {
        texture.with_texture(|texture| {
            check_batch(uv.len(), &[lod.len()], out.len())?;
            crate::kernel::sample_batch(self, texture, uv, Lods::PerSample(lod), &mut out[..uv.len()]);
            Ok(())
        })
    }

    /// [`Sampler::sample_grad`] for many samples, derivatives each.
    ///
    /// ```
    /// # use mipfilter::{BuildOptions, R32F, Sampler, Texture, Tiled};
    /// # let base = [R32F(0.0), R32F(10.0)];
    /// # let mut storage = [R32F(0.0); Tiled::required_len(2, 1)];
    /// # let texture = Texture::<R32F>::build(&base, 2, 1, 2, &mut storage, BuildOptions::default()).unwrap();
    /// let mut out = [[0.0; 4]; 1];
    /// let s = Sampler::anisotropic(4.0);
    /// s.sample_grad_batch(&texture, &[[0.25, 0.5]], &[[1.0, 0.0]], &[[0.0, 0.5]], &mut out).unwrap();
    /// assert_eq!(out[0], s.sample_grad(&texture, 0.25, 0.5, [1.0, 0.0], [0.0, 0.5]));
    /// ```
    pub fn sample_grad_batch(
        &self,
        texture: &impl AsTexture,
        uv: &[[f32; 2]],
        ddx: &[[f32; 2]],
        ddy: &[[f32; 2]],
        out: &mut [[f32; 4]],
    ) -> Result<(), Error> {
        texture.with_texture(|texture| {
            check_batch(uv.len(), &[ddx.len(), ddy.len()], out.len())?;
            crate::kernel::sample_batch(self, texture, uv, Lods::Gradients(ddx, ddy), &mut out[..uv.len()]);
            Ok(())
        })
    }

    /// A 2x2 pixel quad, `uv` in the order top-left, top-right, bottom-left,
    /// bottom-right: the derivatives come from the quad as a GPU derives them
    /// (`ddx = uv[1] - uv[0]`, `ddy = uv[2] - uv[0]`, one pair for the quad),
    /// for rasterisers without analytic derivatives.
    ///
    /// ```
    /// # use mipfilter::{BuildOptions, R32F, Sampler, Texture, Tiled};
    /// # let base = [R32F(0.0), R32F(10.0)];
    /// # let mut storage = [R32F(0.0); Tiled::required_len(2, 1)];
    /// # let texture = Texture::<R32F>::build(&base, 2, 1, 2, &mut storage, BuildOptions::default()).unwrap();
    /// let s = Sampler::TRILINEAR;
    /// let quad = s.sample_quad(&texture, [[0.1, 0.5], [0.6, 0.5], [0.1, 1.0], [0.6, 1.0]]);
    /// assert_eq!(quad[1], s.sample_grad(&texture, 0.6, 0.5, [0.5, 0.0], [0.0, 0.5]));
    /// ```
    #[must_use]
    pub fn sample_quad(&self, texture: &impl AsTexture, uv: [[f32; 2]; 4]) -> [[f32; 4]; 4] {
        texture.with_texture(|texture| crate::kernel::sample_quad(self, texture, uv))
    }

    /// [`Sampler::sample_quad`] for many quads: `out[k]` gets the four pixels
    /// of `quads[k]` (each quad's corners top-left, top-right, bottom-left,
    /// bottom-right, its coarse derivatives shared by its pixels). The same
    /// convention as the other batch entry points; no allocation.
    ///
    /// ```
    /// # use mipfilter::{BuildOptions, R32F, Sampler, Texture, Tiled};
    /// # let base = [R32F(0.0), R32F(10.0)];
    /// # let mut storage = [R32F(0.0); Tiled::required_len(2, 1)];
    /// # let texture = Texture::<R32F>::build(&base, 2, 1, 2, &mut storage, BuildOptions::default()).unwrap();
    /// let s = Sampler::TRILINEAR;
    /// let quads = [[[0.1, 0.5], [0.6, 0.5], [0.1, 1.0], [0.6, 1.0]]; 3];
    /// let mut out = [[[0.0; 4]; 4]; 3];
    /// s.sample_quad_batch(&texture, &quads, &mut out).unwrap();
    /// assert_eq!(out[2], s.sample_quad(&texture, quads[2]));
    /// ```
    pub fn sample_quad_batch(
        &self,
        texture: &impl AsTexture,
        quads: &[[[f32; 2]; 4]],
        out: &mut [[[f32; 4]; 4]],
    ) -> Result<(), Error> {
        texture.with_texture(|texture| {
            check_batch(quads.len(), &[], out.len())?;
            crate::kernel::sample_quad_batch(self, texture, quads, &mut out[..quads.len()]);
            Ok(())
        })
    }

    /// Texel fetch (Vulkan `OpImageFetch`, GLSL `texelFetch`): texel
    /// `(x, y)` of `level`, decoded; no filter, no wrap, no border. Only the
    /// sampler's constant offset ([`Sampler::with_offset`]) applies, added
    /// first. Outside the level, or at a level the texture does not have,
    /// the result is `[0, 0, 0, 0]` (never a panic).
    ///
    /// ```
    /// # use mipfilter::{BuildOptions, R32F, Sampler, Texture, Tiled};
    /// let base = [R32F(0.0), R32F(10.0), R32F(20.0), R32F(30.0)];
    /// let mut storage = [R32F(0.0); Tiled::required_len(2, 2)];
    /// let texture = Texture::<R32F>::build(&base, 2, 2, 2, &mut storage, BuildOptions::default()).unwrap();
    /// assert_eq!(Sampler::NEAREST.fetch(&texture, 1, 1, 0), [30.0, 0.0, 0.0, 1.0]);
    /// assert_eq!(Sampler::NEAREST.fetch(&texture, 0, 0, 1), [15.0, 0.0, 0.0, 1.0]); // the 1x1 level
    /// assert_eq!(Sampler::NEAREST.fetch(&texture, -1, 0, 0), [0.0; 4]);
    /// assert_eq!(Sampler::NEAREST.with_offset([1, 1]).fetch(&texture, 0, 0, 0)[0], 30.0);
    /// ```
    #[must_use]
    pub fn fetch(&self, texture: &impl AsTexture, x: i32, y: i32, level: u32) -> [f32; 4] {
        texture.with_texture(|texture| reference::fetch(self, texture, x, y, level))
    }

    /// [`Sampler::fetch`] for many texels of one level: `out[k]` from
    /// `xy[k]`; four at a time. The batch convention of the other entry
    /// points.
    ///
    /// ```
    /// # use mipfilter::{BuildOptions, R32F, Sampler, Texture, Tiled};
    /// # let base = [R32F(0.0), R32F(10.0), R32F(20.0), R32F(30.0)];
    /// # let mut storage = [R32F(0.0); Tiled::required_len(2, 2)];
    /// # let texture = Texture::<R32F>::build(&base, 2, 2, 2, &mut storage, BuildOptions::default()).unwrap();
    /// let mut out = [[0.0; 4]; 3];
    /// Sampler::NEAREST.fetch_batch(&texture, &[[0, 0], [1, 0], [5, 5]], 0, &mut out).unwrap();
    /// assert_eq!(out.map(|t| t[0]), [0.0, 10.0, 0.0]);
    /// ```
    pub fn fetch_batch(
        &self,
        texture: &impl AsTexture,
        xy: &[[i32; 2]],
        level: u32,
        out: &mut [[f32; 4]],
    ) -> Result<(), Error> {
        texture.with_texture(|texture| {
            check_batch(xy.len(), &[], out.len())?;
            crate::kernel::fetch_batch(self, texture, xy, level, &mut out[..xy.len()]);
            Ok(())
        })
    }

    /// Gather (Vulkan "Texel Gathering", GLSL `textureGather`): component
    /// `component` (0 red, 1 green, 2 blue, 3 alpha; larger reads alpha) of
    /// the four texels the bilinear footprint at `(u, v)` reads on level 0,
    /// in Vulkan's order `(i0, j1), (i1, j1), (i1, j0), (i0, j0)`. The
    /// sampler's wraps, border colour and constant offset apply; its filters
    /// and LOD settings do not.
    ///
    /// ```
    /// # use mipfilter::{BuildOptions, R32F, Sampler, Texture, Tiled};
    /// # let base = [R32F(0.0), R32F(10.0), R32F(20.0), R32F(30.0)];
    /// # let mut storage = [R32F(0.0); Tiled::required_len(2, 2)];
    /// # let texture = Texture::<R32F>::build(&base, 2, 2, 2, &mut storage, BuildOptions::default()).unwrap();
    /// assert_eq!(Sampler::BILINEAR.gather(&texture, 0.5, 0.5, 0), [20.0, 30.0, 10.0, 0.0]);
    /// assert_eq!(Sampler::BILINEAR.gather(&texture, 0.5, 0.5, 3), [1.0; 4]); // R32F's alpha
    /// ```
    #[must_use]
    pub fn gather(&self, texture: &impl AsTexture, u: f32, v: f32, component: usize) -> [f32; 4] {
        texture.with_texture(|texture| reference::gather(self, texture, u, v, component))
    }

    /// [`Sampler::gather`] for many samples: `out[k]` from `uv[k]`, four at
    /// a time. The batch convention of the other entry points.
    ///
    /// ```
    /// # use mipfilter::{BuildOptions, R32F, Sampler, Texture, Tiled};
    /// # let base = [R32F(0.0), R32F(10.0), R32F(20.0), R32F(30.0)];
    /// # let mut storage = [R32F(0.0); Tiled::required_len(2, 2)];
    /// # let texture = Texture::<R32F>::build(&base, 2, 2, 2, &mut storage, BuildOptions::default()).unwrap();
    /// let mut out = [[0.0; 4]; 2];
    /// Sampler::BILINEAR.gather_batch(&texture, &[[0.5, 0.5], [0.0, 0.0]], 0, &mut out).unwrap();
    /// assert_eq!(out[0], Sampler::BILINEAR.gather(&texture, 0.5, 0.5, 0));
    /// ```
    pub fn gather_batch(
        &self,
        texture: &impl AsTexture,
        uv: &[[f32; 2]],
        component: usize,
        out: &mut [[f32; 4]],
    ) -> Result<(), Error> {
        texture.with_texture(|texture| {
            check_batch(uv.len(), &[], out.len())?;
            crate::kernel::gather_batch(self, texture, uv, Gathered::Component(component), &mut out[..uv.len()]);
            Ok(())
        })
    }

    /// Depth comparison, then filtering (Vulkan's "Depth Compare
    /// Operation"; shadow maps): each texel's depth (its first channel) is
    /// compared with `reference` by [`Sampler::compare`] (1 where
    /// `reference OP depth` holds, else 0) before the sampler filters the
    /// results at LOD 0, so bilinear is percentage-closer filtering. The
    /// reference is clamped to `[0, 1]` for unorm formats such as
    /// [`D16`](crate::D16); a NaN reference passes only `NotEqual` and
    /// `Always`. Under `ClampToBorder` the border colour's red is the depth.
    ///
    /// ```
    /// use mipfilter::{BuildOptions, CompareOp, D32F, Sampler, Texture, Tiled, Wrap};
    /// let depths = [D32F(0.2), D32F(0.6)];
    /// let mut storage = [D32F(0.0); Tiled::required_len(2, 1)];
    /// let shadow_map = Texture::<D32F>::build(&depths, 2, 1, 2, &mut storage, BuildOptions::default()).unwrap();
    /// let s = Sampler::BILINEAR.with_wrap(Wrap::ClampToEdge, Wrap::ClampToEdge).with_compare(CompareOp::LessOrEqual);
    /// assert_eq!(s.sample_compare(&shadow_map, 0.5, 0.5, 0.5), 0.5); // one texel of two lit
    /// assert_eq!(s.sample_compare(&shadow_map, 0.5, 0.5, 0.1), 1.0);
    /// ```
    #[must_use]
    pub fn sample_compare(&self, texture: &impl AsTexture, u: f32, v: f32, reference: f32) -> f32 {
        self.sample_compare_lod(texture, u, v, reference, 0.0)
    }

    /// [`Sampler::sample_compare`] at LOD `lod` (trilinear blends two
    /// levels' comparisons).
    ///
    /// ```
    /// # use mipfilter::{BuildOptions, D32F, Sampler, Texture, Tiled};
    /// # let depths = [D32F(0.2), D32F(0.6)];
    /// # let mut storage = [D32F(0.0); Tiled::required_len(2, 1)];
    /// # let shadow_map = Texture::<D32F>::build(&depths, 2, 1, 2, &mut storage, BuildOptions::default()).unwrap();
    /// // Level 1 is the 1x1 mean depth, 0.4: lit for a reference of 0.3.
    /// assert_eq!(Sampler::TRILINEAR.sample_compare_lod(&shadow_map, 0.5, 0.5, 0.3, 1.0), 1.0);
    /// ```
    #[must_use]
    pub fn sample_compare_lod(&self, texture: &impl AsTexture, u: f32, v: f32, reference: f32, lod: f32) -> f32 {
        texture.with_texture(|texture| {
            let compared = reference::Compared::new(texture, self.compare(), reference);
            reference::sample_lod(self, &compared, u, v, lod)[0]
        })
    }

    /// [`Sampler::sample_compare`] with the LOD and anisotropy from
    /// derivatives (every tap compared, then averaged).
    ///
    /// ```
    /// # use mipfilter::{BuildOptions, D32F, Sampler, Texture, Tiled};
    /// # let depths = [D32F(0.2), D32F(0.6)];
    /// # let mut storage = [D32F(0.0); Tiled::required_len(2, 1)];
    /// # let shadow_map = Texture::<D32F>::build(&depths, 2, 1, 2, &mut storage, BuildOptions::default()).unwrap();
    /// let lit = Sampler::anisotropic(4.0).sample_compare_grad(&shadow_map, 0.5, 0.5, 0.9, [0.5, 0.0], [0.0, 0.5]);
    /// assert_eq!(lit, 0.0);
    /// ```
    #[must_use]
    pub fn sample_compare_grad(
        &self,
        texture: &impl AsTexture,
        u: f32,
        v: f32,
        reference: f32,
        ddx: [f32; 2],
        ddy: [f32; 2],
    ) -> f32 {
        texture.with_texture(|texture| {
            let compared = reference::Compared::new(texture, self.compare(), reference);
            reference::sample_grad(self, &compared, u, v, ddx, ddy)[0]
        })
    }

    /// [`Sampler::sample_compare`] for many samples: `out[k]` from `uv[k]`
    /// and `references[k]`, four at a time (percentage-closer filtering in
    /// lanes). The batch convention of the other entry points.
    ///
    /// ```
    /// # use mipfilter::{BuildOptions, D32F, Sampler, Texture, Tiled, Wrap};
    /// # let depths = [D32F(0.2), D32F(0.6)];
    /// # let mut storage = [D32F(0.0); Tiled::required_len(2, 1)];
    /// # let shadow_map = Texture::<D32F>::build(&depths, 2, 1, 2, &mut storage, BuildOptions::default()).unwrap();
    /// let s = Sampler::BILINEAR.with_wrap(Wrap::ClampToEdge, Wrap::ClampToEdge);
    /// let mut lit = [0.0; 2];
    /// s.sample_compare_batch(&shadow_map, &[[0.5, 0.5], [0.5, 0.5]], &[0.5, 0.1], &mut lit).unwrap();
    /// assert_eq!(lit, [0.5, 1.0]);
    /// ```
    pub fn sample_compare_batch(
        &self,
        texture: &impl AsTexture,
        uv: &[[f32; 2]],
        references: &[f32],
        out: &mut [f32],
    ) -> Result<(), Error> {
        texture.with_texture(|texture| {
            check_batch(uv.len(), &[references.len()], out.len())?;
            crate::kernel::compare_batch(self, texture, uv, references, &mut out[..uv.len()]);
            Ok(())
        })
    }

    /// Gather of depth comparisons (Vulkan's gather with a reference): the
    /// comparisons (1 or 0) of the four texels [`Sampler::gather`] returns,
    /// in its order.
    ///
    /// ```
    /// # use mipfilter::{BuildOptions, D32F, Sampler, Texture, Tiled, Wrap};
    /// # let depths = [D32F(0.2), D32F(0.6)];
    /// # let mut storage = [D32F(0.0); Tiled::required_len(2, 1)];
    /// # let shadow_map = Texture::<D32F>::build(&depths, 2, 1, 2, &mut storage, BuildOptions::default()).unwrap();
    /// let s = Sampler::BILINEAR.with_wrap(Wrap::ClampToEdge, Wrap::ClampToEdge);
    /// assert_eq!(s.gather_compare(&shadow_map, 0.5, 0.5, 0.5), [0.0, 1.0, 1.0, 0.0]);
    /// ```
    #[must_use]
    pub fn gather_compare(&self, texture: &impl AsTexture, u: f32, v: f32, reference: f32) -> [f32; 4] {
        texture.with_texture(|texture| {
            reference::gather(self, &reference::Compared::new(texture, self.compare(), reference), u, v, 0)
        })
    }

    /// [`Sampler::gather_compare`] for many samples: `out[k]` from `uv[k]`
    /// and `references[k]`, four at a time. The batch convention of the
    /// other entry points.
    ///
    /// ```
    /// # use mipfilter::{BuildOptions, D32F, Sampler, Texture, Tiled, Wrap};
    /// # let depths = [D32F(0.2), D32F(0.6)];
    /// # let mut storage = [D32F(0.0); Tiled::required_len(2, 1)];
    /// # let shadow_map = Texture::<D32F>::build(&depths, 2, 1, 2, &mut storage, BuildOptions::default()).unwrap();
    /// let s = Sampler::BILINEAR.with_wrap(Wrap::ClampToEdge, Wrap::ClampToEdge);
    /// let mut out = [[0.0; 4]; 2];
    /// s.gather_compare_batch(&shadow_map, &[[0.5, 0.5]; 2], &[0.5, 0.1], &mut out).unwrap();
    /// assert_eq!(out, [[0.0, 1.0, 1.0, 0.0], [1.0; 4]]);
    /// ```
    pub fn gather_compare_batch(
        &self,
        texture: &impl AsTexture,
        uv: &[[f32; 2]],
        references: &[f32],
        out: &mut [[f32; 4]],
    ) -> Result<(), Error> {
        texture.with_texture(|texture| {
            check_batch(uv.len(), &[references.len()], out.len())?;
            crate::kernel::gather_batch(self, texture, uv, Gathered::Compared(references), &mut out[..uv.len()]);
            Ok(())
        })
    }
}

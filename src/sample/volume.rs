//! The 3D-texture entry points, as methods of [`Sampler`]: the four-wide
//! kernel of `kernel/volume.rs` for every one of them (a single sample is a
//! batch of one). 3D textures filter in `f32` (GPU precision does not apply)
//! and isotropically (Vulkan has no anisotropy for them).

use crate::error::Error;
use crate::format::texel::Texel;
use crate::kernel::sample_volume_batch;
use crate::reference::volume_lambda;
use crate::sample::texture::check_batch;
use crate::sampler::Sampler;
use crate::storage::layout::Layout;
use crate::storage::volume::Volume;

impl Sampler {
    /// Filter a 3D texture at `uvw` (texel `(i, j, k)` centred at
    /// `((i + 0.5) / W, (j + 0.5) / H, (k + 0.5) / D)`) at LOD 0: nearest or
    /// trilinear within a level by the min and mag filters, and between
    /// levels by the mip mode (spec section 16). `u` and `v` wrap by
    /// [`Sampler::wrap`], `w` by [`Sampler::wrap_w`].
    ///
    /// ```
    /// use mipfilter::{BuildOptions, R32F, Sampler, Volume, Wrap};
    /// let base: Vec<R32F> = (0..8).map(|k| R32F(k as f32)).collect(); // 2x2x2
    /// let mut storage = vec![R32F(0.0); Volume::<R32F>::required_len(2, 2, 2)];
    /// let volume = Volume::<R32F>::build(&base, 2, 2, 2, 2, &mut storage, BuildOptions::default())?;
    /// let s = Sampler::NEAREST;
    /// assert_eq!(s.sample_volume(&volume, [0.75, 0.25, 0.75])[0], 5.0); // texel (1, 0, 1)
    /// # Ok::<(), mipfilter::Error>(())
    /// ```
    #[must_use]
    pub fn sample_volume<T: Texel, L: Layout>(&self, volume: &Volume<'_, T, L>, uvw: [f32; 3]) -> [f32; 4] {
        self.sample_volume_lod(volume, uvw, 0.0)
    }

    /// [`Sampler::sample_volume`] at LOD `lod` (bias and clamps applied).
    ///
    /// ```
    /// use mipfilter::{BuildOptions, R32F, Sampler, Volume};
    /// let base: Vec<R32F> = (0..8).map(|k| R32F(k as f32)).collect();
    /// let mut storage = vec![R32F(0.0); Volume::<R32F>::required_len(2, 2, 2)];
    /// let volume = Volume::<R32F>::build(&base, 2, 2, 2, 2, &mut storage, BuildOptions::default())?;
    /// assert_eq!(Sampler::TRILINEAR.sample_volume_lod(&volume, [0.1, 0.9, 0.4], 1.0)[0], 3.5); // the 1x1x1 mean
    /// # Ok::<(), mipfilter::Error>(())
    /// ```
    #[must_use]
    pub fn sample_volume_lod<T: Texel, L: Layout>(
        &self,
        volume: &Volume<'_, T, L>,
        uvw: [f32; 3],
        lod: f32,
    ) -> [f32; 4] {
        let mut out = [[0.0; 4]];
        let lambda = self.clamp_lambda(lod);
        sample_volume_batch(self, volume, &[uvw], |_| lambda, &mut out);
        out[0]
    }

    /// [`Sampler::sample_volume`] with the LOD of the screen derivatives
    /// `ddx = d(u, v, w)/dx`, `ddy` likewise (isotropic:
    /// [`reference::volume_lambda`](crate::reference::volume_lambda)).
    ///
    /// ```
    /// use mipfilter::{BuildOptions, R32F, Sampler, Volume};
    /// let base: Vec<R32F> = (0..8).map(|k| R32F(k as f32)).collect();
    /// let mut storage = vec![R32F(0.0); Volume::<R32F>::required_len(2, 2, 2)];
    /// let volume = Volume::<R32F>::build(&base, 2, 2, 2, 2, &mut storage, BuildOptions::default())?;
    /// // A footprint two texels deep: LOD 1.
    /// assert_eq!(Sampler::TRILINEAR.sample_volume_grad(&volume, [0.3; 3], [0.0, 0.0, 1.0], [0.0; 3])[0], 3.5);
    /// # Ok::<(), mipfilter::Error>(())
    /// ```
    #[must_use]
    pub fn sample_volume_grad<T: Texel, L: Layout>(
        &self,
        volume: &Volume<'_, T, L>,
        uvw: [f32; 3],
        ddx: [f32; 3],
        ddy: [f32; 3],
    ) -> [f32; 4] {
        let mut out = [[0.0; 4]];
        let lambda = volume_lambda(self, volume, ddx, ddy);
        sample_volume_batch(self, volume, &[uvw], |_| lambda, &mut out);
        out[0]
    }

    /// [`Sampler::sample_volume`] for many points, four at a time.
    ///
    /// ```
    /// use mipfilter::{BuildOptions, R32F, Sampler, Volume};
    /// let base: Vec<R32F> = (0..8).map(|k| R32F(k as f32)).collect();
    /// let mut storage = vec![R32F(0.0); Volume::<R32F>::required_len(2, 2, 2)];
    /// let volume = Volume::<R32F>::build(&base, 2, 2, 2, 2, &mut storage, BuildOptions::default())?;
    /// let mut out = [[0.0; 4]; 2];
    /// Sampler::NEAREST.sample_volume_batch(&volume, &[[0.25; 3], [0.75; 3]], &mut out)?;
    /// assert_eq!((out[0][0], out[1][0]), (0.0, 7.0));
    /// # Ok::<(), mipfilter::Error>(())
    /// ```
    pub fn sample_volume_batch<T: Texel, L: Layout>(
        &self,
        volume: &Volume<'_, T, L>,
        uvw: &[[f32; 3]],
        out: &mut [[f32; 4]],
    ) -> Result<(), Error> {
        check_batch(uvw.len(), &[], out.len())?;
        let lambda = self.clamp_lambda(0.0);
        sample_volume_batch(self, volume, uvw, |_| lambda, &mut out[..uvw.len()]);
        Ok(())
    }

    /// [`Sampler::sample_volume_lod`] for many points, a LOD each.
    pub fn sample_volume_lod_batch<T: Texel, L: Layout>(
        &self,
        volume: &Volume<'_, T, L>,
        uvw: &[[f32; 3]],
        lod: &[f32],
        out: &mut [[f32; 4]],
    ) -> Result<(), Error> {
        check_batch(uvw.len(), &[lod.len()], out.len())?;
        sample_volume_batch(self, volume, uvw, |k| self.clamp_lambda(lod[k]), &mut out[..uvw.len()]);
        Ok(())
    }

    /// [`Sampler::sample_volume_grad`] for many points, derivatives each.
    pub fn sample_volume_grad_batch<T: Texel, L: Layout>(
        &self,
        volume: &Volume<'_, T, L>,
        uvw: &[[f32; 3]],
        ddx: &[[f32; 3]],
        ddy: &[[f32; 3]],
        out: &mut [[f32; 4]],
    ) -> Result<(), Error> {
        check_batch(uvw.len(), &[ddx.len(), ddy.len()], out.len())?;
        sample_volume_batch(self, volume, uvw, |k| volume_lambda(self, volume, ddx[k], ddy[k]), &mut out[..uvw.len()]);
        Ok(())
    }
}

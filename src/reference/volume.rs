//! 3D textures in the reference (spec section 16): nearest and trilinear
//! within a level (eight taps), linear blending between levels, each axis
//! wrapped on its own, and the isotropic LOD of three-component derivatives.

use super::lerp4;
use crate::arrays::Each;
use crate::format::texel::Texel;
use crate::sampler::lod::LevelChoice;
use crate::sampler::lod_math::isotropic_lambda;
use crate::sampler::wrap::texel_space;
use crate::sampler::{Filter, Sampler};
use crate::storage::layout::Layout;
use crate::storage::volume::Volume;

/// Texel fetch on a 3D texture (GLSL `texelFetch` on a `sampler3D`):
/// texel `(x, y, z)` of `level`, moved by the sampler's offsets, decoded; no
/// wrap, no border: outside the level, or at a level the volume does not
/// have, `[0, 0, 0, 0]`.
///
/// ```
/// use mipfilter::{reference, R32F, Linear, Sampler, Volume};
/// let texels: Vec<R32F> = (0..8).map(|k| R32F(k as f32)).chain([R32F(3.5)]).collect();
/// let v = Volume::<R32F, Linear>::from_levels_with_layout(&texels, 2, 2, 2).unwrap();
/// assert_eq!(reference::volume_fetch(&Sampler::NEAREST, &v, 1, 0, 1, 0)[0], 5.0);
/// assert_eq!(reference::volume_fetch(&Sampler::NEAREST, &v, 0, 0, 0, 1)[0], 3.5);
/// assert_eq!(reference::volume_fetch(&Sampler::NEAREST, &v, 0, 0, 2, 0), [0.0; 4]);
/// ```
#[must_use]
pub fn volume_fetch<T: Texel, L: Layout>(
    sampler: &Sampler,
    volume: &Volume<'_, T, L>,
    x: i32,
    y: i32,
    z: i32,
    level: u32,
) -> [f32; 4] {
    let [dx, dy] = sampler.offset();
    let (x, y, z) = (x.saturating_add(dx), y.saturating_add(dy), z.saturating_add(sampler.offset_w()));
    match (u32::try_from(x), u32::try_from(y), u32::try_from(z), usize::try_from(level)) {
        (Ok(x), Ok(y), Ok(z), Ok(level)) => volume.texel(level, x, y, z).map_or([0.0; 4], Texel::to_linear),
        _ => [0.0; 4],
    }
}

/// Texel `(i, j, k)` of `level`, moved by the sampler's offsets, each axis
/// wrapped by its mode (`u`, `v`, then [`Sampler::wrap_w`]); the border
/// colour where `ClampToBorder` sends any axis outside.
///
/// ```
/// use mipfilter::{reference, R32F, Linear, Sampler, Volume, Wrap};
/// let texels: Vec<R32F> = (0..8).map(|k| R32F(k as f32)).chain([R32F(0.0)]).collect(); // 2x2x2 + 1x1x1
/// let v = Volume::<R32F, Linear>::from_levels_with_layout(&texels, 2, 2, 2).unwrap();
/// assert_eq!(reference::volume_texel(&Sampler::NEAREST, &v, 0, 1, 0, 1)[0], 5.0);
/// assert_eq!(reference::volume_texel(&Sampler::NEAREST, &v, 0, 1, 0, 3)[0], 5.0); // repeat on w
/// ```
#[must_use]
pub fn volume_texel<T: Texel, L: Layout>(
    sampler: &Sampler,
    volume: &Volume<'_, T, L>,
    level: usize,
    i: i32,
    j: i32,
    k: i32,
) -> [f32; 4] {
    let info = volume.geometry().level_clamped(level);
    let (wrap_u, wrap_v) = sampler.wrap();
    let [dx, dy] = sampler.offset();
    let (i, j, k) = (i.saturating_add(dx), j.saturating_add(dy), k.saturating_add(sampler.offset_w()));
    match (wrap_u.apply(i, info.width), wrap_v.apply(j, info.height), sampler.wrap_w().apply(k, info.depth)) {
        (Some(x), Some(y), Some(z)) => volume.fetch(info, x, y, z).to_linear(),
        _ => sampler.border(),
    }
}

/// Nearest on one level: texel `(floor(u W), floor(v H), floor(w D))`.
///
/// ```
/// # use mipfilter::{reference, R32F, Linear, Sampler, Volume};
/// # let texels: Vec<R32F> = (0..8).map(|k| R32F(k as f32)).chain([R32F(0.0)]).collect();
/// # let v = Volume::<R32F, Linear>::from_levels_with_layout(&texels, 2, 2, 2).unwrap();
/// assert_eq!(reference::volume_nearest(&Sampler::NEAREST, &v, 0, [0.9, 0.1, 0.9])[0], 5.0);
/// ```
#[must_use]
pub fn volume_nearest<T: Texel, L: Layout>(
    sampler: &Sampler,
    volume: &Volume<'_, T, L>,
    level: usize,
    uvw: [f32; 3],
) -> [f32; 4] {
    let info = volume.geometry().level_clamped(level);
    // texel_space clamps to ±2^24: the casts are exact.
    let index = |c: f32, n: u32| libm::floorf(texel_space(c, n, 0.0)) as i32;
    volume_texel(
        sampler,
        volume,
        level,
        index(uvw[0], info.width),
        index(uvw[1], info.height),
        index(uvw[2], info.depth),
    )
}

/// Trilinear within one level: the eight texels around
/// `(u W - 0.5, v H - 0.5, w D - 0.5)`, lerped along x, then y, then z.
///
/// ```
/// # use mipfilter::{reference, R32F, Linear, Sampler, Volume, Wrap};
/// # let texels: Vec<R32F> = (0..8).map(|k| R32F(k as f32)).chain([R32F(0.0)]).collect();
/// # let v = Volume::<R32F, Linear>::from_levels_with_layout(&texels, 2, 2, 2).unwrap();
/// // The centre: the mean of all eight, 3.5.
/// assert_eq!(reference::volume_linear(&Sampler::BILINEAR, &v, 0, [0.5, 0.5, 0.5])[0], 3.5);
/// ```
#[must_use]
pub fn volume_linear<T: Texel, L: Layout>(
    sampler: &Sampler,
    volume: &Volume<'_, T, L>,
    level: usize,
    uvw: [f32; 3],
) -> [f32; 4] {
    let info = volume.geometry().level_clamped(level);
    let axis = |c: f32, n: u32| {
        let x = texel_space(c, n, 0.5);
        let x0 = libm::floorf(x);
        // |x0| <= 2^24: exact in i32, and + 1 cannot overflow.
        (x0 as i32, x - x0)
    };
    let ((i0, a), (j0, b), (k0, c)) = (axis(uvw[0], info.width), axis(uvw[1], info.height), axis(uvw[2], info.depth));
    let texel = |i, j, k| volume_texel(sampler, volume, level, i, j, k);
    let plane = |k| {
        let top = lerp4(texel(i0, j0, k), texel(i0 + 1, j0, k), a);
        let bottom = lerp4(texel(i0, j0 + 1, k), texel(i0 + 1, j0 + 1, k), a);
        lerp4(top, bottom, b)
    };
    lerp4(plane(k0), plane(k0 + 1), c)
}

/// Filter a volume at a lambda already biased and clamped (spec sections 5
/// and 6 with [`volume_nearest`] or [`volume_linear`] within a level).
#[must_use]
pub fn sample_volume_at_lambda<T: Texel, L: Layout>(
    sampler: &Sampler,
    volume: &Volume<'_, T, L>,
    uvw: [f32; 3],
    lambda: f32,
) -> [f32; 4] {
    let choice = LevelChoice::new(sampler, lambda, volume.level_count());
    let filter = |level| match choice.filter {
        Filter::Nearest => volume_nearest(sampler, volume, level, uvw),
        Filter::Linear => volume_linear(sampler, volume, level, uvw),
    };
    let first = filter(choice.level);
    if choice.next_weight == 0.0 {
        return first;
    }
    lerp4(first, filter(choice.level + 1), choice.next_weight)
}

/// Filter a volume at LOD `lod` (bias and clamps applied).
///
/// ```
/// # use mipfilter::{reference, R32F, Linear, Sampler, Volume};
/// # let texels: Vec<R32F> = (0..8).map(|k| R32F(k as f32)).chain([R32F(3.5)]).collect();
/// # let v = Volume::<R32F, Linear>::from_levels_with_layout(&texels, 2, 2, 2).unwrap();
/// assert_eq!(reference::sample_volume_lod(&Sampler::TRILINEAR, &v, [0.1, 0.2, 0.3], 1.0)[0], 3.5);
/// ```
#[must_use]
pub fn sample_volume_lod<T: Texel, L: Layout>(
    sampler: &Sampler,
    volume: &Volume<'_, T, L>,
    uvw: [f32; 3],
    lod: f32,
) -> [f32; 4] {
    sample_volume_at_lambda(sampler, volume, uvw, sampler.clamp_lambda(lod))
}

/// [`sample_volume_lod`] at LOD 0.
#[must_use]
pub fn sample_volume<T: Texel, L: Layout>(sampler: &Sampler, volume: &Volume<'_, T, L>, uvw: [f32; 3]) -> [f32; 4] {
    sample_volume_lod(sampler, volume, uvw, 0.0)
}

/// The LOD of 3D derivatives `ddx = d(u, v, w)/dx`, `ddy` likewise:
/// `log2(max(rho_x, rho_y))` with `rho = |(du W, dv H, dw D)|` (Vulkan's
/// isotropic rule; 3D textures take no anisotropy), bias and clamps
/// applied; a NaN or infinite derivative reads the coarsest level.
///
/// ```
/// # use mipfilter::{reference, R32F, Linear, Sampler, Volume};
/// # let texels: Vec<R32F> = (0..8).map(|k| R32F(k as f32)).chain([R32F(3.5)]).collect();
/// # let v = Volume::<R32F, Linear>::from_levels_with_layout(&texels, 2, 2, 2).unwrap();
/// assert_eq!(reference::volume_lambda(&Sampler::TRILINEAR, &v, [0.0, 0.0, 1.0], [0.0; 3]), 1.0);
/// ```
#[must_use]
pub fn volume_lambda<T: Texel, L: Layout>(
    sampler: &Sampler,
    volume: &Volume<'_, T, L>,
    ddx: [f32; 3],
    ddy: [f32; 3],
) -> f32 {
    let size = [volume.width(), volume.height(), volume.depth()].each(|n| n as f32);
    let squared = |d: [f32; 3]| (0..3).map(|c| (d[c] * size[c]) * (d[c] * size[c])).sum::<f32>();
    isotropic_lambda(&sampler.lod_range(), squared(ddx), squared(ddy))
}

/// Filter a volume with the LOD of 3D derivatives ([`volume_lambda`]).
#[must_use]
pub fn sample_volume_grad<T: Texel, L: Layout>(
    sampler: &Sampler,
    volume: &Volume<'_, T, L>,
    uvw: [f32; 3],
    ddx: [f32; 3],
    ddy: [f32; 3],
) -> [f32; 4] {
    sample_volume_at_lambda(sampler, volume, uvw, volume_lambda(sampler, volume, ddx, ddy))
}

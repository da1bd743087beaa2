//! Elliptical weighted average (Heckbert 1989), as pbrt-v4's `MIPMap` does it:
//! the ellipse of the two derivative vectors plus a unit circle (the
//! reconstruction term), a truncated Gaussian weight from a table, on the two
//! levels around the LOD of the ellipse's minor axis, blended linearly.

use super::{Source, bilinear, clamp_keeping_nan, height_of, lerp4, width_of, wrapped_texel};
use crate::arrays::build4;
use crate::sampler::Sampler;
use crate::sampler::lod::LevelChoice;
use crate::sampler::wrap::texel_space;

/// Entries of the Gaussian weight table.
const WEIGHT_TABLE_LEN: usize = 128;

/// Gaussian falloff `alpha`, as pbrt.
const GAUSSIAN_ALPHA: f64 = 2.0;

/// `exp(-alpha r^2) - exp(-alpha)` for `r^2 = i / (len - 1)`: positive inside
/// the ellipse, 0 at its edge.
static WEIGHTS: [f32; WEIGHT_TABLE_LEN] = {
    let mut table = [0.0f32; WEIGHT_TABLE_LEN];
    let edge = crate::format::srgb::exp(-GAUSSIAN_ALPHA);
    let mut i = 0;
    while i < WEIGHT_TABLE_LEN {
        let r2 = i as f64 / (WEIGHT_TABLE_LEN - 1) as f64;
        table[i] = (crate::format::srgb::exp(-GAUSSIAN_ALPHA * r2) - edge) as f32;
        i += 1;
    }
    table
};

/// The longest ellipse axis EWA reads at one level, in that level's texels.
/// A real footprint at its own LOD is at most about `2 * max_anisotropy`; only
/// a LOD clamp can make one larger, and then this cap keeps one sample from
/// reading the whole texture.
pub const MAX_AXIS_TEXELS: f32 = 64.0;

/// The ellipse's axes in level-0 texels, major first; `None` for a degenerate
/// footprint (a NaN or infinite derivative, or a zero minor axis).
pub(crate) struct EwaAxes {
    major: [f32; 2],
    minor: [f32; 2],
    major_len: f32,
    minor_len: f32,
}

impl EwaAxes {
    pub(crate) fn new(ddx: [f32; 2], ddy: [f32; 2], width: u32, height: u32) -> Option<Self> {
        let (w, h) = (width as f32, height as f32);
        let (mut major, mut minor) = ([ddx[0] * w, ddx[1] * h], [ddy[0] * w, ddy[1] * h]);
        let len = |a: [f32; 2]| libm::hypotf(a[0], a[1]);
        if len(major) < len(minor) {
            core::mem::swap(&mut major, &mut minor);
        }
        let (major_len, minor_len) = (len(major), len(minor));
        if !(major_len.is_finite() && minor_len.is_finite()) || minor_len == 0.0 {
            return None;
        }
        Some(EwaAxes { major, minor, major_len, minor_len })
    }
}

/// EWA at `(u, v)` with derivatives `ddx`, `ddy` (normalised units).
///
/// The eccentricity is limited to `max_anisotropy` by lengthening the minor
/// axis (pbrt's rule); the LOD is `log2` of the minor axis in level-0 texels,
/// then bias and clamps. The mip mode and the mag filter are honoured as by
/// every filter: `lambda <= 0` is the mag filter on level 0; otherwise
/// `MipMode::None` reads level 0, `Nearest` one level, `Linear` blends two,
/// with EWA in place of the min filter. A degenerate footprint (a zero minor
/// axis, NaN or infinite derivatives) falls back to the isotropic rule of
/// spec section 5: the LOD of the major axis (magnification when it is zero
/// too), or the coarsest allowed level for NaN or infinity.
///
/// ```
/// # use mipfilter::*;
/// # let base = [R32F(0.0), R32F(1.0), R32F(2.0), R32F(3.0)];
/// # let mut storage = [R32F(0.0); Linear::required_len(2, 2)];
/// # let t = Texture::<R32F, Linear>::build_with_layout(&base, 2, 2, 2, &mut storage, BuildOptions::default()).unwrap();
/// let s = Sampler::anisotropic(4.0).with_anisotropy(Anisotropy::Ewa);
/// let c = reference::ewa(&s, &t, 0.5, 0.5, [0.5, 0.0], [0.0, 0.2]);
/// assert!(c[0] >= 0.0 && c[0] <= 3.0);
/// ```
#[must_use]
pub fn ewa<S: Source + ?Sized>(
    sampler: &Sampler,
    texture: &S,
    u: f32,
    v: f32,
    ddx: [f32; 2],
    ddy: [f32; 2],
) -> [f32; 4] {
    let Some(EwaAxes { major, mut minor, major_len, mut minor_len }) =
        EwaAxes::new(ddx, ddy, width_of(texture), height_of(texture))
    else {
        // NaN, infinite, or a zero minor axis (a line or a point): the
        // isotropic rule of spec section 5 (the coarsest level, or the LOD
        // of the major axis, magnification for a point).
        let isotropic = sampler.with_max_anisotropy(1.0);
        let (w, h, count) = (width_of(texture), height_of(texture), texture.geometry().level_count());
        let plan = crate::sampler::lod::anisotropic_plan(&isotropic, ddx, ddy, w, h, count);
        return super::sample_at_lambda(sampler, texture, u, v, plan.lambda);
    };
    let max_aniso = sampler.max_anisotropy();
    if minor_len * max_aniso < major_len {
        let scale = major_len / (minor_len * max_aniso);
        minor = [minor[0] * scale, minor[1] * scale];
        minor_len *= scale;
    }
    let lambda = sampler.clamp_lambda(crate::sampler::lod::log2(minor_len));
    if lambda <= 0.0 {
        // Magnification: the mag filter on level 0, as for every filter.
        return super::sample_at_lambda(sampler, texture, u, v, lambda);
    }
    // The mip mode picks the level(s) as for every filter (spec sections 5
    // and 6); EWA takes the place of the min filter within each level.
    let choice = LevelChoice::new(sampler, lambda, texture.geometry().level_count());
    let first = ewa_level(sampler, texture, choice.level, u, v, major, minor);
    if choice.next_weight == 0.0 {
        return first;
    }
    let second = ewa_level(sampler, texture, choice.level + 1, u, v, major, minor);
    lerp4(first, second, choice.next_weight)
}

/// EWA on one level; `major`, `minor` in level-0 texels.
fn ewa_level<S: Source + ?Sized>(
    sampler: &Sampler,
    texture: &S,
    level: usize,
    u: f32,
    v: f32,
    major: [f32; 2],
    minor: [f32; 2],
) -> [f32; 4] {
    let info = *texture.geometry().level_clamped(level);
    let (scale_x, scale_y) =
        (info.width as f32 / width_of(texture) as f32, info.height as f32 / height_of(texture) as f32);
    let mut a0 = [major[0] * scale_x, major[1] * scale_y];
    let mut a1 = [minor[0] * scale_x, minor[1] * scale_y];
    let longest = libm::hypotf(a0[0], a0[1]).max(libm::hypotf(a1[0], a1[1]));
    if longest > MAX_AXIS_TEXELS {
        let shrink = MAX_AXIS_TEXELS / longest;
        a0 = [a0[0] * shrink, a0[1] * shrink];
        a1 = [a1[0] * shrink, a1[1] * shrink];
    }
    let s = texel_space(u, info.width, 0.5);
    let t = texel_space(v, info.height, 0.5);
    // The implicit ellipse A s^2 + B s t + C t^2 < F, with the +1 reconstruction term.
    let mut ea = a0[1] * a0[1] + a1[1] * a1[1] + 1.0;
    let mut eb = -2.0 * (a0[0] * a0[1] + a1[0] * a1[1]);
    let mut ec = a0[0] * a0[0] + a1[0] * a1[0] + 1.0;
    let inv_f = 1.0 / (ea * ec - eb * eb * 0.25);
    ea *= inv_f;
    eb *= inv_f;
    ec *= inv_f;
    let det = -eb * eb + 4.0 * ea * ec;
    let inv_det = 1.0 / det;
    let u_extent = 2.0 * inv_det * libm::sqrtf((det * ec).max(0.0));
    let v_extent = 2.0 * inv_det * libm::sqrtf((ea * det).max(0.0));
    if !(u_extent.is_finite() && v_extent.is_finite()) {
        return bilinear(sampler, texture, level, u, v);
    }
    // Extents are at most about MAX_AXIS_TEXELS + 1, so the casts are exact.
    let (s0, s1) = (libm::ceilf(s - u_extent) as i32, libm::floorf(s + u_extent) as i32);
    let (t0, t1) = (libm::ceilf(t - v_extent) as i32, libm::floorf(t + v_extent) as i32);
    let mut sum = [0.0f32; 4];
    let mut weight_sum = 0.0f32;
    let mut low = [f32::INFINITY; 4];
    let mut high = [f32::NEG_INFINITY; 4];
    for it in t0..=t1 {
        let tt = it as f32 - t;
        for is in s0..=s1 {
            let ss = is as f32 - s;
            let r2 = ea * ss * ss + eb * ss * tt + ec * tt * tt;
            if r2 < 1.0 {
                // 0 <= r2 < 1, so the index is below the table length.
                let index = ((r2 * WEIGHT_TABLE_LEN as f32) as usize).min(WEIGHT_TABLE_LEN - 1);
                let weight = WEIGHTS[index];
                let texel = wrapped_texel(sampler, texture, &info, is, it);
                for c in 0..4 {
                    sum[c] += weight * texel[c];
                    low[c] = low[c].min(texel[c]);
                    high[c] = high[c].max(texel[c]);
                }
                weight_sum += weight;
            }
        }
    }
    if weight_sum <= 0.0 || weight_sum.is_nan() {
        return bilinear(sampler, texture, level, u, v);
    }
    build4(|c| clamp_keeping_nan(sum[c] / weight_sum, low[c], high[c]))
}

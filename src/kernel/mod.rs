//! The fast paths behind [`Sampler`]'s entry points, built on `wide`.
//!
//! Control (the LOD, the level choice, the anisotropic plan) is computed per
//! sample by the same scalar functions the reference uses (`lod.rs`), so every
//! decision is identical to the spec's. The data path is vectorised:
//!
//! * one sample: scalar index math, RGBA blended in one `f32x4`;
//! * batches: four samples at a time in structure-of-arrays form, coordinates,
//!   floor, wrap and layout index math lane-wise (`lanes`, `taps`); RGBA
//!   formats blend per sample in an `f32x4`, single-channel formats blend the
//!   four samples lane-wise;
//! * the anisotropic gather: the `N` taps of one sample generated and
//!   filtered four at a time (lanes = taps), so 16x costs four 4-wide
//!   trilinear steps;
//! * EWA stays scalar (the reference): see BENCHMARKS.md for why.
//!
//! Texel fetch is scalar loads (`wide` has no gather). Blends use `mul_add`,
//! which fuses under `+fma`; the property tests hold every path to the
//! reference within 1e-5 (SPEC section 8, item 8).

mod lanes;
mod single;
mod taps;

use crate::layout::Layout;
use crate::lod::{AnisotropicPlan, LevelChoice, anisotropic_plan, tap_fraction};
use crate::reference;
use crate::sampler::{Anisotropy, Filter, Sampler};
use crate::texel::Texel;
use crate::texture::Texture;
use lanes::LevelLanes;
use single::filter_level1;
use taps::{Raw4, bilinear4, finish, nearest4};
use wide::f32x4;

/// One sample at a level choice, raw units.
#[inline]
fn filter1<T: Texel, L: Layout>(s: &Sampler, t: &Texture<'_, T, L>, choice: &LevelChoice, u: f32, v: f32) -> f32x4 {
    let first = filter_level1(s, t, choice.filter, choice.level, u, v);
    if choice.next_weight == 0.0 {
        return first;
    }
    let second = filter_level1(s, t, choice.filter, choice.level + 1, u, v);
    f32x4::splat(choice.next_weight).mul_add(second - first, first)
}

/// `Sampler::sample_lod` for one sample.
#[inline]
pub(crate) fn sample_lod<T: Texel, L: Layout>(
    s: &Sampler,
    t: &Texture<'_, T, L>,
    u: f32,
    v: f32,
    lod: f32,
) -> [f32; 4] {
    let choice = LevelChoice::new(s, s.clamp_lambda(lod), t.level_count());
    finish::<T>(filter1(s, t, &choice, u, v))
}

/// The anisotropic plan of derivatives on `t`.
#[inline]
fn plan_for<T: Texel, L: Layout>(s: &Sampler, t: &Texture<'_, T, L>, ddx: [f32; 2], ddy: [f32; 2]) -> AnisotropicPlan {
    anisotropic_plan(s, ddx, ddy, t.width(), t.height(), t.level_count())
}

/// `Sampler::sample_grad` for one sample.
#[inline]
pub(crate) fn sample_grad<T: Texel, L: Layout>(
    s: &Sampler,
    t: &Texture<'_, T, L>,
    u: f32,
    v: f32,
    ddx: [f32; 2],
    ddy: [f32; 2],
) -> [f32; 4] {
    if s.anisotropy() == Anisotropy::Ewa {
        return ewa1(s, t, u, v, ddx, ddy);
    }
    let plan = plan_for(s, t, ddx, ddy);
    finish::<T>(planned1(s, t, u, v, &plan))
}

/// EWA, scalar (the reference's), except that a degenerate footprint takes
/// the kernel's isotropic path, as the reference takes its own.
fn ewa1<T: Texel, L: Layout>(
    s: &Sampler,
    t: &Texture<'_, T, L>,
    u: f32,
    v: f32,
    ddx: [f32; 2],
    ddy: [f32; 2],
) -> [f32; 4] {
    if reference::EwaAxes::new(ddx, ddy, t.width(), t.height()).is_some() {
        return reference::ewa(s, t, u, v, ddx, ddy);
    }
    let plan = plan_for(&s.with_max_anisotropy(1.0), t, ddx, ddy);
    finish::<T>(planned1(s, t, u, v, &plan))
}

/// One sample following its anisotropic plan, raw units.
#[inline]
fn planned1<T: Texel, L: Layout>(s: &Sampler, t: &Texture<'_, T, L>, u: f32, v: f32, plan: &AnisotropicPlan) -> f32x4 {
    let choice = LevelChoice::new(s, plan.lambda, t.level_count());
    if plan.taps <= 1 { filter1(s, t, &choice, u, v) } else { anisotropic_gather(s, t, u, v, plan, &choice) }
}

/// Four samples at four level choices, raw units: nearest or bilinear on the
/// first level of each, blended with the next where its weight is non-zero.
#[inline]
fn filter4<T: Texel, L: Layout>(
    s: &Sampler,
    t: &Texture<'_, T, L>,
    choices: &[LevelChoice; 4],
    u: f32x4,
    v: f32x4,
) -> Raw4 {
    let geometry = t.geometry();
    let all_nearest = choices.iter().all(|c| c.filter == Filter::Nearest);
    let nearest_lanes =
        f32x4::from(choices.map(|c| if c.filter == Filter::Nearest { f32::from_bits(!0) } else { 0.0 }));
    let level_of = |levels: &LevelLanes| {
        if all_nearest { nearest4(s, t, levels, u, v) } else { bilinear4(s, t, levels, u, v, nearest_lanes) }
    };
    let first = level_of(&LevelLanes::gather(geometry, choices.map(|c| c.level)));
    if choices.iter().all(|c| c.next_weight == 0.0) {
        return first;
    }
    let second = level_of(&LevelLanes::gather(geometry, choices.map(|c| c.level + 1)));
    core::array::from_fn(|k| f32x4::splat(choices[k].next_weight).mul_add(second[k] - first[k], first[k]))
}

/// The anisotropic gather (SPEC section 7): the plan's `N` taps along the
/// major axis, four at a time, all at the plan's level choice; their mean.
fn anisotropic_gather<T: Texel, L: Layout>(
    s: &Sampler,
    t: &Texture<'_, T, L>,
    u: f32,
    v: f32,
    plan: &AnisotropicPlan,
    choice: &LevelChoice,
) -> f32x4 {
    let taps = plan.taps;
    let mut sum = f32x4::ZERO;
    let mut first_tap = 0;
    while first_tap < taps {
        // Tap positions exactly as the reference computes them; lanes past the
        // last tap repeat it and are left out of the sum.
        let position = |lane: u32, axis: usize| {
            let k = (first_tap + lane).min(taps - 1);
            let start = if axis == 0 { u } else { v };
            start + tap_fraction(k, taps) * plan.major[axis]
        };
        let us = f32x4::from(core::array::from_fn::<f32, 4, _>(|lane| position(lane as u32, 0)));
        let vs = f32x4::from(core::array::from_fn::<f32, 4, _>(|lane| position(lane as u32, 1)));
        let raw = filter4(s, t, &[*choice; 4], us, vs);
        for value in raw.iter().take((taps - first_tap).min(4) as usize) {
            sum += *value;
        }
        first_tap += 4;
    }
    sum * f32x4::splat(1.0 / taps as f32)
}

/// Where the LODs of a batch come from.
#[derive(Clone, Copy)]
pub(crate) enum Lods<'a> {
    /// One LOD for every sample.
    Uniform(f32),
    /// One LOD per sample.
    PerSample(&'a [f32]),
    /// Derivatives per sample.
    Gradients(&'a [[f32; 2]], &'a [[f32; 2]]),
}

/// Four lanes of a slice starting at `start`, the last element repeated past its end.
#[inline(always)]
fn lanes_of<X: Copy>(slice: &[X], start: usize, fallback: X) -> [X; 4] {
    core::array::from_fn(|k| slice.get(start + k).or(slice.last()).copied().unwrap_or(fallback))
}

/// The batch entry points: `u`, `v` (and the LOD source) four at a time;
/// `out[k]` receives sample `k`. Lengths are checked by the caller.
pub(crate) fn sample_batch<T: Texel, L: Layout>(
    s: &Sampler,
    t: &Texture<'_, T, L>,
    u: &[f32],
    v: &[f32],
    lods: Lods<'_>,
    out: &mut [[f32; 4]],
) {
    let count = t.level_count();
    // The level choice of a uniform LOD, computed once for the whole batch.
    let uniform_lod = if let Lods::Uniform(lod) = lods { lod } else { 0.0 };
    let uniform = LevelChoice::new(s, s.clamp_lambda(uniform_lod), count);
    for (chunk, results) in out.chunks_mut(4).enumerate() {
        let start = chunk * 4;
        let us = f32x4::from(lanes_of(u, start, 0.0));
        let vs = f32x4::from(lanes_of(v, start, 0.0));
        let raw = match lods {
            Lods::Uniform(_) => filter4(s, t, &[uniform; 4], us, vs),
            Lods::PerSample(lod) => {
                let lod = lanes_of(lod, start, 0.0);
                filter4(s, t, &lod.map(|l| LevelChoice::new(s, s.clamp_lambda(l), count)), us, vs)
            }
            Lods::Gradients(ddx, ddy) => {
                grad4(s, t, us, vs, lanes_of(ddx, start, [0.0; 2]), lanes_of(ddy, start, [0.0; 2]))
            }
        };
        for (slot, value) in results.iter_mut().zip(raw) {
            *slot = finish::<T>(value);
        }
    }
}

/// Four samples with derivatives: isotropic lanes share one 4-wide filter
/// call; anisotropic lanes each run the gather.
fn grad4<T: Texel, L: Layout>(
    s: &Sampler,
    t: &Texture<'_, T, L>,
    u: f32x4,
    v: f32x4,
    ddx: [[f32; 2]; 4],
    ddy: [[f32; 2]; 4],
) -> Raw4 {
    let (ua, va) = (u.to_array(), v.to_array());
    if s.anisotropy() == Anisotropy::Ewa {
        // Back to raw units: `finish` scales again (and clamps 8-bit formats).
        return core::array::from_fn(|k| {
            f32x4::from(ewa1(s, t, ua[k], va[k], ddx[k], ddy[k])) / f32x4::from(T::RAW_SCALE)
        });
    }
    let plans: [AnisotropicPlan; 4] = core::array::from_fn(|k| plan_for(s, t, ddx[k], ddy[k]));
    let count = t.level_count();
    let choices = plans.map(|p| LevelChoice::new(s, p.lambda, count));
    let mut raw = filter4(s, t, &choices, u, v);
    for k in 0..4 {
        if plans[k].taps > 1 {
            raw[k] = anisotropic_gather(s, t, ua[k], va[k], &plans[k], &choices[k]);
        }
    }
    raw
}

/// A 2x2 pixel quad (top-left, top-right, bottom-left, bottom-right), with
/// `ddx`, `ddy` taken from the quad's coordinates as a GPU does (coarse: one
/// pair for the quad).
pub(crate) fn sample_quad<T: Texel, L: Layout>(s: &Sampler, t: &Texture<'_, T, L>, uv: [[f32; 2]; 4]) -> [[f32; 4]; 4] {
    let ddx = [uv[1][0] - uv[0][0], uv[1][1] - uv[0][1]];
    let ddy = [uv[2][0] - uv[0][0], uv[2][1] - uv[0][1]];
    let u = f32x4::from(uv.map(|p| p[0]));
    let v = f32x4::from(uv.map(|p| p[1]));
    grad4(s, t, u, v, [ddx; 4], [ddy; 4]).map(finish::<T>)
}

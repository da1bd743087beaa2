//! The fast paths behind [`Sampler`]'s entry points, built on `wide`.
//!
//! Every decision (the LOD, the level choice, the anisotropic plan) is the
//! reference's: one sample uses the scalar functions of `sampler/lod.rs`; a batch
//! with derivatives computes four LODs or plans at once (`plan`), with the
//! lane instance of the same LOD math (`lod_math`). The data path is
//! vectorised:
//!
//! * one sample: scalar index math (two column and two row offsets per
//!   footprint), RGBA blended in one `f32x4` (`single`);
//! * batches: four samples at a time in structure-of-arrays form:
//!   coordinates, floor, wrap (clamps in the float domain, periodic modes one
//!   remainder per bilinear pair) and layout offsets lane-wise (`lanes`),
//!   texels decoded and blended channel-major (`taps`). A batch whose samples
//!   share one level choice (a uniform LOD, or a run of one LOD) runs one
//!   loop with the filter, the border and the level fixed outside it; the
//!   lane plan of a mixed chunk is kept while the next chunks read the same
//!   levels with the same filters (only the blend weights change);
//! * from derivatives: the footprints four at a time (`plan::footprints4`:
//!   trilinear makes no plan, nor do footprints whose two lengths are
//!   within `2^-22`); stretches of one-tap samples go through the
//!   explicit-LOD loop above (runs included: magnified stretches share one
//!   canonical LOD), chunks of more taps through the anisotropic gather;
//! * quads (spec section 5): one LOD per quad from its coarse derivatives;
//!   a trilinear quad batch gives each pixel its quad's LOD and runs the
//!   explicit-LOD loop over the pixels (a quad is one 4-lane chunk at one
//!   level choice); anisotropic quads plan four quads at once and stream
//!   each quad's taps at its one choice;
//! * the anisotropic gather (spec section 7): for one sample, its `N` taps
//!   four at a time (lanes = taps), so 16x costs four 4-wide trilinear
//!   steps; in a derivative batch, the taps of four samples are packed four
//!   to a step whichever sample they belong to;
//! * GPU precision (`gpu8_lanes`): the same lane-wise index math, then the
//!   integer rule of `gpu8` per sample, RGBA in one register;
//! * EWA stays scalar (the reference): see BENCHMARKS.md for why.
//!
//! Texel fetch here is one scalar load per texel (`wide` has no gather).
//! The one exception is `hw_gather`: on x86-64 with AVX2 (detected at run
//! time with `std`, or enabled at compile time), bilinear and trilinear
//! samples on `Rgba8` / `Bgra8` run eight at a time wherever eight in a row
//! read one level pair (the uniform loop, and stretches of per-sample LODs
//! found by `RunFilter::stretch`), in both precisions, index math in
//! 256-bit lanes and taps read with hardware gathers (the crate's one
//! `unsafe` module); it equals this path bit for bit. Blends use
//! `mul_add`, which fuses under `+fma`; the property tests hold every path to
//! the reference within 1e-5 (spec section 8, item 8).

mod direct;
pub(crate) mod gpu8;
mod gpu8_lanes;
#[cfg(all(target_arch = "x86_64", any(feature = "std", target_feature = "avx2")))]
pub(crate) mod hw_gather;
mod lanes;
mod plan;
mod single;
mod taps;
mod volume;

pub use direct::Gathered;
pub(crate) use direct::{compare_batch, fetch_batch, gather_batch};

use crate::arrays::{Each, build4};
use crate::format::texel::Texel;
use crate::reference;
use crate::sampler::lod::{AnisotropicPlan, Footprint, LevelChoice, anisotropic_plan, isotropic_lambda, tap_fraction};
use crate::sampler::{Anisotropy, Filter, Sampler};
use crate::storage::layout::Layout;
use crate::storage::texture::Texture;
use lanes::{LevelLanes, deinterleave};
use plan::{Footprints4, anisotropic_plans, derivatives4, footprints4, isotropic_lambdas, plans_of_lanes};
use single::filter_level1;
use taps::{
    Bounds, OneLevel, Raw4, bilinear4, border_of, finish, finish4, nearest4, nearest4_by_sample, set_lane, with_source,
};
pub(crate) use volume::sample_volume_batch;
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

/// `Sampler::sample` at an explicit LOD, 2D.
#[inline]
pub(crate) fn sample_lod<T: Texel, L: Layout>(
    s: &Sampler,
    t: &Texture<'_, T, L>,
    u: f32,
    v: f32,
    lod: f32,
) -> [f32; 4] {
    if gpu8::applies::<T>(s) {
        return gpu8::sample_lod(s, t, u, v, lod);
    }
    let choice = LevelChoice::new(s, s.clamp_lambda(lod), t.level_count());
    finish::<T>(filter1(s, t, &choice, u, v), Bounds::of::<T>(s))
}

/// The anisotropic plan of derivatives on `t`; with `max_anisotropy == 1`
/// just the isotropic lambda (spec section 7: the plan it would make is one
/// tap at that lambda).
#[inline]
fn plan_for<T: Texel, L: Layout>(s: &Sampler, t: &Texture<'_, T, L>, ddx: [f32; 2], ddy: [f32; 2]) -> AnisotropicPlan {
    if s.max_anisotropy() <= 1.0 {
        let lambda = isotropic_lambda(s, Footprint::new(ddx, ddy, t.width(), t.height()));
        return AnisotropicPlan { taps: 1, lambda, major: [0.0; 2] };
    }
    anisotropic_plan(s, ddx, ddy, t.width(), t.height(), t.level_count())
}

/// `Sampler::sample` with derivatives, 2D.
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
    if gpu8::applies_to_derivatives::<T>(s) {
        return gpu8::sample_grad(s, t, u, v, ddx, ddy);
    }
    let plan = plan_for(s, t, ddx, ddy);
    let choice = LevelChoice::new(s, plan.lambda, t.level_count());
    let raw = if plan.taps <= 1 {
        filter1(s, t, &choice, u, v)
    } else {
        anisotropic_gather(s, t, u, v, &plan, &LanePlan::uniform(s, t, &choice))
    };
    finish::<T>(raw, Bounds::of::<T>(s))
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
    finish::<T>(filter1(s, t, &LevelChoice::new(s, plan.lambda, t.level_count()), u, v), Bounds::of::<T>(s))
}

/// What four lanes read, resolved from their level choices: the levels,
/// the blend weights of the next levels, and which lanes filter nearest.
/// Built once per call when every lane shares one choice, else per chunk.
#[derive(Clone, Copy)]
struct LanePlan {
    first: LevelLanes,
    /// The next levels and their weights, when any lane blends two levels.
    second: Option<(LevelLanes, f32x4)>,
    all_nearest: bool,
    nearest_lanes: f32x4,
    border: Option<f32x4>,
}

impl LanePlan {
    #[inline]
    fn new<T: Texel, L: Layout>(s: &Sampler, t: &Texture<'_, T, L>, choices: &[LevelChoice; 4]) -> Self {
        if choices[1..].iter().all(|c| c == &choices[0]) {
            return Self::uniform(s, t, &choices[0]);
        }
        let geometry = t.geometry();
        let [c0, c1, c2, c3] = choices;
        let nearest = [c0, c1, c2, c3].each(|c| c.filter == Filter::Nearest);
        let mask = |n: bool| if n { f32::from_bits(!0) } else { 0.0 };
        let levels = [c0.level, c1.level, c2.level, c3.level];
        let weights = [c0.next_weight, c1.next_weight, c2.next_weight, c3.next_weight];
        let second = (weights != [0.0; 4]).then(|| {
            // A lane that reads one level "blends" with that level again, so
            // a level it does not read cannot reach it (a NaN there times a
            // weight of 0 would, spec section 8, item 11).
            let next = build4(|k| levels[k] + usize::from(weights[k] != 0.0));
            (LevelLanes::gather(geometry, next), f32x4::from(weights))
        });
        LanePlan {
            first: LevelLanes::gather(geometry, levels),
            second,
            all_nearest: nearest == [true; 4],
            nearest_lanes: f32x4::from(nearest.each(mask)),
            border: border_of::<T>(s),
        }
    }

    /// Every lane at one level choice (what [`LanePlan::new`] builds when
    /// its four choices are one), from splats: a quad pays this per four
    /// pixels.
    #[inline]
    fn uniform<T: Texel, L: Layout>(s: &Sampler, t: &Texture<'_, T, L>, choice: &LevelChoice) -> Self {
        let geometry = t.geometry();
        let nearest = choice.filter == Filter::Nearest;
        let blend = choice.next_weight != 0.0;
        LanePlan {
            first: LevelLanes::splat(geometry, choice.level),
            second: blend.then(|| (LevelLanes::splat(geometry, choice.level + 1), f32x4::splat(choice.next_weight))),
            all_nearest: nearest,
            nearest_lanes: if nearest { f32x4::splat(f32::from_bits(!0)) } else { f32x4::ZERO },
            border: border_of::<T>(s),
        }
    }
}

/// What of a lane plan does not depend on the blend weights: the levels,
/// the filters, and which lanes blend.
#[derive(Clone, Copy, PartialEq)]
struct LaneKey {
    levels: [usize; 4],
    nearest: [bool; 4],
    blends: [bool; 4],
}

impl LaneKey {
    #[inline(always)]
    fn of(choices: &[LevelChoice; 4]) -> Self {
        LaneKey {
            levels: choices.each(|c| c.level),
            nearest: choices.each(|c| c.filter == Filter::Nearest),
            blends: choices.each(|c| c.next_weight != 0.0),
        }
    }
}

/// The lane plan last built, reused (with new weights) while the choices
/// read the same levels with the same filters: neighbouring chunks and
/// quads mostly do, trilinear ones with other weights.
#[derive(Default)]
struct LanePlanCache(Option<(LaneKey, LanePlan)>);

impl LanePlanCache {
    #[inline]
    fn plan<T: Texel, L: Layout>(
        &mut self,
        s: &Sampler,
        t: &Texture<'_, T, L>,
        choices: &[LevelChoice; 4],
    ) -> &LanePlan {
        let key = LaneKey::of(choices);
        if matches!(&self.0, Some((cached, _)) if *cached != key) {
            self.0 = None;
        }
        let reused = self.0.is_some();
        let (_, plan) = self.0.get_or_insert_with(|| (key, LanePlan::new(s, t, choices)));
        if reused && let Some((_, weights)) = &mut plan.second {
            *weights = f32x4::from(choices.each(|c| c.next_weight));
        }
        plan
    }
}

/// Four samples following a lane plan, raw units: nearest or bilinear on the
/// first level of each, blended with the next where its weight is non-zero.
#[inline]
fn filter4<T: Texel, L: Layout>(s: &Sampler, t: &Texture<'_, T, L>, plan: &LanePlan, u: f32x4, v: f32x4) -> Raw4 {
    let level = |levels: &LevelLanes| {
        with_source!(t, levels, plan.border, |source, BORDER| if plan.all_nearest {
            nearest4::<T, L, BORDER>(s, &source, levels, u, v, plan.border)
        } else {
            bilinear4::<T, L, BORDER>(s, &source, levels, u, v, plan.nearest_lanes, plan.border)
        })
    };
    let first = level(&plan.first);
    let Some((next, weights)) = &plan.second else {
        return first;
    };
    blend_levels(first, level(next), *weights)
}

/// The anisotropic gather (spec section 7): the plan's `N` taps along the
/// major axis, four at a time (lanes = taps), all at the plan's level choice;
/// their mean, raw units. The taps are summed one by one in tap order and
/// the sum multiplied by `1 / N`, exactly as [`tap_stream4`] and the
/// reference do, so that one sample has the same bits through every entry
/// point (a lane-wise sum would add taps `k` and `k + 4` first).
fn anisotropic_gather<T: Texel, L: Layout>(
    s: &Sampler,
    t: &Texture<'_, T, L>,
    u: f32,
    v: f32,
    plan: &AnisotropicPlan,
    lanes: &LanePlan,
) -> f32x4 {
    let taps = plan.taps;
    let mut sum = [0.0f32; 4];
    let mut first_tap = 0;
    while first_tap < taps {
        // Tap positions exactly as the reference computes them; lanes past the
        // last tap repeat it and are masked out of the sum.
        let position = |lane: u32, start: f32, axis: f32| {
            let k = (first_tap + lane).min(taps - 1);
            start + tap_fraction(k, taps) * axis
        };
        let us = f32x4::from(build4(|lane| position(lane as u32, u, plan.major[0])));
        let vs = f32x4::from(build4(|lane| position(lane as u32, v, plan.major[1])));
        let raw = filter4(s, t, lanes, us, vs).each(|channel| channel.to_array());
        let live = (taps - first_tap).min(4) as usize; // lanes 0..live hold taps
        for lane in 0..live {
            for c in 0..4 {
                sum[c] += raw[c][lane & 3];
            }
        }
        first_tap += 4;
    }
    f32x4::from(sum) * f32x4::splat(1.0 / taps as f32)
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

/// Elements `start..start + 4` of a slice of pairs (coordinates `[u, v]`,
/// derivatives `[du, dv]`) as two lanes, the last repeated past the end.
#[inline(always)]
fn pairs4(uv: &[[f32; 2]], start: usize) -> (f32x4, f32x4) {
    // Two loads of [u0 v0 u1 v1], [u2 v2 u3 v3], then four interleaves.
    let [first, second]: [f32x4; 2] = bytemuck::cast(lanes_of(uv, start, [0.0; 2]));
    deinterleave(first, second)
}

/// Four lanes of a slice starting at `start`, the last element repeated past its end.
#[inline(always)]
fn lanes_of<X: Copy>(slice: &[X], start: usize, fallback: X) -> [X; 4] {
    if let Some(&[a, b, c, d]) = slice.get(start..start + 4) {
        return [a, b, c, d];
    }
    let lane = |k: usize| slice.get(start + k).or(slice.last()).copied().unwrap_or(fallback);
    [lane(0), lane(1), lane(2), lane(3)]
}

/// The batch entry points: `u`, `v` (and the LOD source) four at a time;
/// `out[k]` receives sample `k`. Lengths are checked by the caller.
pub(crate) fn sample_batch<T: Texel, L: Layout>(
    s: &Sampler,
    t: &Texture<'_, T, L>,
    uv: &[[f32; 2]],
    lods: Lods<'_>,
    out: &mut [[f32; 4]],
) {
    let count = t.level_count();
    let bounds = Bounds::of::<T>(s);
    let coordinates = |start: usize| pairs4(uv, start);
    let gpu8 = match lods {
        Lods::Gradients(..) => gpu8::applies_to_derivatives::<T>(s),
        _ => gpu8::applies::<T>(s),
    };
    if gpu8 {
        return gpu8_lanes::sample_batch(s, t, uv, lods, out);
    }
    match lods {
        Lods::Uniform(lod) => {
            let choice = LevelChoice::new(s, s.clamp_lambda(lod), count);
            uniform_choice_batch(s, t, uv, &choice, out, bounds);
        }
        Lods::PerSample(lod) => lod_runs(s, t, uv, lod, Lambdas::Unclamped, out, &mut F32Runs { s, t, bounds }),
        Lods::Gradients(ddx, ddy) if s.anisotropy() == Anisotropy::Footprint => {
            gradient_blocks(s, t, uv, ddx, ddy, out, bounds);
        }
        // The other method, EWA.
        Lods::Gradients(ddx, ddy) => by_chunks::<T>(out, bounds, |start| {
            let (us, vs) = coordinates(start);
            ewa4(s, t, us, vs, lanes_of(ddx, start, [0.0; 2]), lanes_of(ddy, start, [0.0; 2]))
        }),
    }
}

/// Trilinear and anisotropic filtering from derivatives (spec section 7):
/// the footprints four at a time ([`footprints4`]); stretches of samples
/// of one tap each wait (up to a block) for the explicit-LOD loop, runs of
/// one level choice included, as for explicit LODs; a chunk with more taps
/// streams them at once ([`tap_stream4`]).
fn gradient_blocks<T: Texel, L: Layout>(
    s: &Sampler,
    t: &Texture<'_, T, L>,
    uv: &[[f32; 2]],
    ddx: &[[f32; 2]],
    ddy: &[[f32; 2]],
    out: &mut [[f32; 4]],
    bounds: Bounds,
) {
    /// The longest stretch of one-tap samples filtered at once (its LODs on the stack).
    const BLOCK: usize = 256;
    let count = t.level_count();
    let last = count.saturating_sub(1) as f32;
    // The one-tap samples `pending..at`, their LODs in `lambdas[..at - pending]`.
    let mut lambdas = [0.0f32; BLOCK];
    let (mut pending, mut at) = (0, 0);
    let one_tap = |from: usize, to: usize, lambdas: &[f32; BLOCK], out: &mut [[f32; 4]]| {
        let (Some(uv), Some(lods), Some(out)) = (uv.get(from..to), lambdas.get(..to - from), out.get_mut(from..to))
        else {
            return;
        };
        lod_runs(s, t, uv, lods, Lambdas::Clamped, out, &mut F32Runs { s, t, bounds });
    };
    while at < out.len() {
        let end = (at + 4).min(out.len());
        match footprints4(s, pairs4(ddx, at), pairs4(ddy, at), t.width(), t.height(), count) {
            Footprints4::OneTap(four) => {
                let four = canonical_lambdas(s, four, last).to_array();
                // `at - pending < BLOCK`, a multiple of 4: the chunk fits.
                if let Some(slots) = lambdas.get_mut(at - pending..end - pending) {
                    slots.copy_from_slice(&four[..end - at]);
                }
                at = end;
                if at - pending == BLOCK {
                    one_tap(pending, at, &lambdas, out);
                    pending = at;
                }
            }
            Footprints4::Taps(lanes) => {
                one_tap(pending, at, &lambdas, out);
                let plans = plans_of_lanes(&lanes, lanes_of(ddx, at, [0.0; 2]), lanes_of(ddy, at, [0.0; 2]));
                let (us, vs) = pairs4(uv, at);
                let choices = plans.each(|p| LevelChoice::new(s, p.lambda, count));
                let raw = tap_stream4(s, t, us.to_array(), vs.to_array(), &plans, TapLevels::PerSample(&choices));
                store4(&mut out[at..end], bytemuck::cast(finish4::<T>(raw, bounds)));
                (pending, at) = (end, end);
            }
        }
    }
    one_tap(pending, at, &lambdas, out);
}

/// Clamped lambdas with the same level choices as `lambdas`, the same for
/// every lambda of a choice that ignores it (magnification: 0; no mips: 1;
/// past the last level: the last), so that such stretches form runs. A
/// minified lambda stays above 0 (a one-level chain has `last == 0`).
#[inline(always)]
fn canonical_lambdas(s: &Sampler, lambdas: f32x4, last: f32) -> f32x4 {
    let minified = if s.uses_mips() { lambdas.fast_min(f32x4::splat(last.max(1.0))) } else { f32x4::ONE };
    lambdas.simd_le(f32x4::ZERO).select(f32x4::ZERO, minified)
}

/// Whether the LODs given to [`lod_runs`] still need the sampler's bias and clamps.
#[derive(Clone, Copy, PartialEq)]
enum Lambdas {
    Unclamped,
    Clamped,
}

/// What a batch computes once its level choices are known: the `f32`
/// kernels ([`F32Runs`]) or GPU precision (`gpu8_lanes`).
trait RunFilter {
    /// Samples that share one level choice (`out` as long as `uv`).
    fn run(&mut self, uv: &[[f32; 2]], choice: &LevelChoice, out: &mut [[f32; 4]]);
    /// Four samples at a lane plan, finished.
    fn chunk(&mut self, plan: &LanePlan, u: f32x4, v: f32x4) -> [[f32; 4]; 4];
    /// Samples from the start of `uv` whose LODs (`choice` of `lods`)
    /// read one level pair, filtered at once where a faster loop takes
    /// them; how many (0: none, the caller goes on four at a time).
    fn stretch(
        &mut self,
        _uv: &[[f32; 2]],
        _lods: &[f32],
        _choice: &impl Fn(f32) -> LevelChoice,
        _out: &mut [[f32; 4]],
    ) -> usize {
        0
    }
}

/// The `f32` kernels as a [`RunFilter`].
struct F32Runs<'s, 't, 'a, T: Texel, L: Layout> {
    s: &'s Sampler,
    t: &'t Texture<'a, T, L>,
    bounds: Bounds,
}

impl<T: Texel, L: Layout> RunFilter for F32Runs<'_, '_, '_, T, L> {
    #[inline(always)]
    fn run(&mut self, uv: &[[f32; 2]], choice: &LevelChoice, out: &mut [[f32; 4]]) {
        uniform_choice_batch(self.s, self.t, uv, choice, out, self.bounds);
    }
    #[inline(always)]
    fn chunk(&mut self, plan: &LanePlan, u: f32x4, v: f32x4) -> [[f32; 4]; 4] {
        bytemuck::cast(finish4::<T>(filter4(self.s, self.t, plan, u, v), self.bounds))
    }
    #[inline]
    fn stretch(
        &mut self,
        uv: &[[f32; 2]],
        lods: &[f32],
        choice: &impl Fn(f32) -> LevelChoice,
        out: &mut [[f32; 4]],
    ) -> usize {
        one_level_stretch(self.s, self.t, uv, lods, choice, out)
    }
}

/// The most samples [`one_level_stretch`] takes at once (their weights on
/// the stack).
const STRETCH: usize = 256;

/// The whole chunks of 8 samples from the start of `uv` (at most
/// [`STRETCH`]) whose LODs all read one level with the linear filter, and
/// the next level by a weight each: filtered by the hardware loop, which
/// blends with a weight a lane. A row of a perspective view keeps its level
/// for many pixels while its LOD changes at every one, so runs of one LOD
/// are rare there but these stretches are not. How many it took (0 where
/// the hardware loop does not apply).
#[inline]
fn one_level_stretch<T: Texel, L: Layout>(
    s: &Sampler,
    t: &Texture<'_, T, L>,
    uv: &[[f32; 2]],
    lods: &[f32],
    choice: &impl Fn(f32) -> LevelChoice,
    out: &mut [[f32; 4]],
) -> usize {
    let n = uv.len().min(lods.len()).min(out.len()).min(STRETCH) / 8 * 8;
    if n == 0 || !hardware_applies::<T>(s) {
        return 0;
    }
    let first = choice(lods[0]);
    if first.filter != Filter::Linear {
        return 0;
    }
    let mut weights = [0.0f32; STRETCH];
    let mut same = 0;
    for (weight, &lod) in weights.iter_mut().zip(&lods[..n]) {
        let c = choice(lod);
        if c.level != first.level || c.filter != first.filter {
            break;
        }
        *weight = c.next_weight;
        same += 1;
    }
    // Under one chunk: nothing for the hardware loop, so no plan either
    // (a miss comes back every 16 samples on mixed stretches).
    let n = same / 8 * 8;
    let Some(weights) = weights.get(..n).filter(|w| !w.is_empty()) else {
        return 0;
    };
    // A level pair when any sample blends (its weight above 0 means the
    // next level exists).
    let blends = weights.iter().any(|&w| w != 0.0);
    let pair = LevelChoice { next_weight: if blends { 1.0 } else { 0.0 }, ..first };
    let plan = LanePlan::uniform(s, t, &pair);
    let (uv, out) = (&uv[..n], &mut out[..n]);
    hardware(Blend::F32, s, t, &plan, Some(Weights::PerSample(weights)), uv, out)
}

/// Samples with a LOD each: runs of one LOD (a constant-LOD draw, a row of
/// equal depth, a magnified stretch) take `filter`'s uniform loop; mixed
/// stretches go four at a time, keeping the last plan (neighbouring chunks
/// often share their LODs). `uv`, `lods` and `out` have one length.
fn lod_runs<T: Texel, L: Layout>(
    s: &Sampler,
    t: &Texture<'_, T, L>,
    uv: &[[f32; 2]],
    lods: &[f32],
    kind: Lambdas,
    out: &mut [[f32; 4]],
    filter: &mut impl RunFilter,
) {
    let count = t.level_count();
    let choice = |lod: f32| {
        let lambda = if kind == Lambdas::Clamped { lod } else { s.clamp_lambda(lod) };
        LevelChoice::new(s, lambda, count)
    };
    let mut cache = LanePlanCache::default();
    let mut start = 0;
    // Where to try `filter.stretch` again after it took nothing.
    let mut retry = 0;
    while start < out.len() {
        let first = lods.get(start).map_or(0, |l| l.to_bits());
        let run = lods.get(start..).unwrap_or(&[]).iter().take_while(|l| l.to_bits() == first).count();
        if run >= UNIFORM_RUN {
            let r = start..start + run;
            let run_uv = uv.get(r.clone()).unwrap_or(&[]);
            if let Some(results) = out.get_mut(r) {
                filter.run(run_uv, &choice(f32::from_bits(first)), results);
            }
            start += run;
            continue;
        }
        if start >= retry {
            let taken = filter.stretch(
                uv.get(start..).unwrap_or(&[]),
                lods.get(start..).unwrap_or(&[]),
                &choice,
                out.get_mut(start..).unwrap_or(&mut []),
            );
            if taken > 0 {
                start += taken;
                continue;
            }
            retry = start + 16;
        }
        let end = (start + 4).min(out.len());
        let (us, vs) = pairs4(uv, start);
        let four = lanes_of(lods, start, 0.0);
        // One LOD for the four (a quad's pixels): one choice.
        let shared = four[1..].iter().all(|l| l.to_bits() == four[0].to_bits());
        let choices = if shared { [choice(four[0]); 4] } else { four.each(choice) };
        store4(&mut out[start..end], filter.chunk(cache.plan(s, t, &choices), us, vs));
        start = end;
    }
}

/// Which arithmetic a uniform batch blends its taps with: the `f32`
/// kernels' (`taps::bilinear4`) or GPU precision's integers (`gpu8`,
/// spec section 7a); `hw_gather` runs either, on the same index math and
/// fetch.
#[derive(Clone, Copy, PartialEq, Eq, Debug)]
pub(crate) enum Blend {
    F32,
    Gpu8,
}

/// The weights towards the second level of a batch on one level pair: one
/// for the batch, or one a sample (lanes whose weight is 0 read the first
/// level alone, exactly: `w (b - a) + a` is `a` there).
// Read by `hw_gather` alone: dead in builds without it.
#[cfg_attr(not(all(target_arch = "x86_64", any(feature = "std", target_feature = "avx2"))), allow(dead_code))]
#[derive(Clone, Copy, Debug)]
pub(crate) enum Weights<'w> {
    Uniform(f32),
    PerSample(&'w [f32]),
}

/// Whether the hardware loop (`hw_gather`) can take `s`'s batches on `T`
/// at all (the format, the wrap modes, the CPU), before any per-sample work.
#[inline]
fn hardware_applies<T: Texel>(s: &Sampler) -> bool {
    #[cfg(all(target_arch = "x86_64", any(feature = "std", target_feature = "avx2")))]
    return hw_gather::applies::<T>(s);
    #[cfg(not(all(target_arch = "x86_64", any(feature = "std", target_feature = "avx2"))))]
    {
        let _ = (s, core::marker::PhantomData::<T>);
        false
    }
}

/// The hardware loop on `plan`'s levels (its second level blended by
/// `weights`, or by the plan's one weight when `None`); how many of the
/// samples it filtered, from the start (0 where it does not apply).
#[inline]
fn hardware<T: Texel, L: Layout>(
    blend: Blend,
    s: &Sampler,
    t: &Texture<'_, T, L>,
    plan: &LanePlan,
    weights: Option<Weights<'_>>,
    uv: &[[f32; 2]],
    out: &mut [[f32; 4]],
) -> usize {
    #[cfg(all(target_arch = "x86_64", any(feature = "std", target_feature = "avx2")))]
    if plan.border.is_none() && !plan.all_nearest {
        let second = plan
            .second
            .as_ref()
            .map(|(levels, uniform)| (levels, weights.unwrap_or(Weights::Uniform(uniform.to_array()[0]))));
        return hw_gather::uniform_bilinear::<T, L>(blend, s, t.texels(), &plan.first, second, uv, out);
    }
    let _ = (blend, s, t, plan, weights, uv, out);
    0
}

/// The uniform batch's samples that the hardware loop takes, filtered;
/// returns the rest of `uv` and `out` for the safe path.
#[inline]
fn hardware_prefix<'u, 'o, T: Texel, L: Layout>(
    blend: Blend,
    s: &Sampler,
    t: &Texture<'_, T, L>,
    plan: &LanePlan,
    uv: &'u [[f32; 2]],
    out: &'o mut [[f32; 4]],
) -> (&'u [[f32; 2]], &'o mut [[f32; 4]]) {
    let done = hardware(blend, s, t, plan, None, uv, out);
    (uv.get(done..).unwrap_or(&[]), out.get_mut(done..).unwrap_or(&mut []))
}

/// Samples from a run this long with one LOD take the uniform loop.
const UNIFORM_RUN: usize = 16;

/// The batch for one level choice shared by every sample: the dispatch
/// (border, filter) hoisted out of the loop.
fn uniform_choice_batch<T: Texel, L: Layout>(
    s: &Sampler,
    t: &Texture<'_, T, L>,
    uv: &[[f32; 2]],
    choice: &LevelChoice,
    out: &mut [[f32; 4]],
    bounds: Bounds,
) {
    let plan = LanePlan::uniform(s, t, choice);
    let (uv, out) = hardware_prefix(Blend::F32, s, t, &plan, uv, out);
    let batch = match (plan.border.is_some(), plan.all_nearest) {
        (false, false) => uniform_batch::<T, L, false, false>,
        (false, true) => uniform_batch::<T, L, false, true>,
        (true, false) => uniform_batch::<T, L, true, false>,
        (true, true) => uniform_batch::<T, L, true, true>,
    };
    batch(s, t, &plan, uv, out, bounds);
}

/// The batch loop when every sample shares one level choice (a uniform
/// LOD): border reads and the filter fixed at compile time, each level read
/// through its own slice, and the per-lane nearest masks gone (all lanes
/// filter alike).
fn uniform_batch<T: Texel, L: Layout, const BORDER: bool, const NEAREST: bool>(
    s: &Sampler,
    t: &Texture<'_, T, L>,
    plan: &LanePlan,
    uv: &[[f32; 2]],
    out: &mut [[f32; 4]],
    bounds: Bounds,
) {
    let source = |levels: &LevelLanes| OneLevel::new(t.texels(), levels.offset[0]);
    let first = source(&plan.first);
    if NEAREST && plan.second.is_none() {
        // Point sampling blends nothing: texels go straight out, no
        // channel-major detour.
        for (chunk, results) in out.chunks_mut(4).enumerate() {
            let (us, vs) = pairs4(uv, chunk * 4);
            let samples = nearest4_by_sample::<T, L, BORDER>(s, &first, &plan.first, us, vs, plan.border);
            for (slot, raw) in results.iter_mut().zip(samples) {
                *slot = finish::<T>(raw, bounds);
            }
        }
        return;
    }
    let level = |source: &OneLevel<'_, T>, levels: &LevelLanes, us: f32x4, vs: f32x4| {
        one_level4::<T, L, BORDER, NEAREST>(s, source, levels, us, vs, plan.border)
    };
    let second = plan.second.map(|(levels, weights)| (source(&levels), levels, weights));
    by_chunks::<T>(out, bounds, |start| {
        let (us, vs) = pairs4(uv, start);
        let near = level(&first, &plan.first, us, vs);
        match &second {
            None => near,
            Some((source, levels, weights)) => blend_levels(near, level(source, levels, us, vs), *weights),
        }
    });
}

/// Nearest or bilinear, fixed at compile time, on one level for every lane.
#[inline(always)]
fn one_level4<T: Texel, L: Layout, const BORDER: bool, const NEAREST: bool>(
    s: &Sampler,
    source: &OneLevel<'_, T>,
    levels: &LevelLanes,
    u: f32x4,
    v: f32x4,
    border: Option<f32x4>,
) -> Raw4 {
    if NEAREST {
        nearest4::<T, L, BORDER>(s, source, levels, u, v, border)
    } else {
        bilinear4::<T, L, BORDER>(s, source, levels, u, v, f32x4::ZERO, border)
    }
}

/// `first` blended towards `second` by `weights`, per channel.
#[inline(always)]
fn blend_levels(first: Raw4, second: Raw4, weights: f32x4) -> Raw4 {
    let mut out = first;
    for c in 0..4 {
        out[c] = weights.mul_add(second[c] - first[c], first[c]);
    }
    out
}

/// Four samples into `results` (at most four long): whole chunks by value,
/// without the `memmove` call a variable-length copy costs.
#[inline(always)]
fn store4(results: &mut [[f32; 4]], samples: [[f32; 4]; 4]) {
    match results {
        [a, b, c, d] => [*a, *b, *c, *d] = samples,
        rest => rest.copy_from_slice(samples.get(..rest.len()).unwrap_or(&[])),
    }
}

/// Fill `out` four samples at a time from `chunk(start)` (raw, channel-major).
/// One call site for `chunk`, so it inlines into the loop.
#[inline(always)]
fn by_chunks<T: Texel>(out: &mut [[f32; 4]], bounds: Bounds, mut chunk: impl FnMut(usize) -> Raw4) {
    for (index, results) in out.chunks_mut(4).enumerate() {
        store4(results, bytemuck::cast(finish4::<T>(chunk(index * 4), bounds)));
    }
}

/// Four EWA samples with derivatives, each through the scalar reference
/// (EWA has no kernel yet; Vulkan-style footprints go through
/// [`gradient_blocks`]), back in raw units for the batch's finish.
fn ewa4<T: Texel, L: Layout>(
    s: &Sampler,
    t: &Texture<'_, T, L>,
    u: f32x4,
    v: f32x4,
    ddx: [[f32; 2]; 4],
    ddy: [[f32; 2]; 4],
) -> Raw4 {
    let (ua, va) = (u.to_array(), v.to_array());
    // Back to raw units: `finish4` divides again (and clamps 8-bit formats).
    let mut raw = [f32x4::ZERO; 4];
    for k in 0..4 {
        set_lane(&mut raw, k, f32x4::from(ewa1(s, t, ua[k], va[k], ddx[k], ddy[k])) * f32x4::from(T::RAW_DIVISOR));
    }
    raw
}

/// The level choices of the samples whose taps [`tap_stream4`] packs.
#[derive(Clone, Copy)]
enum TapLevels<'a> {
    /// A choice per sample: each call's lane plan from its lanes' samples.
    PerSample(&'a [LevelChoice; 4]),
    /// One choice for all (a quad): one lane plan for every call.
    Shared(&'a LanePlan),
}

/// Four samples' taps (spec section 7; an isotropic sample is its one tap)
/// packed four to a filter call, lanes from whichever samples come next, so
/// three samples of three taps take three calls, not one per sample plus an
/// isotropic pass. Each sample's taps are summed in order, then averaged.
fn tap_stream4<T: Texel, L: Layout>(
    s: &Sampler,
    t: &Texture<'_, T, L>,
    u: [f32; 4],
    v: [f32; 4],
    plans: &[AnisotropicPlan; 4],
    levels: TapLevels<'_>,
) -> Raw4 {
    let mut sums = [[0.0f32; 4]; 4];
    // The taps waiting for a call: (sample, u, v); unused lanes repeat the last.
    let mut lanes = [(0usize, 0.0f32, 0.0f32); 4];
    let mut filled = 0;
    let flush = |lanes: &[(usize, f32, f32); 4], filled: usize, sums: &mut [[f32; 4]; 4]| {
        let (us, vs) = (f32x4::from(lanes.each(|l| l.1)), f32x4::from(lanes.each(|l| l.2)));
        let raw = match levels {
            TapLevels::PerSample(choices) => {
                filter4(s, t, &LanePlan::new(s, t, &lanes.each(|(k, _, _)| choices[k & 3])), us, vs)
            }
            TapLevels::Shared(plan) => filter4(s, t, plan, us, vs),
        };
        let raw = raw.each(|c| c.to_array());
        for (lane, &(k, _, _)) in lanes.iter().enumerate().take(filled) {
            for c in 0..4 {
                sums[k & 3][c] += raw[c][lane];
            }
        }
    };
    for (k, plan) in plans.iter().enumerate() {
        let taps = plan.taps.max(1);
        for i in 0..taps {
            // Tap positions exactly as the reference computes them; a single
            // tap sits at the sample itself.
            let position = |p: f32, axis: f32| if taps == 1 { p } else { p + tap_fraction(i, taps) * axis };
            lanes[filled & 3] = (k, position(u[k & 3], plan.major[0]), position(v[k & 3], plan.major[1]));
            filled += 1;
            if filled == 4 {
                flush(&lanes, 4, &mut sums);
                filled = 0;
            }
        }
    }
    if filled > 0 {
        for lane in filled..4 {
            lanes[lane & 3] = lanes[(filled - 1) & 3];
        }
        flush(&lanes, filled, &mut sums);
    }
    let mut raw = [f32x4::ZERO; 4];
    for k in 0..4 {
        let inv = 1.0 / plans[k & 3].taps.max(1) as f32;
        set_lane(&mut raw, k, f32x4::from(sums[k & 3]) * f32x4::splat(inv));
    }
    raw
}

/// The coarse derivatives of a 2x2 quad (top-left, top-right, bottom-left,
/// bottom-right), as GPUs take them (spec section 5): `ddx` = top-right minus
/// top-left, `ddy` = bottom-left minus top-left, shared by the four pixels.
#[inline(always)]
pub(crate) fn quad_derivatives(uv: &[[f32; 2]; 4]) -> ([f32; 2], [f32; 2]) {
    ([uv[1][0] - uv[0][0], uv[1][1] - uv[0][1]], [uv[2][0] - uv[0][0], uv[2][1] - uv[0][1]])
}

/// `Sampler::quad`: one plan for the quad's coarse derivatives.
pub(crate) fn sample_quad<T: Texel, L: Layout>(s: &Sampler, t: &Texture<'_, T, L>, uv: [[f32; 2]; 4]) -> [[f32; 4]; 4] {
    let (ddx, ddy) = quad_derivatives(&uv);
    if gpu8::applies_to_derivatives::<T>(s) {
        return gpu8_lanes::sample_quad(s, t, &uv, ddx, ddy);
    }
    let plan = if s.anisotropy() == Anisotropy::Ewa { None } else { Some(plan_for(s, t, ddx, ddy)) };
    quad_with_plan(s, t, &uv, ddx, ddy, plan.as_ref(), None)
}

/// `Sampler::quad_batch`: the plans of four quads at once (one per
/// quad, lane-wise), then each quad at its plan. `out` is as long as `quads`.
pub(crate) fn sample_quad_batch<T: Texel, L: Layout>(
    s: &Sampler,
    t: &Texture<'_, T, L>,
    quads: &[[[f32; 2]; 4]],
    out: &mut [[[f32; 4]; 4]],
) {
    let (w, h, count) = (t.width(), t.height(), t.level_count());
    let ewa = s.anisotropy() == Anisotropy::Ewa;
    let isotropic = s.max_anisotropy() <= 1.0;
    if gpu8::applies_to_derivatives::<T>(s) {
        for (result, quad) in out.iter_mut().zip(quads) {
            *result = sample_quad(s, t, *quad);
        }
        return;
    }
    if isotropic && !ewa {
        // Trilinear quads: one LOD per quad (four quads a lane step),
        // repeated for its pixels, and the pixels (four per quad, in quad
        // order) through the explicit-LOD loop, runs of one choice included.
        const QUADS: usize = 16;
        let last = count.saturating_sub(1) as f32;
        let bounds = Bounds::of::<T>(s);
        for (block, results) in quads.chunks(QUADS).zip(out.chunks_mut(QUADS)) {
            let mut lambdas = [0.0f32; 4 * QUADS];
            for (group, slots) in block.chunks(4).zip(lambdas.chunks_mut(16)) {
                let derivatives = build4(|k| quad_derivatives(group.get(k).or(group.last()).unwrap_or(&[[0.0; 2]; 4])));
                let (ddx, ddy) = (derivatives4(derivatives.each(|d| d.0)), derivatives4(derivatives.each(|d| d.1)));
                let four = canonical_lambdas(s, isotropic_lambdas(s, ddx, ddy, w, h), last).to_array();
                for (pixels, lambda) in slots.chunks_mut(4).zip(four) {
                    pixels.fill(lambda);
                }
            }
            let pixels = 4 * block.len();
            let flat_out: &mut [[f32; 4]] = bytemuck::cast_slice_mut(results);
            let mut filter = F32Runs { s, t, bounds };
            lod_runs(s, t, bytemuck::cast_slice(block), &lambdas[..pixels], Lambdas::Clamped, flat_out, &mut filter);
        }
        return;
    }
    let mut cache = LanePlanCache::default();
    for (group, results) in quads.chunks(4).zip(out.chunks_mut(4)) {
        let derivatives = build4(|k| quad_derivatives(group.get(k).or(group.last()).unwrap_or(&[[0.0; 2]; 4])));
        let (ddx, ddy) = (derivatives.each(|d| d.0), derivatives.each(|d| d.1));
        let plans = (!ewa).then(|| anisotropic_plans(s, ddx, ddy, w, h, count));
        for (k, (quad, result)) in group.iter().zip(results.iter_mut()).enumerate() {
            let k = k & 3;
            *result = quad_with_plan(s, t, quad, ddx[k], ddy[k], plans.as_ref().map(|p| &p[k]), Some(&mut cache));
        }
    }
}

/// A quad's four pixels at one plan (`None`: EWA, which plans per pixel
/// with the quad's derivatives), the lane plan from `cache` if given.
#[inline]
fn quad_with_plan<T: Texel, L: Layout>(
    s: &Sampler,
    t: &Texture<'_, T, L>,
    uv: &[[f32; 2]; 4],
    ddx: [f32; 2],
    ddy: [f32; 2],
    plan: Option<&AnisotropicPlan>,
    cache: Option<&mut LanePlanCache>,
) -> [[f32; 4]; 4] {
    let Some(plan) = plan else {
        return uv.each(|p| ewa1(s, t, p[0], p[1], ddx, ddy));
    };
    let choice = LevelChoice::new(s, plan.lambda, t.level_count());
    let fresh;
    let lanes = match cache {
        Some(cache) => cache.plan(s, t, &[choice; 4]),
        None if plan.taps <= 1 => {
            // One quad alone: the uniform loop's fixed filter and level
            // source, for four pixels.
            let mut out = [[0.0f32; 4]; 4];
            uniform_choice_batch(s, t, uv, &choice, &mut out, Bounds::of::<T>(s));
            return out;
        }
        None => {
            fresh = LanePlan::uniform(s, t, &choice);
            &fresh
        }
    };
    let (ua, va) = (uv.each(|p| p[0]), uv.each(|p| p[1]));
    let raw = if plan.taps <= 1 {
        filter4(s, t, lanes, f32x4::from(ua), f32x4::from(va))
    } else {
        tap_stream4(s, t, ua, va, &[*plan; 4], TapLevels::Shared(lanes))
    };
    finish4::<T>(raw, Bounds::of::<T>(s)).each(|sample| sample.to_array())
}

//! GPU precision (spec section 7a) four samples at a time: the lane-wise
//! index math of the `f32` kernels (`taps`: the same coordinates, wraps and
//! layout offsets, bit for bit), then `gpu8`'s integer rule per
//! sample, RGBA in one register. Bilinear and trilinear stretches on 8-bit
//! RGBA go to `hw_gather` first where the CPU has AVX2 (`hardware_prefix`).
//! The tests hold every batch to `gpu8`'s one-sample path bit for bit.

use super::gpu8;
use super::lanes::LevelLanes;
use super::plan::anisotropic_plans;
use super::taps::{Source, footprint4, nearest_tap4, with_source};
use super::{Blend, Lambdas, LanePlan, Lods, RunFilter, hardware_prefix, lanes_of, lod_runs, pairs4, store4};
use crate::arrays::{Each, build4};
use crate::format::texel::Texel;
use crate::sampler::Sampler;
use crate::sampler::lod::{AnisotropicPlan, LevelChoice, tap_fraction};
use crate::storage::layout::Layout;
use crate::storage::texture::Texture;
use wide::{f32x4, u32x4};

/// Four samples on the lanes' levels, codes times 2^16: nearest (all lanes
/// of `plan`) or bilinear, with its nearest lanes reading one texel when
/// `MIXED` (without, the nearest masks fold away).
#[inline(always)]
fn level4<T: Texel, L: Layout, const BORDER: bool, const MIXED: bool>(
    s: &Sampler,
    source: &impl Source<T>,
    levels: &LevelLanes,
    plan: &LanePlan,
    u: f32x4,
    v: f32x4,
    border: u32x4,
) -> [u32x4; 4] {
    let codes = |k: usize, local: u32, outside: i32| {
        if BORDER && outside != 0 { border } else { u32x4::from(source.texel(k, local).gpu8_codes()) }
    };
    // Loops, not `array::map` of closures: those are not always inlined.
    let mut values = [u32x4::ZERO; 4];
    if plan.all_nearest {
        let (local, outside) = nearest_tap4::<L>(s, levels, u, v);
        for (k, value) in values.iter_mut().enumerate() {
            *value = codes(k, local[k & 3], outside[k & 3]) << 16;
        }
        return values;
    }
    let nearest = if MIXED { plan.nearest_lanes } else { f32x4::ZERO };
    let footprint = footprint4::<L>(s, levels, u, v, nearest);
    let (a, b) = (gpu8::weights8(footprint.a), gpu8::weights8(footprint.b));
    let [(l00, o00), (l10, o10), (l01, o01), (l11, o11)] =
        [footprint.tap(0, 0), footprint.tap(1, 0), footprint.tap(0, 1), footprint.tap(1, 1)];
    for (k, value) in values.iter_mut().enumerate() {
        let k = k & 3;
        let taps =
            [codes(k, l00[k], o00[k]), codes(k, l10[k], o10[k]), codes(k, l01[k], o01[k]), codes(k, l11[k], o11[k])];
        *value = gpu8::bilinear(taps, a[k], b[k]);
    }
    values
}

/// Four samples following a lane plan, codes times 2^16: the first level of
/// each, blended with the next by its 16-bit weight.
#[inline]
fn filter4<T: Texel, L: Layout>(
    s: &Sampler,
    t: &Texture<'_, T, L>,
    plan: &LanePlan,
    u: f32x4,
    v: f32x4,
    border: u32x4,
) -> [u32x4; 4] {
    let mixed = plan.nearest_lanes.any();
    let level = |levels: &LevelLanes| {
        with_source!(t, levels, plan.border, |source, BORDER| if mixed {
            level4::<T, L, BORDER, true>(s, &source, levels, plan, u, v, border)
        } else {
            level4::<T, L, BORDER, false>(s, &source, levels, plan, u, v, border)
        })
    };
    let first = level(&plan.first);
    let Some((next, weights)) = &plan.second else {
        return first;
    };
    // A lane whose weight rounds to 0 keeps its first level (its "next" is
    // that level again when it reads one, see `LanePlan::new`).
    let (second, weights) = (level(next), weights.to_array());
    let mut values = first;
    for (k, value) in values.iter_mut().enumerate() {
        *value = gpu8::blend_levels(*value, second[k & 3], gpu8::lod_weight(weights[k & 3]));
    }
    values
}

/// One sample's `N` taps at its plan (spec section 7), four to a call
/// (lanes = taps), summed as integers.
fn anisotropic_sum<T: Texel, L: Layout>(
    s: &Sampler,
    t: &Texture<'_, T, L>,
    u: f32,
    v: f32,
    plan: &AnisotropicPlan,
    lanes: &LanePlan,
    border: u32x4,
) -> u32x4 {
    let taps = plan.taps;
    let mut sum = u32x4::ZERO;
    let mut first_tap = 0;
    while first_tap < taps {
        // Tap positions exactly as `gpu8::sample_grad` computes them; lanes
        // past the last tap repeat it and are left out of the sum.
        let position = |lane: u32, start: f32, axis: f32| {
            let f = tap_fraction((first_tap + lane).min(taps - 1), taps);
            start + f * axis
        };
        let us = f32x4::from(build4(|lane| position(lane as u32, u, plan.major[0])));
        let vs = f32x4::from(build4(|lane| position(lane as u32, v, plan.major[1])));
        let values = filter4(s, t, lanes, us, vs, border);
        for value in values.iter().take((taps - first_tap) as usize) {
            sum += *value;
        }
        first_tap += 4;
    }
    sum
}

/// Four samples with derivatives: their plans at once (bit for bit the
/// scalar plans); one call when every sample is one tap, else each
/// sample's taps at its own level choice. Results in `f32`.
fn grad4<T: Texel, L: Layout>(
    s: &Sampler,
    t: &Texture<'_, T, L>,
    (u, v): (f32x4, f32x4),
    ddx: [[f32; 2]; 4],
    ddy: [[f32; 2]; 4],
    border: u32x4,
) -> [[f32; 4]; 4] {
    let count = t.level_count();
    let plans = anisotropic_plans(s, ddx, ddy, t.width(), t.height(), count);
    let choices = plans.each(|p| LevelChoice::new(s, p.lambda, count));
    if plans.iter().all(|p| p.taps <= 1) {
        let values = filter4(s, t, &LanePlan::new(s, t, &choices), u, v, border);
        return finish::<T>(values);
    }
    let (us, vs) = (u.to_array(), v.to_array());
    build4(|k| {
        let k = k & 3;
        let lanes = LanePlan::uniform(s, t, &choices[k]);
        let taps = plans[k].taps.max(1);
        if taps == 1 {
            let values = filter4(s, t, &lanes, f32x4::splat(us[k]), f32x4::splat(vs[k]), border);
            return gpu8::finish::<T>(values[0], 1);
        }
        gpu8::finish::<T>(anisotropic_sum(s, t, us[k], vs[k], &plans[k], &lanes, border), taps)
    })
}

/// Fill `out` four samples at a time from `chunk(start)`.
#[inline(always)]
fn by_chunks(out: &mut [[f32; 4]], mut chunk: impl FnMut(usize) -> [[f32; 4]; 4]) {
    for (index, results) in out.chunks_mut(4).enumerate() {
        store4(results, chunk(index * 4));
    }
}

/// GPU precision as a [`RunFilter`] (runs of one LOD, lane plans).
struct Gpu8Runs<'s, 't, 'a, T: Texel, L: Layout> {
    s: &'s Sampler,
    t: &'t Texture<'a, T, L>,
    border: u32x4,
}

impl<T: Texel, L: Layout> RunFilter for Gpu8Runs<'_, '_, '_, T, L> {
    #[inline(always)]
    fn run(&mut self, uv: &[[f32; 2]], choice: &LevelChoice, out: &mut [[f32; 4]]) {
        let plan = LanePlan::uniform(self.s, self.t, choice);
        let (uv, out) = hardware_prefix(Blend::Gpu8, self.s, self.t, &plan, uv, out);
        by_chunks(out, |start| {
            let (u, v) = pairs4(uv, start);
            finish::<T>(filter4(self.s, self.t, &plan, u, v, self.border))
        });
    }
    #[inline(always)]
    fn chunk(&mut self, plan: &LanePlan, u: f32x4, v: f32x4) -> [[f32; 4]; 4] {
        finish::<T>(filter4(self.s, self.t, plan, u, v, self.border))
    }
}

/// Four samples' values (codes times 2^16, one tap each) in `f32`.
#[inline(always)]
fn finish<T: Texel>(values: [u32x4; 4]) -> [[f32; 4]; 4] {
    let mut samples = [[0.0; 4]; 4];
    for (sample, value) in samples.iter_mut().zip(values) {
        *sample = gpu8::finish::<T>(value, 1);
    }
    samples
}

/// The batch entry points at GPU precision (the caller checked that the
/// mode applies and the lengths): the lane plan of a uniform LOD built
/// once, of per-sample LODs kept while the chunks read the same levels.
pub(crate) fn sample_batch<T: Texel, L: Layout>(
    s: &Sampler,
    t: &Texture<'_, T, L>,
    uv: &[[f32; 2]],
    lods: Lods<'_>,
    out: &mut [[f32; 4]],
) {
    let count = t.level_count();
    let border = gpu8::border_codes::<T>(s);
    let mut runs = Gpu8Runs { s, t, border };
    match lods {
        Lods::Uniform(lod) => runs.run(uv, &LevelChoice::new(s, s.clamp_lambda(lod), count), out),
        Lods::PerSample(lods) => lod_runs(s, t, uv, lods, Lambdas::Unclamped, out, &mut runs),
        Lods::Gradients(ddx, ddy) => by_chunks(out, |start| {
            grad4(s, t, pairs4(uv, start), lanes_of(ddx, start, [0.0; 2]), lanes_of(ddy, start, [0.0; 2]), border)
        }),
    }
}

/// A quad's four pixels at GPU precision, with the quad's coarse
/// derivatives `ddx`, `ddy` for each.
pub(crate) fn sample_quad<T: Texel, L: Layout>(
    s: &Sampler,
    t: &Texture<'_, T, L>,
    uv: &[[f32; 2]; 4],
    ddx: [f32; 2],
    ddy: [f32; 2],
) -> [[f32; 4]; 4] {
    grad4(s, t, pairs4(uv, 0), [ddx; 4], [ddy; 4], gpu8::border_codes::<T>(s))
}

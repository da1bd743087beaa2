//! The batch forms of the reads that do not filter (the reference's
//! `fetch` and `gather`) and of depth comparison (spec section 13): the
//! layout offsets four at a time with the filters' lane-wise index math,
//! one scalar load and decode a texel. Fetch and gather equal the reference
//! bit for bit; compared samples are blended as the kernels blend (1e-5).

use super::LanePlan;
use super::lanes::{LevelLanes, deinterleave};
use super::taps::{OneLevel, Source, border_of, footprint4, nearest_tap4, texel_offsets4};
use super::{lanes_of, pairs4, store4};
use crate::arrays::Each;
use crate::format::texel::Texel;
use crate::reference::compare_reference;
use crate::sampler::lod::LevelChoice;
use crate::sampler::{CompareOp, Sampler};
use crate::storage::layout::Layout;
use crate::storage::texture::Texture;
use bytemuck::cast;
use wide::{f32x4, i32x4};

/// `Sampler::fetch_batch`: `out[k]` from `xy[k]` (lengths checked by the caller).
pub(crate) fn fetch_batch<T: Texel, L: Layout>(
    s: &Sampler,
    t: &Texture<'_, T, L>,
    xy: &[[i32; 2]],
    level: u32,
    out: &mut [[f32; 4]],
) {
    let Some(info) = usize::try_from(level).ok().and_then(|k| t.geometry().level(k)) else {
        out.fill([0.0; 4]);
        return;
    };
    let levels = LevelLanes::splat(t.geometry(), level as usize);
    let source = OneLevel::new(t.texels(), info.offset);
    let [dx, dy] = s.offset();
    // Level sizes are at most 2^16: exact as i32.
    let (width, height) = (i32x4::splat(info.width as i32), i32x4::splat(info.height as i32));
    for (chunk, results) in out.chunks_mut(4).enumerate() {
        // Two loads of [x0 y0 x1 y1], [x2 y2 x3 y3], then four interleaves (as `pairs4`).
        let [first, second]: [i32x4; 2] = cast(lanes_of(xy, chunk * 4, [0, 0]));
        let (x, y) = deinterleave_ints(first, second);
        // A wrapping add: a coordinate near i32::MAX wraps negative, outside
        // like the reference's saturated one.
        let (x, y) = (x + i32x4::splat(dx), y + i32x4::splat(dy));
        let inside = !x.simd_lt(i32x4::ZERO) & x.simd_lt(width) & !y.simd_lt(i32x4::ZERO) & y.simd_lt(height);
        // Lanes outside read texel (0, 0) and are replaced by zero.
        let local = texel_offsets4::<L>(&levels, inside & x, inside & y);
        let inside = inside.to_array();
        for (k, slot) in results.iter_mut().enumerate() {
            *slot = if inside[k & 3] != 0 { linear(source.texel(k, local[k & 3])) } else { [0.0; 4] };
        }
    }
}

/// [`deinterleave`] of integer pairs (bit patterns moved, not converted).
#[inline(always)]
fn deinterleave_ints(first: i32x4, second: i32x4) -> (i32x4, i32x4) {
    let (x, y) = deinterleave(cast(first), cast(second));
    (cast(x), cast(y))
}

/// Raw lanes divided by `divisor` (`T::RAW_DIVISOR`, or one channel of it
/// splatted): exactly what `to_linear` computes. A divisor of all 1s (a
/// constant) leaves the raw value untouched, NaN payloads included.
#[inline(always)]
fn exact(raw: f32x4, divisor: [f32; 4]) -> f32x4 {
    if divisor == [1.0; 4] { raw } else { raw / f32x4::from(divisor) }
}

/// One texel decoded exactly as `to_linear` decodes it.
#[inline(always)]
fn linear<T: Texel>(texel: T) -> [f32; 4] {
    exact(f32x4::from(texel.to_raw()), T::RAW_DIVISOR).to_array()
}

/// Channel `c` of four texels, decoded exactly as `to_linear` decodes it.
#[inline(always)]
fn decoded_channel<T: Texel>(texels: [T; 4], c: usize) -> f32x4 {
    exact(f32x4::from(T::to_raw_lanes(texels)[c & 3]), [T::RAW_DIVISOR[c & 3]; 4])
}

/// What a gather batch returns: one component of the texels, or their
/// depth comparisons with a reference per sample.
#[derive(Clone, Copy)]
pub enum Gathered<'a> {
    /// Component `c` (0 red ... 3 alpha; larger reads alpha).
    Component(usize),
    /// Comparisons with a reference per sample.
    Compared(&'a [f32]),
}

/// `Sampler::gather_batch` and `gather_compare_batch`: `out[k]` from
/// `uv[k]` (lengths checked by the caller). The choice is made once, into
/// one monomorphised loop each.
pub(crate) fn gather_batch<T: Texel, L: Layout>(
    s: &Sampler,
    t: &Texture<'_, T, L>,
    uv: &[[f32; 2]],
    what: Gathered<'_>,
    out: &mut [[f32; 4]],
) {
    match what {
        // A comparison reads the depth, the first channel.
        Gathered::Compared(references) => gather_loop::<T, L, true>(s, t, uv, 0, references, out),
        Gathered::Component(c) => gather_loop::<T, L, false>(s, t, uv, c.min(3), &[], out),
    }
}

/// The gather loop: component `c` of the footprints' texels, compared with
/// `references` when `COMPARED`.
fn gather_loop<T: Texel, L: Layout, const COMPARED: bool>(
    s: &Sampler,
    t: &Texture<'_, T, L>,
    uv: &[[f32; 2]],
    c: usize,
    references: &[f32],
    out: &mut [[f32; 4]],
) {
    let levels = LevelLanes::splat(t.geometry(), 0);
    let source = OneLevel::new(t.texels(), levels.offset[0]);
    let border = border_of::<T>(s).map(|_| f32x4::splat(s.border()[c & 3]));
    for (chunk, results) in out.chunks_mut(4).enumerate() {
        let (u, v) = pairs4(uv, chunk * 4);
        let footprint = footprint4::<L>(s, &levels, u, v, f32x4::ZERO);
        let reference = if COMPARED {
            f32x4::from(lanes_of(references, chunk * 4, 0.0).each(compare_reference::<T>))
        } else {
            f32x4::ZERO
        };
        // Vulkan's order: (i0, j1), (i1, j1), (i1, j0), (i0, j0); each the
        // component of four samples.
        let taps = [footprint.tap(0, 1), footprint.tap(1, 1), footprint.tap(1, 0), footprint.tap(0, 0)];
        // A loop over the taps (closures over them were not always
        // inlined); the four texels by `array::map`, not `arrays::build4`:
        // here it measured three instructions a sample fewer (callgrind).
        let mut components = [f32x4::ZERO; 4];
        for (lanes, (local, outside)) in components.iter_mut().zip(taps) {
            let [t0, t1, t2, t3] = [0, 1, 2, 3].map(|k| source.texel(k, local[k & 3]));
            let value = decoded_channel::<T>([t0, t1, t2, t3], c);
            let value = match border {
                Some(colour) => cast::<[i32; 4], f32x4>(outside).select(colour, value),
                None => value,
            };
            *lanes = if COMPARED { passes4(s.compare_op(), reference, value) } else { value };
        }
        let samples: [[f32; 4]; 4] = cast(f32x4::transpose(components));
        store4(results, samples);
    }
}

/// `Sampler::compare_batch` at one LOD: each sample's depth comparisons at
/// that LOD's level choice, filtered (nearest, or bilinear: percentage-closer
/// filtering; blended with the next level where the choice does), four
/// samples at a time (lengths checked by the caller).
pub(crate) fn compare_batch<T: Texel, L: Layout>(
    s: &Sampler,
    t: &Texture<'_, T, L>,
    uv: &[[f32; 2]],
    references: &[f32],
    lod: f32,
    out: &mut [f32],
) {
    let choice = LevelChoice::new(s, s.clamp_lambda(lod), t.level_count());
    let plan = LanePlan::uniform(s, t, &choice);
    let compare = Comparison { op: s.compare_op(), border: border_of::<T>(s).map(|_| f32x4::splat(s.border()[0])) };
    // Each level read through its own slice, made once per batch.
    let source = |levels: &LevelLanes| OneLevel::new(t.texels(), levels.offset[0]);
    let first = (plan.first, source(&plan.first));
    let second = plan.second.map(|(levels, weights)| (levels, source(&levels), weights));
    for (chunk, results) in out.chunks_mut(4).enumerate() {
        let start = chunk * 4;
        let (u, v) = pairs4(uv, start);
        let reference = f32x4::from(lanes_of(references, start, 0.0).each(compare_reference::<T>));
        let level = |levels: &LevelLanes, source: &OneLevel<'_, T>| {
            compared_level4::<T, L>(s, source, levels, plan.all_nearest, u, v, reference, &compare)
        };
        let near = level(&first.0, &first.1);
        let value = match &second {
            None => near,
            Some((levels, source, weights)) => weights.mul_add(level(levels, source) - near, near),
        };
        for (slot, value) in results.iter_mut().zip(value.to_array()) {
            *slot = value;
        }
    }
}

/// A batch's comparison: the operator, and the border colour's depth
/// (red) where a wrap mode can read it.
struct Comparison {
    op: CompareOp,
    border: Option<f32x4>,
}

/// Four samples' comparisons on the lanes' level, filtered by nearest or
/// bilinear: each tap 1 where `reference OP depth` holds, else 0.
#[inline(always)]
#[allow(clippy::too_many_arguments)]
fn compared_level4<T: Texel, L: Layout>(
    s: &Sampler,
    source: &OneLevel<'_, T>,
    levels: &LevelLanes,
    nearest: bool,
    u: f32x4,
    v: f32x4,
    reference: f32x4,
    compare: &Comparison,
) -> f32x4 {
    let passes = |(local, outside): ([u32; 4], [i32; 4])| {
        let [t0, t1, t2, t3] = [0, 1, 2, 3].map(|k| source.texel(k, local[k & 3]));
        let depth = decoded_channel::<T>([t0, t1, t2, t3], 0);
        let depth = match compare.border {
            Some(border) => cast::<[i32; 4], f32x4>(outside).select(border, depth),
            None => depth,
        };
        passes4(compare.op, reference, depth)
    };
    if nearest {
        return passes(nearest_tap4::<L>(s, levels, u, v));
    }
    let footprint = footprint4::<L>(s, levels, u, v, f32x4::ZERO);
    let (t00, t10) = (passes(footprint.tap(0, 0)), passes(footprint.tap(1, 0)));
    let (t01, t11) = (passes(footprint.tap(0, 1)), passes(footprint.tap(1, 1)));
    let top = footprint.a.mul_add(t10 - t00, t00);
    let bottom = footprint.a.mul_add(t11 - t01, t01);
    footprint.b.mul_add(bottom - top, top)
}

/// `CompareOp::passes` lane-wise (the same table), as 1.0 or 0.0.
#[inline(always)]
fn passes4(op: CompareOp, reference: f32x4, depth: f32x4) -> f32x4 {
    op.test(reference, depth) & f32x4::ONE
}

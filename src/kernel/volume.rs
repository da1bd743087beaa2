//! 3D textures, four samples at a time (spec section 16): each lane's level
//! choice, then per level the two depth slices around `w` filtered by the
//! 2D lane kernels (one [`bilinear4`] or [`nearest4`] per slice, each lane
//! on its own slice through [`LaneLevels`]) and blended along `w`.

use super::lanes::{Axis4, LevelLanes, Wrapped, floor4, texel_space4, wrap_pair4, wrap4};
use super::store4;
use super::taps::{Bounds, LaneLevels, Raw4, bilinear4, border_of, finish4, nearest4, raw_border};
use crate::layout::Layout;
use crate::lod::LevelChoice;
use crate::sampler::{Filter, Sampler};
use crate::texel::Texel;
use crate::volume::{Volume, VolumeLevel};
use crate::wrap::Wrap;
use bytemuck::cast;
use wide::f32x4;

/// Sample `k` of `uvw` at lambda `lambda(k)` (biased and clamped) into `out[k]`;
/// `out` is as long as `uvw`.
pub(crate) fn sample_volume_batch<T: Texel, L: Layout>(
    sampler: &Sampler,
    volume: &Volume<'_, T, L>,
    uvw: &[[f32; 3]],
    lambda: impl Fn(usize) -> f32,
    out: &mut [[f32; 4]],
) {
    let Some(last) = uvw.len().checked_sub(1) else { return };
    let border_w = (sampler.wrap_w() == Wrap::ClampToBorder).then(|| raw_border::<T>(sampler));
    let bounds = Bounds::with_border::<T>(sampler, border_w.is_some() || border_of::<T>(sampler).is_some());
    let levels = volume.level_count();
    for (chunk, results) in out.chunks_mut(4).enumerate() {
        // The last chunk repeats its last sample in the unused lanes.
        let index = |k: usize| (chunk * 4 + k).min(last);
        let coords: [[f32; 3]; 4] = core::array::from_fn(|k| uvw[index(k)]);
        let [u, v, w] = [0, 1, 2].map(|c| f32x4::from(coords.map(|p| p[c])));
        let choices: [LevelChoice; 4] = core::array::from_fn(|k| LevelChoice::new(sampler, lambda(index(k)), levels));
        let first = levels4(sampler, volume, choices.map(|c| c.level), &choices, [u, v, w], border_w);
        let raw = if choices.iter().any(|c| c.next_weight > 0.0) {
            let second = levels4(sampler, volume, choices.map(|c| c.level + 1), &choices, [u, v, w], border_w);
            let weights = f32x4::from(choices.map(|c| c.next_weight));
            // A lane that blends nothing does not read the next level (its
            // texels could be non-finite: spec section 8, item 11).
            let blends = weights.simd_gt(f32x4::ZERO);
            core::array::from_fn(|c| blends.select(weights.mul_add(second[c] - first[c], first[c]), first[c]))
        } else {
            first
        };
        store4(results, cast(finish4::<T>(raw, bounds)));
    }
}

/// The four lanes filtered on their levels `levels[k]` with each lane's
/// filter: nearest or trilinear within the level.
fn levels4<T: Texel, L: Layout>(
    sampler: &Sampler,
    volume: &Volume<'_, T, L>,
    levels: [usize; 4],
    choices: &[LevelChoice; 4],
    [u, v, w]: [f32x4; 3],
    border_w: Option<f32x4>,
) -> Raw4 {
    let infos: [VolumeLevel; 4] = levels.map(|k| *volume.geometry().level_clamped(k));
    let shared = levels[1..].iter().all(|&k| k == levels[0]);
    let slices = LevelLanes::new([&infos[0].slice, &infos[1].slice, &infos[2].slice, &infos[3].slice], shared);
    let depth = Axis4::new(infos.map(|i| i.depth));
    let lanes = Lanes { sampler, texels: volume.texels(), infos: &infos, slices: &slices, u, v, border_w };
    let nearest = choices.map(|c| c.filter == Filter::Nearest);
    if nearest.iter().all(|&n| n) {
        return lanes.nearest::<L>(wrap4(sampler.wrap_w(), slice_tap(sampler, w, &depth, 0.0).0, &depth));
    }
    let (tap, fraction) = slice_tap(sampler, w, &depth, 0.5);
    let [z0, z1] = wrap_pair4(sampler.wrap_w(), tap, &depth);
    let (front, back) = (lanes.bilinear::<L>(z0), lanes.bilinear::<L>(z1));
    let linear: Raw4 = core::array::from_fn(|c| fraction.mul_add(back[c] - front[c], front[c]));
    if nearest.iter().all(|&n| !n) {
        return linear;
    }
    // Mixed filters (magnified and minified lanes): each lane its own.
    let nearest_raw = lanes.nearest::<L>(wrap4(sampler.wrap_w(), slice_tap(sampler, w, &depth, 0.0).0, &depth));
    let mask: f32x4 = cast(wide::i32x4::from(nearest.map(|n| -i32::from(n))));
    core::array::from_fn(|c| mask.select(nearest_raw[c], linear[c]))
}

/// The first slice tap along `w` (texel space `w D - offset`, floored,
/// moved by the sampler's `w` offset) and the fraction past it.
#[inline(always)]
fn slice_tap(sampler: &Sampler, w: f32x4, depth: &Axis4, offset: f32) -> (super::lanes::Tap4, f32x4) {
    let z = texel_space4(w, depth.size_f, f32x4::splat(offset));
    let tap = floor4(z);
    (tap.shifted(sampler.offset_w()), z - tap.float)
}

/// What every slice read of one level choice shares.
struct Lanes<'s, T> {
    sampler: &'s Sampler,
    texels: &'s [T],
    infos: &'s [VolumeLevel; 4],
    slices: &'s LevelLanes,
    u: f32x4,
    v: f32x4,
    border_w: Option<f32x4>,
}

impl<T: Texel> Lanes<'_, T> {
    /// Each lane's slice `z.index` of its level, as a source of texels.
    #[inline(always)]
    fn slice(&self, z: &Wrapped) -> LaneLevels<'_, T> {
        let index = z.index.to_array();
        // Wrapped slice indices are in range (at most 2048): the casts are exact.
        let offsets =
            core::array::from_fn(|k| self.infos[k].slice.offset + index[k] as usize * self.infos[k].slice_len);
        LaneLevels { texels: self.texels, offsets }
    }

    /// The border colour in the lanes whose slice is outside the volume.
    #[inline(always)]
    fn outside(&self, raw: Raw4, z: &Wrapped) -> Raw4 {
        match self.border_w {
            Some(border) => {
                let outside: f32x4 = cast(z.outside);
                let colour = border.to_array();
                core::array::from_fn(|c| outside.select(f32x4::splat(colour[c]), raw[c]))
            }
            None => raw,
        }
    }

    fn nearest<L: Layout>(&self, z: Wrapped) -> Raw4 {
        let source = self.slice(&z);
        let raw = match border_of::<T>(self.sampler) {
            Some(border) => nearest4::<T, L, true>(self.sampler, &source, self.slices, self.u, self.v, Some(border)),
            None => nearest4::<T, L, false>(self.sampler, &source, self.slices, self.u, self.v, None),
        };
        self.outside(raw, &z)
    }

    fn bilinear<L: Layout>(&self, z: Wrapped) -> Raw4 {
        let source = self.slice(&z);
        let (s, u, v) = (self.sampler, self.u, self.v);
        let raw = match border_of::<T>(s) {
            Some(border) => bilinear4::<T, L, true>(s, &source, self.slices, u, v, f32x4::ZERO, Some(border)),
            None => bilinear4::<T, L, false>(s, &source, self.slices, u, v, f32x4::ZERO, None),
        };
        self.outside(raw, &z)
    }
}

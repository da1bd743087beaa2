//! 3D textures, four samples at a time (spec section 16): each lane's level
//! choice, then per level the two depth slices around `w` read by the 2D
//! lane code (one bilinear footprint, [`footprint4`], blended on both
//! slices by [`blend_footprint4`]; or [`nearest4`] on one), each lane on its
//! own slice through [`LaneLevels`] unless all four share one, and blended
//! along `w`.

use super::lanes::{Axis4, LevelLanes, Wrapped, floor4, texel_space4, wrap_pair4, wrap4};
use super::store4;
use super::taps::{
    Bounds, Footprint4, LaneLevels, OneLevel, Raw4, Source, blend_footprint4, border_of, finish4, footprint4, nearest4,
    raw_border,
};
use crate::arrays::{Each, build4};
use crate::format::texel::Texel;
use crate::sampler::lod::LevelChoice;
use crate::sampler::wrap::Wrap;
use crate::sampler::{Filter, Sampler};
use crate::storage::layout::Layout;
use crate::storage::volume::{Volume, VolumeLevel};
use bytemuck::cast;
use wide::{f32x4, i32x4};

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
    // Which axes can read the border colour, decided once for the batch.
    let borders = Borders {
        uv: border_of::<T>(sampler),
        w: (sampler.wrap_w() == Wrap::ClampToBorder).then(|| raw_border::<T>(sampler)),
    };
    let bounds = Bounds::with_border::<T>(sampler, borders.uv.is_some() || borders.w.is_some());
    let levels = volume.level_count();
    // The lanes' level parameters, kept while the level choice repeats
    // (always, for one LOD): the first levels and the next ones.
    let (mut first_levels, mut next_levels) = (None::<LevelsOf4>, None::<LevelsOf4>);
    let mut last_choice: Option<(u32, LevelChoice)> = None;
    for (chunk, results) in out.chunks_mut(4).enumerate() {
        // The last chunk repeats its last sample in the unused lanes.
        let index = |k: usize| (chunk * 4 + k).min(last);
        let [p0, p1, p2, p3] = [uvw[index(0)], uvw[index(1)], uvw[index(2)], uvw[index(3)]];
        let uvw4 = [
            f32x4::from([p0[0], p1[0], p2[0], p3[0]]),
            f32x4::from([p0[1], p1[1], p2[1], p3[1]]),
            f32x4::from([p0[2], p1[2], p2[2], p3[2]]),
        ];
        // One choice per distinct lambda (a batch at one LOD makes one).
        let choices: [LevelChoice; 4] = build4(|k| {
            let lambda = lambda(index(k));
            match last_choice {
                Some((bits, choice)) if bits == lambda.to_bits() => choice,
                _ => {
                    let choice = LevelChoice::new(sampler, lambda, levels);
                    last_choice = Some((lambda.to_bits(), choice));
                    choice
                }
            }
        });
        let first = LevelsOf4::cached(&mut first_levels, volume, choices.each(|c| c.level));
        let first = first.filter(sampler, volume, &choices, uvw4, borders);
        let raw = if choices.iter().any(|c| c.next_weight > 0.0) {
            let second = LevelsOf4::cached(&mut next_levels, volume, choices.each(|c| c.level + 1));
            let second = second.filter(sampler, volume, &choices, uvw4, borders);
            let weights = f32x4::from(choices.each(|c| c.next_weight));
            // A lane that blends nothing does not read the next level (its
            // texels could be non-finite: spec section 8, item 11).
            let blends = weights.simd_gt(f32x4::ZERO);
            build4(|c| blends.select(weights.mul_add(second[c] - first[c], first[c]), first[c]))
        } else {
            first
        };
        store4(results, cast(finish4::<T>(raw, bounds)));
    }
}

/// The border colour in raw units where the `u`/`v` wraps, or the `w`
/// wrap, can read it.
#[derive(Clone, Copy)]
struct Borders {
    uv: Option<f32x4>,
    w: Option<f32x4>,
}

/// The levels four lanes read: their sizes and slice layouts.
struct LevelsOf4 {
    levels: [usize; 4],
    infos: [VolumeLevel; 4],
    slices: LevelLanes,
    depth: Axis4,
}

impl LevelsOf4 {
    /// The parameters of `levels`, from `cache` when it holds them.
    #[inline(always)]
    fn cached<'c, T: Texel, L: Layout>(
        cache: &'c mut Option<LevelsOf4>,
        volume: &Volume<'_, T, L>,
        levels: [usize; 4],
    ) -> &'c LevelsOf4 {
        if cache.as_ref().is_some_and(|c| c.levels == levels) {
            return cache.get_or_insert_with(|| Self::new(volume, levels));
        }
        cache.insert(Self::new(volume, levels))
    }

    fn new<T: Texel, L: Layout>(volume: &Volume<'_, T, L>, levels: [usize; 4]) -> Self {
        let infos: [VolumeLevel; 4] = levels.each(|k| *volume.geometry().level_clamped(k));
        let shared = levels[1..].iter().all(|&k| k == levels[0]);
        let slices = LevelLanes::new([&infos[0].slice, &infos[1].slice, &infos[2].slice, &infos[3].slice], shared);
        let depth = Axis4::new(infos.each(|i| i.depth));
        LevelsOf4 { levels, infos, slices, depth }
    }

    /// The four lanes filtered on these levels with each lane's filter:
    /// nearest, or trilinear within the level.
    fn filter<T: Texel, L: Layout>(
        &self,
        sampler: &Sampler,
        volume: &Volume<'_, T, L>,
        choices: &[LevelChoice; 4],
        [u, v, w]: [f32x4; 3],
        borders: Borders,
    ) -> Raw4 {
        let depth = &self.depth;
        let lanes = Lanes { sampler, texels: volume.texels(), infos: &self.infos, slices: &self.slices, u, v, borders };
        let nearest = choices.each(|c| c.filter == Filter::Nearest);
        let nearest_taps = || wrap4(sampler.wrap_w(), slice_tap(sampler, w, depth, 0.0).0, depth);
        if nearest.iter().all(|&n| n) {
            return lanes.nearest::<L>(nearest_taps());
        }
        let (tap, fraction) = slice_tap(sampler, w, depth, 0.5);
        let [z0, z1] = wrap_pair4(sampler.wrap_w(), tap, depth);
        let footprint = footprint4::<L>(sampler, &self.slices, u, v, f32x4::ZERO);
        let (front, back) = (lanes.bilinear(&footprint, z0), lanes.bilinear(&footprint, z1));
        let linear: Raw4 = build4(|c| fraction.mul_add(back[c] - front[c], front[c]));
        if nearest.iter().all(|&n| !n) {
            return linear;
        }
        // Mixed filters (magnified and minified lanes): each lane its own.
        let nearest_raw = lanes.nearest::<L>(nearest_taps());
        let mask: f32x4 = cast(wide::i32x4::from(nearest.each(|n| -i32::from(n))));
        build4(|c| mask.select(nearest_raw[c], linear[c]))
    }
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
    borders: Borders,
}

impl<T: Texel> Lanes<'_, T> {
    /// Each lane's slice `z.index` of its level, as a source of texels.
    #[inline(always)]
    fn slice(&self, z: &Wrapped) -> LaneLevels<'_, T> {
        let index = z.index.to_array();
        // Wrapped slice indices are in range (at most 2048): the casts are exact.
        let offsets = build4(|k| self.infos[k].slice.offset + index[k] as usize * self.infos[k].slice_len);
        LaneLevels { texels: self.texels, offsets }
    }

    /// The border colour in the lanes whose slice is outside the volume.
    #[inline(always)]
    fn outside(&self, raw: Raw4, z: &Wrapped) -> Raw4 {
        match self.borders.w {
            Some(border) => {
                let outside: f32x4 = cast(z.outside);
                let colour = border.to_array();
                build4(|c| outside.select(f32x4::splat(colour[c]), raw[c]))
            }
            None => raw,
        }
    }

    fn nearest<L: Layout>(&self, z: Wrapped) -> Raw4 {
        let source = self.slice(&z);
        let raw = match self.borders.uv {
            Some(border) => nearest4::<T, L, true>(self.sampler, &source, self.slices, self.u, self.v, Some(border)),
            None => nearest4::<T, L, false>(self.sampler, &source, self.slices, self.u, self.v, None),
        };
        self.outside(raw, &z)
    }

    /// The slices `z` of the lanes' levels, filtered bilinearly over
    /// `footprint` (computed once for both slices).
    fn bilinear(&self, footprint: &Footprint4, z: Wrapped) -> Raw4 {
        let raw = if self.slices.shared && z.index.simd_eq(i32x4::splat(z.index.to_array()[0])).all() {
            // Every lane on one slice of one level: one base offset, as a
            // 2D level is read (the common case: w varies slowly).
            let first = self.infos[0].slice.offset + z.index.to_array()[0] as usize * self.infos[0].slice_len;
            self.blend(&OneLevel::new(self.texels, first), footprint)
        } else {
            self.blend(&self.slice(&z), footprint)
        };
        self.outside(raw, &z)
    }

    #[inline(always)]
    fn blend(&self, source: &impl Source<T>, footprint: &Footprint4) -> Raw4 {
        match self.borders.uv {
            Some(border) => blend_footprint4::<T, true>(source, footprint, Some(border)),
            None => blend_footprint4::<T, false>(source, footprint, None),
        }
    }
}

//! The texel fetch at hardware speed: bilinear (and trilinear at one level
//! pair) on 8-bit RGBA textures, eight samples at a time with AVX2
//! gathers, for the batch loops whose eight samples read one level pair
//! ([`super::uniform_choice_batch`]: one LOD for the batch, runs of one LOD,
//! quads, one-tap derivative stretches; and stretches of a LOD a sample,
//! where the level weight is a lane). Both precisions: `f32` blends in
//! float lanes, [`super::gpu8`]'s integer rule in 16-bit lanes (the same
//! footprints and fetch). Each pair of wrap modes is its own loop, and
//! power-of-two sizes wrap by a mask instead of a remainder.
//!
//! The only module of the crate with `unsafe`, for the two things safe
//! Rust cannot do: issue a hardware gather (it takes a raw pointer) and call
//! an AVX2 function from code compiled without AVX2 once the CPU is known to
//! have it. It is compiled on x86-64 with the `std` feature (run-time
//! detection) or with AVX2 enabled at compile time (no run-time check,
//! `no_std` included); elsewhere the crate forbids `unsafe` outright.
//!
//! Every lane computes what the four-lane safe kernel (`lanes`, `taps`,
//! `finish4`) computes for the same sample, the same IEEE operations in the
//! same order (multiply-adds fused exactly when the build enables `fma`,
//! as `wide`'s are), so the two paths agree bit for bit; the suite holds
//! them to it through every entry point that reaches this module (the
//! suite's `hw_gather` tests, and this module's unit test, which also runs
//! under Miri). What this path does not cover (other formats, the border
//! colour, nearest filtering, storage past 2^31 texels from the level on)
//! takes the safe path.

#![deny(unsafe_op_in_unsafe_fn)]
#![allow(unsafe_code)]

use super::gpu8;
use super::lanes::LevelLanes;
use super::{Blend, Weights};
use crate::format::texel::{Bgra8, Rgba8, Texel};
use crate::sampler::Sampler;
use crate::sampler::wrap::{COORD_LIMIT, Wrap};
use crate::storage::layout::Layout;
use core::any::TypeId;
use core::arch::x86_64::*;

/// Where the byte of each channel sits in a texel's 32-bit word.
#[derive(Clone, Copy)]
struct Channels {
    red_shift: i32,
    blue_shift: i32,
}

/// The formats this path reads: four unorm bytes a texel, decoded as codes
/// (`Texel::to_raw_lanes` of `Rgba8` and `Bgra8`).
fn channels_of<T: Texel>() -> Option<Channels> {
    let id = TypeId::of::<T>();
    if id == TypeId::of::<Rgba8>() {
        Some(Channels { red_shift: 0, blue_shift: 16 })
    } else if id == TypeId::of::<Bgra8>() {
        Some(Channels { red_shift: 16, blue_shift: 0 })
    } else {
        None
    }
}

/// One level of a batch as the safe path's `LevelLanes` holds it (lane
/// 0's values, not recomputed), and the storage from the level's first
/// texel on: scalars, so that a batch's set-up copies a few words (the
/// AVX2 loop splats them once, [`Level8::splat`]; a rasteriser's spans of
/// 16 samples paid a quarter of their time for set-up while these were
/// vectors built and copied outside it).
#[derive(Clone, Copy)]
struct Level<'a> {
    /// The level's texels on (byte-aligned: a texture may start anywhere).
    words: &'a [[u8; 4]],
    /// `words.len()`, at most `i32::MAX` (gathers take signed indices).
    len: i32,
    columns: Axis,
    rows: Axis,
    pitch: i32,
    /// Log2 of the tile edge; 0 for row-major levels.
    tile_log2: i32,
    /// Whether taps are read with hardware gathers (levels up to
    /// [`GATHER_TEXELS`]) or eight scalar loads (larger ones).
    gathers: bool,
}

/// `lanes::Axis4`'s values (lane 0).
#[derive(Clone, Copy)]
struct Axis {
    size: i32,
    size_f: f32,
    last_f: f32,
    inv_size: f32,
}

/// The largest level (in texels) read with gathers. Measured on Zen 3
/// (BENCHMARKS.md, session 11, `examples/hw_gather_ab.rs` of the benches):
/// gathers are 1.3-1.5x the safe path's loads on levels that stay in the
/// caches, but 0.9x on a 1024x1024 RGBA8 level read at 2 texels a pixel,
/// where eight scalar loads (1.1x) keep more cache misses in flight; on a
/// 512x512 level the two were even, so it takes the scalar loads.
const GATHER_TEXELS: u32 = 1 << 17;

/// A [`Level`] in every lane, as the AVX2 loop reads it.
#[derive(Clone, Copy)]
struct Level8<'a> {
    words: &'a [[u8; 4]],
    /// The words' count, for the bounds mask.
    len: __m256i,
    columns: Axis8,
    rows: Axis8,
    pitch: __m256i,
    tile_log2: i32,
    gathers: bool,
}

/// An [`Axis`] in every lane.
#[derive(Clone, Copy)]
struct Axis8 {
    size: __m256i,
    size_f: __m256,
    last_f: __m256,
    inv_size: __m256,
    /// Whether the size is a power of two: the periodic modes' remainders
    /// are then a mask of the two's complement index (the same integers as
    /// `rem_euclid`'s, for every index), 1 instruction instead of 13.
    power_of_two: bool,
}

impl<'a> Level8<'a> {
    /// `level`'s values splatted, once a batch (called from the loops).
    #[target_feature(enable = "avx2")]
    fn splat(level: &Level<'a>) -> Self {
        let axis = |a: &Axis| Axis8 {
            size: _mm256_set1_epi32(a.size),
            size_f: _mm256_set1_ps(a.size_f),
            last_f: _mm256_set1_ps(a.last_f),
            inv_size: _mm256_set1_ps(a.inv_size),
            power_of_two: a.size > 0 && a.size & (a.size - 1) == 0,
        };
        Level8 {
            words: level.words,
            len: _mm256_set1_epi32(level.len),
            columns: axis(&level.columns),
            rows: axis(&level.rows),
            pitch: _mm256_set1_epi32(level.pitch),
            tile_log2: level.tile_log2,
            gathers: level.gathers,
        }
    }
}

/// The level `levels` reads (every lane reads the one of lane 0) within
/// `texels`, or `None` where this path does not apply.
fn level_of<'a, L: Layout>(texels: &'a [[u8; 4]], levels: &LevelLanes) -> Option<Level<'a>> {
    let words = texels.get(levels.offset[0]..)?;
    // Gathers take signed 32-bit indices; a level past 2^31 texels (8 GiB)
    // stays on the safe path.
    let len = i32::try_from(words.len()).ok().filter(|&n| n > 0)?;
    let lane0 = |x: wide::f32x4| x.to_array()[0];
    let axis = |a: &super::lanes::Axis4| Axis {
        size: a.size.to_array()[0],
        size_f: lane0(a.size_f),
        last_f: lane0(a.last_f),
        inv_size: lane0(a.inv_size),
    };
    let (columns, rows) = (axis(&levels.columns), axis(&levels.rows));
    let row_major = levels.row_major.to_array()[0] != 0;
    Some(Level {
        words,
        len,
        columns,
        rows,
        pitch: levels.pitch.to_array()[0],
        tile_log2: if row_major { 0 } else { L::TILE_LOG2 as i32 },
        gathers: u64::from(columns.size.unsigned_abs()) * u64::from(rows.size.unsigned_abs())
            <= u64::from(GATHER_TEXELS),
    })
}

/// Whether the AVX2 path runs: at compile time when the build enables AVX2;
/// else detected once at run time (`std` caches the CPU's answer).
#[inline]
fn available() -> bool {
    #[cfg(feature = "std")]
    if SAFE_PATH_ONLY.with(core::cell::Cell::get) {
        return false;
    }
    cfg!(target_feature = "avx2") || detected()
}

#[cfg(target_feature = "avx2")]
#[inline]
fn detected() -> bool {
    true
}

#[cfg(not(target_feature = "avx2"))]
#[inline]
fn detected() -> bool {
    std::arch::is_x86_feature_detected!("avx2")
}

#[cfg(feature = "std")]
std::thread_local! {
    /// Set by [`with_safe_path`]: this thread's batches take the safe path.
    static SAFE_PATH_ONLY: core::cell::Cell<bool> = const { core::cell::Cell::new(false) };
}

/// Run `f` with the hardware path switched off on this thread (tests hold
/// the two paths to each other through the public entry points).
#[cfg(feature = "std")]
pub fn with_safe_path<R>(f: impl FnOnce() -> R) -> R {
    let before = SAFE_PATH_ONLY.with(|cell| cell.replace(true));
    let result = f();
    SAFE_PATH_ONLY.with(|cell| cell.set(before));
    result
}

/// Whether batches on this thread take the hardware path where it applies.
pub fn active() -> bool {
    available()
}

/// Whether batches of `s` on `T` can take this path: the format, no
/// border, and the CPU (the checks of [`uniform_bilinear`] that do not
/// depend on the levels).
#[inline]
pub(crate) fn applies<T: Texel>(s: &Sampler) -> bool {
    let (u, v) = s.wrap();
    channels_of::<T>().is_some() && u != Wrap::ClampToBorder && v != Wrap::ClampToBorder && available()
}

/// The uniform batch of bilinear samples on `first` (blended towards
/// `second` by its weight) in AVX2, eight samples at a time; how many of
/// `out`'s samples it filled (a multiple of 8; 0 where the path does not
/// apply). The caller filters the rest on the safe path.
pub(crate) fn uniform_bilinear<T: Texel, L: Layout>(
    blend: Blend,
    s: &Sampler,
    texels: &[T],
    first: &LevelLanes,
    second: Option<(&LevelLanes, Weights<'_>)>,
    uv: &[[f32; 2]],
    out: &mut [[f32; 4]],
) -> usize {
    // The format first: a constant per instantiation, so the other
    // formats' batches pay nothing here; then a whole chunk, so that a
    // quad (four samples) pays no set-up for nothing.
    let Some(channels) = channels_of::<T>() else {
        return 0;
    };
    if uv.len().min(out.len()) < 8 {
        return 0;
    }
    if !applies::<T>(s) {
        return 0;
    }
    let (wrap, offset) = (s.wrap(), s.offset());
    // Four bytes a texel (checked: `Rgba8` and `Bgra8` are `[u8; 4]`).
    let Ok(words) = bytemuck::try_cast_slice::<T, [u8; 4]>(texels) else {
        return 0;
    };
    let Some(first) = level_of::<L>(words, first) else {
        return 0;
    };
    let second = match second {
        // GPU precision blends levels with one weight for the batch here.
        Some((_, Weights::PerSample(_))) if blend == Blend::Gpu8 => return 0,
        Some((levels, weights)) => match level_of::<L>(words, levels) {
            Some(level) => Some((level, weights)),
            None => return 0,
        },
        None => None,
    };
    let mut count = uv.len().min(out.len());
    if let Some((_, Weights::PerSample(weights))) = second {
        count = count.min(weights.len());
    }
    let count = count / 8 * 8;
    let job = Job { first, second, wrap, offset, channels };
    let (uv, out) = (&uv[..count], &mut out[..count]);
    // SAFETY (every arm): `available()` returned true: the build enables
    // AVX2 for all code (so every CPU it runs on has it), or `std` detected
    // it on this CPU; `run_with` needs nothing else.
    match wrap_code(wrap.0) {
        0 => unsafe { job.run_with::<0>(blend, uv, out) },
        1 => unsafe { job.run_with::<1>(blend, uv, out) },
        2 => unsafe { job.run_with::<2>(blend, uv, out) },
        _ => unsafe { job.run_with::<3>(blend, uv, out) },
    }
    count
}

/// One uniform batch's fixed state.
struct Job<'a> {
    first: Level<'a>,
    second: Option<(Level<'a>, Weights<'a>)>,
    wrap: (Wrap, Wrap),
    offset: [i32; 2],
    channels: Channels,
}

/// Raw channels of eight samples, `[red, green, blue, alpha]`.
type Raw8 = [__m256; 4];

/// The wrap modes this path reads, as the constants that pick each loop.
const WRAPS: [Wrap; 4] = [Wrap::Repeat, Wrap::MirroredRepeat, Wrap::ClampToEdge, Wrap::MirrorClampToEdge];

/// `mode`'s index in [`WRAPS`] (`ClampToBorder` never reaches this path).
fn wrap_code(mode: Wrap) -> u8 {
    match mode {
        Wrap::Repeat => 0,
        Wrap::MirroredRepeat => 1,
        Wrap::ClampToEdge | Wrap::ClampToBorder => 2,
        Wrap::MirrorClampToEdge => 3,
    }
}

/// The wrap mode of a loop's constant: folded at compile time.
#[inline]
const fn wrap_of(code: u8) -> Wrap {
    WRAPS[code as usize]
}

impl Job<'_> {
    /// The loop of this batch's wrap modes (`WU` across, `v`'s from
    /// `self.wrap`) and blend: each combination is its own loop, with no
    /// wrap-mode branch in it (as llvmpipe specialises its code per sampler).
    #[target_feature(enable = "avx2")]
    fn run_with<const WU: u8>(&self, blend: Blend, uv: &[[f32; 2]], out: &mut [[f32; 4]]) {
        macro_rules! loops {
            ($($code:literal)*) => {
                match (wrap_code(self.wrap.1), blend) {
                    $(
                        ($code, Blend::F32) => self.run::<WU, $code>(uv, out),
                        ($code, Blend::Gpu8) => self.run_gpu8::<WU, $code>(uv, out),
                    )*
                    _ => {}
                }
            };
        }
        loops!(0 1 2 3);
    }

    /// Every whole chunk of eight of `uv` into `out` (as long as `uv`).
    #[target_feature(enable = "avx2")]
    fn run<const WU: u8, const WV: u8>(&self, uv: &[[f32; 2]], out: &mut [[f32; 4]]) {
        let (pairs, _) = uv.as_chunks::<8>();
        let (results, _) = out.as_chunks_mut::<8>();
        let first = Level8::splat(&self.first);
        let second = self.second.as_ref().map(|(level, weights)| (Level8::splat(level), weights));
        for (chunk, (pairs, results)) in pairs.iter().zip(results).enumerate() {
            let (u, v) = coordinates(pairs);
            let mut raw = self.level::<WU, WV>(&first, u, v);
            if let Some((next, weights)) = &second {
                let weight = match weights {
                    Weights::Uniform(w) => _mm256_set1_ps(*w),
                    Weights::PerSample(all) => lanes_in_order(all, chunk),
                };
                let second = self.level::<WU, WV>(next, u, v);
                for c in 0..4 {
                    raw[c] = mul_add(weight, _mm256_sub_ps(second[c], raw[c]), raw[c]);
                }
            }
            store(results, finish(raw));
        }
    }

    /// [`Job::run`] at GPU precision (`gpu8_lanes`'s uniform loop): the same
    /// footprints and texels, then `gpu8`'s integer blends, exactly,
    /// with RGBA of each sample in one 128-bit half (so no transposition).
    #[target_feature(enable = "avx2")]
    fn run_gpu8<const WU: u8, const WV: u8>(&self, uv: &[[f32; 2]], out: &mut [[f32; 4]]) {
        let (pairs, _) = uv.as_chunks::<8>();
        let (results, _) = out.as_chunks_mut::<8>();
        // At most 2^16: the cast is exact. (`uniform_bilinear` sends GPU
        // precision here with one weight for the batch only.)
        let lod_weight = match self.second {
            Some((_, Weights::Uniform(w))) => Some(_mm256_set1_epi32(gpu8::lod_weight(w) as i32)),
            _ => None,
        };
        let first = Level8::splat(&self.first);
        let second = self.second.as_ref().map(|(level, _)| Level8::splat(level));
        for (pairs, results) in pairs.iter().zip(results) {
            let (u, v) = coordinates(pairs);
            // SAFETY (both calls): this function enables AVX2, and is only
            // called on a CPU with it (its `target_feature` contract).
            let mut values = unsafe { self.gpu8_level::<WU, WV>(&first, u, v) };
            if let (Some(next), Some(f)) = (&second, lod_weight) {
                let second = unsafe { self.gpu8_level::<WU, WV>(next, u, v) };
                for k in 0..4 {
                    values[k] = blend_levels(values[k], second[k], f);
                }
            }
            if self.channels.red_shift != 0 {
                // `Bgra8`: the bytes' order is blue, green, red, alpha.
                for value in &mut values {
                    *value = _mm256_shuffle_epi32::<0b11_00_01_10>(*value);
                }
            }
            store_gpu8(results, values);
        }
    }

    /// `gpu8::bilinear` of eight lanes on `level`, read the way that pays
    /// for its size: codes times 2^16, samples `[0 1]`, `[2 3]`, `[4 5]`,
    /// `[6 7]` (one sample a 128-bit half, channels in byte order).
    ///
    /// # Safety
    ///
    /// The CPU has AVX2 (see [`Job::footprint`]).
    #[inline(always)]
    unsafe fn gpu8_level<const WU: u8, const WV: u8>(&self, level: &Level8<'_>, u: __m256, v: __m256) -> [__m256i; 4] {
        // SAFETY: the CPU has AVX2 (this function's contract), all that
        // these functions need.
        unsafe {
            let footprint = self.footprint::<WU, WV>(level, u, v);
            let texels = if level.gathers {
                self.texels::<true>(level, &footprint)
            } else {
                self.texels::<false>(level, &footprint)
            };
            gpu8_bilinear(texels, weights8(footprint.a), weights8(footprint.b))
        }
    }

    /// Bilinear on `level`, its texels read the way that pays for its size.
    #[inline]
    #[target_feature(enable = "avx2")]
    fn level<const WU: u8, const WV: u8>(&self, level: &Level8<'_>, u: __m256, v: __m256) -> Raw8 {
        // SAFETY: this function enables AVX2, and is only called on a CPU
        // with it (its `target_feature` contract).
        unsafe {
            if level.gathers {
                self.bilinear::<WU, WV, true>(level, u, v)
            } else {
                self.bilinear::<WU, WV, false>(level, u, v)
            }
        }
    }

    /// `taps::footprint4` of eight lanes on `level`: the fractions across
    /// and down, and the taps' texel offsets within the level.
    ///
    /// # Safety
    ///
    /// The CPU has AVX2. This and the other `unsafe fn`s of `Job` are the
    /// steps of the loops that `#[target_feature]` functions would be, but
    /// LLVM does not inline those (they are large and called from several
    /// places), and a call passes every vector through memory: about 15%
    /// of the loop's time here. `#[inline(always)]`, which a
    /// `#[target_feature]` function cannot have, merges them into their
    /// callers, the AVX2 loops.
    #[inline(always)]
    unsafe fn footprint<const WU: u8, const WV: u8>(&self, level: &Level8<'_>, u: __m256, v: __m256) -> Footprint8 {
        // SAFETY: the CPU has AVX2 (this function's contract), all that
        // these functions need.
        unsafe {
            let half = _mm256_set1_ps(0.5);
            let x = texel_space(u, level.columns.size_f, half);
            let y = texel_space(v, level.rows.size_f, half);
            let (i0, j0) = (floor(x), floor(y));
            let a = _mm256_sub_ps(x, i0.float);
            let b = _mm256_sub_ps(y, j0.float);
            let (i0, j0) = (i0.shifted(self.offset[0]), j0.shifted(self.offset[1]));
            let [x0, x1] = wrap_pair(wrap_of(WU), i0, &level.columns);
            let [y0, y1] = wrap_pair(wrap_of(WV), j0, &level.rows);
            // No closures in this path: LLVM does not always inline them.
            let (x0, x1) = (column_offset(level.tile_log2, x0), column_offset(level.tile_log2, x1));
            let (y0, y1) = (row_offset(level.tile_log2, level.pitch, y0), row_offset(level.tile_log2, level.pitch, y1));
            let taps = [
                _mm256_add_epi32(x0, y0),
                _mm256_add_epi32(x1, y0),
                _mm256_add_epi32(x0, y1),
                _mm256_add_epi32(x1, y1),
            ];
            Footprint8 { a, b, taps }
        }
    }

    /// The footprint's four taps' texels (`t00`, `t10`, `t01`, `t11`).
    ///
    /// # Safety
    ///
    /// The CPU has AVX2 (see [`Job::footprint`]).
    #[inline(always)]
    unsafe fn texels<const GATHER: bool>(&self, level: &Level8<'_>, footprint: &Footprint8) -> [__m256i; 4] {
        // SAFETY: the CPU has AVX2 (this function's contract), all that
        // `load` needs.
        unsafe {
            let [t00, t10, t01, t11] = footprint.taps;
            [
                load::<GATHER>(level, t00),
                load::<GATHER>(level, t10),
                load::<GATHER>(level, t01),
                load::<GATHER>(level, t11),
            ]
        }
    }

    /// `taps::bilinear4` of eight lanes on `level`, raw units.
    ///
    /// # Safety
    ///
    /// The CPU has AVX2 (see [`Job::footprint`]).
    #[inline(always)]
    unsafe fn bilinear<const WU: u8, const WV: u8, const GATHER: bool>(
        &self,
        level: &Level8<'_>,
        u: __m256,
        v: __m256,
    ) -> Raw8 {
        // SAFETY: the CPU has AVX2 (this function's contract), all that
        // these functions need.
        unsafe {
            let footprint = self.footprint::<WU, WV>(level, u, v);
            let (a, b) = (footprint.a, footprint.b);
            let [t00, t10, t01, t11] = self.texels::<GATHER>(level, &footprint);
            let [t00, t10, t01, t11] = [self.decode(t00), self.decode(t10), self.decode(t01), self.decode(t11)];
            let mut out = t00;
            for c in 0..4 {
                let top = mul_add(a, _mm256_sub_ps(t10[c], t00[c]), t00[c]);
                let bottom = mul_add(a, _mm256_sub_ps(t11[c], t01[c]), t01[c]);
                out[c] = mul_add(b, _mm256_sub_ps(bottom, top), top);
            }
            out
        }
    }

    /// Eight texels' channels as `f32` codes (`Texel::to_raw_lanes`).
    #[inline]
    #[target_feature(enable = "avx2")]
    fn decode(&self, texels: __m256i) -> Raw8 {
        [
            channel(texels, self.channels.red_shift),
            channel(texels, 8),
            channel(texels, self.channels.blue_shift),
            channel(texels, 24),
        ]
    }
}

/// The byte at `shift` of each lane's word, as an `f32` code.
#[inline]
#[target_feature(enable = "avx2")]
fn channel(texels: __m256i, shift: i32) -> __m256 {
    // `_mm256_srl_epi32` takes its count from a register: one function for
    // every channel's shift.
    let shifted = _mm256_srl_epi32(texels, _mm_cvtsi32_si128(shift));
    _mm256_cvtepi32_ps(_mm256_and_si256(shifted, _mm256_set1_epi32(0xff)))
}

/// A footprint of eight lanes: `Footprint8::taps` are texel offsets within
/// the level, wrapped (so within its rows and columns).
struct Footprint8 {
    a: __m256,
    b: __m256,
    taps: [__m256i; 4],
}

/// The texels at `index` (offsets within the level) of eight lanes, each
/// as the little-endian word of its four bytes; an index outside the level
/// reads 0, as the safe path's `OneLevel::texel` does.
#[inline]
#[target_feature(enable = "avx2")]
fn load<const GATHER: bool>(level: &Level8<'_>, index: __m256i) -> __m256i {
    // The lanes with 0 <= index < len (unsigned compare: negative
    // indices are huge), all bits set.
    let last = _mm256_sub_epi32(level.len, _mm256_set1_epi32(1));
    let inside = _mm256_cmpeq_epi32(_mm256_min_epu32(index, last), index);
    if GATHER {
        // SAFETY: the gather reads `words[index[k]]` only for the lanes
        // set in `inside`, where `0 <= index[k] < words.len()` (checked
        // just above; `len` is `words.len()`, at most `i32::MAX`, so the
        // signed index the instruction scales is the same value); the
        // other lanes keep 0 and read nothing. Each read is 4 bytes with
        // no alignment requirement (the texels are `[u8; 4]`), taken as a
        // little-endian word, the order `Rgba8::to_raw_lanes` decodes.
        // `words` is borrowed for the call.
        unsafe { _mm256_mask_i32gather_epi32::<4>(_mm256_setzero_si256(), level.words.as_ptr().cast(), index, inside) }
    } else {
        // Eight bounds-checked loads; out of range reads 0, as the
        // gather's mask does.
        let index: [u32; 8] = bytemuck::cast(index);
        let mut words = [0u32; 8];
        for (word, i) in words.iter_mut().zip(index) {
            *word = level.words.get(i as usize).map_or(0, |&b| u32::from_le_bytes(b));
        }
        bytemuck::cast(words)
    }
}

/// The `u` and `v` of eight samples, lanes in the order `[0 1 4 5 2 3 6 7]`
/// (the shuffle works within 128-bit halves); `store` undoes it, and
/// `gpu8_bilinear`'s unpacks put the samples back in order.
#[inline]
#[target_feature(enable = "avx2")]
fn coordinates(pairs: &[[f32; 2]; 8]) -> (__m256, __m256) {
    let [low, high]: [__m256; 2] = bytemuck::cast(*pairs);
    (_mm256_shuffle_ps::<0b10_00_10_00>(low, high), _mm256_shuffle_ps::<0b11_01_11_01>(low, high))
}

/// The 8 values `all[8 chunk..]` in the lanes' order of [`coordinates`]
/// (`all` holds at least that many: the batch is cut to its length).
#[inline]
#[target_feature(enable = "avx2")]
fn lanes_in_order(all: &[f32], chunk: usize) -> __m256 {
    let mut eight = [0.0f32; 8];
    if let Some(values) = all.get(chunk * 8..chunk * 8 + 8) {
        eight.copy_from_slice(values);
    }
    let order = _mm256_setr_epi32(0, 1, 4, 5, 2, 3, 6, 7);
    _mm256_permutevar8x32_ps(bytemuck::cast(eight), order)
}

/// `gpu8::weights8`: fractions in `[0, 1]` as 8-bit weights (`0..=256`),
/// rounded by adding and taking away 2^23 (`gpu8::round_small4`).
#[inline]
#[target_feature(enable = "avx2")]
fn weights8(fractions: __m256) -> __m256i {
    let shift = _mm256_set1_ps(8_388_608.0);
    let scaled = _mm256_mul_ps(fractions, _mm256_set1_ps(256.0));
    _mm256_cvttps_epi32(_mm256_sub_ps(_mm256_add_ps(scaled, shift), shift))
}

/// `gpu8::bilinear` of the texels `[t00, t10, t01, t11]` of eight lanes
/// (lanes in `coordinates`' order) with weights `a` across and `b` down:
/// codes times 2^16, two samples a register in sample order.
///
/// The texels' bytes widen to 16-bit channels, two samples a 128-bit half.
/// The lerp across is exact in 16 bits: each product and their sum are at
/// most `255 * 256 < 2^16`. The lerp down is exact in 32: each product's
/// low and high 16 bits (`mullo`, `mulhi`) interleave into its 32-bit value.
#[inline]
#[target_feature(enable = "avx2")]
fn gpu8_bilinear([t00, t10, t01, t11]: [__m256i; 4], a: __m256i, b: __m256i) -> [__m256i; 4] {
    let zero = _mm256_setzero_si256();
    // Each lane's weight in both of its 16-bit halves.
    let (a, b) = (_mm256_or_si256(a, _mm256_slli_epi32::<16>(a)), _mm256_or_si256(b, _mm256_slli_epi32::<16>(b)));
    // Lane positions 0 and 1 of each half hold samples 0, 1 (low half) and
    // 2, 3 (high half); positions 2 and 3 hold 4, 5 and 6, 7.
    let (a_low, b_low) = (_mm256_unpacklo_epi32(a, a), _mm256_unpacklo_epi32(b, b));
    let (a_high, b_high) = (_mm256_unpackhi_epi32(a, a), _mm256_unpackhi_epi32(b, b));
    let top_low = lerp16(_mm256_unpacklo_epi8(t00, zero), _mm256_unpacklo_epi8(t10, zero), a_low);
    let bottom_low = lerp16(_mm256_unpacklo_epi8(t01, zero), _mm256_unpacklo_epi8(t11, zero), a_low);
    let top_high = lerp16(_mm256_unpackhi_epi8(t00, zero), _mm256_unpackhi_epi8(t10, zero), a_high);
    let bottom_high = lerp16(_mm256_unpackhi_epi8(t01, zero), _mm256_unpackhi_epi8(t11, zero), a_high);
    // Samples [0 | 2] and [1 | 3], then [4 | 6] and [5 | 7].
    let (s02, s13) = lerp32(top_low, bottom_low, b_low);
    let (s46, s57) = lerp32(top_high, bottom_high, b_high);
    [
        _mm256_permute2x128_si256::<0x20>(s02, s13),
        _mm256_permute2x128_si256::<0x31>(s02, s13),
        _mm256_permute2x128_si256::<0x20>(s46, s57),
        _mm256_permute2x128_si256::<0x31>(s46, s57),
    ]
}

/// `x0 (256 - w) + x1 w` of 16-bit channels, exact (see `gpu8_bilinear`).
#[inline]
#[target_feature(enable = "avx2")]
fn lerp16(x0: __m256i, x1: __m256i, w: __m256i) -> __m256i {
    let w0 = _mm256_sub_epi16(_mm256_set1_epi16(256), w);
    _mm256_add_epi16(_mm256_mullo_epi16(x0, w0), _mm256_mullo_epi16(x1, w))
}

/// `top (256 - w) + bottom w` of 16-bit channels in 32 bits, exact: the
/// first and the second sample of each 128-bit half.
#[inline]
#[target_feature(enable = "avx2")]
fn lerp32(top: __m256i, bottom: __m256i, w: __m256i) -> (__m256i, __m256i) {
    let w0 = _mm256_sub_epi16(_mm256_set1_epi16(256), w);
    let (p_low, p_high) = (_mm256_mullo_epi16(top, w0), _mm256_mulhi_epu16(top, w0));
    let (q_low, q_high) = (_mm256_mullo_epi16(bottom, w), _mm256_mulhi_epu16(bottom, w));
    let first = _mm256_add_epi32(_mm256_unpacklo_epi16(p_low, p_high), _mm256_unpacklo_epi16(q_low, q_high));
    let second = _mm256_add_epi32(_mm256_unpackhi_epi16(p_low, p_high), _mm256_unpackhi_epi16(q_low, q_high));
    (first, second)
}

/// `gpu8::blend_levels` of 32-bit lanes: `first + ((d f + 2^15) >> 16)`
/// with `d = second - first`, floored, for a weight `f` in `[0, 2^16]`.
/// Codes times 2^16 of 8-bit formats are below 2^24, so `d + 2^24` is
/// positive and below 2^25, and its product with `f` fits the 64-bit
/// lanes of `mul_epu32`; the bias adds exactly `f 2^8` to the quotient.
#[inline]
#[target_feature(enable = "avx2")]
fn blend_levels(first: __m256i, second: __m256i, f: __m256i) -> __m256i {
    let biased = _mm256_add_epi32(_mm256_sub_epi32(second, first), _mm256_set1_epi32(1 << 24));
    let half = _mm256_set1_epi64x(1 << 15);
    let even = _mm256_srli_epi64::<16>(_mm256_add_epi64(_mm256_mul_epu32(biased, f), half));
    let odd = _mm256_srli_epi64::<16>(_mm256_add_epi64(_mm256_mul_epu32(_mm256_srli_epi64::<32>(biased), f), half));
    let shifted = _mm256_blend_epi32::<0b1010_1010>(even, _mm256_slli_epi64::<32>(odd));
    _mm256_add_epi32(first, _mm256_sub_epi32(shifted, _mm256_slli_epi32::<8>(f)))
}

/// `gpu8::finish` of one tap (8-bit formats: `value / (255 * 2^16)`, the
/// value below 2^24 so its conversion is exact), two samples a register.
#[inline]
#[target_feature(enable = "avx2")]
fn store_gpu8(out: &mut [[f32; 4]; 8], values: [__m256i; 4]) {
    let scale = _mm256_set1_ps(255.0 * 65_536.0);
    let mut samples = [_mm256_setzero_ps(); 4];
    for (sample, value) in samples.iter_mut().zip(values) {
        *sample = _mm256_div_ps(_mm256_cvtepi32_ps(value), scale);
    }
    *out = bytemuck::cast(samples);
}

/// `a * b + c`, fused exactly when the build enables `fma` (as `wide`'s
/// `mul_add`, which the safe path uses).
#[inline]
#[target_feature(enable = "avx2")]
fn mul_add(a: __m256, b: __m256, c: __m256) -> __m256 {
    #[cfg(target_feature = "fma")]
    // SAFETY: this branch is compiled only when the build enables FMA for
    // all code, so every CPU it runs on has it.
    return unsafe { _mm256_fmadd_ps(a, b, c) };
    #[cfg(not(target_feature = "fma"))]
    return _mm256_add_ps(_mm256_mul_ps(a, b), c);
}

/// `lanes::texel_space4`: `u * size - offset`, NaN read as 0, clamped.
#[inline]
#[target_feature(enable = "avx2")]
fn texel_space(u: __m256, size: __m256, offset: __m256) -> __m256 {
    let nan = _mm256_cmp_ps::<_CMP_UNORD_Q>(u, u);
    let u = _mm256_andnot_ps(nan, u);
    let x = _mm256_sub_ps(_mm256_mul_ps(u, size), offset);
    _mm256_min_ps(_mm256_max_ps(x, _mm256_set1_ps(-COORD_LIMIT)), _mm256_set1_ps(COORD_LIMIT))
}

/// `lanes::Tap4`: a tap index as an integer and as the same value in a float.
#[derive(Clone, Copy)]
struct Tap8 {
    int: __m256i,
    float: __m256,
}

impl Tap8 {
    #[inline]
    #[target_feature(enable = "avx2")]
    fn shifted(self, by: i32) -> Self {
        Tap8 {
            int: _mm256_add_epi32(self.int, _mm256_set1_epi32(by)),
            float: _mm256_add_ps(self.float, _mm256_set1_ps(by as f32)),
        }
    }

    #[inline]
    #[target_feature(enable = "avx2")]
    fn next(self) -> Self {
        Tap8 {
            int: _mm256_add_epi32(self.int, _mm256_set1_epi32(1)),
            float: _mm256_add_ps(self.float, _mm256_set1_ps(1.0)),
        }
    }
}

/// `lanes::floor4`: truncate, then step down where truncation went up.
#[inline]
#[target_feature(enable = "avx2")]
fn floor(x: __m256) -> Tap8 {
    let int = _mm256_cvttps_epi32(x);
    let float = _mm256_cvtepi32_ps(int);
    let went_up = _mm256_cmp_ps::<_CMP_GT_OQ>(float, x);
    Tap8 {
        int: _mm256_add_epi32(int, _mm256_castps_si256(went_up)),
        float: _mm256_sub_ps(float, _mm256_and_ps(went_up, _mm256_set1_ps(1.0))),
    }
}

/// `lanes::rem_euclid4`: `i mod n` through a float reciprocal, corrected.
#[inline]
#[target_feature(enable = "avx2")]
fn rem_euclid(i: Tap8, n: __m256i, inv_n: __m256) -> __m256i {
    let quotient = floor(_mm256_mul_ps(i.float, inv_n)).int;
    let r = _mm256_sub_epi32(i.int, _mm256_mullo_epi32(quotient, n));
    let r = _mm256_add_epi32(r, _mm256_and_si256(n, _mm256_cmpgt_epi32(_mm256_setzero_si256(), r)));
    // r >= n: not n > r.
    _mm256_sub_epi32(r, _mm256_andnot_si256(_mm256_cmpgt_epi32(n, r), n))
}

/// `tap mod size` (`Repeat`).
#[inline]
#[target_feature(enable = "avx2")]
fn repeat(tap: Tap8, axis: &Axis8) -> __m256i {
    if axis.power_of_two {
        return _mm256_and_si256(tap.int, _mm256_sub_epi32(axis.size, _mm256_set1_epi32(1)));
    }
    rem_euclid(tap, axis.size, axis.inv_size)
}

/// `tap mod 2 size` (`MirroredRepeat`'s period, before the fold).
#[inline]
#[target_feature(enable = "avx2")]
fn mirror_period(tap: Tap8, axis: &Axis8) -> __m256i {
    let period = _mm256_add_epi32(axis.size, axis.size);
    if axis.power_of_two {
        return _mm256_and_si256(tap.int, _mm256_sub_epi32(period, _mm256_set1_epi32(1)));
    }
    rem_euclid(tap, period, _mm256_mul_ps(axis.inv_size, _mm256_set1_ps(0.5)))
}

/// `lanes::next_mod`: `r + 1`, wrapped back to 0 at `n`.
#[inline]
#[target_feature(enable = "avx2")]
fn next_mod(r: __m256i, n: __m256i) -> __m256i {
    let next = _mm256_add_epi32(r, _mm256_set1_epi32(1));
    _mm256_andnot_si256(_mm256_cmpeq_epi32(next, n), next)
}

/// `lanes::fold`: a remainder modulo `2n` into `[0, n)`.
#[inline]
#[target_feature(enable = "avx2")]
fn fold(t: __m256i, n: __m256i) -> __m256i {
    let mirrored = _mm256_sub_epi32(_mm256_sub_epi32(_mm256_add_epi32(n, n), _mm256_set1_epi32(1)), t);
    // t >= n: not n > t.
    let upper = _mm256_andnot_si256(_mm256_cmpgt_epi32(n, t), _mm256_set1_epi32(-1));
    _mm256_blendv_epi8(t, mirrored, upper)
}

/// `lanes::clamp_to_edge`.
#[inline]
#[target_feature(enable = "avx2")]
fn clamp_to_edge(tap: Tap8, axis: &Axis8) -> __m256i {
    _mm256_cvttps_epi32(_mm256_min_ps(_mm256_max_ps(tap.float, _mm256_setzero_ps()), axis.last_f))
}

/// `lanes::wrap4` for the modes without a border.
#[inline]
#[target_feature(enable = "avx2")]
fn wrap(mode: Wrap, tap: Tap8, axis: &Axis8) -> __m256i {
    match mode {
        Wrap::Repeat => repeat(tap, axis),
        Wrap::MirroredRepeat => fold(mirror_period(tap, axis), axis.size),
        // ClampToBorder never reaches this path (`uniform_bilinear`).
        Wrap::ClampToEdge | Wrap::ClampToBorder => clamp_to_edge(tap, axis),
        Wrap::MirrorClampToEdge => {
            let mirrored = _mm256_xor_si256(tap.int, _mm256_srai_epi32::<31>(tap.int));
            _mm256_cvttps_epi32(_mm256_min_ps(_mm256_cvtepi32_ps(mirrored), axis.last_f))
        }
    }
}

/// `lanes::wrap_pair4`: taps `tap` and `tap + 1`, the periodic modes from
/// one remainder.
#[inline]
#[target_feature(enable = "avx2")]
fn wrap_pair(mode: Wrap, tap: Tap8, axis: &Axis8) -> [__m256i; 2] {
    match mode {
        Wrap::Repeat => {
            let first = repeat(tap, axis);
            [first, next_mod(first, axis.size)]
        }
        Wrap::MirroredRepeat => {
            let period = _mm256_add_epi32(axis.size, axis.size);
            let first = mirror_period(tap, axis);
            [fold(first, axis.size), fold(next_mod(first, period), axis.size)]
        }
        _ => [wrap(mode, tap, axis), wrap(mode, tap.next(), axis)],
    }
}

/// `Layout::column_offset4` of a level with tiles `2^log2` wide (0: row-major).
#[inline]
#[target_feature(enable = "avx2")]
fn column_offset(log2: i32, x: __m256i) -> __m256i {
    if log2 == 0 {
        return x;
    }
    let tiles = _mm256_sll_epi32(_mm256_srl_epi32(x, count(log2)), count(2 * log2));
    _mm256_or_si256(tiles, spread(_mm256_and_si256(x, _mm256_set1_epi32((1 << log2) - 1))))
}

/// `Layout::row_offset4` of a level with tiles `2^log2` high (0: row-major).
#[inline]
#[target_feature(enable = "avx2")]
fn row_offset(log2: i32, pitch: __m256i, y: __m256i) -> __m256i {
    if log2 == 0 {
        return _mm256_mullo_epi32(y, pitch);
    }
    let tiles_before = _mm256_mullo_epi32(_mm256_srl_epi32(y, count(log2)), pitch);
    let within = spread(_mm256_and_si256(y, _mm256_set1_epi32((1 << log2) - 1)));
    _mm256_or_si256(_mm256_sll_epi32(tiles_before, count(2 * log2)), _mm256_slli_epi32::<1>(within))
}

/// A shift count for `_mm256_sll_epi32` / `_mm256_srl_epi32`.
#[inline]
#[target_feature(enable = "avx2")]
fn count(bits: i32) -> __m128i {
    _mm_cvtsi32_si128(bits)
}

/// `layout::spread4`: the low 4 bits of each lane to the even positions.
#[inline]
#[target_feature(enable = "avx2")]
fn spread(v: __m256i) -> __m256i {
    let v = _mm256_and_si256(_mm256_or_si256(v, _mm256_slli_epi32::<2>(v)), _mm256_set1_epi32(0x33));
    _mm256_and_si256(_mm256_or_si256(v, _mm256_slli_epi32::<1>(v)), _mm256_set1_epi32(0x55))
}

/// `taps::finish4` for the 8-bit formats without a border: divide by 255
/// (one correctly rounded division), clamp to [0, 1].
#[inline]
#[target_feature(enable = "avx2")]
fn finish(raw: Raw8) -> Raw8 {
    let (divisor, one) = (_mm256_set1_ps(255.0), _mm256_set1_ps(1.0));
    let mut out = raw;
    for c in &mut out {
        *c = _mm256_min_ps(_mm256_max_ps(_mm256_div_ps(*c, divisor), _mm256_setzero_ps()), one);
    }
    out
}

/// Eight samples' channels (lanes in the order `[0 1 4 5 2 3 6 7]`) as one
/// RGBA each, into `out` in sample order.
#[inline]
#[target_feature(enable = "avx2")]
fn store(out: &mut [[f32; 4]; 8], [r, g, b, a]: Raw8) {
    let (rg_low, rg_high) = (_mm256_unpacklo_ps(r, g), _mm256_unpackhi_ps(r, g));
    let (ba_low, ba_high) = (_mm256_unpacklo_ps(b, a), _mm256_unpackhi_ps(b, a));
    // Each half holds one sample: positions (0, 4), (1, 5), (2, 6), (3, 7).
    let p04 = _mm256_shuffle_ps::<0b01_00_01_00>(rg_low, ba_low);
    let p15 = _mm256_shuffle_ps::<0b11_10_11_10>(rg_low, ba_low);
    let p26 = _mm256_shuffle_ps::<0b01_00_01_00>(rg_high, ba_high);
    let p37 = _mm256_shuffle_ps::<0b11_10_11_10>(rg_high, ba_high);
    // Positions hold samples [0 1 4 5 2 3 6 7].
    let pairs: [[[f32; 4]; 2]; 4] = bytemuck::cast([
        _mm256_permute2f128_ps::<0x20>(p04, p15), // samples 0, 1
        _mm256_permute2f128_ps::<0x31>(p04, p15), // samples 2, 3
        _mm256_permute2f128_ps::<0x20>(p26, p37), // samples 4, 5
        _mm256_permute2f128_ps::<0x31>(p26, p37), // samples 6, 7
    ]);
    *out = bytemuck::cast(pairs);
}

#[cfg(all(test, feature = "std"))]
mod tests {
    use crate::{BuildOptions, Layout, Linear, Lods, Rgba8, Sampler, Texture, Tiled, Wrap};
    use alloc::vec;
    use alloc::vec::Vec;

    /// Both paths on one small texture, every wrap mode without a border,
    /// bilinear and trilinear, `f32` and GPU precision: bit for bit. Under
    /// Miri (`cargo +nightly miri test --lib hw_gather` with `-C
    /// target-feature=+avx2`), which checks the gathers' reads against the
    /// borrowed slice, a subset of the samplers.
    fn paths_agree<L: Layout>(w: u32, h: u32) {
        let base: Vec<Rgba8> =
            (0..w * h).map(|k| Rgba8([k as u8, (k * 7) as u8, (k * 13) as u8, 255 - k as u8])).collect();
        let mut storage = vec![Rgba8::default(); crate::Geometry::new::<L>(w, h).unwrap().len()];
        Texture::<Rgba8, L>::build_with_layout(&base, w, h, w as usize, &mut storage, BuildOptions::default()).unwrap();
        // The chain one byte into a byte buffer: texels need no alignment,
        // and the gathers read them where they are.
        let mut bytes = vec![0u8; storage.len() * 4 + 1];
        bytes[1..].copy_from_slice(bytemuck::cast_slice(&storage));
        let unaligned: &[Rgba8] = bytemuck::cast_slice(&bytes[1..]);
        for texels in [&storage[..], unaligned] {
            check(&Texture::<Rgba8, L>::from_levels_with_layout(texels, w, h).unwrap());
        }
    }

    fn check<L: Layout>(t: &Texture<'_, Rgba8, L>) {
        let uv: Vec<[f32; 2]> = (0..19).map(|k| [k as f32 * 0.173 - 1.1, 0.9 - k as f32 * 0.061]).collect();
        let modes = [Wrap::Repeat, Wrap::MirroredRepeat, Wrap::ClampToEdge, Wrap::MirrorClampToEdge];
        for (wrap_u, wrap_v) in modes.iter().flat_map(|&u| modes.iter().map(move |&v| (u, v))) {
            let gpu8 = |s: Sampler| s.with_precision(crate::Precision::Gpu8);
            let samplers = [
                (Sampler::BILINEAR, 0.0),
                (gpu8(Sampler::TRILINEAR), 1.3),
                (Sampler::TRILINEAR, 1.3),
                (gpu8(Sampler::BILINEAR), 0.0),
                (gpu8(Sampler::TRILINEAR), 0.998),
            ];
            // Under Miri (about 10^4 times slower) the first two: both
            // loops, one and two levels, every read the others make.
            let samplers = if cfg!(miri) { &samplers[..2] } else { &samplers[..] };
            for &(s, lod) in samplers {
                let s = s.with_wrap(wrap_u, wrap_v).with_offset([1, -2]);
                let (mut fast, mut safe) = (vec![[0.0; 4]; uv.len()], vec![[1.0; 4]; uv.len()]);
                s.sample_batch(t, &uv, Lods::Uniform(lod), &mut fast).unwrap();
                super::with_safe_path(|| s.sample_batch(t, &uv, Lods::Uniform(lod), &mut safe)).unwrap();
                let bits = |x: &[[f32; 4]]| x.iter().map(|p| p.map(f32::to_bits)).collect::<Vec<_>>();
                assert_eq!(bits(&fast), bits(&safe), "{s:?} at {lod}");
                // A LOD a sample on one level pair: a weight a lane.
                let lods: Vec<f32> = (0..uv.len()).map(|k| lod + k as f32 * 0.01).collect();
                s.sample_batch(t, &uv, Lods::PerSample(&lods), &mut fast).unwrap();
                super::with_safe_path(|| s.sample_batch(t, &uv, Lods::PerSample(&lods), &mut safe)).unwrap();
                assert_eq!(bits(&fast), bits(&safe), "{s:?} from {lod}, a LOD a sample");
            }
        }
    }

    #[test]
    fn the_hardware_path_equals_the_safe_path() {
        // Sizes that are not powers of two (remainders through a
        // reciprocal) and that are (masks).
        for (w, h) in [(20, 12), (16, 8)] {
            paths_agree::<Tiled>(w, h);
            paths_agree::<Linear>(w, h);
            paths_agree::<crate::TiledN<2>>(w, h);
        }
    }
}

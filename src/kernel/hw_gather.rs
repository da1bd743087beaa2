//! The texel fetch at hardware speed: bilinear (and trilinear at one level
//! choice) on 8-bit RGBA textures, eight samples at a time with AVX2
//! gathers, for the batch loop whose samples share one level choice
//! ([`super::uniform_choice_batch`]: one LOD for the batch, runs of one LOD,
//! quads, one-tap derivative stretches).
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

use super::lanes::LevelLanes;
use crate::layout::Layout;
use crate::texel::{Bgra8, Rgba8, Texel};
use crate::wrap::{COORD_LIMIT, Wrap};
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

/// One level as every lane reads it: the splatted constants of the safe
/// path's `LevelLanes` (the same values, not recomputed) and the storage
/// from the level's first texel on.
#[derive(Clone, Copy)]
struct Level8<'a> {
    /// The level's texels on (byte-aligned: a texture may start anywhere).
    words: &'a [[u8; 4]],
    /// The words' count as a lane, for the bounds mask (at most 2^31).
    len: __m256i,
    columns: Axis8,
    rows: Axis8,
    pitch: __m256i,
    /// Log2 of the tile edge; 0 for row-major levels.
    tile_log2: i32,
    /// Whether taps are read with hardware gathers (levels up to
    /// [`GATHER_TEXELS`]) or eight scalar loads (larger ones).
    gathers: bool,
}

/// The largest level (in texels) read with gathers. Measured on Zen 3
/// (BENCHMARKS.md, session 11, `examples/hw_gather_ab.rs` of the benches):
/// gathers are 1.3-1.5x the safe path's loads on levels that stay in the
/// caches, but 0.9x on a 1024x1024 RGBA8 level read at 2 texels a pixel,
/// where eight scalar loads (1.1x) keep more cache misses in flight; on a
/// 512x512 level the two were even, so it takes the scalar loads.
const GATHER_TEXELS: u32 = 1 << 17;

/// `lanes::Axis4`'s values for eight lanes.
#[derive(Clone, Copy)]
struct Axis8 {
    size: __m256i,
    size_f: __m256,
    last_f: __m256,
    inv_size: __m256,
}

/// The level `levels` reads (every lane reads the one of lane 0) within
/// `texels`, or `None` where this path does not apply.
fn level8<'a, L: Layout>(texels: &'a [[u8; 4]], levels: &LevelLanes) -> Option<Level8<'a>> {
    let words = texels.get(levels.offset[0]..)?;
    // Gathers take signed 32-bit indices; a level past 2^31 texels (8 GiB)
    // stays on the safe path.
    let len = i32::try_from(words.len()).ok().filter(|&n| n > 0)?;
    let axis = |a: &super::lanes::Axis4| {
        let lane0 = |x: wide::f32x4| x.to_array()[0];
        Axis8 {
            size: splat_i(a.size.to_array()[0]),
            size_f: splat_f(lane0(a.size_f)),
            last_f: splat_f(lane0(a.last_f)),
            inv_size: splat_f(lane0(a.inv_size)),
        }
    };
    let row_major = levels.row_major.to_array()[0] != 0;
    Some(Level8 {
        words,
        len: splat_i(len),
        columns: axis(&levels.columns),
        rows: axis(&levels.rows),
        pitch: splat_i(levels.pitch.to_array()[0]),
        tile_log2: if row_major { 0 } else { L::TILE_LOG2 as i32 },
        gathers: u64::from(levels.columns.size.to_array()[0].unsigned_abs())
            * u64::from(levels.rows.size.to_array()[0].unsigned_abs())
            <= u64::from(GATHER_TEXELS),
    })
}

/// `x` in every lane (a value move: no instruction set needed).
fn splat_i(x: i32) -> __m256i {
    bytemuck::cast([x; 8])
}

/// `x` in every lane.
fn splat_f(x: f32) -> __m256 {
    bytemuck::cast([x; 8])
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

/// The uniform batch of bilinear samples on `first` (blended towards
/// `second` by its weight) in AVX2, eight samples at a time; how many of
/// `out`'s samples it filled (a multiple of 8; 0 where the path does not
/// apply). The caller filters the rest on the safe path.
pub(crate) fn uniform_bilinear<T: Texel, L: Layout>(
    texels: &[T],
    first: &LevelLanes,
    second: Option<(&LevelLanes, f32)>,
    wrap: (Wrap, Wrap),
    offset: [i32; 2],
    uv: &[[f32; 2]],
    out: &mut [[f32; 4]],
) -> usize {
    // The format first: a constant per instantiation, so the other
    // formats' batches pay nothing here.
    let Some(channels) = channels_of::<T>() else {
        return 0;
    };
    if wrap.0 == Wrap::ClampToBorder || wrap.1 == Wrap::ClampToBorder || !available() {
        return 0;
    }
    // Four bytes a texel (checked: `Rgba8` and `Bgra8` are `[u8; 4]`).
    let Ok(words) = bytemuck::try_cast_slice::<T, [u8; 4]>(texels) else {
        return 0;
    };
    let Some(first) = level8::<L>(words, first) else {
        return 0;
    };
    let second = match second {
        Some((levels, weight)) => match level8::<L>(words, levels) {
            Some(level) => Some((level, weight)),
            None => return 0,
        },
        None => None,
    };
    let count = uv.len().min(out.len()) / 8 * 8;
    let job = Job { first, second, wrap, offset, channels };
    let (uv, out) = (&uv[..count], &mut out[..count]);
    // SAFETY: `available()` returned true: the build enables AVX2 for all
    // code (so every CPU it runs on has it), or `std` detected it on this
    // CPU; `run` needs nothing else.
    unsafe { job.run(uv, out) };
    count
}

/// One uniform batch's fixed state.
struct Job<'a> {
    first: Level8<'a>,
    second: Option<(Level8<'a>, f32)>,
    wrap: (Wrap, Wrap),
    offset: [i32; 2],
    channels: Channels,
}

/// Raw channels of eight samples, `[red, green, blue, alpha]`.
type Raw8 = [__m256; 4];

impl Job<'_> {
    /// Every whole chunk of eight of `uv` into `out` (as long as `uv`).
    #[target_feature(enable = "avx2")]
    fn run(&self, uv: &[[f32; 2]], out: &mut [[f32; 4]]) {
        let (pairs, _) = uv.as_chunks::<8>();
        let (results, _) = out.as_chunks_mut::<8>();
        let weight = self.second.map(|(_, w)| _mm256_set1_ps(w));
        for (pairs, results) in pairs.iter().zip(results) {
            let [low, high]: [__m256; 2] = bytemuck::cast(*pairs);
            // Lanes in the order [0 1 4 5 2 3 6 7] (the shuffle works within
            // 128-bit halves); `store` undoes it.
            let u = _mm256_shuffle_ps::<0b10_00_10_00>(low, high);
            let v = _mm256_shuffle_ps::<0b11_01_11_01>(low, high);
            let mut raw = self.level(&self.first, u, v);
            if let (Some((next, _)), Some(weight)) = (&self.second, weight) {
                let second = self.level(next, u, v);
                for c in 0..4 {
                    raw[c] = mul_add(weight, _mm256_sub_ps(second[c], raw[c]), raw[c]);
                }
            }
            store(results, finish(raw));
        }
    }

    /// Bilinear on `level`, its texels read the way that pays for its size.
    #[inline]
    #[target_feature(enable = "avx2")]
    fn level(&self, level: &Level8<'_>, u: __m256, v: __m256) -> Raw8 {
        if level.gathers { self.bilinear::<true>(level, u, v) } else { self.bilinear::<false>(level, u, v) }
    }

    /// `taps::bilinear4` of eight lanes on `level`, raw units.
    #[target_feature(enable = "avx2")]
    fn bilinear<const GATHER: bool>(&self, level: &Level8<'_>, u: __m256, v: __m256) -> Raw8 {
        let half = _mm256_set1_ps(0.5);
        let x = texel_space(u, level.columns.size_f, half);
        let y = texel_space(v, level.rows.size_f, half);
        let (i0, j0) = (floor(x), floor(y));
        let a = _mm256_sub_ps(x, i0.float);
        let b = _mm256_sub_ps(y, j0.float);
        let (i0, j0) = (i0.shifted(self.offset[0]), j0.shifted(self.offset[1]));
        let [x0, x1] = wrap_pair(self.wrap.0, i0, &level.columns);
        let [y0, y1] = wrap_pair(self.wrap.1, j0, &level.rows);
        let [x0, x1] = [x0, x1].map(|x| column_offset(level.tile_log2, x));
        let [y0, y1] = [y0, y1].map(|y| row_offset(level.tile_log2, level.pitch, y));
        let t00 = self.fetch::<GATHER>(level, _mm256_add_epi32(x0, y0));
        let t10 = self.fetch::<GATHER>(level, _mm256_add_epi32(x1, y0));
        let t01 = self.fetch::<GATHER>(level, _mm256_add_epi32(x0, y1));
        let t11 = self.fetch::<GATHER>(level, _mm256_add_epi32(x1, y1));
        let mut out = t00;
        for c in 0..4 {
            let top = mul_add(a, _mm256_sub_ps(t10[c], t00[c]), t00[c]);
            let bottom = mul_add(a, _mm256_sub_ps(t11[c], t01[c]), t01[c]);
            out[c] = mul_add(b, _mm256_sub_ps(bottom, top), top);
        }
        out
    }

    /// The raw texels at `index` (offsets within the level) of eight lanes;
    /// an index outside the level reads 0, as the safe path's
    /// `OneLevel::texel` does.
    #[target_feature(enable = "avx2")]
    fn fetch<const GATHER: bool>(&self, level: &Level8<'_>, index: __m256i) -> Raw8 {
        // The lanes with 0 <= index < len (unsigned compare: negative
        // indices are huge), all bits set.
        let last = _mm256_sub_epi32(level.len, _mm256_set1_epi32(1));
        let inside = _mm256_cmpeq_epi32(_mm256_min_epu32(index, last), index);
        let texels = if GATHER {
            // SAFETY: the gather reads `words[index[k]]` only for the lanes
            // set in `inside`, where `0 <= index[k] < words.len()` (checked
            // just above; `len` is `words.len()`, at most `i32::MAX`, so the
            // signed index the instruction scales is the same value); the
            // other lanes keep 0 and read nothing. Each read is 4 bytes with
            // no alignment requirement (the texels are `[u8; 4]`), taken as a
            // little-endian word, the order `Rgba8::to_raw_lanes` decodes.
            // `words` is borrowed for the call.
            unsafe {
                _mm256_mask_i32gather_epi32::<4>(_mm256_setzero_si256(), level.words.as_ptr().cast(), index, inside)
            }
        } else {
            // Eight bounds-checked loads; out of range reads 0, as the
            // gather's mask does.
            let index: [u32; 8] = bytemuck::cast(index);
            bytemuck::cast(index.map(|i| level.words.get(i as usize).map_or(0, |&b| i32::from_le_bytes(b))))
        };
        let byte = _mm256_set1_epi32(0xff);
        let channel = |shift: i32| {
            // `_mm256_srl_epi32` takes its count from a register: one
            // function for every channel's shift.
            let shifted = _mm256_srl_epi32(texels, _mm_cvtsi32_si128(shift));
            _mm256_cvtepi32_ps(_mm256_and_si256(shifted, byte))
        };
        [channel(self.channels.red_shift), channel(8), channel(self.channels.blue_shift), channel(24)]
    }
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
        Wrap::Repeat => rem_euclid(tap, axis.size, axis.inv_size),
        Wrap::MirroredRepeat => fold(
            rem_euclid(tap, _mm256_add_epi32(axis.size, axis.size), _mm256_mul_ps(axis.inv_size, _mm256_set1_ps(0.5))),
            axis.size,
        ),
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
            let first = rem_euclid(tap, axis.size, axis.inv_size);
            [first, next_mod(first, axis.size)]
        }
        Wrap::MirroredRepeat => {
            let period = _mm256_add_epi32(axis.size, axis.size);
            let first = rem_euclid(tap, period, _mm256_mul_ps(axis.inv_size, _mm256_set1_ps(0.5)));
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
    let divisor = _mm256_set1_ps(255.0);
    raw.map(|c| _mm256_min_ps(_mm256_max_ps(_mm256_div_ps(c, divisor), _mm256_setzero_ps()), _mm256_set1_ps(1.0)))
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
    use crate::{BuildOptions, Layout, Linear, Rgba8, Sampler, Texture, Tiled, Wrap};
    use alloc::vec;
    use alloc::vec::Vec;

    /// Both paths on one small texture, every wrap mode without a border,
    /// bilinear and trilinear: bit for bit. Small enough for Miri
    /// (`cargo +nightly miri test --lib hw_gather` with `-C target-feature=+avx2`),
    /// which checks the gathers' reads against the borrowed slice.
    fn paths_agree<L: Layout>() {
        let (w, h) = (20, 12);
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
            for (s, lod) in [(Sampler::BILINEAR, 0.0), (Sampler::TRILINEAR, 1.3)] {
                let s = s.with_wrap(wrap_u, wrap_v).with_offset([1, -2]);
                let (mut fast, mut safe) = (vec![[0.0; 4]; uv.len()], vec![[1.0; 4]; uv.len()]);
                s.sample_batch_at_lod(t, &uv, lod, &mut fast).unwrap();
                super::with_safe_path(|| s.sample_batch_at_lod(t, &uv, lod, &mut safe)).unwrap();
                let bits = |x: &[[f32; 4]]| x.iter().map(|p| p.map(f32::to_bits)).collect::<Vec<_>>();
                assert_eq!(bits(&fast), bits(&safe), "{s:?} at {lod}");
            }
        }
    }

    #[test]
    fn the_hardware_path_equals_the_safe_path() {
        paths_agree::<Tiled>();
        paths_agree::<Linear>();
        paths_agree::<crate::TiledN<2>>();
    }
}

//! The texel fetch at hardware speed: AVX2's gather reads the four texels of
//! a tap in one instruction where the scalar path ([`OneLevel`]) makes four
//! loads and four lane moves. The crate's only `unsafe` is here, for two
//! reasons safe Rust cannot avoid: a gather takes a raw pointer, and a
//! function compiled for AVX2 (`#[target_feature]`) can only be called
//! from code without that feature once the CPU is known to have it.
//!
//! The rules this module keeps:
//!
//! * [`Gather`] is the proof that the CPU executes AVX2 (detected once at
//!   run time with the `std` feature, by the compiler where AVX2 is enabled
//!   at compile time), that a texel is one 32-bit word, and that every index
//!   into the storage fits an `i32`. It has private fields: only
//!   [`Gather::detect`] makes one.
//! * Every gather index is clamped to the slice it reads in the same
//!   function, before the gather, and the lanes the clamp moved read zero,
//!   exactly as the scalar loads do past the end (which no texture the crate
//!   builds or wraps reaches): the two paths return the same bits for every
//!   index (`tests/kernels.rs` holds them to each other).
//! * The batch loop is the same generic code as the scalar path's
//!   ([`ReaderBody`]), compiled a second time inside [`run_avx2`].
//!
//! [`OneLevel`]: super::taps::OneLevel
#![allow(unsafe_code)]
#![deny(unsafe_op_in_unsafe_fn)]

use super::taps::{LevelReader, ReaderBody, Source};
use crate::texel::Texel;
use core::arch::x86_64::{__m128i, _mm_and_si128, _mm_cmpeq_epi32, _mm_i32gather_epi32, _mm_min_epu32, _mm_set1_epi32};
use core::marker::PhantomData;

/// Proof that the hardware gather may run on this CPU for texels `T` of a
/// storage whose indices fit an `i32` (see the module's rules).
pub(crate) struct Gather<T> {
    _texel: PhantomData<fn() -> T>,
}

impl<T> Clone for Gather<T> {
    fn clone(&self) -> Self {
        *self
    }
}
impl<T> Copy for Gather<T> {}

impl<T: Texel> Gather<T> {
    /// The proof for `texels`, if this CPU has AVX2, `T` is one 32-bit word
    /// and `texels` has at most `i32::MAX` of them.
    #[inline]
    pub(crate) fn detect(texels: &[T]) -> Option<Self> {
        let fits = size_of::<T>() == 4 && i32::try_from(texels.len()).is_ok();
        (fits && has_avx2()).then_some(Gather { _texel: PhantomData })
    }

    /// Run `body` with the gather, in a function compiled for AVX2.
    #[inline]
    pub(crate) fn run(self, body: impl ReaderBody<T>) {
        #[cfg(test)]
        tests::GATHERED_RUNS.with(|runs| runs.set(runs.get() + 1));
        // SAFETY: `self` exists only where `has_avx2` held (see `detect`),
        // so the CPU executes the AVX2 code `run_avx2` is compiled to.
        unsafe { run_avx2(body, self) }
    }
}

/// Whether this thread's batches must take the scalar loads: always false
/// outside the crate's unit tests, which set it to hold the two paths to
/// each other bit for bit.
#[inline(always)]
pub(crate) fn scalar_only() -> bool {
    #[cfg(test)]
    {
        tests::SCALAR_ONLY.with(core::cell::Cell::get)
    }
    #[cfg(not(test))]
    {
        false
    }
}

/// Whether the CPU executes AVX2: known at compile time where it is
/// enabled, else asked once (the standard library caches the answer).
#[inline(always)]
fn has_avx2() -> bool {
    #[cfg(target_feature = "avx2")]
    {
        true
    }
    #[cfg(not(target_feature = "avx2"))]
    {
        std::is_x86_feature_detected!("avx2")
    }
}

/// `body`'s loop compiled for AVX2, its gathers inlined.
///
/// # Safety
///
/// The CPU must execute AVX2.
#[target_feature(enable = "avx2")]
unsafe fn run_avx2<T: Texel>(body: impl ReaderBody<T>, gather: Gather<T>) {
    body.run(gather);
}

impl<T: Texel> LevelReader<T> for Gather<T> {
    type Level<'a> = GatherLevel<'a, T>;
    #[inline(always)]
    fn level<'a>(&self, texels: &'a [T], offset: usize) -> GatherLevel<'a, T> {
        GatherLevel { texels: texels.get(offset..).unwrap_or(&[]), gather: *self }
    }
}

/// One level read by the gather: the storage from the level's first texel
/// on, as [`OneLevel`](super::taps::OneLevel).
#[derive(Clone, Copy)]
pub(crate) struct GatherLevel<'a, T> {
    texels: &'a [T],
    gather: Gather<T>,
}

impl<T: Texel> Source<T> for GatherLevel<'_, T> {
    #[inline(always)]
    fn texel(&self, _lane: usize, local: u32) -> T {
        self.texels.get(local as usize).copied().unwrap_or_else(T::zeroed)
    }

    #[inline(always)]
    fn raw4(&self, local: [u32; 4]) -> [[f32; 4]; 4] {
        let words = gather_words(self.gather, self.texels, local);
        // `Gather` exists only for 32-bit texels, so the cast holds; the
        // fallback keeps the function total.
        match bytemuck::try_cast::<[i32; 4], [T; 4]>(words) {
            Ok(texels) => T::to_raw_lanes(texels),
            Err(_) => T::to_raw_lanes([0, 1, 2, 3].map(|k| self.texel(k, local[k]))),
        }
    }
}

/// The 32-bit words `texels[local[k]]`, one hardware gather; indices past
/// the end read 0 (as [`GatherLevel::texel`] does).
#[inline(always)]
fn gather_words<T: Texel>(_proof: Gather<T>, texels: &[T], local: [u32; 4]) -> [i32; 4] {
    let Some(last) = texels.len().checked_sub(1) else {
        return [0; 4];
    };
    // `Gather` holds only for storage of at most `i32::MAX` texels.
    let last = last as u32 as i32;
    let index: __m128i = bytemuck::cast(local);
    // SAFETY: `_proof` shows the CPU executes AVX2 (and so SSE4.1). The
    // indices are clamped to `last`, the slice's last texel, as unsigned
    // values, so every lane reads `texels[i]` with `0 <= i <= last`, inside
    // the slice; `last` fits an `i32`, so the gather's signed indices are
    // those same non-negative values, and a 32-bit texel is 4 bytes, the
    // gather's scale. The gather has no alignment requirement.
    let words = unsafe {
        let clamped = _mm_min_epu32(index, _mm_set1_epi32(last));
        let inside = _mm_cmpeq_epi32(clamped, index);
        let words = _mm_i32gather_epi32::<4>(texels.as_ptr().cast::<i32>(), clamped);
        _mm_and_si128(words, inside)
    };
    bytemuck::cast(words)
}

#[cfg(test)]
mod tests {
    //! The hardware gather against the scalar loads, bit for bit, through
    //! every entry point whose loop it runs, on every 32-bit format, wrap
    //! mode, border, offset, level count and coordinate class (NaN,
    //! infinities, huge values, edges, the last texel).
    use crate::{
        Bgra8, BuildOptions, CubeTexture, Layout, Linear, R32F, Rgb10a2, Rgba8, Rgba8Srgb, Sampler, Texel, Texture,
        TextureArray, Tiled, Wrap,
    };
    use core::cell::Cell;
    use std::vec;
    use std::vec::Vec;

    std::thread_local! {
        pub(super) static SCALAR_ONLY: Cell<bool> = const { Cell::new(false) };
        /// How many batch loops this thread ran with the gather.
        pub(super) static GATHERED_RUNS: Cell<usize> = const { Cell::new(0) };
    }

    /// `f` with the scalar loads, then with the gather: the two results.
    /// Where the CPU has AVX2 the second run must have gathered, and the
    /// first must not have.
    fn both<R>(mut f: impl FnMut() -> R) -> (R, R) {
        let runs = || GATHERED_RUNS.with(Cell::get);
        SCALAR_ONLY.with(|s| s.set(true));
        let before = runs();
        let scalar = f();
        assert_eq!(runs(), before, "the scalar run gathered");
        SCALAR_ONLY.with(|s| s.set(false));
        let gathered = f();
        if std::is_x86_feature_detected!("avx2") {
            assert!(runs() > before, "the gather did not run");
        }
        (scalar, gathered)
    }

    struct Rng(u64);
    impl Rng {
        fn next(&mut self) -> u32 {
            self.0 ^= self.0 << 13;
            self.0 ^= self.0 >> 7;
            self.0 ^= self.0 << 17;
            (self.0 >> 16) as u32
        }
        fn unit(&mut self) -> f32 {
            self.next() as f32 / u32::MAX as f32
        }
    }

    /// Coordinates of every class: random in and around [0, 1], edges,
    /// texel centres of the last texel, NaN, infinities, huge values.
    fn coordinates(rng: &mut Rng, w: u32, h: u32) -> Vec<[f32; 2]> {
        let special =
            [0.0, 1.0, -0.0, f32::NAN, f32::INFINITY, f32::NEG_INFINITY, 1e30, -1e30, 16777216.0, 0.5, 1.0 - 1e-7];
        let mut uv = Vec::new();
        for &a in &special {
            for &b in &special {
                uv.push([a, b]);
            }
        }
        uv.push([(w as f32 - 0.5) / w as f32, (h as f32 - 0.5) / h as f32]);
        // Under Miri (which interprets every instruction) the special
        // coordinates alone.
        let random = if cfg!(miri) { 0 } else { 480 };
        while uv.len() < 121 + 1 + random {
            uv.push([rng.unit() * 6.0 - 2.5, rng.unit() * 6.0 - 2.5]);
        }
        uv
    }

    fn bits(out: &[[f32; 4]]) -> Vec<[u32; 4]> {
        out.iter().map(|p| p.map(f32::to_bits)).collect()
    }

    fn samplers() -> Vec<Sampler> {
        let wraps =
            [Wrap::Repeat, Wrap::MirroredRepeat, Wrap::ClampToEdge, Wrap::ClampToBorder, Wrap::MirrorClampToEdge];
        let mut all = Vec::new();
        for (k, &wrap_u) in wraps.iter().enumerate() {
            let wrap_v = wraps[(k + 2) % wraps.len()];
            for base in [Sampler::BILINEAR, Sampler::TRILINEAR] {
                let s = base.with_wrap(wrap_u, wrap_v).with_border([0.25, 0.5, 0.75, 1.0]);
                all.push(s);
                all.push(s.with_wrap(wrap_u, wrap_u).with_offset([-3, 2]).with_lod_bias(0.5));
            }
        }
        all
    }

    fn check_format<T: Texel, L: Layout>(texel: impl Fn(u32) -> T) {
        let mut rng = Rng(0x9e37_79b9_7f4a_7c15);
        let sizes: &[(u32, u32)] = if cfg!(miri) { &[(3, 5)] } else { &[(1, 1), (3, 5), (37, 19), (64, 64)] };
        for &(w, h) in sizes {
            let base: Vec<T> = (0..w * h).map(|_| texel(rng.next())).collect();
            let mut storage = vec![T::zeroed(); Texture::<T, L>::required_len(w, h)];
            let texture =
                Texture::<T, L>::build_with_layout(&base, w, h, w as usize, &mut storage, BuildOptions::default())
                    .unwrap();
            let uv = coordinates(&mut rng, w, h);
            let n = uv.len();
            let lods: Vec<f32> = (0..n).map(|k| [-1.0, 0.0, 0.5, 1.5, 3.0, 20.0][(k / 20) % 6]).collect();
            let ddx: Vec<[f32; 2]> = (0..n).map(|k| [0.3 / w as f32 * (k / 32) as f32, 0.0]).collect();
            let ddy: Vec<[f32; 2]> = (0..n).map(|k| [0.0, 0.2 / h as f32 * (k / 50) as f32]).collect();
            let quads: Vec<[[f32; 2]; 4]> = uv.chunks_exact(4).map(|q| [q[0], q[1], q[2], q[3]]).collect();
            for s in samplers().into_iter().take(if cfg!(miri) { 4 } else { usize::MAX }) {
                let mut out = vec![[0.0f32; 4]; n];
                let case = |name: &str| std::format!("{name} {w}x{h} {s:?}");
                let (a, b) = both(|| {
                    s.sample_batch(&texture, &uv, &mut out).unwrap();
                    bits(&out)
                });
                assert_eq!(a, b, "{}", case("sample_batch"));
                for lod in [-0.5, 0.0, 0.75, 1.5, 2.0, 9.0] {
                    let (a, b) = both(|| {
                        s.sample_batch_at_lod(&texture, &uv, lod, &mut out).unwrap();
                        bits(&out)
                    });
                    assert_eq!(a, b, "{} at {lod}", case("sample_batch_at_lod"));
                }
                let (a, b) = both(|| {
                    s.sample_lod_batch(&texture, &uv, &lods, &mut out).unwrap();
                    bits(&out)
                });
                assert_eq!(a, b, "{}", case("sample_lod_batch"));
                let (a, b) = both(|| {
                    s.sample_grad_batch(&texture, &uv, &ddx, &ddy, &mut out).unwrap();
                    bits(&out)
                });
                assert_eq!(a, b, "{}", case("sample_grad_batch"));
                let mut quad_out = vec![[[0.0f32; 4]; 4]; quads.len()];
                let (a, b) = both(|| {
                    s.sample_quad_batch(&texture, &quads, &mut quad_out).unwrap();
                    quad_out.iter().map(|q| bits(q)).collect::<Vec<_>>()
                });
                assert_eq!(a, b, "{}", case("sample_quad_batch"));
                let (a, b) = both(|| quads.iter().map(|q| bits(&s.sample_quad(&texture, *q))).collect::<Vec<_>>());
                assert_eq!(a, b, "{}", case("sample_quad"));
            }
        }
    }

    #[test]
    fn the_gather_runs_where_the_cpu_has_it() {
        let storage = [Rgba8([1, 2, 3, 4])];
        let detected = super::Gather::<Rgba8>::detect(&storage).is_some();
        assert_eq!(detected, std::is_x86_feature_detected!("avx2"));
        // Only 32-bit texels are gathered.
        assert!(super::Gather::<crate::Rgba32F>::detect(&[crate::Rgba32F([0.0; 4])]).is_none());
        assert!(super::Gather::<crate::R8>::detect(&[crate::R8(0)]).is_none());
    }

    #[test]
    fn gathered_words_are_the_stored_texels_and_zero_past_the_end() {
        let Some(gather) = super::Gather::<Rgba8>::detect(&[]) else {
            return; // no AVX2 here: nothing to compare
        };
        let texels: Vec<Rgba8> = (0..10u8).map(|k| Rgba8([k, k + 1, k + 2, k + 3])).collect();
        let word = |k: usize| i32::from_le_bytes(texels[k].0);
        for local in [[0, 1, 2, 3], [9, 0, 9, 5], [10, 9, u32::MAX, 1 << 31], [7, 11, 12, 0]] {
            let expected = local.map(|i| if (i as usize) < texels.len() { word(i as usize) } else { 0 });
            assert_eq!(super::gather_words(gather, &texels, local), expected, "{local:?}");
        }
        assert_eq!(super::gather_words(gather, &[], [0, 1, 2, 3]), [0; 4]);
    }

    #[test]
    fn the_gather_equals_the_scalar_loads_on_every_32_bit_format() {
        check_format::<Rgba8, Tiled>(|w| Rgba8(w.to_le_bytes()));
        if cfg!(miri) {
            return;
        }
        check_format::<Rgba8, Linear>(|w| Rgba8(w.to_le_bytes()));
        check_format::<Bgra8, Tiled>(|w| Bgra8(w.to_le_bytes()));
        check_format::<Rgba8Srgb, Linear>(|w| Rgba8Srgb(w.to_le_bytes()));
        check_format::<Rgb10a2, Tiled>(Rgb10a2);
        // Float texels, NaN and infinite ones among them.
        check_format::<R32F, Tiled>(|w| R32F(if w % 17 == 0 { f32::from_bits(w) } else { w as f32 / 1e9 }));
    }

    #[test]
    fn the_gather_equals_the_scalar_loads_through_arrays() {
        let (w, h, layers) = (19, 23, 3);
        let mut rng = Rng(7);
        let base: Vec<Rgba8> = (0..w * h * layers).map(|_| Rgba8(rng.next().to_le_bytes())).collect();
        let mut storage = vec![Rgba8::default(); Tiled::required_len(w, h) * layers as usize];
        let array =
            TextureArray::build(&base, w, h, layers, w as usize, &mut storage, BuildOptions::default()).unwrap();
        let uv = coordinates(&mut rng, w, h);
        let layer: Vec<f32> = (0..uv.len()).map(|k| (k / 64 % 3) as f32).collect();
        for s in samplers() {
            let mut out = vec![[0.0f32; 4]; uv.len()];
            let (a, b) = both(|| {
                s.sample_array_batch(&array, &uv, &layer, &mut out).unwrap();
                bits(&out)
            });
            assert_eq!(a, b, "sample_array_batch {s:?}");
        }
    }

    #[test]
    fn the_gather_equals_the_scalar_loads_through_cube_maps() {
        let size = 21;
        let mut rng = Rng(11);
        let base: Vec<Rgba8> = (0..size * size * 6).map(|_| Rgba8(rng.next().to_le_bytes())).collect();
        let mut storage = vec![Rgba8::default(); CubeTexture::<Rgba8, Tiled>::required_len(size, 1)];
        let cube = CubeTexture::build(&base, size, 1, size as usize, &mut storage, BuildOptions::default()).unwrap();
        // A sweep around the cube (runs on one face, as a rasteriser's rows
        // give them), then random directions and the special ones.
        let mut directions: Vec<[f32; 3]> = (0..800)
            .map(|k| {
                let (sin, cos) = (k as f32 * 0.01).sin_cos();
                [cos, 0.3 * sin - 0.1, sin]
            })
            .collect();
        directions.extend((0..200).map(|_| [rng.unit() * 2.0 - 1.0, rng.unit() * 2.0 - 1.0, rng.unit() * 2.0 - 1.0]));
        directions.extend([[0.0; 3], [f32::NAN, 1.0, 0.0], [f32::INFINITY, 0.0, 0.0], [1.0, 1.0, 1.0]]);
        let lods: Vec<f32> = (0..directions.len()).map(|k| (k / 40 % 5) as f32 * 0.75).collect();
        for s in [Sampler::BILINEAR, Sampler::TRILINEAR, Sampler::TRILINEAR.with_lod_bias(1.25)] {
            let mut out = vec![[0.0f32; 4]; directions.len()];
            let (a, b) = both(|| {
                s.sample_cube_batch(&cube, &directions, &mut out).unwrap();
                bits(&out)
            });
            assert_eq!(a, b, "sample_cube_batch {s:?}");
            let (a, b) = both(|| {
                s.sample_cube_lod_batch(&cube, &directions, &lods, &mut out).unwrap();
                bits(&out)
            });
            assert_eq!(a, b, "sample_cube_lod_batch {s:?}");
        }
    }
}

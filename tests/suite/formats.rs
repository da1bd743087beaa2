//! The formats beyond the first five (spec: "Formats"): every code decodes
//! by Vulkan's conversion formula, `code / (2^b - 1)` of the field where the
//! Vulkan format name puts it (the bit layouts are written here from the
//! names, not read from the crate); encodes back to itself; unit values
//! encode to the nearest code; and every entry point on every format equals
//! the reference (1e-5), keeps a constant, and is layout independent.
//! (Level averaging: `tests/suite/mip_generation.rs`; half floats: the `half`
//! unit tests, exhaustive.)

use crate::common::strategies::*;
use crate::common::*;
use mipfilter::*;
use proptest::prelude::*;
use proptest::test_runner::TestCaseError;

/// `(shift, bits)` of red, green, blue and alpha in the little-endian word.
type Fields = [Option<(u32, u32)>; 4];

/// What a missing channel reads as (Vulkan): 0 for colour, 1 for alpha.
fn substitute(c: usize) -> f32 {
    if c == 3 { 1.0 } else { 0.0 }
}

/// The decode of `word` by the fields: each channel `code / max` (an f64
/// quotient rounded to f32: the correctly rounded f32 quotient), the
/// others substituted.
fn formula(fields: Fields, word: u32) -> [f32; 4] {
    core::array::from_fn(|c| match fields[c] {
        Some((shift, bits)) => {
            let max = (1u64 << bits) - 1;
            (f64::from((word >> shift) & max as u32) / max as f64) as f32
        }
        None => substitute(c),
    })
}

/// Decode and round trip of `make(word)` for each of `words`, against the
/// fields ([`formula`]); then every one of those texels read through the
/// filters at its centre, where one texel has weight 1.
fn decodes_by_the_formula<T: Texel>(fields: Fields, make: impl Fn(u32) -> T, words: impl Iterator<Item = u32>) {
    let mut texels = Vec::new();
    let mut expected = Vec::new();
    for word in words {
        let texel = make(word);
        let got = texel.to_linear();
        let want = formula(fields, word);
        for c in 0..4 {
            assert_eq!(got[c], want[c], "{texel:?} channel {c}");
        }
        assert_eq!(T::from_linear(got), texel, "round trip of {texel:?}");
        texels.push(texel);
        expected.push(want);
    }
    assert!(!texels.is_empty());
    filters_at_texel_centres_return_the_decode(&texels, &expected);
}

/// Issue: nearest, bilinear and trilinear decoded unorm codes as
/// `code * f32(1/255)`, one ulp off the spec's `code / max` for 378 of 768
/// 8-bit decodes. At a texel's centre nearest and bilinear weigh that one
/// texel by 1, so every entry point, in the kernels and the reference, must
/// return exactly the formula's value, for every texel given (laid out 256
/// wide, rows padded to a power of two, so the centres are exact in f32).
fn filters_at_texel_centres_return_the_decode<T: Texel>(texels: &[T], expected: &[[f32; 4]]) {
    let width = 256usize.min(texels.len()).next_power_of_two();
    let height = texels.len().div_ceil(width).next_power_of_two();
    let mut base = texels.to_vec();
    base.resize(width * height, texels[texels.len() - 1]);
    let (w, h) = (width as u32, height as u32);
    let mut storage = vec![texels[0]; Texture::<T, Linear>::required_len(w, h)];
    let t = Texture::<T, Linear>::build_with_layout(&base, w, h, width, &mut storage, BuildOptions::default()).unwrap();
    let clamp = |s: Sampler| s.with_wrap(Wrap::ClampToEdge, Wrap::ClampToEdge);
    let uv: Vec<[f32; 2]> = (0..texels.len())
        .map(|k| [((k % width) as f32 + 0.5) / w as f32, ((k / width) as f32 + 0.5) / h as f32])
        .collect();
    let bits = |c: [f32; 4]| c.map(f32::to_bits);
    let mut out = vec![[0.0; 4]; uv.len()];
    let zero = vec![[0.0; 2]; uv.len()];
    for s in [clamp(Sampler::NEAREST), clamp(Sampler::BILINEAR), clamp(Sampler::TRILINEAR)] {
        s.sample_batch(&t, &uv, Lods::Base, &mut out).unwrap();
        let batch = out.clone();
        s.sample_batch(&t, &uv, Lods::Uniform(0.0), &mut out).unwrap();
        let at_lod = out.clone();
        s.sample_batch(&t, &uv, Lods::Grad(&zero, &zero), &mut out).unwrap();
        for (k, want) in expected.iter().enumerate() {
            let [u, v] = uv[k];
            let what = format!("{:?} at texel {k} ({:?}), {:?}", texels[k], want, s.mag_filter());
            assert_eq!(bits(s.sample(&t, [u, v], Lod::Base)), bits(*want), "sample: {what}");
            assert_eq!(bits(reference::sample(&s, &t, u, v)), bits(*want), "reference: {what}");
            assert_eq!(bits(batch[k]), bits(*want), "sample_batch: {what}");
            assert_eq!(bits(at_lod[k]), bits(*want), "sample_batch_at_lod: {what}");
            assert_eq!(bits(out[k]), bits(*want), "sample_grad_batch: {what}");
        }
    }
}

/// The 8-bit formats and `D16`, every code of every channel.
#[test]
fn eight_bit_and_depth_formats_decode_exactly_through_the_filters() {
    let rgba8: Fields = [Some((0, 8)), Some((8, 8)), Some((16, 8)), Some((24, 8))];
    // Byte k in every channel, the channels rotated so each sees every code.
    let words = (0..256u32).map(|k| k | ((k + 85) & 255) << 8 | ((k + 170) & 255) << 16 | ((255 - k) << 24));
    decodes_by_the_formula(rgba8, |w| Rgba8(w.to_le_bytes()), words);
    let r8: Fields = [Some((0, 8)), None, None, None];
    decodes_by_the_formula(r8, |w| R8(w as u8), 0..256);
    let d16: Fields = [Some((0, 16)), None, None, None];
    decodes_by_the_formula(d16, |w| D16(w as u16), 0..65_536);
    // sRGB alpha is unorm: its decode goes through the same division.
    let alphas: Vec<Rgba8Srgb> = (0..256u32).map(|a| Rgba8Srgb([a as u8, 0, 255, a as u8])).collect();
    let expected: Vec<[f32; 4]> = alphas
        .iter()
        .map(|t| {
            let linear = t.to_linear();
            [linear[0], linear[1], linear[2], (f64::from(t.0[3]) / 255.0) as f32]
        })
        .collect();
    filters_at_texel_centres_return_the_decode(&alphas, &expected);
}

/// Every 16-bit word (words with bits outside the fields are not texels).
fn all_words(fields: Fields) -> impl Iterator<Item = u32> {
    let used: u32 = fields.iter().flatten().map(|&(shift, bits)| ((1u32 << bits) - 1) << shift).fold(0, |a, m| a | m);
    (0..=u32::from(u16::MAX)).filter(move |w| w & !used == 0)
}

#[test]
fn sixteen_bit_formats_decode_every_code_by_the_formula() {
    let rgb565: Fields = [Some((11, 5)), Some((5, 6)), Some((0, 5)), None];
    decodes_by_the_formula(rgb565, |w| Rgb565(w as u16), all_words(rgb565));
    let rgba4444: Fields = [Some((12, 4)), Some((8, 4)), Some((4, 4)), Some((0, 4))];
    decodes_by_the_formula(rgba4444, |w| Rgba4444(w as u16), all_words(rgba4444));
    let rgba5551: Fields = [Some((11, 5)), Some((6, 5)), Some((1, 5)), Some((0, 1))];
    decodes_by_the_formula(rgba5551, |w| Rgba5551(w as u16), all_words(rgba5551));
    let r16: Fields = [Some((0, 16)), None, None, None];
    decodes_by_the_formula(r16, |w| R16(w as u16), all_words(r16));
    // R8G8: byte 0 is red.
    let rg8: Fields = [Some((0, 8)), Some((8, 8)), None, None];
    decodes_by_the_formula(rg8, |w| Rg8([w as u8, (w >> 8) as u8]), all_words(rg8));
}

#[test]
fn wide_formats_decode_by_the_formula() {
    // A2B10G10R10: red in the low ten bits. Every code of each channel with
    // the others random, and random words.
    let fields: Fields = [Some((0, 10)), Some((10, 10)), Some((20, 10)), Some((30, 2))];
    let mut rng = SplitMix(7);
    let mut words: Vec<u32> = (0..200_000).map(|_| (rng.unit() * 4_294_967_295.0) as u32).collect();
    for (shift, bits) in fields.iter().flatten() {
        for code in 0..(1u32 << bits) {
            let others = (rng.unit() * 4_294_967_295.0) as u32 & !(((1 << bits) - 1) << shift);
            words.push(others | (code << shift));
        }
    }
    decodes_by_the_formula(fields, Rgb10a2, words.iter().copied());
    // B8G8R8A8: byte 0 is blue, byte 2 red.
    let fields: Fields = [Some((16, 8)), Some((8, 8)), Some((0, 8)), Some((24, 8))];
    decodes_by_the_formula(fields, |w| Bgra8(w.to_le_bytes()), words.iter().copied());
}

/// The sRGB BGRA format decodes as sRGB RGBA with red and blue swapped, and
/// averages levels alike.
#[test]
fn bgra_srgb_is_rgba_srgb_swizzled() {
    let mut rng = SplitMix(11);
    for _ in 0..100_000 {
        let bytes = [0, 1, 2, 3].map(|_| (rng.unit() * 255.0).round() as u8);
        let [b, g, r, a] = bytes;
        assert_eq!(Bgra8Srgb(bytes).to_linear(), Rgba8Srgb([r, g, b, a]).to_linear());
        let linear = Rgba8Srgb([r, g, b, a]).to_linear();
        assert_eq!(Bgra8Srgb::from_linear(linear), Bgra8Srgb(bytes));
    }
    let base: Vec<[u8; 4]> = (0..7 * 5).map(|_| [0, 1, 2, 3].map(|_| (rng.unit() * 255.0) as u8)).collect();
    let swapped = |t: [u8; 4]| [t[2], t[1], t[0], t[3]];
    let mut bgra = Owned::from_base::<Tiled>(base.iter().map(|&t| Bgra8Srgb(t)).collect(), 7, 5);
    let mut rgba = Owned::from_base::<Tiled>(base.iter().map(|&t| Rgba8Srgb(swapped(t))).collect(), 7, 5);
    let (bgra, rgba) = (bgra.build::<Tiled>(BuildOptions::default()), rgba.build::<Tiled>(BuildOptions::default()));
    for level in 0..bgra.level_count() {
        let size = bgra.geometry().level(level).unwrap();
        for y in 0..size.height {
            for x in 0..size.width {
                assert_eq!(swapped(bgra.texel(level, x, y).unwrap().0), rgba.texel(level, x, y).unwrap().0);
            }
        }
    }
}

/// Unit values encode to the nearest code (halves up), out-of-range values
/// saturate, NaN encodes as 0.
#[test]
fn encoding_rounds_to_the_nearest_code() {
    let mut rng = SplitMix(3);
    let nearest = |x: f32, max: u32| (f64::from(x.clamp(0.0, 1.0)) * f64::from(max) + 0.5).floor() as u32;
    for _ in 0..100_000 {
        let v = [0, 1, 2, 3].map(|_| rng.unit() * 1.2 - 0.1);
        let t = Rgb565::from_linear(v).0;
        assert_eq!(
            [t >> 11, (t >> 5) & 63, t & 31].map(u32::from),
            [nearest(v[0], 31), nearest(v[1], 63), nearest(v[2], 31)]
        );
        let t = Rgb10a2::from_linear(v).0;
        assert_eq!(
            [t & 1023, (t >> 10) & 1023, (t >> 20) & 1023, t >> 30],
            [nearest(v[0], 1023), nearest(v[1], 1023), nearest(v[2], 1023), nearest(v[3], 3)]
        );
        assert_eq!(u32::from(R16::from_linear(v).0), nearest(v[0], 65_535));
    }
    assert_eq!(Rgba4444::from_linear([f32::NAN, 2.0, -1.0, 0.5]), Rgba4444(0x0f08));
}

/// The formats of this file, numbered for the property tests.
const FORMATS: u8 = 9;

macro_rules! for_new_format {
    ($format:expr, $check:ident ( $($arg:expr),* )) => {
        match $format {
            0 => $check::<Bgra8>($($arg),*),
            1 => $check::<Bgra8Srgb>($($arg),*),
            2 => $check::<Rg8>($($arg),*),
            3 => $check::<R16>($($arg),*),
            4 => $check::<Rgb565>($($arg),*),
            5 => $check::<Rgba4444>($($arg),*),
            6 => $check::<Rgba5551>($($arg),*),
            7 => $check::<Rgb10a2>($($arg),*),
            _ => $check::<Rgba16F>($($arg),*),
        }
    };
}

/// Every entry point against the reference; a constant texture gives its
/// constant everywhere. (Both layouts agreeing bit for bit, spec section 8
/// item 9, is `tests/suite/properties.rs`'s, for every format: instantiating every
/// entry point a second time here would double this binary's build.)
fn format_samples_like_the_reference<T: TestTexel>(
    w: u32,
    h: u32,
    seed: u64,
    s: Sampler,
    queries: &[Query],
) -> Result<(), TestCaseError> {
    let mut tiled = Owned::<T>::random::<Tiled>(w, h, seed);
    every_entry_point_matches_reference(&tiled.build::<Tiled>(BuildOptions::default()), s, queries)?;
    let texel = T::from_unit([0.3, 0.6, 0.9, 0.5]);
    let expected = texel.to_linear();
    let s = s.with_border(expected);
    let mut constant = Owned::<T>::from_fn::<Tiled>(w, h, |_, _| texel);
    let constant = constant.build::<Tiled>(BuildOptions::default());
    for q in queries {
        for got in
            [s.sample(&constant, [q.u, q.v], Lod::At(q.lod)), s.sample(&constant, [q.u, q.v], Lod::Grad(q.ddx, q.ddy))]
        {
            for c in 0..4 {
                prop_assert!((got[c] - expected[c]).abs() <= 1e-6, "{}: {got:?} vs {expected:?}", T::NAME);
            }
        }
    }
    Ok(())
}

proptest! {
    #![proptest_config(config(192))]
    #[test]
    fn every_format_samples_like_the_reference(
        w in dimension(), h in dimension(), format in 0..FORMATS, seed in any::<u64>(),
        s in sampler(), queries in prop::collection::vec(query(), 1..8)
    ) {
        for_new_format!(format, format_samples_like_the_reference(w, h, seed, s, &queries))?;
    }
}

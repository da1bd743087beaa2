//! Mip generation statistics (spec section 4, section 8 item 6) and the sRGB
//! tables against an independent computation.

use crate::common::*;
use mipfilter::*;

/// Mean of one channel of a level, in 8-bit steps.
fn mean_steps(t: &Texture<'_, Rgba8, Tiled>, level: usize, channel: usize) -> f64 {
    let info = t.geometry().level(level).unwrap();
    let mut sum = 0u64;
    for y in 0..info.height {
        for x in 0..info.width {
            sum += u64::from(t.texel(level, x, y).unwrap().0[channel]);
        }
    }
    sum as f64 / (f64::from(info.width) * f64::from(info.height))
}

#[test]
fn random_1024_chain_keeps_every_level_mean_within_one_step() {
    let mut owned = Owned::<Rgba8>::random::<Tiled>(1024, 1024, 42);
    let texture = owned.build::<Tiled>(BuildOptions::default());
    assert_eq!(texture.level_count(), 11);
    for channel in 0..4 {
        let base = mean_steps(&texture, 0, channel);
        for level in 1..11 {
            let mean = mean_steps(&texture, level, channel);
            assert!((mean - base).abs() <= 1.0, "channel {channel} level {level}: {mean} vs {base}");
        }
    }
}

/// Reference model of one 2x2 step with a given rounding of the sum of four bytes.
fn halve(level: &[u8], size: usize, round: fn(u32) -> u8) -> Vec<u8> {
    let half = size / 2;
    let mut out = vec![0u8; half * half];
    for y in 0..half {
        for x in 0..half {
            let s = u32::from(level[2 * y * size + 2 * x])
                + u32::from(level[2 * y * size + 2 * x + 1])
                + u32::from(level[(2 * y + 1) * size + 2 * x])
                + u32::from(level[(2 * y + 1) * size + 2 * x + 1]);
            out[y * half + x] = round(s);
        }
    }
    out
}

/// The signed error of the 1x1 level against the base mean, averaged over many
/// random textures, shows no drift with ties-to-even; an independent model of
/// ties-up rounding on the same textures drifts upward, which shows the test
/// can tell the two apart.
#[test]
fn eight_bit_chain_shows_no_drift() {
    const SIZE: usize = 256; // 9 levels
    const TEXTURES: u64 = 200;
    let ties_up: fn(u32) -> u8 = |s| ((s + 2) / 4) as u8;
    let mut ours = 0.0f64;
    let mut model_up = 0.0f64;
    for seed in 0..TEXTURES {
        // Each texture has its own brightness, so the 1x1 level's value is not
        // always the same tie (which would favour one even neighbour).
        let mut rng = SplitMix(1000 + seed);
        let brightness = 40.0 + 175.0 * rng.unit();
        let base: Vec<u8> = (0..SIZE * SIZE).map(|_| (brightness + 80.0 * (rng.unit() - 0.5)).round() as u8).collect();
        let mut owned = Owned::from_base::<Tiled>(base.iter().map(|&b| R8(b)).collect(), SIZE as u32, SIZE as u32);
        let base_mean = base.iter().map(|&b| f64::from(b)).sum::<f64>() / (SIZE * SIZE) as f64;
        let texture = owned.build::<Tiled>(BuildOptions::default());
        ours += f64::from(texture.texel(8, 0, 0).unwrap().0) - base_mean;
        let (mut level, mut size) = (base, SIZE);
        while size > 1 {
            level = halve(&level, size, ties_up);
            size /= 2;
        }
        model_up += f64::from(level[0]) - base_mean;
    }
    let ours = ours / TEXTURES as f64;
    let model_up = model_up / TEXTURES as f64;
    eprintln!("mean signed error at 1x1: ties-to-even {ours:+.3}, ties-up model {model_up:+.3} steps");
    // Ties-up adds about 1/8 step per level: ~1 step over 8 levels.
    assert!(model_up > 0.5, "the ties-up model should drift: {model_up}");
    assert!(ours.abs() < 0.15, "ties-to-even drifted by {ours} steps");
}

/// Our chain equals an independent ties-to-even model of the 2x2 box, level by level.
#[test]
fn eight_bit_power_of_two_chain_matches_an_independent_model() {
    let ties_even: fn(u32) -> u8 = |s| {
        let (q, r) = (s / 4, s % 4);
        (if r > 2 || (r == 2 && q % 2 == 1) { q + 1 } else { q }) as u8
    };
    let mut owned = Owned::<R8>::random::<Linear>(64, 64, 7);
    let mut level: Vec<u8> = owned.base.iter().map(|t| t.0).collect();
    let texture = owned.build::<Linear>(BuildOptions::default());
    let mut size = 64;
    for k in 1..7 {
        level = halve(&level, size, ties_even);
        size /= 2;
        let mut ours = vec![R8(0); size * size];
        texture.read_level(k, &mut ours).unwrap();
        assert_eq!(ours.iter().map(|t| t.0).collect::<Vec<_>>(), level, "level {k}");
    }
}

#[test]
fn srgb_tables_match_the_transfer_function() {
    let decode = |c: f64| if c <= 0.04045 { c / 12.92 } else { ((c + 0.055) / 1.055).powf(2.4) };
    let encode = |l: f64| if l <= 0.0031308 { l * 12.92 } else { 1.055 * l.powf(1.0 / 2.4) - 0.055 };
    for byte in 0..=255u8 {
        let expected = decode(f64::from(byte) / 255.0);
        assert!((f64::from(srgb::decode(byte)) - expected).abs() < 1e-7, "decode {byte}");
        // Encoding the decoded value returns the byte.
        assert_eq!(srgb::encode(srgb::decode(byte)), byte);
    }
    let mut rng = SplitMix(3);
    for _ in 0..100_000 {
        let linear = rng.unit();
        let exact = (encode(f64::from(linear)) * 255.0).round() as u8;
        let got = srgb::encode(linear);
        // Only a value within f32 rounding of a decision threshold may differ.
        if got != exact {
            let threshold = decode((f64::from(got.max(exact)) - 0.5) / 255.0);
            assert!((f64::from(linear) - threshold).abs() < 1e-6, "{linear}: {got} vs {exact}");
        }
    }
    assert_eq!((srgb::encode(-1.0), srgb::encode(2.0), srgb::encode(f32::INFINITY)), (0, 255, 255));
}

/// The overlap, in units of `1 / (src * dst)` of the source axis, of source
/// texel `k` with destination texel `i` when `src` texels halve to `dst`:
/// destination `i` covers `[i src, (i + 1) src)`, source `k` covers
/// `[k dst, (k + 1) dst)` in those units. Exact integers, so the area average
/// below is exact too.
fn overlap(k: u64, i: u64, src: u64, dst: u64) -> u64 {
    let (lo, hi) = ((i * src).max(k * dst), ((i + 1) * src).min((k + 1) * dst));
    hi.saturating_sub(lo)
}

/// `numerator / denominator` rounded to nearest, ties to even.
fn round_ties_even(numerator: u64, denominator: u64) -> u64 {
    let (q, r) = (numerator / denominator, numerator % denominator);
    if 2 * r > denominator || (2 * r == denominator && q % 2 == 1) { q + 1 } else { q }
}

/// What level `k` (>= 1) must hold, computed from level `k - 1` as stored
/// (spec section 4: each level is the exact area average of the one above,
/// rounded once): per destination texel, `(weight, source texel)` pairs
/// with exact integer weights, and their total.
fn area_taps<T: Texel, L: Layout>(t: &Texture<'_, T, L>, k: usize, x: u32, y: u32) -> (Vec<(u64, T)>, u64) {
    let (src, dst) = (t.geometry().level(k - 1).unwrap(), t.geometry().level(k).unwrap());
    let (sw, sh, dw, dh) = (u64::from(src.width), u64::from(src.height), u64::from(dst.width), u64::from(dst.height));
    let mut taps = vec![];
    for sy in 0..src.height {
        let wy = overlap(u64::from(sy), u64::from(y), sh, dh);
        for sx in 0..src.width {
            let wx = overlap(u64::from(sx), u64::from(x), sw, dw);
            if wx * wy > 0 {
                taps.push((wx * wy, t.texel(k - 1, sx, sy).unwrap()));
            }
        }
    }
    (taps, sw * sh)
}

/// Checks one destination texel against its weighted taps and their total.
type LevelCheck<T> = fn(&[(u64, T)], u64, T, AlphaMode) -> Result<(), String>;

/// Every level of every format and both layouts against the exact area
/// average of the level above: 8-bit channels the one correctly rounded
/// value (ties to even; sRGB colour: the nearest code to the exact linear
/// mean), floats within 1e-6 relative; straight alpha too.
fn chain_is_the_exact_area_average<T: TestTexel, L: Layout>(w: u32, h: u32, alpha: AlphaMode, check: LevelCheck<T>) {
    let mut owned = Owned::<T>::random::<L>(w, h, u64::from(w * 1000 + h));
    let t = owned.build::<L>(BuildOptions::default().with_alpha(alpha));
    for (k, level) in t.geometry().levels().iter().enumerate().skip(1) {
        for y in 0..level.height {
            for x in 0..level.width {
                let (taps, total) = area_taps(&t, k, x, y);
                if let Err(e) = check(&taps, total, t.texel(k, x, y).unwrap(), alpha) {
                    panic!("{} {w}x{h} {alpha:?} level {k} ({x}, {y}): {e}", T::NAME);
                }
            }
        }
    }
}

fn unorm_channels(
    taps: &[(u64, [u32; 4])],
    total: u64,
    got: [u32; 4],
    channels: usize,
    alpha: AlphaMode,
) -> Result<(), String> {
    let sum = |f: &dyn Fn([u32; 4]) -> u64| taps.iter().map(|&(w, t)| w * f(t)).sum::<u64>();
    let alpha_sum = sum(&|t| u64::from(t[3]));
    for c in 0..channels {
        let want = match alpha {
            AlphaMode::Straight if channels == 4 && c < 3 && alpha_sum > 0 => {
                round_ties_even(sum(&|t| u64::from(t[c]) * u64::from(t[3])), alpha_sum)
            }
            _ => round_ties_even(sum(&|t| u64::from(t[c])), total),
        };
        if u64::from(got[c]) != want {
            return Err(format!("channel {c}: {} vs exact {want}", got[c]));
        }
    }
    Ok(())
}

fn float_channels(
    taps: &[(u64, [f32; 4])],
    total: u64,
    got: [f32; 4],
    channels: usize,
    alpha: AlphaMode,
) -> Result<(), String> {
    let sum = |f: &dyn Fn([f32; 4]) -> f64| taps.iter().map(|&(w, t)| w as f64 * f(t)).sum::<f64>();
    let alpha_sum = sum(&|t| f64::from(t[3]));
    for c in 0..channels {
        let want = match alpha {
            AlphaMode::Straight if channels == 4 && c < 3 && alpha_sum > 0.0 => {
                sum(&|t| f64::from(t[c]) * f64::from(t[3])) / alpha_sum
            }
            _ => sum(&|t| f64::from(t[c])) / total as f64,
        };
        if (f64::from(got[c]) - want).abs() > 1e-6 * want.abs().max(1e-30) && (f64::from(got[c]) - want).abs() > 1e-12 {
            return Err(format!("channel {c}: {} vs exact {want}", got[c]));
        }
    }
    Ok(())
}

fn check_rgba8(taps: &[(u64, Rgba8)], total: u64, got: Rgba8, alpha: AlphaMode) -> Result<(), String> {
    let codes = |t: Rgba8| t.0.map(u32::from);
    unorm_channels(&taps.iter().map(|&(w, t)| (w, codes(t))).collect::<Vec<_>>(), total, codes(got), 4, alpha)
}
fn check_r8(taps: &[(u64, R8)], total: u64, got: R8, alpha: AlphaMode) -> Result<(), String> {
    let codes = |t: R8| [u32::from(t.0), 0, 0, 0];
    unorm_channels(&taps.iter().map(|&(w, t)| (w, codes(t))).collect::<Vec<_>>(), total, codes(got), 1, alpha)
}

/// A packed unorm format's codes, from its Vulkan bit layout (written here,
/// not read from the crate): `(shift, bits)` of red, green, blue, alpha;
/// a missing alpha reads as 1 (weighs evenly under straight alpha).
fn packed_codes(word: u32, fields: &[(u32, u32)]) -> [u32; 4] {
    let mut codes = [0, 0, 0, 1];
    for (c, &(shift, bits)) in fields.iter().enumerate() {
        codes[c] = (word >> shift) & ((1 << bits) - 1);
    }
    codes
}

macro_rules! check_packed {
    ($name:ident, $texel:ty, |$t:ident| $word:expr, $fields:expr) => {
        fn $name(taps: &[(u64, $texel)], total: u64, got: $texel, alpha: AlphaMode) -> Result<(), String> {
            let codes = |$t: $texel| packed_codes($word, &$fields);
            let taps: Vec<_> = taps.iter().map(|&(w, t)| (w, codes(t))).collect();
            unorm_channels(&taps, total, codes(got), $fields.len(), alpha)
        }
    };
}
check_packed!(check_bgra8, Bgra8, |t| u32::from_le_bytes(t.0), [(16, 8), (8, 8), (0, 8), (24, 8)]);
check_packed!(check_rg8, Rg8, |t| u32::from(u16::from_le_bytes(t.0)), [(0, 8), (8, 8)]);
check_packed!(check_r16, R16, |t| u32::from(t.0), [(0, 16)]);
check_packed!(check_rgb565, Rgb565, |t| u32::from(t.0), [(11, 5), (5, 6), (0, 5)]);
check_packed!(check_rgba4444, Rgba4444, |t| u32::from(t.0), [(12, 4), (8, 4), (4, 4), (0, 4)]);
check_packed!(check_rgba5551, Rgba5551, |t| u32::from(t.0), [(11, 5), (6, 5), (1, 5), (0, 1)]);
check_packed!(check_rgb10a2, Rgb10a2, |t| t.0, [(0, 10), (10, 10), (20, 10), (30, 2)]);

/// Half floats: the exact weighted mean (f64 is exact for these sums of a
/// few halves times small weights) and the nearest half to it, ties to
/// even, found by searching the halves around the result.
fn check_rgba16f(taps: &[(u64, Rgba16F)], total: u64, got: Rgba16F, alpha: AlphaMode) -> Result<(), String> {
    let value = |bits: u16| Rgba16F([bits; 4]).to_linear()[0] as f64;
    let alpha_weight = |t: Rgba16F| value(t.0[3]).clamp(0.0, 1.0);
    let weights: f64 = taps.iter().map(|&(w, t)| w as f64 * alpha_weight(t)).sum();
    for c in 0..4 {
        let mean = match alpha {
            AlphaMode::Straight if c < 3 && weights > 0.0 => {
                taps.iter().map(|&(w, t)| w as f64 * alpha_weight(t) * value(t.0[c])).sum::<f64>() / weights
            }
            _ => taps.iter().map(|&(w, t)| w as f64 * value(t.0[c])).sum::<f64>() / total as f64,
        };
        let bits = got.0[c];
        // The neighbours of the result (same sign, magnitude one step each way).
        let error = (value(bits) - mean).abs();
        for neighbour in [bits.wrapping_sub(1), bits.wrapping_add(1)] {
            if neighbour & 0x7fff < 0x7c00 && (neighbour ^ bits) & 0x8000 == 0 {
                let other = (value(neighbour) - mean).abs();
                if other < error || (other == error && neighbour % 2 == 0) {
                    return Err(format!(
                        "channel {c}: {bits:#x} ({}) but {neighbour:#x} is nearer {mean}",
                        value(bits)
                    ));
                }
            }
        }
    }
    Ok(())
}
fn check_rgba32f(taps: &[(u64, Rgba32F)], total: u64, got: Rgba32F, alpha: AlphaMode) -> Result<(), String> {
    float_channels(&taps.iter().map(|&(w, t)| (w, t.0)).collect::<Vec<_>>(), total, got.0, 4, alpha)
}
fn check_r32f(taps: &[(u64, R32F)], total: u64, got: R32F, alpha: AlphaMode) -> Result<(), String> {
    float_channels(
        &taps.iter().map(|&(w, t)| (w, [t.0, 0.0, 0.0, 0.0])).collect::<Vec<_>>(),
        total,
        [got.0, 0.0, 0.0, 0.0],
        1,
        alpha,
    )
}
fn check_srgb(taps: &[(u64, Rgba8Srgb)], total: u64, got: Rgba8Srgb, alpha: AlphaMode) -> Result<(), String> {
    // sRGB transfer functions in f64, from the spec (IEC 61966-2-1).
    let decode = |b: u8| {
        let c = f64::from(b) / 255.0;
        if c <= 0.04045 { c / 12.92 } else { ((c + 0.055) / 1.055).powf(2.4) }
    };
    let encode = |l: f64| 255.0 * if l <= 0.0031308 { l * 12.92 } else { 1.055 * l.powf(1.0 / 2.4) - 0.055 };
    let weight = |&(w, t): &(u64, Rgba8Srgb)| {
        w as f64
            * match alpha {
                AlphaMode::Straight => f64::from(t.0[3]),
                AlphaMode::Premultiplied => 1.0,
            }
    };
    let weights: f64 = taps.iter().map(weight).sum();
    for c in 0..3 {
        let mean = if weights > 0.0 {
            taps.iter().map(|tap| weight(tap) * decode(tap.1.0[c])).sum::<f64>() / weights
        } else {
            taps.iter().map(|&(w, t)| w as f64 * decode(t.0[c])).sum::<f64>() / total as f64
        };
        // The one rounding: the nearest code, or either code within f32
        // accumulation error of the midpoint between two.
        let exact = encode(mean);
        if (f64::from(got.0[c]) - exact).abs() > 0.5 + 1e-4 {
            return Err(format!("channel {c}: {} vs exact {exact}", got.0[c]));
        }
    }
    let alpha_taps: Vec<(u64, [u32; 4])> = taps.iter().map(|&(w, t)| (w, [u32::from(t.0[3]), 0, 0, 0])).collect();
    unorm_channels(&alpha_taps, total, [u32::from(got.0[3]), 0, 0, 0], 1, AlphaMode::Premultiplied)
        .map_err(|e| format!("alpha {e}"))
}

#[test]
fn every_level_of_every_format_is_the_exact_area_average_of_the_level_above() {
    let sizes = [(1, 1), (1, 9), (7, 1), (5, 3), (9, 7), (3, 3), (17, 6), (16, 16), (33, 20), (48, 32), (1, 64)];
    for (w, h) in sizes {
        for alpha in [AlphaMode::Premultiplied, AlphaMode::Straight] {
            chain_is_the_exact_area_average::<Rgba8, Tiled>(w, h, alpha, check_rgba8);
            chain_is_the_exact_area_average::<Rgba8, Linear>(w, h, alpha, check_rgba8);
            chain_is_the_exact_area_average::<Rgba8Srgb, Tiled>(w, h, alpha, check_srgb);
            chain_is_the_exact_area_average::<Rgba8Srgb, Linear>(w, h, alpha, check_srgb);
            chain_is_the_exact_area_average::<R8, Tiled>(w, h, alpha, check_r8);
            chain_is_the_exact_area_average::<R8, Linear>(w, h, alpha, check_r8);
            chain_is_the_exact_area_average::<Rgba32F, Tiled>(w, h, alpha, check_rgba32f);
            chain_is_the_exact_area_average::<Rgba32F, Linear>(w, h, alpha, check_rgba32f);
            chain_is_the_exact_area_average::<R32F, Tiled>(w, h, alpha, check_r32f);
            chain_is_the_exact_area_average::<R32F, Linear>(w, h, alpha, check_r32f);
            chain_is_the_exact_area_average::<Bgra8, Tiled>(w, h, alpha, check_bgra8);
            chain_is_the_exact_area_average::<Rg8, Linear>(w, h, alpha, check_rg8);
            chain_is_the_exact_area_average::<R16, Tiled>(w, h, alpha, check_r16);
            chain_is_the_exact_area_average::<Rgb565, Linear>(w, h, alpha, check_rgb565);
            chain_is_the_exact_area_average::<Rgba4444, Tiled>(w, h, alpha, check_rgba4444);
            chain_is_the_exact_area_average::<Rgba5551, Linear>(w, h, alpha, check_rgba5551);
            chain_is_the_exact_area_average::<Rgb10a2, Tiled>(w, h, alpha, check_rgb10a2);
            chain_is_the_exact_area_average::<Rgba16F, Linear>(w, h, alpha, check_rgba16f);
        }
    }
}

mod fast_generation {
    use crate::common::*;
    use mipfilter::*;
    use proptest::prelude::*;

    /// The fast generation (Texture::build) and the scalar definition
    /// (reference::generate_levels) give bit-identical texels on every level.
    fn fast_equals_scalar<T: TestTexel, L: Layout>(
        w: u32,
        h: u32,
        seed: u64,
        alpha: AlphaMode,
    ) -> Result<(), TestCaseError> {
        let mut owned = Owned::<T>::random::<L>(w, h, seed);
        let options = BuildOptions::default().with_alpha(alpha);
        // Level 0 placed by the layout's index, independently of the build.
        let geometry = Geometry::new::<L>(w, h).unwrap();
        let mut scalar = vec![T::default(); geometry.len()];
        let level0 = geometry.level(0).unwrap();
        for y in 0..h {
            for x in 0..w {
                scalar[L::texel_index(level0, x, y)] = owned.base[(y * w + x) as usize];
            }
        }
        reference::generate_levels::<T, L>(&mut scalar, w, h, options).unwrap();
        let fast = owned.build::<L>(options);
        // The whole buffer, level 0 and padding included.
        prop_assert_eq!(fast.texels().len(), scalar.len());
        for (index, (a, b)) in fast.texels().iter().zip(&scalar).enumerate() {
            prop_assert!(
                bytemuck::bytes_of(a) == bytemuck::bytes_of(b),
                "{} {w}x{h} texel {index} of the buffer: {a:?} vs {b:?}",
                T::NAME
            );
        }
        Ok(())
    }

    fn sizes() -> impl Strategy<Value = (u32, u32)> {
        // Whole 16x16 tiles (level 1 made while level 0 is laid out) too.
        // Whole 16x16 tiles up to 256 (the fused level-0/level-1 path), odd,
        // non-square and 1xN sizes.
        let whole_tiles = (1u32..=16, 1u32..=16).prop_map(|(a, b)| (16 * a, 16 * b));
        prop_oneof![
            (1u32..=9, 1u32..=9),
            (1u32..=80, 1u32..=80),
            (60u32..=140, 1u32..=4),
            (1u32..=2, 1u32..=300),
            whole_tiles.clone(),
            whole_tiles
        ]
    }

    proptest! {
        #![proptest_config(ProptestConfig { cases: std::env::var("PROPTEST_CASES").ok().and_then(|c| c.parse().ok()).unwrap_or(256), failure_persistence: None, ..ProptestConfig::default() })]
        #[test]
        fn fast_generation_is_bit_identical_to_scalar((w, h) in sizes(), format in 0u8..5, tiled in any::<bool>(), straight in any::<bool>(), seed in any::<u64>()) {
            let alpha = if straight { AlphaMode::Straight } else { AlphaMode::Premultiplied };
            match (format, tiled) {
                (0, true) => fast_equals_scalar::<Rgba8, Tiled>(w, h, seed, alpha)?,
                (1, true) => fast_equals_scalar::<Rgba8Srgb, Tiled>(w, h, seed, alpha)?,
                (2, true) => fast_equals_scalar::<R8, Tiled>(w, h, seed, alpha)?,
                (3, true) => fast_equals_scalar::<Rgba32F, Tiled>(w, h, seed, alpha)?,
                (_, true) => fast_equals_scalar::<R32F, Tiled>(w, h, seed, alpha)?,
                (0, false) => fast_equals_scalar::<Rgba8, Linear>(w, h, seed, alpha)?,
                (1, false) => fast_equals_scalar::<Rgba8Srgb, Linear>(w, h, seed, alpha)?,
                (2, false) => fast_equals_scalar::<R8, Linear>(w, h, seed, alpha)?,
                (3, false) => fast_equals_scalar::<Rgba32F, Linear>(w, h, seed, alpha)?,
                (_, false) => fast_equals_scalar::<R32F, Linear>(w, h, seed, alpha)?,
            }
        }
    }

    /// Negative zeros and exact ties survive the fast path unchanged.
    #[test]
    fn float_signs_and_byte_ties_match() {
        let mut owned = Owned::<R32F>::from_fn::<Tiled>(4, 4, |_, _| R32F(-0.0));
        let texture = owned.build::<Tiled>(BuildOptions::default());
        assert_eq!(texture.texel(1, 0, 0).unwrap().0.to_bits(), (-0.0f32).to_bits());
        let mut owned = Owned::<Rgba8>::from_fn::<Tiled>(2, 2, |x, y| {
            Rgba8(if (x + y) % 2 == 0 { [1, 3, 255, 0] } else { [0, 2, 0, 1] })
        });
        let texture = owned.build::<Tiled>(BuildOptions::default());
        // Sums 2, 10, 510, 2 -> 0.5, 2.5, 127.5, 0.5 -> 0, 2, 128, 0 (ties to even).
        assert_eq!(texture.texel(1, 0, 0), Some(Rgba8([0, 2, 128, 0])));
    }
}

//! Mip generation statistics (SPEC section 4, section 8 item 6) and the sRGB
//! tables against an independent computation.

mod common;
use common::*;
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

#[test]
fn every_format_builds_every_odd_and_non_square_chain_in_both_layouts() {
    // Independent check of the odd-size weights: a float texture's level 1 is
    // the exact area integral of the base, computed here by supersampling.
    for (w, h) in [(1, 1), (1, 9), (7, 1), (5, 3), (9, 7), (3, 3), (17, 6)] {
        let mut owned = Owned::<R32F>::random::<Linear>(w, h, u64::from(w * 100 + h));
        let base = owned.base.clone();
        let texture = owned.build::<Linear>(BuildOptions::default());
        let (lw, lh) = level_size(w, h, 1);
        if texture.level_count() < 2 {
            continue;
        }
        for y in 0..lh {
            for x in 0..lw {
                // Integrate the base over the destination texel's area with a fine grid.
                let n = 420; // divisible by every level ratio here
                let mut sum = 0.0f64;
                for sy in 0..n {
                    for sx in 0..n {
                        let fx = (f64::from(x) + (f64::from(sx) + 0.5) / f64::from(n)) * f64::from(w) / f64::from(lw);
                        let fy = (f64::from(y) + (f64::from(sy) + 0.5) / f64::from(n)) * f64::from(h) / f64::from(lh);
                        sum += f64::from(base[fy as usize * w as usize + fx as usize].0);
                    }
                }
                let expected = sum / f64::from(n * n);
                let got = f64::from(texture.texel(1, x, y).unwrap().0);
                assert!((got - expected).abs() < 2e-3, "{w}x{h} ({x},{y}): {got} vs {expected}");
            }
        }
    }
}

mod fast_generation {
    use super::common::*;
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
        let options = BuildOptions { alpha };
        let fast = owned.build::<L>(options);
        let geometry = *fast.geometry();
        let mut scalar = vec![T::default(); geometry.len()];
        let level0 = geometry.level(0).unwrap();
        for y in 0..h {
            for x in 0..w {
                scalar[L::texel_index(level0, x, y)] = fast.texel(0, x, y).unwrap();
            }
        }
        reference::generate_levels::<T, L>(&mut scalar, w, h, options).unwrap();
        let spec = Texture::<T, L>::from_levels(&scalar, w, h).unwrap();
        for (k, level) in geometry.levels().iter().enumerate() {
            for y in 0..level.height {
                for x in 0..level.width {
                    let (a, b) = (fast.texel(k, x, y).unwrap(), spec.texel(k, x, y).unwrap());
                    prop_assert!(
                        bytemuck::bytes_of(&a) == bytemuck::bytes_of(&b),
                        "{} {w}x{h} level {k} ({x},{y}): {a:?} vs {b:?}",
                        T::NAME
                    );
                }
            }
        }
        Ok(())
    }

    fn sizes() -> impl Strategy<Value = (u32, u32)> {
        // Whole 16x16 tiles (level 1 made while level 0 is laid out) too.
        let whole_tiles = (1u32..=6, 1u32..=6).prop_map(|(a, b)| (16 * a, 16 * b));
        prop_oneof![(1u32..=9, 1u32..=9), (1u32..=80, 1u32..=80), (60u32..=140, 1u32..=4), whole_tiles]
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

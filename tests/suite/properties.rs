//! spec section 8's properties (1 to 7, 9, 10) as proptest properties over
//! random sizes (1x1, 1xN, odd, non-square), every format, every wrap mode,
//! every filter and mip mode, and coordinates, LODs and derivatives that
//! include far-away values, exact edges, NaN and infinities.

use crate::common::strategies::*;
use crate::common::*;
use mipfilter::__testing::lod;
use mipfilter::*;
use proptest::prelude::*;
use proptest::test_runner::TestCaseError;

/// Every public sampling entry point for one query.
fn all_entry_points<T: Texel, L: Layout>(s: &Sampler, t: &Texture<'_, T, L>, q: &Query) -> [[f32; 4]; 6] {
    [
        s.sample(t, [q.u, q.v], Lod::Base),
        s.sample(t, [q.u, q.v], Lod::At(q.lod)),
        s.sample(t, [q.u, q.v], Lod::Grad(q.ddx, q.ddy)),
        s.sample(t, (t).to_uv([q.u * 7.0, q.v * 5.0]), Lod::Base),
        s.sample(t, (t).to_uv([q.u * 7.0, q.v * 5.0]), Lod::At(q.lod)),
        s.sample(t, (t).to_uv([q.u, q.v]), Lod::Grad((t).to_uv_derivative(q.ddx), (t).to_uv_derivative(q.ddy))),
    ]
}

/// How many formats `for_format!` numbers.
const FORMATS: u8 = 16;

/// Run `check::<T, Tiled>` for the format numbered `format`.
macro_rules! for_format {
    ($format:expr, $check:ident ( $($arg:expr),* )) => {
        match $format {
            0 => $check::<Rgba8>($($arg),*),
            1 => $check::<Rgba8Srgb>($($arg),*),
            2 => $check::<R8>($($arg),*),
            3 => $check::<Rgba32F>($($arg),*),
            4 => $check::<R32F>($($arg),*),
            5 => $check::<Bgra8>($($arg),*),
            6 => $check::<Bgra8Srgb>($($arg),*),
            7 => $check::<Rg8>($($arg),*),
            8 => $check::<R16>($($arg),*),
            9 => $check::<Rgb565>($($arg),*),
            10 => $check::<Rgba4444>($($arg),*),
            11 => $check::<Rgba5551>($($arg),*),
            12 => $check::<Rgb10a2>($($arg),*),
            13 => $check::<Rgba16F>($($arg),*),
            14 => $check::<D16>($($arg),*),
            _ => $check::<D32F>($($arg),*),
        }
    };
}

// ---- Property 1: a constant texture gives the same constant. ----

fn constant_in_constant_out<T: TestTexel>(
    w: u32,
    h: u32,
    value: [f32; 4],
    s: Sampler,
    queries: &[Query],
) -> Result<(), TestCaseError> {
    let texel = T::from_unit(value);
    let expected = texel.to_linear();
    // The border is the same constant, so ClampToBorder keeps it constant too.
    let s = s.with_border(expected);
    let mut owned = Owned::<T>::from_fn::<Tiled>(w, h, |_, _| texel);
    let texture = owned.build::<Tiled>(BuildOptions::default());
    for q in queries {
        for (k, got) in all_entry_points(&s, &texture, q).iter().enumerate() {
            for c in 0..4 {
                prop_assert!(
                    (got[c] - expected[c]).abs() <= 1e-6,
                    "{} entry {k}: {got:?} vs {expected:?} at {q:?}",
                    T::NAME
                );
            }
        }
    }
    Ok(())
}

proptest! {
    #![proptest_config(config(256))]
    #[test]
    fn p1_constant_texture_gives_the_constant(
        w in dimension(), h in dimension(), format in 0u8..FORMATS,
        value in [0.0f32..=1.0, 0.0f32..=1.0, 0.0f32..=1.0, 0.0f32..=1.0],
        s in sampler(), queries in prop::collection::vec(query(), 8)
    ) {
        for_format!(format, constant_in_constant_out(w, h, value, s, &queries))?;
    }
}

// ---- Property 2 (and 10): every result is finite and in the convex hull
// of the texels its footprint can touch: tests/suite/oracles.rs, where the hull
// comes from the independent model of the footprint. ----

// ---- Property 3: bilinear at a texel centre returns that texel. ----

fn centre_returns_texel<T: TestTexel>(
    w: u32,
    h: u32,
    seed: u64,
    wrap: usize,
    picks: &[(u32, u32)],
) -> Result<(), TestCaseError> {
    let mut owned = Owned::<T>::random::<Tiled>(w, h, seed);
    let texture = owned.build::<Tiled>(BuildOptions::default());
    let s = Sampler::BILINEAR.with_wrap(WRAPS[wrap], WRAPS[(wrap + 2) % 5]);
    for &(pi, pj) in picks {
        let (i, j) = (pi % w, pj % h);
        let expected = texture.texel(0, i, j).unwrap().to_linear();
        // Texel space: exact.
        let exact = reference::bilinear_texel_space(&s, &texture, 0, i as f32, j as f32);
        prop_assert_eq!(exact, expected);
        // Normalised coordinates: the centre (i + 0.5) / W, within its rounding.
        let got = s.sample(&texture, [(i as f32 + 0.5) / w as f32, (j as f32 + 0.5) / h as f32], Lod::Base);
        for c in 0..4 {
            prop_assert!((got[c] - expected[c]).abs() <= 1e-5, "{got:?} vs {expected:?}");
        }
    }
    Ok(())
}

proptest! {
    #![proptest_config(config(256))]
    #[test]
    fn p3_bilinear_at_a_texel_centre_is_the_texel(
        w in dimension(), h in dimension(), format in 0u8..FORMATS, seed in any::<u64>(), wrap in 0usize..5,
        picks in prop::collection::vec((any::<u32>(), any::<u32>()), 8)
    ) {
        for_format!(format, centre_returns_texel(w, h, seed, wrap, &picks))?;
    }
}

// ---- Property 4: bilinear reproduces an affine function. ----

proptest! {
    #![proptest_config(config(256))]
    #[test]
    fn p4_bilinear_reproduces_affine_functions(
        w in 2u32..=70, h in 2u32..=70,
        a in -1.0f32..1.0, b in -0.05f32..0.05, c in -0.05f32..0.05,
        points in prop::collection::vec((0.0f32..=1.0, 0.0f32..=1.0), 16)
    ) {
        let f = |x: f32, y: f32| a + b * x + c * y;
        let mut owned = Owned::<Rgba32F>::from_fn::<Tiled>(w, h, |i, j| {
            let value = f(i as f32, j as f32);
            Rgba32F([value, -value, 2.0 * value, 0.5])
        });
        let texture = owned.build::<Tiled>(BuildOptions::default());
        let s = Sampler::BILINEAR.with_wrap(Wrap::ClampToEdge, Wrap::ClampToEdge);
        for (px, py) in points {
            // An interior point: x in [0, W-1], y in [0, H-1] in texel space.
            let (x, y) = (px * (w - 1) as f32, py * (h - 1) as f32);
            let expected = f(x, y);
            let got = s.sample(&texture, texture.to_uv([x, y]), Lod::Base);
            prop_assert!((got[0] - expected).abs() <= 1e-5, "{got:?} vs {expected} at ({x}, {y})");
            prop_assert!((got[1] + expected).abs() <= 1e-5);
            prop_assert!((got[2] - 2.0 * expected).abs() <= 2e-5);
            prop_assert_eq!(got[3], 0.5);
        }
    }
}

// ---- Property 5: Repeat is invariant to integer shifts. ----

fn repeat_shift_invariant<T: TestTexel>(
    w: u32,
    h: u32,
    seed: u64,
    mip: u32,
    points: &[(f32, f32, i32, i32, f32)],
) -> Result<(), TestCaseError> {
    let mut owned = Owned::<T>::random::<Tiled>(w, h, seed);
    let texture = owned.build::<Tiled>(BuildOptions::default());
    let s = sampler_from(mip * 4 + 3, 0, 0, [0.0; 4], 1.0);
    for &(u, v, ku, kv, lod) in points {
        let (shifted_u, shifted_v) = (u + ku as f32, v + kv as f32);
        // The shift is exact back to u (Sterbenz), so only x = u W - 0.5 rounds differently.
        let (back_u, back_v) = (shifted_u - ku as f32, shifted_v - kv as f32);
        let a = s.sample(&texture, [back_u, back_v], Lod::At(lod));
        let b = s.sample(&texture, [shifted_u, shifted_v], Lod::At(lod));
        // Rounding of the texel coordinate: a few ulps of |u| W.
        let scale = (shifted_u.abs() * w as f32).max(shifted_v.abs() * h as f32).max(1.0);
        let tolerance = 8.0 * f32::EPSILON * scale + 1e-6;
        for c in 0..4 {
            prop_assert!(
                (a[c] - b[c]).abs() <= tolerance,
                "{a:?} vs {b:?} (tolerance {tolerance}) at {u} {v} + {ku} {kv}"
            );
        }
    }
    Ok(())
}

proptest! {
    #![proptest_config(config(256))]
    #[test]
    fn p5_repeat_is_shift_invariant(
        w in dimension(), h in dimension(), format in 0u8..FORMATS, seed in any::<u64>(), mip in 0u32..3,
        points in prop::collection::vec((0.0f32..1.0, 0.0f32..1.0, -8i32..8, -8i32..8, -1.0f32..8.0), 8)
    ) {
        for_format!(format, repeat_shift_invariant(w, h, seed, mip, &points))?;
    }
}

// ---- Property 6: every level keeps the base's mean. ----

fn level_mean<T: Texel, L: Layout>(t: &Texture<'_, T, L>, level: usize) -> [f64; 4] {
    let info = t.geometry().level(level).unwrap();
    let mut sum = [0.0f64; 4];
    for y in 0..info.height {
        for x in 0..info.width {
            let c = t.texel(level, x, y).unwrap().to_linear();
            for k in 0..4 {
                sum[k] += f64::from(c[k]);
            }
        }
    }
    let n = f64::from(info.width) * f64::from(info.height);
    sum.map(|s| s / n)
}

fn means_are_kept<T: TestTexel>(w: u32, h: u32, seed: u64) -> Result<(), TestCaseError> {
    let mut owned = Owned::<T>::random::<Tiled>(w, h, seed);
    let texture = owned.build::<Tiled>(BuildOptions::default());
    let base = level_mean(&texture, 0);
    for level in 1..texture.level_count() {
        let mean = level_mean(&texture, level);
        // Floats: 1e-5 relative. Unorm: half a step of rounding per level
        // (a step is 1 / (2^bits - 1) of each channel). sRGB: half an
        // encoded step per level, which in linear light is at most
        // 0.5 * 2.4 / 255 (the curve's steepest slope near 1 is ~2.4). Half
        // floats: half a unit in the last of their 11 bits, per level.
        let step = |bits: [u32; 4]| bits.map(|b| if b == 0 { 0.0 } else { 0.5 / f64::from((1u32 << b) - 1) });
        let per_level = match T::NAME {
            "Rgba8" | "R8" | "Bgra8" | "Rg8" => step([8; 4]),
            "Rgba8Srgb" | "Bgra8Srgb" => [0.5 * 2.4 / 255.0; 4],
            "R16" | "D16" => step([16; 4]),
            "Rgb565" => step([5, 6, 5, 0]),
            "Rgba4444" => step([4; 4]),
            "Rgba5551" => step([5, 5, 5, 1]),
            "Rgb10a2" => step([10, 10, 10, 2]),
            "Rgba16F" => base.map(|b| b.abs().max(1.0 / 16384.0) / 2048.0),
            _ => [0.0; 4],
        };
        for c in 0..4 {
            let tolerance = per_level[c] * level as f64 + 1e-5 * base[c].abs().max(1e-3);
            prop_assert!(
                (mean[c] - base[c]).abs() <= tolerance,
                "{} level {level} channel {c}: {} vs {}",
                T::NAME,
                mean[c],
                base[c]
            );
        }
    }
    Ok(())
}

proptest! {
    #![proptest_config(config(256))]
    #[test]
    fn p6_every_level_keeps_the_mean(w in dimension(), h in dimension(), format in 0u8..FORMATS, seed in any::<u64>()) {
        for_format!(format, means_are_kept(w, h, seed))?;
    }
}

// ---- Property 7: trilinear at an integer LOD is bilinear on that level;
// anisotropic with an isotropic footprint is trilinear. ----

fn integer_lod_and_isotropic<T: TestTexel>(
    w: u32,
    h: u32,
    seed: u64,
    wrap: usize,
    points: &[(f32, f32, f32)],
) -> Result<(), TestCaseError> {
    let mut owned = Owned::<T>::random::<Tiled>(w, h, seed);
    let texture = owned.build::<Tiled>(BuildOptions::default());
    let trilinear = Sampler::TRILINEAR.with_wrap(WRAPS[wrap], WRAPS[wrap]);
    let aniso = trilinear.with_max_anisotropy(16.0);
    for &(u, v, lod) in points {
        for level in 0..texture.level_count() {
            let bilinear = reference::bilinear(&trilinear, &texture, level, u, v);
            // The spec exactly, and the fast path within the kernel tolerance.
            prop_assert_eq!(reference::sample_lod(&trilinear, &texture, u, v, level as f32), bilinear);
            let fast = trilinear.sample(&texture, [u, v], Lod::At(level as f32));
            for c in 0..4 {
                prop_assert!((fast[c] - bilinear[c]).abs() <= 1e-5, "{fast:?} vs {bilinear:?}");
            }
        }
        // An isotropic footprint of 2^lod texels, axis-aligned and rotated.
        let r = lod.exp2();
        let (sin, cos) = (0.6f32, 0.8f32);
        for (ddx, ddy) in [
            ([r / w as f32, 0.0], [0.0, r / h as f32]),
            ([r * cos / w as f32, r * sin / h as f32], [-r * sin / w as f32, r * cos / h as f32]),
        ] {
            let plan = lod::anisotropic_plan(&aniso, ddx, ddy, w, h, texture.level_count());
            prop_assert_eq!(plan.taps, 1);
            prop_assert_eq!(
                aniso.sample(&texture, [u, v], Lod::Grad(ddx, ddy)),
                trilinear.sample(&texture, [u, v], Lod::Grad(ddx, ddy))
            );
        }
    }
    Ok(())
}

proptest! {
    #![proptest_config(config(192))]
    #[test]
    fn p7_integer_lod_is_bilinear_and_isotropic_aniso_is_trilinear(
        w in dimension(), h in dimension(), format in 0u8..FORMATS, seed in any::<u64>(), wrap in 0usize..5,
        points in prop::collection::vec((-0.5f32..1.5, -0.5f32..1.5, -1.0f32..8.0), 6)
    ) {
        for_format!(format, integer_lod_and_isotropic(w, h, seed, wrap, &points))?;
    }
}

// ---- Property 9: Tiled and Linear give bit-identical results. ----

/// Every texel of every level of a `L` build equals `linear`'s.
fn same_texels_as<T: TestTexel, L: Layout>(
    linear: &Texture<'_, T, Linear>,
    w: u32,
    h: u32,
    seed: u64,
) -> Result<(), TestCaseError> {
    let mut owned = Owned::<T>::random::<L>(w, h, seed);
    let texture = owned.build::<L>(BuildOptions::default());
    for level in 0..texture.level_count() {
        let info = texture.geometry().level(level).unwrap();
        for y in 0..info.height {
            for x in 0..info.width {
                prop_assert_eq!(
                    texture.texel(level, x, y),
                    linear.texel(level, x, y),
                    "level {} ({}, {})",
                    level,
                    x,
                    y
                );
            }
        }
    }
    Ok(())
}

/// The texels of every level of a `Tiled` build equal a `Linear` build's.
fn layouts_hold_the_same_texels<T: TestTexel>(w: u32, h: u32, seed: u64) -> Result<(), TestCaseError> {
    let mut linear = Owned::<T>::random::<Linear>(w, h, seed);
    let linear = linear.build::<Linear>(BuildOptions::default());
    same_texels_as::<T, Tiled>(&linear, w, h, seed)
}

/// The same on the other tile sizes, and sampling through `Tiled` and
/// `Linear` bit-identical.
fn layouts_agree<T: TestTexel>(w: u32, h: u32, seed: u64, s: Sampler, queries: &[Query]) -> Result<(), TestCaseError> {
    let mut tiled = Owned::<T>::random::<Tiled>(w, h, seed);
    let mut linear = Owned::<T>::random::<Linear>(w, h, seed);
    let tiled = tiled.build::<Tiled>(BuildOptions::default());
    let linear = linear.build::<Linear>(BuildOptions::default());
    same_texels_as::<T, Tiled>(&linear, w, h, seed)?;
    // The other tile sizes lay out (and generate) the same texels too.
    same_texels_as::<T, TiledN<1>>(&linear, w, h, seed)?;
    same_texels_as::<T, TiledN<2>>(&linear, w, h, seed)?;
    same_texels_as::<T, TiledN<3>>(&linear, w, h, seed)?;
    for q in queries {
        let a = all_entry_points(&s, &tiled, q);
        let b = all_entry_points(&s, &linear, q);
        prop_assert_eq!(a.map(|r| r.map(f32::to_bits)), b.map(|r| r.map(f32::to_bits)), "{:?}", q);
    }
    Ok(())
}

/// How many formats `for_layout_format!` numbers.
const LAYOUT_FORMATS: u8 = 8;

/// Run `check::<T>` for the format numbered `format` of those that differ
/// in what a layout can change: where a texel is read, an index into a
/// `[T]`, which depends on the format only through its size. Every size
/// (1, 2, 4, 8 and 16 bytes) and every way the kernels read a texel (one
/// and two channels, packed codes, the 8-bit and AVX2 paths of `Rgba8`,
/// swapped sRGB channels, half and full floats). The texels every layout
/// holds are checked on all sixteen formats (`p9_tiled_and_linear_hold_the_same_texels`);
/// sampling and the other tile sizes on these eight, which halves what the
/// property instantiates (each format and layout instantiates the sampling
/// kernels and the mip generation once more).
macro_rules! for_layout_format {
    ($format:expr, $check:ident ( $($arg:expr),* )) => {
        match $format {
            0 => $check::<R8>($($arg),*),
            1 => $check::<Rg8>($($arg),*),
            2 => $check::<Rgb565>($($arg),*),
            3 => $check::<Rgba8>($($arg),*),
            4 => $check::<Bgra8Srgb>($($arg),*),
            5 => $check::<R32F>($($arg),*),
            6 => $check::<Rgba16F>($($arg),*),
            _ => $check::<Rgba32F>($($arg),*),
        }
    };
}

proptest! {
    #![proptest_config(config(256))]
    #[test]
    fn p9_tiled_and_linear_hold_the_same_texels(
        w in dimension(), h in dimension(), format in 0u8..FORMATS, seed in any::<u64>(),
    ) {
        for_format!(format, layouts_hold_the_same_texels(w, h, seed))?;
    }

    #[test]
    fn p9_tiled_and_linear_are_bit_identical(
        w in dimension(), h in dimension(), format in 0u8..LAYOUT_FORMATS, seed in any::<u64>(),
        s in sampler(), queries in prop::collection::vec(query(), 8)
    ) {
        for_layout_format!(format, layouts_agree(w, h, seed, s, &queries))?;
    }
}

/// Sampling through the other tile sizes (`TiledN<1..=3>`) is bit-identical
/// to `Linear` too: the kernels compute tile addresses of their own. Two
/// formats (the 8-bit and the float kernels) keep the build small: each
/// format and layout instantiates every kernel.
fn tile_sizes_sample_alike<T: TestTexel>(
    w: u32,
    h: u32,
    seed: u64,
    s: Sampler,
    queries: &[Query],
) -> Result<(), TestCaseError> {
    let mut linear = Owned::<T>::random::<Linear>(w, h, seed);
    let linear = linear.build::<Linear>(BuildOptions::default());
    let (mut t1, mut t2, mut t3) = (
        Owned::<T>::random::<TiledN<1>>(w, h, seed),
        Owned::<T>::random::<TiledN<2>>(w, h, seed),
        Owned::<T>::random::<TiledN<3>>(w, h, seed),
    );
    let (t1, t2, t3) = (
        t1.build::<TiledN<1>>(BuildOptions::default()),
        t2.build::<TiledN<2>>(BuildOptions::default()),
        t3.build::<TiledN<3>>(BuildOptions::default()),
    );
    let uv: Vec<[f32; 2]> = queries.iter().map(|q| [q.u, q.v]).collect();
    let (ddx, ddy): (Vec<_>, Vec<_>) = queries.iter().map(|q| (q.ddx, q.ddy)).unzip();
    let bits = |r: &[[f32; 4]]| r.iter().flatten().map(|c| c.to_bits()).collect::<Vec<_>>();
    let batch = |t: &dyn Fn(&mut [[f32; 4]])| {
        let mut out = vec![[0.0f32; 4]; uv.len()];
        t(&mut out);
        bits(&out)
    };
    let want = batch(&|out| s.sample_batch(&linear, &uv, Lods::Grad(&ddx, &ddy), out).unwrap());
    for q in queries {
        let want = bits(&all_entry_points(&s, &linear, q));
        prop_assert_eq!(&bits(&all_entry_points(&s, &t1, q)), &want, "TiledN<1> {:?}", q);
        prop_assert_eq!(&bits(&all_entry_points(&s, &t2, q)), &want, "TiledN<2> {:?}", q);
        prop_assert_eq!(&bits(&all_entry_points(&s, &t3, q)), &want, "TiledN<3> {:?}", q);
    }
    prop_assert_eq!(
        &batch(&|out| s.sample_batch(&t1, &uv, Lods::Grad(&ddx, &ddy), out).unwrap()),
        &want,
        "TiledN<1> batch"
    );
    prop_assert_eq!(
        &batch(&|out| s.sample_batch(&t2, &uv, Lods::Grad(&ddx, &ddy), out).unwrap()),
        &want,
        "TiledN<2> batch"
    );
    prop_assert_eq!(
        &batch(&|out| s.sample_batch(&t3, &uv, Lods::Grad(&ddx, &ddy), out).unwrap()),
        &want,
        "TiledN<3> batch"
    );
    Ok(())
}

proptest! {
    #![proptest_config(config(128))]
    #[test]
    fn p9_every_tile_size_samples_as_linear(
        w in dimension(), h in dimension(), float in any::<bool>(), seed in any::<u64>(),
        s in sampler(), queries in prop::collection::vec(query(), 8)
    ) {
        if float {
            tile_sizes_sample_alike::<Rgba32F>(w, h, seed, s, &queries)?;
        } else {
            tile_sizes_sample_alike::<Rgba8>(w, h, seed, s, &queries)?;
        }
    }
}

/// `with_filters(mag, min)` sets the two filters (and nothing else): each of
/// the four pairs samples as `Sampler::new` with them, magnified and minified.
#[test]
fn with_filters_sets_mag_and_min() {
    let mut owned = Owned::<R32F>::random::<Tiled>(16, 16, 5);
    let t = owned.build::<Tiled>(BuildOptions::default());
    for mag in [Filter::Nearest, Filter::Linear] {
        for min in [Filter::Nearest, Filter::Linear] {
            let base = Sampler::TRILINEAR.with_wrap(Wrap::ClampToEdge, Wrap::Repeat).with_lod_bias(0.25);
            let s = base.with_filters(mag, min);
            assert_eq!((s.mag_filter(), s.min_filter()), (mag, min));
            assert_eq!((s.mip_mode(), s.wrap(), s.lod_bias()), (base.mip_mode(), base.wrap(), base.lod_bias()));
            let new =
                Sampler::new(mag, min, MipMode::Linear).with_wrap(Wrap::ClampToEdge, Wrap::Repeat).with_lod_bias(0.25);
            for (u, v, lod) in [(0.31, 0.72, -1.0), (0.43, 0.18, 1.6), (0.9, 0.05, 2.3)] {
                assert_eq!(
                    s.sample(&t, [u, v], Lod::At(lod)),
                    new.sample(&t, [u, v], Lod::At(lod)),
                    "{mag:?}/{min:?} at lod {lod}"
                );
            }
        }
    }
}

// ---- Property 10: bad input has defined results. ----

fn bad_input_defined<T: TestTexel>(w: u32, h: u32, seed: u64, s: Sampler, u: f32, v: f32) -> Result<(), TestCaseError> {
    let mut owned = Owned::<T>::random::<Tiled>(w, h, seed);
    let texture = owned.build::<Tiled>(BuildOptions::default());
    let bits = |c: [f32; 4]| c.map(f32::to_bits);
    // A NaN coordinate reads as 0.
    prop_assert_eq!(bits(s.sample(&texture, [f32::NAN, v], Lod::Base)), bits(s.sample(&texture, [0.0, v], Lod::Base)));
    prop_assert_eq!(bits(s.sample(&texture, [u, f32::NAN], Lod::Base)), bits(s.sample(&texture, [u, 0.0], Lod::Base)));
    // A NaN or infinite derivative reads the coarsest allowed level; so does a NaN LOD.
    let coarsest = s.sample(&texture, [u, v], Lod::At(f32::INFINITY));
    for bad in [f32::NAN, f32::INFINITY, f32::NEG_INFINITY] {
        prop_assert_eq!(bits(s.sample(&texture, [u, v], Lod::Grad([bad, 0.0], [0.0, 0.01]))), bits(coarsest));
        prop_assert_eq!(bits(s.sample(&texture, [u, v], Lod::Grad([0.01, 0.0], [0.0, bad]))), bits(coarsest));
    }
    prop_assert_eq!(bits(s.sample(&texture, [u, v], Lod::At(f32::NAN))), bits(coarsest));
    Ok(())
}

proptest! {
    #![proptest_config(config(256))]
    #[test]
    fn p10_nan_and_infinity_have_defined_results(
        w in dimension(), h in dimension(), format in 0u8..FORMATS, seed in any::<u64>(),
        s in sampler(), u in -2.0f32..2.0, v in -2.0f32..2.0
    ) {
        for_format!(format, bad_input_defined(w, h, seed, s, u, v))?;
    }

    #[test]
    fn p10_invalid_sizes_and_short_buffers_are_errors(
        w in 0u32..=80, h in 0u32..=80, stride_less in 0usize..3, base_less in 0usize..3, storage_less in 0usize..3
    ) {
        let needed = Tiled::try_required_len(w, h);
        let stride = (w as usize).saturating_sub(stride_less);
        let base_len = (stride * h as usize).saturating_sub(base_less);
        let base = vec![R8(0); base_len];
        let mut storage = vec![R8(0); needed.unwrap_or(0).saturating_sub(storage_less)];
        let result = Texture::<R8>::build(&base, w, h, stride, &mut storage, BuildOptions::default()).map(|_| ());
        let expected = if w == 0 || h == 0 {
            Err(Error::ZeroDimension { width: w, height: h })
        } else if storage_less > 0 {
            Err(Error::StorageTooShort { needed: needed.unwrap(), got: storage.len() })
        } else if stride_less > 0 {
            Err(Error::StrideTooSmall { stride, width: w })
        } else if base_less > 0 && base_len < stride * (h as usize - 1) + w as usize {
            Err(Error::BaseTooShort { needed: stride * (h as usize - 1) + w as usize, got: base_len })
        } else {
            Ok(())
        };
        prop_assert_eq!(result, expected);
    }
}

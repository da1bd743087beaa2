//! The hardware texel fetch (AVX2 gathers, `kernel::hw_gather`) against the
//! safe path, bit for bit, through every public entry point that reaches
//! it: batches at one LOD, per-sample LODs (runs of one LOD), derivatives
//! (one-tap stretches), quads and array layers, at both precisions
//! (`f32` and `Precision::Gpu8`). Where the CPU or the build
//! has no AVX2, both sides are the safe path and the checks still run;
//! `the_hardware_path_is_taken_where_the_cpu_has_it` says which.

use crate::common::strategies::*;
use crate::common::*;
use mipfilter::__testing::{hw_gather_active, with_safe_path};
use mipfilter::*;
use proptest::prelude::*;
use proptest::test_runner::TestCaseError;

#[test]
fn the_hardware_path_is_taken_where_the_cpu_has_it() {
    #[cfg(target_arch = "x86_64")]
    assert_eq!(hw_gather_active(), std::arch::is_x86_feature_detected!("avx2"));
    #[cfg(not(target_arch = "x86_64"))]
    assert!(!hw_gather_active());
    with_safe_path(|| assert!(!hw_gather_active()));
    // And back on after the closure.
    #[cfg(target_arch = "x86_64")]
    assert_eq!(hw_gather_active(), std::arch::is_x86_feature_detected!("avx2"));
}

fn same_bits(fast: &[[f32; 4]], safe: &[[f32; 4]], what: &str) -> Result<(), TestCaseError> {
    prop_assert_eq!(fast.len(), safe.len());
    for (k, (a, b)) in fast.iter().zip(safe).enumerate() {
        prop_assert!(
            a.map(f32::to_bits) == b.map(f32::to_bits),
            "{}: sample {}: hardware path {:?}, safe path {:?}",
            what,
            k,
            a,
            b
        );
    }
    Ok(())
}

/// `f` run twice, as it is and on the safe path, must fill `out` alike.
fn both_paths(
    n: usize,
    what: &str,
    mut f: impl FnMut(&mut [[f32; 4]]) -> Result<(), Error>,
) -> Result<(), TestCaseError> {
    let mut fast = vec![[f32::NAN; 4]; n];
    let mut safe = vec![[0.5; 4]; n];
    f(&mut fast).map_err(|e| TestCaseError::fail(format!("{what}: {e:?}")))?;
    with_safe_path(|| f(&mut safe)).map_err(|e| TestCaseError::fail(format!("{what}: {e:?}")))?;
    same_bits(&fast, &safe, what)
}

fn entry_points_agree<T: TestTexel, L: Layout>(
    w: u32,
    h: u32,
    seed: u64,
    s: Sampler,
    queries: &[Query],
    lod: f32,
) -> Result<(), TestCaseError> {
    let mut owned = Owned::<T>::random::<L>(w, h, seed);
    let t = owned.build::<L>(BuildOptions::default());
    let n = queries.len();
    let Batch { uv, lod: lods, ddx, ddy, quads } = Batch::of(queries);
    let name = |entry: &str| format!("{entry} on {} {w}x{h} {:?}, {s:?}", T::NAME, L::default());
    both_paths(n, &name("sample_batch"), |out| s.sample_batch(&t, &uv, Lods::Base, out))?;
    both_paths(n, &name("sample_batch_at_lod"), |out| s.sample_batch(&t, &uv, Lods::Uniform(lod), out))?;
    both_paths(n, &name("sample_lod_batch"), |out| s.sample_batch(&t, &uv, Lods::PerSample(&lods), out))?;
    // Runs of one LOD (past the uniform loop's threshold) between the
    // queries' own LODs.
    let runs: Vec<f32> = lods.iter().enumerate().map(|(k, &l)| if k / 20 % 2 == 0 { lod } else { l }).collect();
    both_paths(n, &name("sample_lod_batch, runs"), |out| s.sample_batch(&t, &uv, Lods::PerSample(&runs), out))?;
    // LODs that change at every sample but stay on one level pair for
    // stretches (a perspective row): the loop with a weight a lane. Whole
    // levels among them blend with weight 0.
    let base = lod.clamp(-2.0, 12.0).floor();
    let one_level: Vec<f32> = (0..n)
        .map(|k| if k % 5 == 0 { base + (k / 24) as f32 } else { base + (k / 24) as f32 + (k % 24) as f32 / 25.0 })
        .collect();
    both_paths(n, &name("sample_lod_batch, one level pair"), |out| {
        s.sample_batch(&t, &uv, Lods::PerSample(&one_level), out)
    })?;
    both_paths(n, &name("sample_grad_batch"), |out| s.sample_batch(&t, &uv, Lods::Grad(&ddx, &ddy), out))?;
    // Derivatives that grow smoothly along the batch (a ground plane's row).
    let scale = 1.0 / (w.max(h) as f32);
    let smooth_dx: Vec<[f32; 2]> = (0..n).map(|k| [scale * (1.0 + k as f32 * 0.05), 0.0]).collect();
    let smooth_dy: Vec<[f32; 2]> = (0..n).map(|k| [0.0, scale * (1.0 + k as f32 * 0.05)]).collect();
    both_paths(n, &name("sample_grad_batch, smooth derivatives"), |out| {
        s.sample_batch(&t, &uv, Lods::Grad(&smooth_dx, &smooth_dy), out)
    })?;
    // One derivative pair for every sample: one-tap stretches.
    let (dx, dy) = (vec![ddx[0]; n], vec![ddy[0]; n]);
    both_paths(n, &name("sample_grad_batch, shared derivatives"), |out| {
        s.sample_batch(&t, &uv, Lods::Grad(&dx, &dy), out)
    })?;
    let mut fast = vec![[[f32::NAN; 4]; 4]; quads.len()];
    let mut safe = vec![[[0.5; 4]; 4]; quads.len()];
    s.quad_batch(&t, &quads, &mut fast).unwrap();
    with_safe_path(|| s.quad_batch(&t, &quads, &mut safe)).unwrap();
    same_bits(fast.as_flattened(), safe.as_flattened(), &name("sample_quad_batch"))?;
    Ok(())
}

fn queries_strategy() -> impl Strategy<Value = Vec<Query>> {
    // Long enough for several 8-sample chunks and a ragged tail.
    prop::collection::vec(query(), 8..80)
}

proptest! {
    #![proptest_config(config(96))]

    #[test]
    fn hw_gather_equals_the_safe_path(
        w in dimension(), h in dimension(), seed in any::<u64>(),
        choice in 0u32..48, wrap_u in 0usize..5, wrap_v in 0usize..5, aniso in prop::sample::select(vec![1.0f32, 4.0, 16.0]),
        offset in [-8i32..=7, -8i32..=7], bgra in any::<bool>(), layout in 0u32..3,
        queries in queries_strategy(), lod in lod_value(), gpu8 in any::<bool>(),
    ) {
        // Every filter, mip mode and anisotropy (EWA too): anisotropic
        // derivative batches reach the loop through their one-tap stretches.
        // Both precisions: GPU precision's batches reach it too.
        let precision = if gpu8 { Precision::Gpu8 } else { Precision::F32 };
        let s = sampler_from(choice, wrap_u, wrap_v, [0.25, 0.5, 0.75, 1.0], aniso)
            .with_offset(offset)
            .with_precision(precision);
        match (bgra, layout) {
            (false, 0) => entry_points_agree::<Rgba8, Linear>(w, h, seed, s, &queries, lod)?,
            (false, 1) => entry_points_agree::<Rgba8, Tiled>(w, h, seed, s, &queries, lod)?,
            (false, _) => entry_points_agree::<Rgba8, TiledN<2>>(w, h, seed, s, &queries, lod)?,
            (true, 0) => entry_points_agree::<Bgra8, Linear>(w, h, seed, s, &queries, lod)?,
            (true, 1) => entry_points_agree::<Bgra8, Tiled>(w, h, seed, s, &queries, lod)?,
            (true, _) => entry_points_agree::<Bgra8, TiledN<2>>(w, h, seed, s, &queries, lod)?,
        }
    }
}

/// Larger textures (many tiles, tiled levels and the row-major tail of the
/// chain; 1030x260 is past the level size read with gathers, so its level
/// 0 takes the scalar loads) and every wrap mode, over coordinates far outside [0, 1]:
/// bilinear and trilinear, deterministic.
#[test]
fn hw_gather_equals_the_safe_path_on_large_textures() {
    let mut rng = SplitMix(7);
    for (w, h) in [(300, 200), (64, 64), (1000, 3), (17, 129), (1030, 260)] {
        let mut linear = Owned::<Rgba8>::random::<Linear>(w, h, u64::from(w));
        let mut tiled = Owned::<Bgra8>::random::<Tiled>(w, h, u64::from(h));
        let (linear, tiled) =
            (linear.build::<Linear>(BuildOptions::default()), tiled.build::<Tiled>(BuildOptions::default()));
        let uv: Vec<[f32; 2]> = (0..1003)
            .map(|_| {
                let spread = [1.0, 4.0, 300.0][rng.below(3) as usize];
                [(rng.unit() - 0.5) * spread, (rng.unit() - 0.5) * spread]
            })
            .collect();
        for wrap_u in [Wrap::Repeat, Wrap::MirroredRepeat, Wrap::ClampToEdge, Wrap::MirrorClampToEdge] {
            for wrap_v in [Wrap::Repeat, Wrap::MirroredRepeat, Wrap::ClampToEdge, Wrap::MirrorClampToEdge] {
                for (s, lod, precision) in [
                    (Sampler::BILINEAR, 0.0, Precision::F32),
                    (Sampler::TRILINEAR, 0.0, Precision::F32),
                    (Sampler::TRILINEAR, 2.3, Precision::F32),
                    (Sampler::TRILINEAR, 5.5, Precision::F32),
                    (Sampler::BILINEAR, 0.0, Precision::Gpu8),
                    (Sampler::TRILINEAR, 2.3, Precision::Gpu8),
                    (Sampler::TRILINEAR, 5.5, Precision::Gpu8),
                ] {
                    let s = s.with_wrap(wrap_u, wrap_v).with_precision(precision);
                    let what = format!("{w}x{h} {s:?} at {lod}");
                    both_paths(uv.len(), &format!("linear {what}"), |out| {
                        s.sample_batch(&linear, &uv, Lods::Uniform(lod), out)
                    })
                    .unwrap();
                    both_paths(uv.len(), &format!("tiled {what}"), |out| {
                        s.sample_batch(&tiled, &uv, Lods::Uniform(lod), out)
                    })
                    .unwrap();
                    // A LOD a sample, on one level pair for stretches of 40.
                    let lods: Vec<f32> =
                        (0..uv.len()).map(|k| lod + (k / 40 % 3) as f32 + (k % 40) as f32 / 41.0).collect();
                    both_paths(uv.len(), &format!("linear {what}, LOD a sample"), |out| {
                        s.sample_batch(&linear, &uv, Lods::PerSample(&lods), out)
                    })
                    .unwrap();
                    both_paths(uv.len(), &format!("tiled {what}, LOD a sample"), |out| {
                        s.sample_batch(&tiled, &uv, Lods::PerSample(&lods), out)
                    })
                    .unwrap();
                }
            }
        }
    }
}

/// Array batches reach the same loop layer by layer.
#[test]
fn hw_gather_equals_the_safe_path_on_array_layers() {
    let (w, h, layers) = (40, 24, 3);
    let mut rng = SplitMix(11);
    let base: Vec<Rgba8> = (0..(w * h * layers) as usize)
        .map(|_| Rgba8([rng.below(256) as u8, rng.below(256) as u8, rng.below(256) as u8, rng.below(256) as u8]))
        .collect();
    let mut storage = vec![Rgba8::default(); TextureArray::<Rgba8>::required_len(w, h, layers)];
    let array =
        TextureArray::<Rgba8>::build(&base, w, h, layers, w as usize, &mut storage, BuildOptions::default()).unwrap();
    let n = 500;
    let uv: Vec<[f32; 2]> = (0..n).map(|_| [rng.unit() * 3.0 - 1.0, rng.unit() * 3.0 - 1.0]).collect();
    let layer_of: Vec<f32> = (0..n).map(|k| (k / 70) as f32).collect();
    let lods: Vec<f32> = (0..n).map(|k| (k / 33) as f32 * 0.4).collect();
    let s = Sampler::TRILINEAR;
    both_paths(n, "sample_array_batch", |out| s.sample_batch(&array, &layered(&uv, &layer_of), Lods::Base, out))
        .unwrap();
    both_paths(n, "sample_array_lod_batch", |out| {
        s.sample_batch(&array, &layered(&uv, &layer_of), Lods::PerSample(&lods), out)
    })
    .unwrap();
}

//! Sampling on the `Tiled` and `Linear` layouts, RGBA8 4096x4096 (larger than
//! L2), the access patterns: magnified, rotated-minified, ground plane (and
//! the same plane seen with the camera turned 30 degrees) and uniformly
//! random. Each pair is measured in one run.

mod common;

use common::{Pattern, SCREEN, criterion, noise};
use criterion::Throughput;
use mipfilter::*;
use std::time::Instant;

const SIZE: u32 = 4096;
/// Rounds of the interleaved measurement (one frame per layout each).
const ROUNDS: usize = 15;

fn run<L: Layout>(
    texture: &Texture<'_, Rgba8, L>,
    pattern: &Pattern,
    uv: &[[f32; 2]],
    ground: bool,
    out: &mut [[f32; 4]],
) {
    let sampler = Sampler::TRILINEAR.with_wrap(Wrap::Repeat, Wrap::Repeat);
    for row in 0..SCREEN {
        let r = row * SCREEN..(row + 1) * SCREEN;
        let (uv, o) = (&uv[r.clone()], &mut out[r.clone()]);
        if ground {
            sampler.sample_batch(texture, uv, Lods::Grad(&pattern.ddx[r.clone()], &pattern.ddy[r]), o).unwrap();
        } else {
            Sampler::BILINEAR.sample_batch(texture, uv, Lods::Base, o).unwrap();
        }
    }
}

/// Storage for a `SIZE`² chain in layout `L`.
fn storage_for<L: Layout>() -> Vec<Rgba8> {
    vec![Rgba8::default(); Geometry::new::<L>(SIZE, SIZE).unwrap().len()]
}

/// The chain of `texels` (`SIZE`², row-major) in layout `L`.
fn build<'a, L: Layout>(texels: &[Rgba8], storage: &'a mut [Rgba8]) -> Texture<'a, Rgba8, L> {
    Texture::<Rgba8, L>::build_with_layout(texels, SIZE, SIZE, SIZE as usize, storage, BuildOptions::default()).unwrap()
}

fn main() {
    let mut c = criterion();
    let texels: Vec<Rgba8> = noise((SIZE * SIZE) as usize, 3).into_iter().map(Rgba8).collect();
    let mut tiled_storage = storage_for::<Tiled>();
    let mut linear_storage = storage_for::<Linear>();
    // The tile-size candidates beside the default 16x16.
    let mut tiled4_storage = storage_for::<TiledN<2>>();
    let mut tiled8_storage = storage_for::<TiledN<3>>();
    let tiled = build::<Tiled>(&texels, &mut tiled_storage);
    let linear = build::<Linear>(&texels, &mut linear_storage);
    let tiled4 = build::<TiledN<2>>(&texels, &mut tiled4_storage);
    let tiled8 = build::<TiledN<3>>(&texels, &mut tiled8_storage);
    let mut out = vec![[0.0f32; 4]; SCREEN * SCREEN];
    let mut interleaved = String::new();
    for (pattern, ground) in [
        (Pattern::magnified(SIZE), false),
        (Pattern::rotated_minified(SIZE), false),
        (Pattern::ground_plane(SIZE), true),
        (Pattern::ground_plane_turned(SIZE), true),
        (Pattern::random(SIZE), false),
    ] {
        let uv = pattern.uv();
        let mut g = c.benchmark_group(format!("layout-rgba8-4096/{}", pattern.name));
        g.throughput(Throughput::Elements(pattern.len() as u64));
        g.bench_function("tiled", |b| b.iter(|| run(&tiled, &pattern, &uv, ground, &mut out)));
        g.bench_function("linear", |b| b.iter(|| run(&linear, &pattern, &uv, ground, &mut out)));
        g.bench_function("tiled-4x4", |b| b.iter(|| run(&tiled4, &pattern, &uv, ground, &mut out)));
        g.bench_function("tiled-8x8", |b| b.iter(|| run(&tiled8, &pattern, &uv, ground, &mut out)));
        g.finish();
        // The same four, interleaved: one frame of each in turn, rounds
        // over, so a machine that drifts (a neighbour's load coming and
        // going) moves all four alike. The report takes its ratios from
        // these medians.
        let mut frames: [Vec<f64>; 4] = Default::default();
        let mut timed = |k: usize, f: &mut dyn FnMut()| {
            let start = Instant::now();
            f();
            frames[k].push(start.elapsed().as_secs_f64() * 1e9);
        };
        for round in 0..ROUNDS {
            for k in (0..4).map(|k| (k + round) % 4) {
                match k {
                    0 => timed(0, &mut || run(&tiled, &pattern, &uv, ground, &mut out)),
                    1 => timed(1, &mut || run(&linear, &pattern, &uv, ground, &mut out)),
                    2 => timed(2, &mut || run(&tiled8, &pattern, &uv, ground, &mut out)),
                    _ => timed(3, &mut || run(&tiled4, &pattern, &uv, ground, &mut out)),
                }
            }
        }
        for (name, times) in ["tiled", "linear", "tiled-8x8", "tiled-4x4"].iter().zip(&mut frames) {
            times.sort_by(f64::total_cmp);
            interleaved.push_str(&format!("{}\t{name}\t{:.0}\n", pattern.name, times[times.len() / 2]));
        }
    }
    let dir = std::path::PathBuf::from(std::env::var("CARGO_TARGET_DIR").unwrap_or_else(|_| "target".into()))
        .join("criterion");
    if std::fs::create_dir_all(&dir).is_ok() {
        let _ = std::fs::write(dir.join("mipfilter-layout-interleaved.tsv"), interleaved);
    }
    c.final_summary();
}

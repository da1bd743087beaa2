//! Sampling on the `Tiled` and `Linear` layouts, RGBA8 4096x4096 (larger than
//! L2), the access patterns: magnified, rotated-minified, ground plane (and
//! the same plane seen with the camera turned 30 degrees) and uniformly
//! random. Each pair is measured in one run.

mod common;

use common::{Pattern, SCREEN, criterion, noise};
use criterion::Throughput;
use mipfilter::*;

const SIZE: u32 = 4096;

fn run<L: Layout>(texture: &Texture<'_, Rgba8, L>, pattern: &Pattern, ground: bool, out: &mut [[f32; 4]]) {
    let sampler = Sampler::TRILINEAR.with_wrap(Wrap::Repeat, Wrap::Repeat);
    for row in 0..SCREEN {
        let r = row * SCREEN..(row + 1) * SCREEN;
        let (u, v, o) = (&pattern.u[r.clone()], &pattern.v[r.clone()], &mut out[r.clone()]);
        if ground {
            sampler.sample_grad_batch(texture, u, v, &pattern.ddx[r.clone()], &pattern.ddy[r], o).unwrap();
        } else {
            Sampler::BILINEAR.sample_batch(texture, u, v, o).unwrap();
        }
    }
}

fn main() {
    let mut c = criterion();
    let texels: Vec<Rgba8> = noise((SIZE * SIZE) as usize, 3).into_iter().map(Rgba8).collect();
    let mut tiled_storage = vec![Rgba8::default(); Tiled::required_len(SIZE, SIZE)];
    let tiled =
        Texture::<Rgba8>::build(&texels, SIZE, SIZE, SIZE as usize, &mut tiled_storage, BuildOptions::default())
            .unwrap();
    let mut linear_storage = vec![Rgba8::default(); Linear::required_len(SIZE, SIZE)];
    let linear = Texture::<Rgba8, Linear>::build(
        &texels,
        SIZE,
        SIZE,
        SIZE as usize,
        &mut linear_storage,
        BuildOptions::default(),
    )
    .unwrap();
    // The tile-size candidates beside the default 16x16.
    let mut tiled4_storage = vec![Rgba8::default(); TiledN::<2>::required_len(SIZE, SIZE)];
    let tiled4 = Texture::<Rgba8, TiledN<2>>::build(
        &texels,
        SIZE,
        SIZE,
        SIZE as usize,
        &mut tiled4_storage,
        BuildOptions::default(),
    )
    .unwrap();
    let mut tiled8_storage = vec![Rgba8::default(); TiledN::<3>::required_len(SIZE, SIZE)];
    let tiled8 = Texture::<Rgba8, TiledN<3>>::build(
        &texels,
        SIZE,
        SIZE,
        SIZE as usize,
        &mut tiled8_storage,
        BuildOptions::default(),
    )
    .unwrap();
    let mut out = vec![[0.0f32; 4]; SCREEN * SCREEN];
    for (pattern, ground) in [
        (Pattern::magnified(SIZE), false),
        (Pattern::rotated_minified(SIZE), false),
        (Pattern::ground_plane(SIZE), true),
        (Pattern::ground_plane_turned(SIZE), true),
        (Pattern::random(SIZE), false),
    ] {
        let mut g = c.benchmark_group(format!("layout-rgba8-4096/{}", pattern.name));
        g.throughput(Throughput::Elements(pattern.len() as u64));
        g.bench_function("tiled", |b| b.iter(|| run(&tiled, &pattern, ground, &mut out)));
        g.bench_function("linear", |b| b.iter(|| run(&linear, &pattern, ground, &mut out)));
        g.bench_function("tiled-4x4", |b| b.iter(|| run(&tiled4, &pattern, ground, &mut out)));
        g.bench_function("tiled-8x8", |b| b.iter(|| run(&tiled8, &pattern, ground, &mut out)));
        g.finish();
    }
    c.final_summary();
}

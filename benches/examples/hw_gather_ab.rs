//! The AVX2 texel fetch (`kernel::hw_gather`) against the safe path on the
//! benchmark patterns, alternated sample by sample of the timing so that a
//! noisy machine moves both sides alike: `cargo run --release -p
//! mipfilter-benches --features hw-gather-ab --example hw_gather_ab`.
//! Prints, per workload, the median over 21 rounds of the safe path's time
//! over the hardware path's (above 1: the hardware path is faster) with
//! its quartiles, and the median frame time of each side.
#[path = "../benches/common/mod.rs"]
mod common;
use common::{Pattern, SCREEN, noise};
use mipfilter::*;
use std::time::Instant;

/// One frame's work for a range of screen samples into their results.
type Work<'a> = Box<dyn Fn(std::ops::Range<usize>, &mut [[f32; 4]]) + 'a>;

fn main() {
    println!("hardware path active: {}", __testing::hw_gather_active());
    for size in [256u32, 1024] {
        let texels: Vec<Rgba8> = noise((size * size) as usize, 1).into_iter().map(Rgba8).collect();
        let mut storage = vec![Rgba8::default(); Tiled::required_len(size, size)];
        Texture::<Rgba8>::build(&texels, size, size, size as usize, &mut storage, BuildOptions::default()).unwrap();
        let t = Texture::<Rgba8>::from_levels(&storage, size, size).unwrap();
        // The wrap modes of the criterion and llvmpipe benchmarks: the
        // rotated pattern's coordinates are folded into [0, 1), the ground
        // plane repeats.
        for (pattern, wrap) in
            [(Pattern::rotated_minified(size), Wrap::ClampToEdge), (Pattern::ground_plane(size), Wrap::Repeat)]
        {
            let uv = pattern.uv();
            let mut out = vec![[0.0f32; 4]; uv.len()];
            let rows = |out: &mut [[f32; 4]], f: &Work<'_>| {
                for row in 0..SCREEN {
                    let r = row * SCREEN..(row + 1) * SCREEN;
                    f(r.clone(), &mut out[r]);
                }
            };
            let bilinear = Sampler::BILINEAR.with_wrap(wrap, wrap);
            let trilinear = Sampler::TRILINEAR.with_wrap(wrap, wrap);
            let workloads: [(&str, Work<'_>); 3] = [
                ("bilinear batch", Box::new(|r, o| bilinear.sample_batch(&t, &uv[r], Lods::Base, o).unwrap())),
                (
                    "trilinear, LOD 1.5",
                    Box::new(|r, o| trilinear.sample_batch(&t, &uv[r], Lods::Uniform(1.5), o).unwrap()),
                ),
                (
                    "trilinear from derivatives",
                    Box::new(|r: std::ops::Range<usize>, o| {
                        trilinear
                            .sample_batch(&t, &uv[r.clone()], Lods::Grad(&pattern.ddx[r.clone()], &pattern.ddy[r]), o)
                            .unwrap()
                    }),
                ),
            ];
            for (name, f) in &workloads {
                let (mut ratios, mut hw, mut safe) = (vec![], vec![], vec![]);
                for _ in 0..21 {
                    let h = seconds(|| rows(&mut out, f));
                    let s = seconds(|| __testing::with_safe_path(|| rows(&mut out, f)));
                    ratios.push(s / h);
                    hw.push(h);
                    safe.push(s);
                }
                for v in [&mut ratios, &mut hw, &mut safe] {
                    v.sort_by(f64::total_cmp);
                }
                println!(
                    "{size}x{size} {}, {name}: safe / hardware {:.2}x (quartiles {:.2}-{:.2}); hardware {:.2} ms, safe {:.2} ms",
                    pattern.name,
                    ratios[10],
                    ratios[5],
                    ratios[15],
                    hw[10] * 1e3,
                    safe[10] * 1e3
                );
                std::hint::black_box(&out);
            }
            // GPU precision (`Precision::Gpu8`) against the `f32` batch of
            // the same filter, both on the path a user gets (issue 19's
            // "pays" floor: 1.5x), and against its own safe path.
            let gpu8 = |s: Sampler| s.with_precision(Precision::Gpu8);
            let pairs: [(&str, Work<'_>, Work<'_>); 2] = [
                (
                    "bilinear batch",
                    Box::new(|r, o| bilinear.sample_batch(&t, &uv[r], Lods::Base, o).unwrap()),
                    Box::new(|r, o| gpu8(bilinear).sample_batch(&t, &uv[r], Lods::Base, o).unwrap()),
                ),
                (
                    "trilinear, LOD 1.5",
                    Box::new(|r, o| trilinear.sample_batch(&t, &uv[r], Lods::Uniform(1.5), o).unwrap()),
                    Box::new(|r, o| gpu8(trilinear).sample_batch(&t, &uv[r], Lods::Uniform(1.5), o).unwrap()),
                ),
            ];
            for (name, f32_work, gpu8_work) in &pairs {
                let (mut over_f32, mut over_safe, mut times) = (vec![], vec![], vec![]);
                for _ in 0..21 {
                    let f = seconds(|| rows(&mut out, f32_work));
                    let g = seconds(|| rows(&mut out, gpu8_work));
                    let gs = seconds(|| __testing::with_safe_path(|| rows(&mut out, gpu8_work)));
                    over_f32.push(f / g);
                    over_safe.push(gs / g);
                    times.push(g);
                }
                for v in [&mut over_f32, &mut over_safe, &mut times] {
                    v.sort_by(f64::total_cmp);
                }
                println!(
                    "{size}x{size} {}, {name}, Gpu8: f32 / Gpu8 {:.2}x (quartiles {:.2}-{:.2}), Gpu8 safe / hardware {:.2}x; Gpu8 {:.2} ms",
                    pattern.name,
                    over_f32[10],
                    over_f32[5],
                    over_f32[15],
                    over_safe[10],
                    times[10] * 1e3
                );
                std::hint::black_box(&out);
            }
        }
    }
}

/// The wall time of `f`, in seconds.
fn seconds(f: impl FnOnce()) -> f64 {
    let start = Instant::now();
    f();
    start.elapsed().as_secs_f64()
}

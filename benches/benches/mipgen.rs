//! Mip generation against the crates a user would otherwise pick, and
//! against memory-bandwidth bounds measured in the same run.
//!
//! (a) `from-level0`: levels 1 and below from a level 0 already in place (what
//!     the peers do), bound: read level 0 once + write the other levels once.
//! (b) `from-row-major`: the whole build from a row-major base, level 0
//!     re-laid into the tiled buffer, bound: `copy_from_slice` of the base plus
//!     the rest of the chain's bytes.

mod common;

use common::{criterion, noise};
use criterion::Throughput;
use fast_image_resize as fr;
use mipfilter::*;
use std::hint::black_box;

/// Bytes of a whole RGBA8 chain below level 0 (row-major sizes).
fn rest_of_chain_texels(size: u32) -> usize {
    (1..level_count(size, size)).map(|k| level_size(size, size, k)).map(|(w, h)| (w * h) as usize).sum()
}

/// fast_image_resize's Box filter, level by level, alpha handling off.
fn fir_chain(base: &[u8], size: u32, resizer: &mut fr::Resizer, levels: &mut [fr::images::Image<'static>]) {
    let options = fr::ResizeOptions::new().resize_alg(fr::ResizeAlg::Convolution(fr::FilterType::Box)).use_alpha(false);
    let mut source = fr::images::Image::from_vec_u8(size, size, base.to_vec(), fr::PixelType::U8x4).unwrap();
    let _ = &mut source;
    for k in 0..levels.len() {
        let (before, after) = levels.split_at_mut(k);
        let src = if k == 0 { &source } else { &before[k - 1] };
        resizer.resize(src, &mut after[0], &options).unwrap();
    }
}

/// image's resize with the triangle filter, level by level.
fn image_chain(base: &image::RgbaImage) -> Vec<image::RgbaImage> {
    let mut levels = Vec::new();
    let mut current = base.clone();
    while current.width() > 1 || current.height() > 1 {
        let (w, h) = ((current.width() / 2).max(1), (current.height() / 2).max(1));
        current = image::imageops::resize(&current, w, h, image::imageops::FilterType::Triangle);
        levels.push(current.clone());
    }
    levels
}

fn bench_chain(c: &mut criterion::Criterion, size: u32) {
    let bytes: Vec<u8> = noise((size * size) as usize, 7).into_iter().flatten().collect();
    let texels: Vec<Rgba8> = bytemuck::cast_slice(&bytes).to_vec();
    let geometry = Geometry::new::<Tiled>(size, size).unwrap();
    let mut storage = vec![Rgba8::default(); geometry.len()];
    Texture::<Rgba8>::build(&texels, size, size, size as usize, &mut storage, BuildOptions::default()).unwrap();
    // Level 0 alone: the chain less the chain of level 1 (a square power of two).
    let level0_len = geometry.len() - Tiled::required_len(size / 2, size / 2);
    let chain_bytes = (geometry.len() * 4) as u64;

    let mut g = c.benchmark_group(format!("mipgen-rgba8-{size}/from-level0"));
    g.throughput(Throughput::Bytes(chain_bytes));
    g.bench_function("mipfilter", |b| {
        b.iter(|| {
            Texture::<Rgba8>::generate_in_place(&mut storage, size, size, BuildOptions::default())
                .map(|t| t.level_count())
                .unwrap()
        })
    });
    let mut resizer = fr::Resizer::new();
    let mut fir_levels: Vec<fr::images::Image<'static>> = (1..level_count(size, size))
        .map(|k| level_size(size, size, k))
        .map(|(w, h)| fr::images::Image::new(w, h, fr::PixelType::U8x4))
        .collect();
    // The peers' source is a plain image already in memory: build it once.
    let fir_source = fr::images::Image::from_vec_u8(size, size, bytes.clone(), fr::PixelType::U8x4).unwrap();
    g.bench_function("fast_image_resize-6-box", |b| {
        let options =
            fr::ResizeOptions::new().resize_alg(fr::ResizeAlg::Convolution(fr::FilterType::Box)).use_alpha(false);
        b.iter(|| {
            for k in 0..fir_levels.len() {
                let (before, after) = fir_levels.split_at_mut(k);
                let src = if k == 0 { &fir_source } else { &before[k - 1] };
                resizer.resize(src, &mut after[0], &options).unwrap();
            }
        })
    });
    let image_base = image::RgbaImage::from_raw(size, size, bytes.clone()).unwrap();
    if size <= 1024 {
        g.bench_function("image-0.25-triangle", |b| b.iter(|| black_box(image_chain(&image_base)).len()));
    }
    // Bound: read all of level 0, write the rest of the chain once.
    let rest_len = geometry.len() - level0_len;
    g.bench_function("bound-read-level0-write-rest", |b| {
        b.iter(|| {
            let (level0, rest) = storage.split_at_mut(level0_len);
            let words: &[u64] = bytemuck::cast_slice(&level0[..level0_len & !1]);
            let sum = words.iter().fold(0u64, |a, &w| a.wrapping_add(w));
            rest[..rest_len].copy_from_slice(&level0[..rest_len]);
            black_box(sum)
        })
    });
    // What the access pattern alone costs in safe Rust: level 1's reads and
    // writes (64 bytes in, 16 out, in storage order) with no arithmetic to
    // speak of (an OR of each group of four), and plain stores (`copy_from_slice`
    // in the bound is `memcpy`, whose large copies avoid reading the target
    // before writing it).
    g.bench_function("access-pattern-level1-or-loop", |b| {
        b.iter(|| {
            let (level0, rest) = storage.split_at_mut(level0_len);
            let (src, dst): (&[u32], &mut [u32]) = (bytemuck::cast_slice(level0), bytemuck::cast_slice_mut(rest));
            for (out, group) in dst.chunks_exact_mut(4).zip(src.chunks_exact(16)) {
                for k in 0..4 {
                    out[k] = group[4 * k] | group[4 * k + 1] | group[4 * k + 2] | group[4 * k + 3];
                }
            }
            black_box(dst[0])
        })
    });
    g.finish();

    let mut g = c.benchmark_group(format!("mipgen-rgba8-{size}/from-row-major"));
    g.throughput(Throughput::Bytes(chain_bytes));
    g.bench_function("mipfilter", |b| {
        b.iter(|| {
            Texture::<Rgba8>::build(&texels, size, size, size as usize, &mut storage, BuildOptions::default())
                .map(|t| t.level_count())
                .unwrap()
        })
    });
    let mut linear_storage = vec![Rgba8::default(); Linear::required_len(size, size)];
    g.bench_function("mipfilter-linear-layout", |b| {
        b.iter(|| {
            Texture::<Rgba8, Linear>::build_with_layout(
                &texels,
                size,
                size,
                size as usize,
                &mut linear_storage,
                BuildOptions::default(),
            )
            .map(|t| t.level_count())
            .unwrap()
        })
    });
    g.bench_function("bound-copy-base-and-chain", |b| {
        b.iter(|| {
            let (level0, rest) = storage.split_at_mut(texels.len());
            level0.copy_from_slice(&texels);
            let rest_len = rest_of_chain_texels(size).min(rest.len());
            rest[..rest_len].copy_from_slice(&texels[..rest_len]);
        })
    });
    g.finish();

    if size == 1024 {
        let srgb: Vec<Rgba8Srgb> = bytemuck::cast_slice(&bytes).to_vec();
        let mut srgb_storage = vec![Rgba8Srgb::default(); geometry.len()];
        let mut g = c.benchmark_group("mipgen-rgba8-1024/srgb-vs-linear");
        g.throughput(Throughput::Bytes(chain_bytes));
        g.bench_function("mipfilter-srgb", |b| {
            b.iter(|| {
                Texture::<Rgba8Srgb>::build(
                    &srgb,
                    size,
                    size,
                    size as usize,
                    &mut srgb_storage,
                    BuildOptions::default(),
                )
                .map(|t| t.level_count())
                .unwrap()
            })
        });
        g.bench_function("mipfilter-unorm", |b| {
            b.iter(|| {
                Texture::<Rgba8>::build(&texels, size, size, size as usize, &mut storage, BuildOptions::default())
                    .map(|t| t.level_count())
                    .unwrap()
            })
        });
        g.finish();
        accuracy(&bytes, size, &storage);
    }
}

/// Level 1 and the last level of each peer against ours on the same random
/// texture: largest and mean absolute difference in 8-bit steps, and the mean
/// signed difference (the peers' drift), written for the report.
fn accuracy(bytes: &[u8], size: u32, ours_storage: &[Rgba8]) {
    let ours = Texture::<Rgba8>::from_levels(ours_storage, size, size).unwrap();
    let levels = level_count(size, size);
    let mut resizer = fr::Resizer::new();
    let mut fir_levels: Vec<fr::images::Image<'static>> = (1..levels)
        .map(|k| level_size(size, size, k))
        .map(|(w, h)| fr::images::Image::new(w, h, fr::PixelType::U8x4))
        .collect();
    fir_chain(bytes, size, &mut resizer, &mut fir_levels);
    let image_levels = image_chain(&image::RgbaImage::from_raw(size, size, bytes.to_vec()).unwrap());
    let compare = |level: usize, peer: &[u8]| {
        let (w, h) = level_size(size, size, level);
        let (mut max, mut sum, mut signed) = (0i32, 0i64, 0i64);
        for y in 0..h {
            for x in 0..w {
                let mine = ours.texel(level, x, y).unwrap().0;
                for c in 0..4 {
                    let d = i32::from(peer[((y * w + x) * 4) as usize + c]) - i32::from(mine[c]);
                    max = max.max(d.abs());
                    sum += i64::from(d.abs());
                    signed += i64::from(d);
                }
            }
        }
        let n = f64::from(w * h * 4);
        (max, sum as f64 / n, signed as f64 / n)
    };
    let mut report = String::from("peer\tlevel\tmax\tmean_abs\tmean_signed\n");
    for (name, level1, last) in [
        ("fast_image_resize-6-box", fir_levels[0].buffer().to_vec(), fir_levels[levels - 2].buffer().to_vec()),
        ("image-0.25-triangle", image_levels[0].as_raw().clone(), image_levels[levels - 2].as_raw().clone()),
    ] {
        for (level, data) in [(1, &level1), (levels - 1, &last)] {
            let (max, mean, signed) = compare(level, data);
            report += &format!("{name}\t{level}\t{max}\t{mean:.4}\t{signed:+.4}\n");
        }
    }
    let dir = std::path::PathBuf::from(std::env::var("CARGO_TARGET_DIR").unwrap_or_else(|_| "target".into()))
        .join("criterion");
    if std::fs::create_dir_all(&dir).is_ok() {
        let _ = std::fs::write(dir.join("mipfilter-accuracy.tsv"), report);
    }
}

fn main() {
    let mut c = criterion();
    bench_chain(&mut c, 1024);
    bench_chain(&mut c, 4096);
    c.final_summary();
}

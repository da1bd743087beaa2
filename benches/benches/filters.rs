//! Filters: the kernels against the scalar reference and against
//! `image::imageops::sample_bilinear`, per sample, on a 1024x1024 texture
//! sampled by a 1024x1024 screen. `scripts/bench-report` turns the results
//! into BENCHMARKS.md.

mod common;

use common::{Pattern, SCREEN, criterion, noise};
use criterion::{BenchmarkGroup, Throughput, measurement::WallTime};
use mipfilter::__testing::lod;
use mipfilter::*;
use std::hint::black_box;

const SIZE: u32 = 1024;

fn build<T: Texel + Default>(texels: &[T]) -> Vec<T> {
    let mut storage = vec![T::default(); Tiled::required_len(SIZE, SIZE)];
    Texture::<T>::build(texels, SIZE, SIZE, SIZE as usize, &mut storage, BuildOptions::default()).unwrap();
    storage
}

fn group<'a>(c: &'a mut criterion::Criterion, name: &str, samples: usize) -> BenchmarkGroup<'a, WallTime> {
    let mut g = c.benchmark_group(name);
    g.throughput(Throughput::Elements(samples as u64));
    g
}

/// Run a batch entry point over the whole pattern, row by row (a rasteriser's order).
fn rows(
    uv: &[[f32; 2]],
    out: &mut [[f32; 4]],
    mut f: impl FnMut(&[[f32; 2]], std::ops::Range<usize>, &mut [[f32; 4]]),
) {
    for row in 0..SCREEN {
        let r = row * SCREEN..(row + 1) * SCREEN;
        f(&uv[r.clone()], r.clone(), &mut out[r]);
    }
}

fn bench_rgba8(c: &mut criterion::Criterion) {
    let bytes = noise((SIZE * SIZE) as usize, 1);
    let texels: Vec<Rgba8> = bytes.iter().map(|b| Rgba8(*b)).collect();
    let storage = build(&texels);
    let texture = Texture::<Rgba8>::from_levels(&storage, SIZE, SIZE).unwrap();
    let image = image::RgbaImage::from_raw(SIZE, SIZE, bytes.iter().flatten().copied().collect()).unwrap();
    let mut out = vec![[0.0f32; 4]; SCREEN * SCREEN];
    let clamp = Wrap::ClampToEdge;
    let bilinear = Sampler::BILINEAR.with_wrap(clamp, clamp);
    let nearest = Sampler::NEAREST.with_wrap(clamp, clamp);
    let trilinear = Sampler::TRILINEAR.with_wrap(clamp, clamp);

    let rotated = Pattern::rotated_minified(SIZE);

    let rotated_uv = rotated.uv();
    let mut g = group(c, "rgba8-rotated-minified", rotated.len());
    g.bench_function("bilinear-kernel-batch", |b| {
        b.iter(|| rows(&rotated_uv, &mut out, |uv, _, o| bilinear.sample_batch(&texture, uv, Lods::Base, o).unwrap()))
    });
    // The same batch on the safe path (no AVX2 texel fetch): the baseline
    // of the hardware path, in the same run.
    g.bench_function("bilinear-kernel-batch-safe-path", |b| {
        b.iter(|| {
            __testing::with_safe_path(|| {
                rows(&rotated_uv, &mut out, |uv, _, o| bilinear.sample_batch(&texture, uv, Lods::Base, o).unwrap())
            })
        })
    });
    g.bench_function("bilinear-kernel-single", |b| {
        b.iter(|| {
            for (i, o) in out.iter_mut().enumerate() {
                *o = bilinear.sample(&texture, [rotated.u[i], rotated.v[i]], Lod::Base);
            }
        })
    });
    g.bench_function("bilinear-reference", |b| {
        b.iter(|| {
            for (i, o) in out.iter_mut().enumerate() {
                *o = reference::sample(&bilinear, &texture, rotated.u[i], rotated.v[i]);
            }
        })
    });
    g.bench_function("bilinear-image-0.25", |b| {
        b.iter(|| {
            let mut sum = 0u32;
            for i in 0..rotated.len() {
                let p = image::imageops::sample_bilinear(&image, rotated.u[i], rotated.v[i]);
                sum = sum.wrapping_add(p.map_or(0, |p| u32::from_le_bytes(p.0)));
            }
            black_box(sum)
        })
    });
    g.bench_function("nearest-kernel-batch", |b| {
        b.iter(|| rows(&rotated_uv, &mut out, |uv, _, o| nearest.sample_batch(&texture, uv, Lods::Base, o).unwrap()))
    });
    // Reads that do not filter, on the same samples: gather (one component
    // of the bilinear footprint) and texel fetch (of the nearest texels).
    g.bench_function("gather-batch", |b| {
        b.iter(|| rows(&rotated_uv, &mut out, |uv, _, o| bilinear.gather_batch(&texture, uv, 1, o).unwrap()))
    });
    let texel_xy: Vec<[i32; 2]> =
        rotated_uv.iter().map(|p| p.map(|c| ((c * SIZE as f32) as i32).min(SIZE as i32 - 1))).collect();
    g.bench_function("fetch-batch", |b| {
        b.iter(|| {
            for row in 0..SCREEN {
                let r = row * SCREEN..(row + 1) * SCREEN;
                nearest.fetch_batch(&texture, &texel_xy[r.clone()], 0, &mut out[r]).unwrap();
            }
        })
    });
    let lods = vec![1.5f32; SCREEN];
    // GPU precision (8-bit weights, integer blends) on the same samples.
    let gpu_bilinear = bilinear.with_precision(Precision::Gpu8);
    let gpu_trilinear = trilinear.with_precision(Precision::Gpu8);
    g.bench_function("bilinear-gpu8-batch", |b| {
        b.iter(|| {
            rows(&rotated_uv, &mut out, |uv, _, o| gpu_bilinear.sample_batch(&texture, uv, Lods::Base, o).unwrap())
        })
    });
    g.bench_function("trilinear-gpu8-batch", |b| {
        b.iter(|| {
            rows(&rotated_uv, &mut out, |uv, _, o| {
                gpu_trilinear.sample_batch(&texture, uv, Lods::PerSample(&lods), o).unwrap()
            })
        })
    });
    g.bench_function("trilinear-kernel-batch", |b| {
        b.iter(|| {
            rows(&rotated_uv, &mut out, |uv, _, o| {
                trilinear.sample_batch(&texture, uv, Lods::PerSample(&lods), o).unwrap()
            })
        })
    });
    g.bench_function("trilinear-kernel-batch-safe-path", |b| {
        b.iter(|| {
            __testing::with_safe_path(|| {
                rows(&rotated_uv, &mut out, |uv, _, o| {
                    trilinear.sample_batch(&texture, uv, Lods::PerSample(&lods), o).unwrap()
                })
            })
        })
    });
    g.bench_function("trilinear-kernel-single", |b| {
        b.iter(|| {
            for (i, o) in out.iter_mut().enumerate() {
                *o = trilinear.sample(&texture, [rotated.u[i], rotated.v[i]], Lod::At(1.5));
            }
        })
    });
    g.bench_function("trilinear-reference", |b| {
        b.iter(|| {
            for (i, o) in out.iter_mut().enumerate() {
                *o = reference::sample_lod(&trilinear, &texture, rotated.u[i], rotated.v[i], 1.5);
            }
        })
    });
    // An isotropic footprint through the derivative path: trilinear, and
    // anisotropic 16x (which must cost one tap here).
    let aniso = Sampler::anisotropic(16.0).with_wrap(clamp, clamp);
    for (name, sampler) in [("trilinear-grad-batch", trilinear), ("aniso16-isotropic-grad-batch", aniso)] {
        g.bench_function(name, |b| {
            b.iter(|| {
                rows(&rotated_uv, &mut out, |uv, r, o| {
                    sampler.sample_batch(&texture, uv, Lods::Grad(&rotated.ddx[r.clone()], &rotated.ddy[r]), o).unwrap()
                })
            })
        });
    }
    g.finish();

    let ground = Pattern::ground_plane(SIZE);

    let ground_uv = ground.uv();
    let mut g = group(c, "rgba8-ground-plane", ground.len());
    for (name, sampler) in
        [("trilinear-grad-batch", Sampler::TRILINEAR), ("aniso16-grad-batch", Sampler::anisotropic(16.0))]
    {
        g.bench_function(name, |b| {
            b.iter(|| {
                rows(&ground_uv, &mut out, |uv, r, o| {
                    sampler.sample_batch(&texture, uv, Lods::Grad(&ground.ddx[r.clone()], &ground.ddy[r]), o).unwrap()
                })
            })
        });
    }
    // The same pixels at an explicit per-sample LOD: the LODs the
    // derivatives give, computed outside the timing.
    let trilinear_lods: Vec<f32> = (0..ground.len())
        .map(|i| {
            lod::isotropic_lambda(&Sampler::TRILINEAR, lod::Footprint::new(ground.ddx[i], ground.ddy[i], SIZE, SIZE))
        })
        .collect();
    g.bench_function("trilinear-lod-batch", |b| {
        b.iter(|| {
            rows(&ground_uv, &mut out, |uv, r, o| {
                Sampler::TRILINEAR.sample_batch(&texture, uv, Lods::PerSample(&trilinear_lods[r]), o).unwrap()
            })
        })
    });
    g.bench_function("trilinear-grad-reference", |b| {
        let s = Sampler::TRILINEAR;
        b.iter(|| {
            for (i, o) in out.iter_mut().enumerate() {
                *o = reference::sample_grad(&s, &texture, ground.u[i], ground.v[i], ground.ddx[i], ground.ddy[i]);
            }
        })
    });
    let quads = quads_of(&ground);
    let mut quad_out = vec![[[0.0f32; 4]; 4]; quads.len()];
    for (name, sampler) in
        [("trilinear-quad-batch", Sampler::TRILINEAR), ("aniso16-quad-batch", Sampler::anisotropic(16.0))]
    {
        g.bench_function(name, |b| {
            b.iter(|| {
                for (row, results) in quads.chunks(SCREEN / 2).zip(quad_out.chunks_mut(SCREEN / 2)) {
                    sampler.quad_batch(&texture, row, results).unwrap();
                }
            })
        });
    }
    g.bench_function("trilinear-quad-single", |b| {
        b.iter(|| {
            for (quad, result) in quads.iter().zip(quad_out.iter_mut()) {
                *result = Sampler::TRILINEAR.quad(&texture, *quad);
            }
        })
    });
    g.bench_function("ewa16-grad-single", |b| {
        let ewa = Sampler::anisotropic(16.0).with_anisotropy(Anisotropy::Ewa);
        b.iter(|| {
            for (i, o) in out.iter_mut().enumerate().step_by(16) {
                *o = ewa.sample(&texture, [ground.u[i], ground.v[i]], Lod::Grad(ground.ddx[i], ground.ddy[i]));
            }
        })
    });
    g.bench_function("aniso16-grad-reference", |b| {
        let s = Sampler::anisotropic(16.0);
        b.iter(|| {
            for (i, o) in out.iter_mut().enumerate().step_by(16) {
                *o = reference::sample_grad(&s, &texture, ground.u[i], ground.v[i], ground.ddx[i], ground.ddy[i]);
            }
        })
    });
    g.finish();

    let grazing = Pattern::grazing(SIZE);
    let grazing_uv = grazing.uv();
    let grazing_quads = quads_of(&grazing);
    let mut g = group(c, "rgba8-grazing", grazing.len());
    for (name, sampler) in
        [("trilinear-grad-batch", Sampler::TRILINEAR), ("aniso16-grad-batch", Sampler::anisotropic(16.0))]
    {
        g.bench_function(name, |b| {
            b.iter(|| {
                rows(&grazing_uv, &mut out, |uv, r, o| {
                    sampler.sample_batch(&texture, uv, Lods::Grad(&grazing.ddx[r.clone()], &grazing.ddy[r]), o).unwrap()
                })
            })
        });
    }
    g.bench_function("aniso16-quad-batch", |b| {
        let s = Sampler::anisotropic(16.0);
        b.iter(|| {
            for (row, results) in grazing_quads.chunks(SCREEN / 2).zip(quad_out.chunks_mut(SCREEN / 2)) {
                s.quad_batch(&texture, row, results).unwrap();
            }
        })
    });
    g.finish();

    let magnified = Pattern::magnified(SIZE);

    let magnified_uv = magnified.uv();
    let mut g = group(c, "rgba8-magnified", magnified.len());
    g.bench_function("bilinear-kernel-batch", |b| {
        b.iter(|| rows(&magnified_uv, &mut out, |uv, _, o| bilinear.sample_batch(&texture, uv, Lods::Base, o).unwrap()))
    });
    g.bench_function("nearest-kernel-batch", |b| {
        b.iter(|| rows(&magnified_uv, &mut out, |uv, _, o| nearest.sample_batch(&texture, uv, Lods::Base, o).unwrap()))
    });
    g.finish();
    stats(&ground, "ground-plane");
    stats(&grazing, "grazing");
}

/// The pattern's pixels as 2x2 quads (top-left, top-right, bottom-left,
/// bottom-right), quad rows in screen order.
/// The bilinear batch of format `T` on the rotated-minified pattern, its
/// texels the noise bytes encoded by the format (`byte / 255`).
fn bilinear_format<T: Texel + Default>(
    g: &mut BenchmarkGroup<'_, WallTime>,
    name: &str,
    bytes: &[[u8; 4]],
    uv: &[[f32; 2]],
) {
    let texels: Vec<T> = bytes.iter().map(|b| T::from_linear(Rgba8(*b).to_linear())).collect();
    let storage = build(&texels);
    let texture = Texture::<T>::from_levels(&storage, SIZE, SIZE).unwrap();
    let bilinear = Sampler::BILINEAR.with_wrap(Wrap::ClampToEdge, Wrap::ClampToEdge);
    let mut out = vec![[0.0f32; 4]; uv.len()];
    g.bench_function(name, |b| {
        b.iter(|| rows(uv, &mut out, |uv, _, o| bilinear.sample_batch(&texture, uv, Lods::Base, o).unwrap()))
    });
}

/// Every format's bilinear batch beside `Rgba8`'s, one group.
fn bench_formats(c: &mut criterion::Criterion) {
    let bytes = noise((SIZE * SIZE) as usize, 1);
    let rotated = Pattern::rotated_minified(SIZE);
    let uv = rotated.uv();
    let mut g = group(c, "formats-rotated-minified", rotated.len());
    bilinear_format::<Rgba8>(&mut g, "rgba8", &bytes, &uv);
    bilinear_format::<Bgra8>(&mut g, "bgra8", &bytes, &uv);
    bilinear_format::<Bgra8Srgb>(&mut g, "bgra8-srgb", &bytes, &uv);
    bilinear_format::<Rg8>(&mut g, "rg8", &bytes, &uv);
    bilinear_format::<R16>(&mut g, "r16", &bytes, &uv);
    bilinear_format::<Rgb565>(&mut g, "rgb565", &bytes, &uv);
    bilinear_format::<Rgba4444>(&mut g, "rgba4444", &bytes, &uv);
    bilinear_format::<Rgba5551>(&mut g, "rgba5551", &bytes, &uv);
    bilinear_format::<Rgb10a2>(&mut g, "rgb10a2", &bytes, &uv);
    bilinear_format::<Rgba16F>(&mut g, "rgba16f", &bytes, &uv);
    g.finish();
}

/// Shadow-map filtering: bilinear percentage-closer filtering of a D32F map
/// beside the bilinear batch of an R32F texture of the same values.
fn bench_depth(c: &mut criterion::Criterion) {
    let bytes = noise((SIZE * SIZE) as usize, 3);
    let depth = |b: &[u8; 4]| f32::from(b[0]) / 255.0;
    let r32f = build(&bytes.iter().map(|b| R32F(depth(b))).collect::<Vec<_>>());
    let d32f = build(&bytes.iter().map(|b| D32F(depth(b))).collect::<Vec<_>>());
    let (r32f, d32f) = (
        Texture::<R32F>::from_levels(&r32f, SIZE, SIZE).unwrap(),
        Texture::<D32F>::from_levels(&d32f, SIZE, SIZE).unwrap(),
    );
    let rotated = Pattern::rotated_minified(SIZE);
    let uv = rotated.uv();
    let references: Vec<f32> = (0..uv.len()).map(|k| (k % 251) as f32 / 250.0).collect();
    let bilinear = Sampler::BILINEAR.with_wrap(Wrap::ClampToEdge, Wrap::ClampToEdge);
    let mut out = vec![[0.0f32; 4]; uv.len()];
    let mut lit = vec![0.0f32; uv.len()];
    let mut g = group(c, "depth-rotated-minified", rotated.len());
    g.bench_function("r32f-bilinear-batch", |b| {
        b.iter(|| rows(&uv, &mut out, |uv, _, o| bilinear.sample_batch(&r32f, uv, Lods::Base, o).unwrap()))
    });
    g.bench_function("d32f-pcf-bilinear-batch", |b| {
        b.iter(|| {
            for row in 0..SCREEN {
                let r = row * SCREEN..(row + 1) * SCREEN;
                bilinear.compare_batch(&d32f, &uv[r.clone()], &references[r.clone()], Lods::Base, &mut lit[r]).unwrap();
            }
        })
    });
    g.finish();
}

/// Arrays, cube maps and volumes beside 2D textures of about the same
/// texel count, on the rotated-minified walk (spec sections 14 to 16).
fn bench_kinds(c: &mut criterion::Criterion) {
    let clamp = Wrap::ClampToEdge;
    let rotated = Pattern::rotated_minified(SIZE);
    let uv = rotated.uv();
    let n = uv.len();
    let mut out = vec![[0.0f32; 4]; n];
    let mut g = group(c, "kinds-rotated-minified", n);

    // Arrays: 4 layers of 512x512 against one 512x512 texture (layer 0's
    // texels): every sample on layer 0 (the array path's own cost, on the
    // same memory), the layer changing every 64 samples (a sprite or terrain
    // batch; four times the memory), or every sample.
    let half = SIZE / 2;
    let layers = 4;
    let texels: Vec<Rgba8> = noise((half * half * layers) as usize, 5).iter().map(|b| Rgba8(*b)).collect();
    let mut array_storage = vec![Rgba8::default(); TextureArray::<Rgba8>::required_len(half, half, layers)];
    let array = TextureArray::<Rgba8>::build(
        &texels,
        half,
        half,
        layers,
        half as usize,
        &mut array_storage,
        BuildOptions::default(),
    )
    .unwrap();
    let mut flat_storage = vec![Rgba8::default(); Tiled::required_len(half, half)];
    let flat = Texture::<Rgba8>::build(
        &texels[..(half * half) as usize],
        half,
        half,
        half as usize,
        &mut flat_storage,
        BuildOptions::default(),
    )
    .unwrap();
    let trilinear = Sampler::TRILINEAR.with_wrap(clamp, clamp);
    // LODs that change every 256 samples (a renderer's, coherent along a row).
    let lods: Vec<f32> = (0..n).map(|k| 0.5 + ((k / 256) % 7) as f32 * 0.25).collect();
    let coherent: Vec<f32> = (0..n).map(|k| ((k / 64) % layers as usize) as f32).collect();
    let scattered: Vec<f32> = (0..n).map(|k| ((k * 7 + k / 3) % layers as usize) as f32).collect();
    g.bench_function("2d-trilinear-lod-batch-512", |b| {
        b.iter(|| {
            rows(&uv, &mut out, |uv, r, o| trilinear.sample_batch(&flat, uv, Lods::PerSample(&lods[r]), o).unwrap())
        })
    });
    let one_layer = vec![0.0f32; n];
    let layered = |layers: &[f32]| -> Vec<[f32; 3]> { uv.iter().zip(layers).map(|(&[u, v], &l)| [u, v, l]).collect() };
    let (one_layer, coherent, scattered) = (layered(&one_layer), layered(&coherent), layered(&scattered));
    g.bench_function("array-trilinear-lod-batch-one-layer", |b| {
        b.iter(|| {
            rows(&uv, &mut out, |_, r, o| {
                trilinear.sample_batch(&array, &one_layer[r.clone()], Lods::PerSample(&lods[r]), o).unwrap()
            })
        })
    });
    g.bench_function("array-trilinear-lod-batch-runs-of-64", |b| {
        b.iter(|| {
            rows(&uv, &mut out, |_, r, o| {
                trilinear.sample_batch(&array, &coherent[r.clone()], Lods::PerSample(&lods[r]), o).unwrap()
            })
        })
    });
    g.bench_function("array-trilinear-lod-batch-scattered", |b| {
        b.iter(|| {
            rows(&uv, &mut out, |_, r, o| {
                trilinear.sample_batch(&array, &scattered[r.clone()], Lods::PerSample(&lods[r]), o).unwrap()
            })
        })
    });

    // Cube maps: six 418x418 faces (1,048,344 texels) against a 1024x1024
    // texture, trilinear at the same LODs; the directions look through a
    // 90-degree frustum turned so that three faces and their edges show.
    let face = 418;
    let texels: Vec<Rgba8> = noise((face * face * 6) as usize, 6).iter().map(|b| Rgba8(*b)).collect();
    let mut cube_storage = vec![Rgba8::default(); CubeTexture::<Rgba8>::required_len(face, 1)];
    let cube = CubeTexture::<Rgba8>::build(&texels, face, 1, face as usize, &mut cube_storage, BuildOptions::default())
        .unwrap();
    let big_texels: Vec<Rgba8> = noise((SIZE * SIZE) as usize, 1).iter().map(|b| Rgba8(*b)).collect();
    let big_storage = build(&big_texels);
    let big = Texture::<Rgba8>::from_levels(&big_storage, SIZE, SIZE).unwrap();
    let (sin, cos) = 35f32.to_radians().sin_cos();
    let directions: Vec<[f32; 3]> = uv
        .iter()
        .enumerate()
        .map(|(k, _)| {
            let (x, y) =
                ((k % SCREEN) as f32 / SCREEN as f32 * 2.0 - 1.0, (k / SCREEN) as f32 / SCREEN as f32 * 2.0 - 1.0);
            // Forward (cos, 0.4, sin) turned about y.
            [cos + x * -sin, 0.4 - y, sin + x * cos]
        })
        .collect();
    let cube_lods: Vec<f32> = (0..n).map(|k| 1.0 + ((k / 256) % 5) as f32 * 0.2).collect();
    g.bench_function("2d-trilinear-lod-batch-1024", |b| {
        b.iter(|| {
            rows(&uv, &mut out, |uv, r, o| trilinear.sample_batch(&big, uv, Lods::PerSample(&cube_lods[r]), o).unwrap())
        })
    });
    g.bench_function("cube-trilinear-lod-batch", |b| {
        b.iter(|| {
            for row in 0..SCREEN {
                let r = row * SCREEN..(row + 1) * SCREEN;
                trilinear
                    .sample_batch(&cube, &directions[r.clone()], Lods::PerSample(&cube_lods[r.clone()]), &mut out[r])
                    .unwrap();
            }
        })
    });

    // Volumes: 128x128x64 (1,048,576 texels) against the 1024x1024 texture,
    // trilinear within level 0 against bilinear on level 0, on a slanted
    // slice through the volume.
    let (vw, vh, vd) = (128, 128, 64);
    let texels: Vec<Rgba8> = noise((vw * vh * vd) as usize, 7).iter().map(|b| Rgba8(*b)).collect();
    let mut volume_storage = vec![Rgba8::default(); Volume::<Rgba8>::required_len(vw, vh, vd)];
    let volume =
        Volume::<Rgba8>::build(&texels, vw, vh, vd, vw as usize, &mut volume_storage, BuildOptions::default()).unwrap();
    let uvw: Vec<[f32; 3]> = uv.iter().map(|&[u, v]| [u, v, 0.2 + 0.3 * u + 0.2 * v]).collect();
    let bilinear = Sampler::BILINEAR.with_wrap(clamp, clamp).with_wrap_w(clamp);
    g.bench_function("2d-bilinear-batch-1024", |b| {
        b.iter(|| rows(&uv, &mut out, |uv, _, o| bilinear.sample_batch(&big, uv, Lods::Base, o).unwrap()))
    });
    g.bench_function("volume-trilinear-level-batch", |b| {
        b.iter(|| {
            for row in 0..SCREEN {
                let r = row * SCREEN..(row + 1) * SCREEN;
                bilinear.sample_batch(&volume, &uvw[r.clone()], Lods::Base, &mut out[r]).unwrap();
            }
        })
    });

    // Volume layouts: 256x256x64 (16 MiB of RGBA8), Tiled (16x16 tiles per
    // slice) against row-major slices, walking slices in raster order and
    // at random points.
    let (lw, lh, ld) = (256, 256, 64);
    let texels: Vec<Rgba8> = noise((lw * lh * ld) as usize, 8).iter().map(|b| Rgba8(*b)).collect();
    let mut tiled_storage = vec![Rgba8::default(); Volume::<Rgba8, Tiled>::required_len(lw, lh, ld)];
    let tiled =
        Volume::<Rgba8, Tiled>::build(&texels, lw, lh, ld, lw as usize, &mut tiled_storage, BuildOptions::default())
            .unwrap();
    let mut linear_storage = vec![Rgba8::default(); Volume::<Rgba8, Linear>::required_len(lw, lh, ld)];
    let linear = Volume::<Rgba8, Linear>::build_with_layout(
        &texels,
        lw,
        lh,
        ld,
        lw as usize,
        &mut linear_storage,
        BuildOptions::default(),
    )
    .unwrap();
    // Each screen row walks one row of a slice, rows of a slice in turn, 16 slices.
    let slice_walk: Vec<[f32; 3]> = (0..n)
        .map(|k| {
            let (x, y) = (k % SCREEN, k / SCREEN);
            [
                (x as f32 + 0.5) / SCREEN as f32,
                ((y % 64) as f32 * 4.0 + 0.5) / 256.0,
                ((y / 64) as f32 * 4.0 + 0.5) / 64.0,
            ]
        })
        .collect();
    let mut state = 0x9e37_79b9_7f4a_7c15u64;
    let mut unit = || {
        state ^= state << 13;
        state ^= state >> 7;
        state ^= state << 17;
        (state >> 40) as f32 / (1u64 << 24) as f32
    };
    let random_walk: Vec<[f32; 3]> = (0..n).map(|_| [unit(), unit(), unit()]).collect();
    for (name, points) in [("slice-walk", &slice_walk), ("random-walk", &random_walk)] {
        g.bench_function(format!("volume-tiled-{name}"), |b| {
            b.iter(|| {
                for row in 0..SCREEN {
                    let r = row * SCREEN..(row + 1) * SCREEN;
                    bilinear.sample_batch(&tiled, &points[r.clone()], Lods::Base, &mut out[r]).unwrap();
                }
            })
        });
        g.bench_function(format!("volume-linear-{name}"), |b| {
            b.iter(|| {
                for row in 0..SCREEN {
                    let r = row * SCREEN..(row + 1) * SCREEN;
                    bilinear.sample_batch(&linear, &points[r.clone()], Lods::Base, &mut out[r]).unwrap();
                }
            })
        });
    }
    g.finish();
}

fn quads_of(p: &Pattern) -> Vec<[[f32; 2]; 4]> {
    let at = |x: usize, y: usize| [p.u[y * SCREEN + x], p.v[y * SCREEN + x]];
    (0..SCREEN / 2)
        .flat_map(|qy| (0..SCREEN / 2).map(move |qx| (2 * qx, 2 * qy)))
        .map(|(x, y)| [at(x, y), at(x + 1, y), at(x, y + 1), at(x + 1, y + 1)])
        .collect()
}

fn bench_r8(c: &mut criterion::Criterion) {
    let texels: Vec<R8> = noise((SIZE * SIZE) as usize, 2).iter().map(|b| R8(b[0])).collect();
    let storage = build(&texels);
    let texture = Texture::<R8>::from_levels(&storage, SIZE, SIZE).unwrap();
    let mut out = vec![[0.0f32; 4]; SCREEN * SCREEN];
    let clamp = Wrap::ClampToEdge;
    let bilinear = Sampler::BILINEAR.with_wrap(clamp, clamp);
    let trilinear = Sampler::TRILINEAR.with_wrap(clamp, clamp);
    let rotated = Pattern::rotated_minified(SIZE);
    let rotated_uv = rotated.uv();
    let mut g = group(c, "r8-rotated-minified", rotated.len());
    g.bench_function("bilinear-kernel-batch", |b| {
        b.iter(|| rows(&rotated_uv, &mut out, |uv, _, o| bilinear.sample_batch(&texture, uv, Lods::Base, o).unwrap()))
    });
    g.bench_function("bilinear-reference", |b| {
        b.iter(|| {
            for (i, o) in out.iter_mut().enumerate() {
                *o = reference::sample(&bilinear, &texture, rotated.u[i], rotated.v[i]);
            }
        })
    });
    let lods = vec![1.5f32; SCREEN];
    g.bench_function("trilinear-kernel-batch", |b| {
        b.iter(|| {
            rows(&rotated_uv, &mut out, |uv, _, o| {
                trilinear.sample_batch(&texture, uv, Lods::PerSample(&lods), o).unwrap()
            })
        })
    });
    g.finish();
}

/// Mean 16x anisotropic taps per sample of a pattern, written beside
/// criterion's results for the report (`mipfilter-NAME-taps.txt`).
fn stats(pattern: &Pattern, name: &str) {
    let s = Sampler::anisotropic(16.0);
    let levels = level_count(SIZE, SIZE);
    let taps: u64 = (0..pattern.len())
        .map(|i| u64::from(lod::anisotropic_plan(&s, pattern.ddx[i], pattern.ddy[i], SIZE, SIZE, levels).taps))
        .sum();
    let mean = taps as f64 / pattern.len() as f64;
    let dir = std::path::PathBuf::from(std::env::var("CARGO_TARGET_DIR").unwrap_or_else(|_| "target".into()))
        .join("criterion");
    if std::fs::create_dir_all(&dir).is_ok() {
        let _ = std::fs::write(dir.join(format!("mipfilter-{name}-taps.txt")), format!("{mean:.3}\n"));
    }
}

fn main() {
    let run = || {
        let mut c = criterion();
        bench_rgba8(&mut c);
        bench_r8(&mut c);
        bench_formats(&mut c);
        bench_depth(&mut c);
        bench_kinds(&mut c);
        c.final_summary();
    };
    // `MIPFILTER_SAFE_PATH=1`: every benchmark without the AVX2 texel fetch,
    // for an A/B of the whole suite with the same binary.
    if std::env::var_os("MIPFILTER_SAFE_PATH").is_some() {
        __testing::with_safe_path(run);
    } else {
        run();
    }
}

//! A fixed sampling workload for instruction counting:
//! `valgrind --tool=callgrind target/release/instruction_count FILTER N`
//! (`cargo build --release -p mipfilter-benches --bin instruction_count`)
//! runs N (at most 81920) samples of the rotated-minified pattern on a 1024x1024 RGBA8
//! texture (FILTER: nearest, bilinear, trilinear, bilinear-single, reference-bilinear,
//! gpu8-bilinear: the bilinear batch at GPU precision), or of
//! 80 rows of the ground-plane pattern from row FIRST_ROW (third argument, default 40:
//! minified; 400 is the magnified half) with derivatives (trilinear-grad:
//! `sample_grad_batch`; trilinear-lod: `sample_lod_batch` at the LODs the derivatives
//! give; trilinear-quad-batch, trilinear-quad-single: the same pixels as 2x2 quads,
//! per pixel); array-trilinear, cube-trilinear, volume-bilinear: the same
//! rotated pattern on a 4-layer array of the texture (the layer changing
//! every 64 samples, LOD 1.5), on a cube of six 418x418 faces (directions
//! through a turned 90-degree frustum, LOD 1.5), and trilinear within level
//! 0 of a 128x128x64 volume on a slanted slice. Running it for two
//! N and dividing the difference by the difference of N gives instructions per
//! sample without the set-up (`scripts/instruction-counts` does exactly that).
//! `SPAN=N` in the environment calls the 2D batches on spans of N samples
//! instead of rows of 1024 (a rasteriser's short spans: the fixed cost of a call).

use mipfilter::{BuildOptions, CubeTexture, Rgba8, Sampler, Texture, TextureArray, Tiled, Volume, Wrap};
use mipfilter::{Lod, Lods};

fn main() {
    let mut args = std::env::args().skip(1);
    let filter = args.next().unwrap_or_else(|| "bilinear".into());
    let n: usize = args.next().and_then(|n| n.parse().ok()).unwrap_or(65_536);
    let first_row: usize = args.next().and_then(|r| r.parse().ok()).unwrap_or(40);
    const SIZE: u32 = 1024;
    let mut state = 1u32;
    let base: Vec<Rgba8> = (0..SIZE * SIZE)
        .map(|_| {
            state ^= state << 13;
            state ^= state >> 17;
            state ^= state << 5;
            Rgba8(state.to_le_bytes())
        })
        .collect();
    let mut storage = vec![Rgba8::default(); Tiled::required_len(SIZE, SIZE)];
    let texture =
        Texture::<Rgba8>::build(&base, SIZE, SIZE, SIZE as usize, &mut storage, BuildOptions::default()).unwrap();
    // The rotated-minified pattern: 30 degrees, 2 texels per pixel, rows of 1024.
    let (sin, cos) = 30f32.to_radians().sin_cos();
    let scale = 2.0 / SIZE as f32;
    let clamp = Wrap::ClampToEdge;
    let sampler = match filter.as_str() {
        "nearest" | "fetch" => Sampler::NEAREST,
        "trilinear"
        | "trilinear-grad"
        | "trilinear-lod"
        | "trilinear-quad-batch"
        | "trilinear-quad-single"
        | "array-trilinear"
        | "cube-trilinear" => Sampler::TRILINEAR,
        "aniso16" => Sampler::anisotropic(16.0),
        "gpu8-bilinear" => Sampler::BILINEAR.with_precision(mipfilter::Precision::Gpu8),
        _ => Sampler::BILINEAR,
    }
    .with_wrap(clamp, clamp);
    // Coordinates for the largest run are made up front, whatever N is, so
    // the difference of two runs counts sampling alone.
    const POOL: usize = 81_920;
    let (mut u, mut v) = (Vec::with_capacity(POOL), Vec::with_capacity(POOL));
    for i in 0..POOL {
        let (dx, dy) = ((i % 1024) as f32 - 512.0, (i / 1024) as f32 - 512.0);
        u.push((0.5 + (cos * dx - sin * dy) * scale).rem_euclid(1.0));
        v.push((0.5 + (sin * dx + cos * dy) * scale).rem_euclid(1.0));
    }
    let mut lod = vec![1.5f32; POOL];
    let (mut ddx, mut ddy) = (vec![[0.0f32; 2]; POOL], vec![[0.0f32; 2]; POOL]);
    let ground = filter.starts_with("trilinear-");
    if ground {
        // The benchmarks' ground plane: camera 1 unit up, horizon 24 rows above the screen.
        let (horizon, focal, repeat) = (-24.0f32, 512.0f32, 0.125f32);
        for i in 0..POOL {
            let (x, y) = ((i % 1024) as f32 + 0.5, (first_row + i / 1024) as f32 + 0.5);
            let below = y - horizon;
            let side = x - 512.0;
            u[i] = side / below * repeat;
            v[i] = focal / below * repeat;
            ddx[i] = [repeat / below, 0.0];
            ddy[i] = [-side / (below * below) * repeat, -focal / (below * below) * repeat];
            lod[i] = mipfilter::__testing::lod::isotropic_lambda(
                &sampler,
                mipfilter::__testing::lod::Footprint::new(ddx[i], ddy[i], SIZE, SIZE),
            );
        }
    }
    let uv: Vec<[f32; 2]> = u.iter().zip(&v).map(|(&u, &v)| [u, v]).collect();
    // Quads of two rows each: quad k of row pair p covers pixels 2k, 2k + 1 of rows 2p, 2p + 1.
    let quads: Vec<[[f32; 2]; 4]> = (0..POOL / 4)
        .map(|q| {
            let (pair, k) = (q / 512, q % 512);
            let at = |dx: usize, dy: usize| uv[(2 * pair + dy) * 1024 + 2 * k + dx];
            [at(0, 0), at(1, 0), at(0, 1), at(1, 1)]
        })
        .collect();
    // The nearest texels of the coordinates, for texel fetch.
    let texel_xy: Vec<[i32; 2]> =
        uv.iter().map(|p| p.map(|c| ((c * SIZE as f32) as i32).min(SIZE as i32 - 1))).collect();
    let mut quad_out = vec![[[0.0f32; 4]; 4]; POOL / 4];
    let mut out = vec![[0.0f32; 4]; POOL];
    let n = n.min(POOL);
    let mut checksum = 0.0f32;
    if filter.starts_with("trilinear-quad") {
        // Per pixel: n pixels are n / 4 quads, in runs of one quad row (512 quads).
        for start in (0..n / 4).step_by(512) {
            let r = start..(start + 512).min(n / 4);
            if filter == "trilinear-quad-single" {
                for k in r.clone() {
                    quad_out[k] = sampler.quad(&texture, quads[k]);
                }
            } else {
                sampler.quad_batch(&texture, &quads[r.clone()], &mut quad_out[r.clone()]).unwrap();
            }
            checksum += quad_out[r].iter().map(|q| q[0][0]).sum::<f32>();
        }
        println!("{filter} {n} samples, checksum {checksum}");
        return;
    }
    if let Some(kind) = filter
        .strip_suffix("-trilinear")
        .or(filter.strip_suffix("-bilinear"))
        .filter(|k| ["array", "cube", "volume"].contains(k))
    {
        let sampler = sampler.with_wrap_w(clamp);
        let mut kind_storage = vec![Rgba8::default(); TextureArray::<Rgba8>::required_len(SIZE, SIZE, 4)];
        let layers: Vec<f32> = (0..POOL).map(|k| ((k / 64) % 4) as f32).collect();
        let uvl: Vec<[f32; 3]> = uv.iter().zip(&layers).map(|(&[u, v], &l)| [u, v, l]).collect();
        let (sin, cos) = 35f32.to_radians().sin_cos();
        let dirs: Vec<[f32; 3]> = (0..POOL)
            .map(|k| {
                let (x, y) = ((k % 1024) as f32 / 512.0 - 1.0, (k / 1024) as f32 / 512.0 - 1.0);
                [cos - x * sin, 0.4 - y, sin + x * cos]
            })
            .collect();
        let uvw: Vec<[f32; 3]> = uv.iter().map(|&[u, v]| [u, v, 0.2 + 0.3 * u + 0.2 * v]).collect();
        let four = [base.as_slice(); 4].concat();
        let array = TextureArray::<Rgba8>::build(
            &four,
            SIZE,
            SIZE,
            4,
            SIZE as usize,
            &mut kind_storage,
            BuildOptions::default(),
        )
        .unwrap();
        let mut cube_storage = vec![Rgba8::default(); CubeTexture::<Rgba8>::required_len(418, 1)];
        let cube = CubeTexture::<Rgba8>::build(
            &base[..418 * 418 * 6],
            418,
            1,
            418,
            &mut cube_storage,
            BuildOptions::default(),
        )
        .unwrap();
        let mut volume_storage = vec![Rgba8::default(); Volume::<Rgba8>::required_len(128, 128, 64)];
        let volume = Volume::<Rgba8>::build(
            &base[..128 * 128 * 64],
            128,
            128,
            64,
            128,
            &mut volume_storage,
            BuildOptions::default(),
        )
        .unwrap();
        for start in (0..n).step_by(1024) {
            let r = start..(start + 1024).min(n);
            match kind {
                "array" => {
                    sampler.sample_batch(&array, &uvl[r.clone()], Lods::PerSample(&lod[r.clone()]), &mut out[r.clone()])
                }
                "cube" => {
                    sampler.sample_batch(&cube, &dirs[r.clone()], Lods::PerSample(&lod[r.clone()]), &mut out[r.clone()])
                }
                _ => sampler.sample_batch(&volume, &uvw[r.clone()], Lods::Base, &mut out[r.clone()]),
            }
            .unwrap();
            checksum += out[r].iter().map(|c| c[0]).sum::<f32>();
        }
        println!("{filter} {n} samples, checksum {checksum}");
        return;
    }
    // SPAN=N in the environment: batches of N samples (a rasteriser's
    // spans) instead of rows of 1024, for the 2D paths below.
    let span = std::env::var("SPAN").ok().and_then(|s| s.parse().ok()).filter(|&s: &usize| s > 0).unwrap_or(1024);
    for start in (0..n).step_by(span) {
        let r = start..(start + span).min(n);
        if filter == "bilinear-single" {
            for k in r.clone() {
                out[k] = sampler.sample(&texture, [u[k], v[k]], Lod::Base);
            }
            checksum += out[r].iter().map(|c| c[0]).sum::<f32>();
            continue;
        }
        if filter == "reference-bilinear" {
            for k in r.clone() {
                out[k] = mipfilter::reference::sample(&sampler, &texture, u[k], v[k]);
            }
            checksum += out[r].iter().map(|c| c[0]).sum::<f32>();
            continue;
        }
        match filter.as_str() {
            "trilinear" | "trilinear-lod" => {
                sampler.sample_batch(&texture, &uv[r.clone()], Lods::PerSample(&lod[r.clone()]), &mut out[r.clone()])
            }
            "trilinear-grad" => sampler.sample_batch(
                &texture,
                &uv[r.clone()],
                Lods::Grad(&ddx[r.clone()], &ddy[r.clone()]),
                &mut out[r.clone()],
            ),
            "gather" => sampler.gather_batch(&texture, &uv[r.clone()], 1, &mut out[r.clone()]),
            "fetch" => sampler.fetch_batch(&texture, &texel_xy[r.clone()], 0, &mut out[r.clone()]),
            _ => sampler.sample_batch(&texture, &uv[r.clone()], Lods::Base, &mut out[r.clone()]),
        }
        .unwrap();
        checksum += out[r].iter().map(|c| c[0]).sum::<f32>();
    }
    println!("{filter} {n} samples, checksum {checksum}");
}

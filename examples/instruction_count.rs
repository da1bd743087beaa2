//! A fixed sampling workload for instruction counting:
//! `valgrind --tool=callgrind target/release/examples/instruction_count FILTER N`
//! runs N (at most 81920) samples of the rotated-minified pattern on a 1024x1024 RGBA8
//! texture (FILTER: nearest, bilinear, trilinear, bilinear-single, reference-bilinear). Running it for two
//! N and dividing the difference by the difference of N gives instructions per
//! sample without the set-up (`scripts/instruction-counts` does exactly that).

use mipfilter::{BuildOptions, Rgba8, Sampler, Texture, Tiled, Wrap};

fn main() {
    let mut args = std::env::args().skip(1);
    let filter = args.next().unwrap_or_else(|| "bilinear".into());
    let n: usize = args.next().and_then(|n| n.parse().ok()).unwrap_or(65_536);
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
        "nearest" => Sampler::NEAREST,
        "trilinear" => Sampler::TRILINEAR,
        "aniso16" => Sampler::anisotropic(16.0),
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
    let lod = vec![1.5f32; POOL];
    let uv: Vec<[f32; 2]> = u.iter().zip(&v).map(|(&u, &v)| [u, v]).collect();
    let mut out = vec![[0.0f32; 4]; POOL];
    let n = n.min(POOL);
    let mut checksum = 0.0f32;
    for start in (0..n).step_by(1024) {
        let r = start..(start + 1024).min(n);
        if filter == "bilinear-single" {
            for k in r.clone() {
                out[k] = sampler.sample(&texture, u[k], v[k]);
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
            "trilinear" => sampler.sample_lod_batch(&texture, &uv[r.clone()], &lod[r.clone()], &mut out[r.clone()]),
            _ => sampler.sample_batch(&texture, &uv[r.clone()], &mut out[r.clone()]),
        }
        .unwrap();
        checksum += out[r].iter().map(|c| c[0]).sum::<f32>();
    }
    println!("{filter} {n} samples, checksum {checksum}");
}

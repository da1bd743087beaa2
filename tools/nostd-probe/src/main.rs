//! A bare-metal binary that calls every public constructor and sampling entry
//! point of mipfilter on static buffers. It has no global allocator and no
//! `alloc` crate: if anything reachable from these calls allocated, it would
//! fail to link. Built for `thumbv7em-none-eabihf` by `.ci/run`.
#![no_std]
#![no_main]

use mipfilter::{Lod, Lods};
use core::hint::black_box;
use core::panic::PanicInfo;
use mipfilter::{
    Anisotropy, BuildOptions, CubeTexture, Filter, Linear, MipMode, R8, R32F, Rgb565, Rgba8, Rgba8Srgb, Rgba16F,
    Rgba32F, Sampler, Texel, Texture, TextureArray, Tiled, Volume, Wrap, reference,
};

const W: u32 = 13;
const H: u32 = 7;

fn exercise<T: Texel + Default>(base: &[T], storage: &mut [T], out: &mut [[f32; 4]; 4]) -> f32 {
    let mut sum = 0.0;
    let samplers = [
        Sampler::NEAREST,
        Sampler::BILINEAR.with_wrap(Wrap::ClampToBorder, Wrap::MirrorClampToEdge).with_border([1.0; 4]),
        Sampler::new(Filter::Nearest, Filter::Linear, MipMode::Nearest).with_lod_range(0.5, 3.0),
        Sampler::anisotropic(16.0).with_lod_bias(-0.5),
        Sampler::anisotropic(4.0).with_anisotropy(Anisotropy::Ewa),
    ];
    let u = black_box([0.1f32, 0.7, f32::NAN, 3.0]);
    let v = black_box([0.2f32, 0.4, 0.5, -1.0e30]);
    let uv = black_box([[u[0], v[0]], [u[1], v[1]], [u[2], v[2]], [u[3], v[3]]]);
    let lod = black_box([0.0f32, 1.5, 7.0, f32::NAN]);
    let ddx = black_box([[0.1f32, 0.0], [0.02, 0.01], [0.0; 2], [f32::INFINITY, 0.0]]);
    let ddy = black_box([[0.0f32, 0.3], [0.0, 0.02], [0.0; 2], [0.0, 1.0]]);
    if let Ok(texture) = Texture::<T>::build(base, W, H, W as usize, storage, BuildOptions::default()) {
        let mut level = [T::default(); (W * H) as usize];
        sum += f32::from(u8::from(texture.read_level(1, &mut level).is_ok()));
        for s in samplers {
            for k in 0..4 {
                sum += s.sample(&texture, [u[k], v[k]], Lod::Base)[0];
                sum += s.sample(&texture, [u[k], v[k]], Lod::At(lod[k]))[0];
                sum += s.sample(&texture, [u[k], v[k]], Lod::Grad(ddx[k], ddy[k]))[0];
                sum += s.sample(&texture, texture.to_uv([u[k], v[k]]), Lod::Base)[0];
                sum += s.sample(&texture, texture.to_uv([u[k], v[k]]), Lod::At(lod[k]))[0];
                sum += s.sample(&texture, texture.to_uv([u[k], v[k]]), Lod::Grad(texture.to_uv_derivative(ddx[k]), texture.to_uv_derivative(ddy[k])))[0];
                sum += reference::sample_grad(&s, &texture, u[k], v[k], ddx[k], ddy[k])[0];
                sum += reference::sample_lod(&s, &texture, u[k], v[k], lod[k])[0];
            }
            let _ = s.sample_batch(&texture, &uv, Lods::Base, out);
            let _ = s.sample_batch(&texture, &uv, Lods::Uniform(1.5), out);
            let _ = s.sample_batch(&texture, &uv, Lods::PerSample(&lod), out);
            let _ = s.sample_batch(&texture, &uv, Lods::Grad(&ddx, &ddy), out);
            sum += out[3][0] + s.quad(&texture, [[0.1, 0.1], [0.2, 0.1], [0.1, 0.2], [0.2, 0.2]])[0][0];
            let moved = s.with_offset([1, -2]);
            sum += moved.sample(&texture, [u[0], v[0]], Lod::Base)[0] + moved.gather(&texture, [u[1], v[1]], 2)[0];
            sum += s.fetch(&texture, [1, 2], 0)[0] + moved.fetch(&texture, [-1, 9], 1)[0];
            let _ = moved.gather_batch(&texture, &uv, 1, out);
            sum += s.compare(&texture, [u[0], v[0]], 0.5, Lod::Base)
                + s.compare(&texture, [u[1], v[1]], 0.5, Lod::Grad(ddx[1], ddy[1]));
            sum += s.gather_compare(&texture, [u[2], v[2]], lod[3])[1];
            let mut lit = [0.0f32; 4];
            let _ = s.compare_batch(&texture, &uv, &lod, Lods::Base, &mut lit);
            let _ = s.gather_compare_batch(&texture, &uv, &lod, out);
            sum += lit[2];
            let _ = moved.fetch_batch(&texture, &[[0, 1], [2, 3], [-1, 0], [99, 99]], 1, out);
        }
    }
    if let Ok(texture) = Texture::<T>::generate_in_place(storage, W, H, BuildOptions::default()) {
        sum += Sampler::TRILINEAR.sample(&texture, [0.5, 0.5], Lod::Base)[0];
    }
    if let Ok(texture) = Texture::<T, Tiled>::from_levels(storage, W, H) {
        sum += Sampler::TRILINEAR.sample(&texture, [0.5, 0.5], Lod::Base)[0];
    }
    sum += f32::from(u8::from(reference::generate_levels::<T, Tiled>(storage, W, H, BuildOptions::default()).is_ok()));
    sum
}

/// The entry point the linker keeps; everything it calls is linked.
#[unsafe(no_mangle)]
pub extern "C" fn _start() -> ! {
    let mut out = [[0.0f32; 4]; 4];
    let base = black_box([Rgba8([9, 8, 7, 6]); (W * H) as usize]);
    let mut storage = [Rgba8([0; 4]); Tiled::required_len(W, H)];
    let mut sum = exercise(&base, &mut storage, &mut out);
    let base = black_box([Rgba8Srgb([9, 8, 7, 6]); (W * H) as usize]);
    let mut storage = [Rgba8Srgb([0; 4]); Tiled::required_len(W, H)];
    sum += exercise(&base, &mut storage, &mut out);
    let base = black_box([R8(9); (W * H) as usize]);
    let mut storage = [R8(0); Tiled::required_len(W, H)];
    sum += exercise(&base, &mut storage, &mut out);
    let base = black_box([Rgba16F([0x3c00; 4]); (W * H) as usize]);
    let mut storage = [Rgba16F([0; 4]); Tiled::required_len(W, H)];
    sum += exercise(&base, &mut storage, &mut out);
    let base = black_box([Rgb565(0x1234); (W * H) as usize]);
    let mut storage = [Rgb565(0); Tiled::required_len(W, H)];
    sum += exercise(&base, &mut storage, &mut out);
    let base = black_box([Rgba32F([0.5; 4]); (W * H) as usize]);
    let mut storage = [Rgba32F([0.0; 4]); Tiled::required_len(W, H)];
    sum += exercise(&base, &mut storage, &mut out);
    let base = black_box([R32F(0.5); (W * H) as usize]);
    let mut storage = [R32F(0.0); Tiled::required_len(W, H)];
    sum += exercise(&base, &mut storage, &mut out);
    // The row-major layout too.
    let base = black_box([R8(3); 16]);
    let mut storage = [R8(0); Linear::required_len(4, 4)];
    if let Ok(texture) = Texture::<R8, Linear>::build_with_layout(&base, 4, 4, 4, &mut storage, BuildOptions::default())
    {
        sum += Sampler::anisotropic(16.0).sample(&texture, [0.5, 0.5], Lod::Grad([1.0, 0.0], [0.0, 0.1]))[0];
    }
    sum += kinds(&mut out);
    black_box(sum);
    loop {}
}

/// Arrays, cube maps and volumes: every constructor and entry point.
fn kinds(out: &mut [[f32; 4]; 4]) -> f32 {
    let mut sum = 0.0;
    let s = Sampler::anisotropic(8.0);
    let third = black_box([0.0f32, 1.6, f32::NAN, 9.0]);
    let uvl = black_box([[0.1f32, 0.2, 0.0], [0.7, 0.4, 1.6], [f32::NAN, 0.5, f32::NAN], [3.0, -1.0e30, 9.0]]);
    let ddx2 = black_box([[0.1f32, 0.0]; 4]);
    let ddy2 = black_box([[0.0f32, 0.3]; 4]);
    let base = black_box([Rgba8([1, 2, 3, 4]); 4 * 4 * 6]);
    let mut storage = [Rgba8([0; 4]); TextureArray::<Rgba8>::required_len(4, 4, 6)];
    if let Ok(array) = TextureArray::<Rgba8>::build(&base, 4, 4, 6, 4, &mut storage, BuildOptions::default()) {
        sum += s.sample(&array.layer_at(third[1]), [0.5, 0.5], Lod::Grad([0.1, 0.0], [0.0, 0.1]))[0];
        let _ = s.sample_batch(&array, &uvl, Lods::Base, out);
        let _ = s.sample_batch(&array, &uvl, Lods::PerSample(&third), out);
        let _ = s.sample_batch(&array, &uvl, Lods::Grad(&ddx2, &ddy2), out);
        let _ = s.sample_batch(&array, &uvl, Lods::SharedGrad(ddx2[0], ddy2[0]), out);
        sum += out[1][0];
        // Shadows and gathers on the array's layers, fetch by layer.
        let mut lit = [0.0; 4];
        sum += s.compare(&array, uvl[1], third[1], Lod::Grad(ddx2[0], ddy2[0]));
        let _ = s.compare_batch(&array, &uvl, &third, Lods::Uniform(0.5), &mut lit);
        let _ = s.compare_batch(&array, &uvl, &third, Lods::Grad(&ddx2, &ddy2), &mut lit);
        sum += s.gather(&array, uvl[0], 1)[0] + s.gather_compare(&array, uvl[2], 0.5)[1] + lit[3];
        let _ = s.gather_batch(&array, &uvl, 2, out);
        let _ = s.gather_compare_batch(&array, &uvl, &third, out);
        sum += s.fetch(&array, [1, 2, 3], 1)[0] + s.quad(&array, uvl)[3][0];
        let _ = s.fetch_batch(&array, &[[0, 0, 0], [9, 9, 9], [-1, 0, 2], [3, 3, 5]], 0, out);
        let _ = s.quad_batch(&array, &[uvl], &mut [[[0.0; 4]; 4]]);
        sum += out[0][0];
    }
    let dirs = black_box([[1.0f32, 0.2, -0.3], [0.0, -1.0, 0.1], [f32::NAN, 1.0, 1.0], [0.0; 3]]);
    let ddx3 = black_box([[0.01f32, 0.0, 0.0]; 4]);
    let ddy3 = black_box([[0.0f32, 0.01, 0.0]; 4]);
    if let Ok(cube) = CubeTexture::<Rgba8>::build(&base, 4, 1, 4, &mut storage, BuildOptions::default()) {
        sum += s.sample(&cube, dirs[0], Lod::Base)[0] + s.sample(&cube, dirs[1], Lod::At(1.5))[1];
        sum += s.sample(&cube.cube_at(0.0), dirs[2], Lod::Grad(ddx3[0], ddy3[0]))[2];
        let _ = s.sample_batch(&cube, &dirs, Lods::Base, out);
        let _ = s.sample_batch(&cube, &dirs, Lods::PerSample(&third), out);
        let _ = s.sample_batch(&cube, &dirs, Lods::Grad(&ddx3, &ddy3), out);
        sum += reference::sample_cube_grad(&s, &cube, dirs[3], ddx3[1], ddy3[1])[0] + out[2][0];
        // Point-light shadows, seamless gathers, quads, cube arrays.
        let mut lit = [0.0; 4];
        sum += s.compare(&cube, dirs[0], third[0], Lod::At(1.0)) + s.gather(&cube, dirs[1], 0)[2];
        let _ = s.compare_batch(&cube, &dirs, &third, Lods::PerSample(&third), &mut lit);
        let _ = s.gather_compare_batch(&cube, &dirs, &third, out);
        sum += s.quad(&cube, dirs)[1][0] + lit[0] + out[3][1];
        let cubes = cube.as_cube_array();
        let coords = dirs.map(|[x, y, z]| [x, y, z, third[1]]);
        sum += s.sample(&cubes, coords[0], Lod::Base)[0] + s.compare(&cubes, coords[1], 0.5, Lod::Base);
        let _ = s.sample_batch(&cubes, &coords, Lods::SharedGrad(ddx3[0], ddy3[0]), out);
        let _ = s.compare_batch(&cubes, &coords, &third, Lods::Grad(&ddx3, &ddy3), &mut lit);
        let _ = s.gather_batch(&cubes, &coords, 1, out);
        sum += s.gather_compare(&cubes, coords[2], 0.25)[0] + lit[2] + out[1][1];
    }
    let mut volume_storage = [Rgba8([0; 4]); Volume::<Rgba8>::required_len(4, 4, 6)];
    if let Ok(volume) = Volume::<Rgba8>::build(&base, 4, 4, 6, 4, &mut volume_storage, BuildOptions::default()) {
        let t = Sampler::TRILINEAR.with_wrap_w(Wrap::ClampToBorder);
        sum += t.sample(&volume, dirs[0], Lod::Base)[0] + t.sample(&volume, dirs[1], Lod::At(0.5))[0];
        sum += t.sample(&volume, dirs[2], Lod::Grad(ddx3[0], ddy3[0]))[0];
        let _ = t.sample_batch(&volume, &dirs, Lods::Base, out);
        let _ = t.sample_batch(&volume, &dirs, Lods::PerSample(&third), out);
        let _ = t.sample_batch(&volume, &dirs, Lods::Grad(&ddx3, &ddy3), out);
        sum += reference::sample_volume_lod(&t, &volume, dirs[3], 1.0)[0] + out[3][0];
        sum += t.fetch(&volume, [1, 2, 3], 0)[0] + t.quad(&volume, dirs)[2][0];
        let _ = t.fetch_batch(&volume, &[[0, 0, 0], [3, 3, 5], [-1, 0, 0], [4, 0, 0]], 1, out);
        sum += out[1][0];
    }
    sum
}

#[panic_handler]
fn panic(_: &PanicInfo) -> ! {
    loop {}
}

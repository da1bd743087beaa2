//! A bare-metal binary that calls every public constructor and sampling entry
//! point of mipfilter on static buffers. It has no global allocator and no
//! `alloc` crate: if anything reachable from these calls allocated, it would
//! fail to link. Built for `thumbv7em-none-eabihf` by `.ci/run`.
#![no_std]
#![no_main]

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
                sum += s.sample(&texture, u[k], v[k])[0];
                sum += s.sample_lod(&texture, u[k], v[k], lod[k])[0];
                sum += s.sample_grad(&texture, u[k], v[k], ddx[k], ddy[k])[0];
                sum += s.sample_texel(&texture, u[k], v[k])[0];
                sum += s.sample_texel_lod(&texture, u[k], v[k], lod[k])[0];
                sum += s.sample_texel_grad(&texture, u[k], v[k], ddx[k], ddy[k])[0];
                sum += reference::sample_grad(&s, &texture, u[k], v[k], ddx[k], ddy[k])[0];
                sum += reference::sample_lod(&s, &texture, u[k], v[k], lod[k])[0];
            }
            let _ = s.sample_batch(&texture, &uv, out);
            let _ = s.sample_batch_at_lod(&texture, &uv, 1.5, out);
            let _ = s.sample_lod_batch(&texture, &uv, &lod, out);
            let _ = s.sample_grad_batch(&texture, &uv, &ddx, &ddy, out);
            sum += out[3][0] + s.sample_quad(&texture, [[0.1, 0.1], [0.2, 0.1], [0.1, 0.2], [0.2, 0.2]])[0][0];
            let moved = s.with_offset([1, -2]);
            sum += moved.sample(&texture, u[0], v[0])[0] + moved.gather(&texture, u[1], v[1], 2)[0];
            sum += s.fetch(&texture, 1, 2, 0)[0] + moved.fetch(&texture, -1, 9, 1)[0];
            let _ = moved.gather_batch(&texture, &uv, 1, out);
            sum += s.sample_compare(&texture, u[0], v[0], 0.5)
                + s.sample_compare_grad(&texture, u[1], v[1], 0.5, ddx[1], ddy[1]);
            sum += s.gather_compare(&texture, u[2], v[2], lod[3])[1];
            let mut lit = [0.0f32; 4];
            let _ = s.sample_compare_batch(&texture, &uv, &lod, &mut lit);
            let _ = s.gather_compare_batch(&texture, &uv, &lod, out);
            sum += lit[2];
            let _ = moved.fetch_batch(&texture, &[[0, 1], [2, 3], [-1, 0], [99, 99]], 1, out);
        }
    }
    if let Ok(texture) = Texture::<T>::generate_in_place(storage, W, H, BuildOptions::default()) {
        sum += Sampler::TRILINEAR.sample(&texture, 0.5, 0.5)[0];
    }
    if let Ok(texture) = Texture::<T, Tiled>::from_levels(storage, W, H) {
        sum += Sampler::TRILINEAR.sample(&texture, 0.5, 0.5)[0];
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
        sum += Sampler::anisotropic(16.0).sample_grad(&texture, 0.5, 0.5, [1.0, 0.0], [0.0, 0.1])[0];
    }
    sum += kinds(&mut out);
    black_box(sum);
    loop {}
}

/// Arrays, cube maps and volumes: every constructor and entry point.
fn kinds(out: &mut [[f32; 4]; 4]) -> f32 {
    let mut sum = 0.0;
    let s = Sampler::anisotropic(8.0);
    let uv = black_box([[0.1f32, 0.2], [0.7, 0.4], [f32::NAN, 0.5], [3.0, -1.0e30]]);
    let third = black_box([0.0f32, 1.6, f32::NAN, 9.0]);
    let ddx2 = black_box([[0.1f32, 0.0]; 4]);
    let ddy2 = black_box([[0.0f32, 0.3]; 4]);
    let base = black_box([Rgba8([1, 2, 3, 4]); 4 * 4 * 6]);
    let mut storage = [Rgba8([0; 4]); TextureArray::<Rgba8>::required_len(4, 4, 6)];
    if let Ok(array) = TextureArray::<Rgba8>::build(&base, 4, 4, 6, 4, &mut storage, BuildOptions::default()) {
        sum += s.sample_grad(&array.layer_at(third[1]), 0.5, 0.5, [0.1, 0.0], [0.0, 0.1])[0];
        let _ = s.sample_array_batch(&array, &uv, &third, out);
        let _ = s.sample_array_lod_batch(&array, &uv, &third, &third, out);
        let _ = s.sample_array_grad_batch(&array, &uv, &third, &ddx2, &ddy2, out);
        sum += out[1][0];
    }
    let dirs = black_box([[1.0f32, 0.2, -0.3], [0.0, -1.0, 0.1], [f32::NAN, 1.0, 1.0], [0.0; 3]]);
    let ddx3 = black_box([[0.01f32, 0.0, 0.0]; 4]);
    let ddy3 = black_box([[0.0f32, 0.01, 0.0]; 4]);
    if let Ok(cube) = CubeTexture::<Rgba8>::build(&base, 4, 1, 4, &mut storage, BuildOptions::default()) {
        sum += s.sample_cube(&cube, dirs[0])[0] + s.sample_cube_lod(&cube, dirs[1], 1.5)[1];
        sum += s.sample_cube_grad(&cube.cube_at(0.0), dirs[2], ddx3[0], ddy3[0])[2];
        let _ = s.sample_cube_batch(&cube, &dirs, out);
        let _ = s.sample_cube_lod_batch(&cube, &dirs, &third, out);
        let _ = s.sample_cube_grad_batch(&cube, &dirs, &ddx3, &ddy3, out);
        sum += reference::sample_cube_grad(&s, &cube, dirs[3], ddx3[1], ddy3[1])[0] + out[2][0];
    }
    let mut volume_storage = [Rgba8([0; 4]); Volume::<Rgba8>::required_len(4, 4, 6)];
    if let Ok(volume) = Volume::<Rgba8>::build(&base, 4, 4, 6, 4, &mut volume_storage, BuildOptions::default()) {
        let t = Sampler::TRILINEAR.with_wrap_w(Wrap::ClampToBorder);
        sum += t.sample_volume(&volume, dirs[0])[0] + t.sample_volume_lod(&volume, dirs[1], 0.5)[0];
        sum += t.sample_volume_grad(&volume, dirs[2], ddx3[0], ddy3[0])[0];
        let _ = t.sample_volume_batch(&volume, &dirs, out);
        let _ = t.sample_volume_lod_batch(&volume, &dirs, &third, out);
        let _ = t.sample_volume_grad_batch(&volume, &dirs, &ddx3, &ddy3, out);
        sum += reference::sample_volume_lod(&t, &volume, dirs[3], 1.0)[0] + out[3][0];
    }
    sum
}

#[panic_handler]
fn panic(_: &PanicInfo) -> ! {
    loop {}
}

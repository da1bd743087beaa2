//! Nothing allocates: every constructor and sampling entry point run
//! between two readings of an allocation counter. The counter is the
//! suite's global allocator, `System` counted per thread, so that the tests
//! running beside this one on other threads do not count; what this test's
//! thread allocates between the readings is what the crate allocated.

use mipfilter::*;
use std::alloc::{GlobalAlloc, Layout as AllocLayout, System};
use std::cell::Cell;

struct CountingPerThread;

thread_local! {
    // Const-initialised and without a destructor: reading it allocates
    // nothing and registers nothing, so the allocator may use it.
    static ALLOCATIONS: Cell<usize> = const { Cell::new(0) };
}

fn count_one() {
    // `try_with`: a thread being torn down has no counter left to bump.
    let _ = ALLOCATIONS.try_with(|count| count.set(count.get() + 1));
}

/// This thread's allocations so far.
fn allocations() -> usize {
    ALLOCATIONS.with(Cell::get)
}

unsafe impl GlobalAlloc for CountingPerThread {
    unsafe fn alloc(&self, layout: AllocLayout) -> *mut u8 {
        count_one();
        unsafe { System.alloc(layout) }
    }
    unsafe fn dealloc(&self, ptr: *mut u8, layout: AllocLayout) {
        unsafe { System.dealloc(ptr, layout) }
    }
    unsafe fn realloc(&self, ptr: *mut u8, layout: AllocLayout, new_size: usize) -> *mut u8 {
        count_one();
        unsafe { System.realloc(ptr, layout, new_size) }
    }
}

#[global_allocator]
static GLOBAL: CountingPerThread = CountingPerThread;

fn exercise<T: Texel>(base: &[T], storage: &mut [T], scratch: &mut [T], out: &mut [[f32; 4]]) -> f32 {
    let (w, h) = (37, 21);
    let mut sum = 0.0;
    let texture = Texture::<T>::build(base, w, h, w as usize, storage, BuildOptions::default()).expect("valid");
    let mut level = [T::zeroed(); 37 * 21];
    texture.read_level(1, &mut level).expect("level 1");
    let samplers = [
        Sampler::NEAREST,
        Sampler::BILINEAR.with_wrap(Wrap::ClampToBorder, Wrap::MirroredRepeat).with_border([1.0, 0.0, 0.5, 1.0]),
        Sampler::TRILINEAR.with_lod_bias(0.5),
        Sampler::anisotropic(16.0),
        Sampler::anisotropic(8.0).with_anisotropy(Anisotropy::Ewa),
    ];
    let u = [0.1f32, 0.5, f32::NAN, 2.5, -1.0e30];
    let v = [0.9f32, 0.25, 0.5, f32::INFINITY, 0.0];
    let uv: [[f32; 2]; 5] = core::array::from_fn(|k| [u[k], v[k]]);
    let lod = [0.0f32, 1.5, f32::NAN, 9.0, -3.0];
    let ddx = [[0.3f32, 0.0], [0.01, 0.02], [f32::NAN, 0.0], [1e30, 0.0], [0.0, 0.0]];
    let ddy = [[0.0f32, 0.02], [0.0, 0.2], [0.0, 0.1], [0.0, 1e-30], [0.0, 0.0]];
    for s in samplers {
        for k in 0..u.len() {
            sum += s.sample(&texture, [u[k], v[k]], Lod::Base)[0];
            sum += s.sample(&texture, [u[k], v[k]], Lod::At(lod[k]))[1];
            sum += s.sample(&texture, [u[k], v[k]], Lod::Grad(ddx[k], ddy[k]))[2];
            sum += s.sample(&texture, texture.to_uv([u[k] * 9.0, v[k]]), Lod::Base)[0];
            sum += s.sample(&texture, texture.to_uv([u[k], v[k]]), Lod::At(lod[k]))[0];
            sum += s.sample(
                &texture,
                texture.to_uv([u[k], v[k]]),
                Lod::Grad(texture.to_uv_derivative(ddx[k]), texture.to_uv_derivative(ddy[k])),
            )[0];
            sum += reference::sample_grad(&s, &texture, u[k], v[k], ddx[k], ddy[k])[3];
        }
        s.sample_batch(&texture, &uv, Lods::Base, out).expect("lengths");
        s.sample_batch(&texture, &uv, Lods::Uniform(2.5), out).expect("lengths");
        s.sample_batch(&texture, &uv, Lods::PerSample(&lod), out).expect("lengths");
        s.sample_batch(&texture, &uv, Lods::Grad(&ddx, &ddy), out).expect("lengths");
        sum += out[4][0];
        sum += s.quad(&texture, [[0.1, 0.1], [0.2, 0.1], [0.1, 0.3], [0.2, 0.3]])[3][0];
    }
    let wrapped = Texture::<T>::from_levels(storage, w, h).expect("valid");
    sum += Sampler::TRILINEAR.sample(&wrapped, [0.5, 0.5], Lod::Base)[0];
    scratch.copy_from_slice(storage);
    let regenerated =
        Texture::<T>::generate_in_place(scratch, w, h, BuildOptions::default().with_alpha(AlphaMode::Straight))
            .expect("valid");
    sum += Sampler::TRILINEAR.sample(&regenerated, [0.5, 0.5], Lod::At(2.0))[0];
    reference::generate_levels::<T, Tiled>(scratch, w, h, BuildOptions::default()).expect("valid");
    sum
}

#[test]
fn building_and_sampling_allocate_nothing() {
    let len = Tiled::required_len(37, 21);
    // Every buffer is made before counting starts.
    let rgba: Vec<Rgba8> = (0..37 * 21).map(|i| Rgba8([i as u8, (i * 7) as u8, 3, 200])).collect();
    let (mut storage, mut scratch) = (vec![Rgba8::default(); len], vec![Rgba8::default(); len]);
    let srgb: Vec<Rgba8Srgb> = rgba.iter().map(|t| Rgba8Srgb(t.0)).collect();
    let (mut storage_s, mut scratch_s) = (vec![Rgba8Srgb::default(); len], vec![Rgba8Srgb::default(); len]);
    let r8: Vec<R8> = rgba.iter().map(|t| R8(t.0[0])).collect();
    let (mut storage_r, mut scratch_r) = (vec![R8::default(); len], vec![R8::default(); len]);
    let f: Vec<Rgba32F> = rgba.iter().map(|t| Rgba32F(t.0.map(|c| f32::from(c) / 255.0))).collect();
    let (mut storage_f, mut scratch_f) = (vec![Rgba32F::default(); len], vec![Rgba32F::default(); len]);
    let rf: Vec<R32F> = f.iter().map(|t| R32F(t.0[0])).collect();
    let (mut storage_rf, mut scratch_rf) = (vec![R32F::default(); len], vec![R32F::default(); len]);
    let mut out = vec![[0.0f32; 4]; 5];

    let before = allocations();
    let mut sum = exercise(&rgba, &mut storage, &mut scratch, &mut out);
    sum += exercise(&srgb, &mut storage_s, &mut scratch_s, &mut out);
    sum += exercise(&r8, &mut storage_r, &mut scratch_r, &mut out);
    sum += exercise(&f, &mut storage_f, &mut scratch_f, &mut out);
    sum += exercise(&rf, &mut storage_rf, &mut scratch_rf, &mut out);
    let after = allocations();

    assert!(sum.is_finite());
    assert_eq!(after - before, 0, "{} allocations while building and sampling", after - before);
    // The counter works: an allocation between two readings is seen.
    let probe = allocations();
    let boxed = std::hint::black_box(Box::new(7u64));
    assert!(allocations() > probe && *boxed == 7);
}

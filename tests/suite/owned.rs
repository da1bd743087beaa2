//! Owning textures and chains: what an engine holds. Built from a row-major
//! slice, edited in place and regenerated, read back, sampled through the
//! same entry points as the borrowed texture; bad input is a typed error.

use crate::common::*;
use mipfilter::*;

fn base(w: u32, h: u32, seed: u64) -> Vec<Rgba8> {
    Owned::<Rgba8>::random::<Tiled>(w, h, seed).base
}

#[test]
fn an_owned_texture_samples_like_the_borrowed_one() {
    let (w, h) = (37, 20);
    let pixels = base(w, h, 1);
    let owned = OwnedTexture::<Rgba8>::new(&pixels, w, h, w as usize, BuildOptions::default()).unwrap();
    let mut storage = vec![Rgba8::default(); Texture::<Rgba8>::required_len(w, h)];
    let borrowed = Texture::<Rgba8>::build(&pixels, w, h, w as usize, &mut storage, BuildOptions::default()).unwrap();
    assert_eq!(owned.texels(), borrowed.texels());
    let s = Sampler::anisotropic(8.0).with_wrap(Wrap::Repeat, Wrap::ClampToEdge);
    let (u, v) = ([0.1f32, 0.5, 0.93], [0.2f32, 0.7, 0.4]);
    let uv = [[u[0], v[0]], [u[1], v[1]], [u[2], v[2]]];
    for k in 0..3 {
        assert_eq!(s.sample(&owned, [u[k], v[k]], Lod::Base), s.sample(&borrowed, [u[k], v[k]], Lod::Base));
        assert_eq!(s.sample(&owned, [u[k], v[k]], Lod::At(1.3)), s.sample(&borrowed, [u[k], v[k]], Lod::At(1.3)));
        let (ddx, ddy) = ([0.05, 0.01], [0.0, 0.004]);
        assert_eq!(
            s.sample(&owned, [u[k], v[k]], Lod::Grad(ddx, ddy)),
            s.sample(&borrowed, [u[k], v[k]], Lod::Grad(ddx, ddy))
        );
    }
    let (mut a, mut b) = ([[0.0; 4]; 3], [[0.0; 4]; 3]);
    s.sample_batch(&owned, &uv, Lods::PerSample(&[0.5, 1.5, 2.5]), &mut a).unwrap();
    s.sample_batch(&borrowed, &uv, Lods::PerSample(&[0.5, 1.5, 2.5]), &mut b).unwrap();
    assert_eq!(a, b);
    let quad = [[0.1, 0.1], [0.12, 0.1], [0.1, 0.13], [0.12, 0.13]];
    assert_eq!(s.quad(&owned, quad), s.quad(&borrowed, quad));
}

#[test]
fn editing_level_zero_and_regenerating_equals_a_fresh_build() {
    let (w, h) = (33, 16);
    let mut pixels = base(w, h, 2);
    let mut owned =
        OwnedTexture::<Rgba8, Linear>::new_with_layout(&pixels, w, h, w as usize, BuildOptions::default()).unwrap();
    for (x, y) in [(0, 0), (32, 15), (7, 9)] {
        *owned.texel_mut(x, y).unwrap() = Rgba8([255, 0, 255, 0]);
        pixels[(y * w + x) as usize] = Rgba8([255, 0, 255, 0]);
    }
    assert!(owned.texel_mut(33, 0).is_none() && owned.texel_mut(0, 16).is_none());
    owned.regenerate();
    let fresh =
        OwnedTexture::<Rgba8, Linear>::new_with_layout(&pixels, w, h, w as usize, BuildOptions::default()).unwrap();
    assert_eq!(owned.texels(), fresh.texels());
    // Replacing level 0 wholesale.
    let other = base(w, h, 3);
    owned.write_level0(&other, w as usize).unwrap();
    assert_eq!(owned.level_to_vec(0).unwrap(), other);
    assert_eq!(
        owned.write_level0(&other[..5], w as usize),
        Err(Error::BaseTooShort { needed: (w * h) as usize, got: 5 })
    );
}

#[test]
fn levels_read_back_row_major() {
    let owned = OwnedTexture::<R8>::new(&[R8(0), R8(10), R8(20), R8(30)], 2, 2, 2, BuildOptions::default()).unwrap();
    assert_eq!(owned.level_to_vec(0).unwrap(), [R8(0), R8(10), R8(20), R8(30)]);
    assert_eq!(owned.level_to_vec(1).unwrap(), [R8(15)]);
    assert_eq!(owned.level_to_vec(2), Err(Error::LevelOutOfRange { level: 2, levels: 2 }));
    let mut short = [R8(0); 3];
    assert_eq!(owned.read_level(0, &mut short), Err(Error::OutputTooShort { needed: 4, got: 3 }));
}

#[test]
fn owned_construction_errors() {
    let o = BuildOptions::default();
    assert_eq!(OwnedTexture::<R8>::new(&[], 0, 4, 0, o).err(), Some(Error::ZeroDimension { width: 0, height: 4 }));
    // Refused before any allocation: 65537 x 65537 would be about 5.7 GB of texels.
    assert_eq!(
        OwnedTexture::<Rgba32F>::new(&[], 65_537, 65_537, 65_537, o).err(),
        Some(Error::TooLarge { width: 65_537, height: 65_537, max: MAX_DIMENSION })
    );
    assert_eq!(
        OwnedTexture::<R8>::new(&[R8(0); 4], 4, 1, 3, o).err(),
        Some(Error::StrideTooSmall { stride: 3, width: 4 })
    );
    assert_eq!(OwnedTexture::<R8>::new(&[R8(0); 5], 3, 2, 3, o).err(), Some(Error::BaseTooShort { needed: 6, got: 5 }));
}

#[test]
fn a_chain_builds_into_storage_it_does_not_keep_borrowed() {
    struct Material {
        chain: Chain<Rgba8>,
        storage: Vec<Rgba8>,
    }
    let (w, h) = (48, 32);
    let pixels = base(w, h, 4);
    let chain = Chain::<Rgba8>::new(w, h).unwrap();
    assert_eq!(chain.required_len(), Tiled::required_len(w, h));
    let mut material = Material { chain, storage: vec![Rgba8::default(); chain.required_len()] };
    material.chain.build(&pixels, w as usize, &mut material.storage, BuildOptions::default()).unwrap();
    // The storage is free again: edit it, regenerate, view it.
    let index = material.chain.texel_index(3, 4).unwrap();
    material.storage[index] = Rgba8([1, 2, 3, 4]);
    material.chain.generate(&mut material.storage, BuildOptions::default()).unwrap();
    let texture = material.chain.texture(&material.storage);
    assert_eq!(texture.texel(0, 3, 4), Some(Rgba8([1, 2, 3, 4])));
    let mut expected = pixels.clone();
    expected[4 * w as usize + 3] = Rgba8([1, 2, 3, 4]);
    let fresh = OwnedTexture::<Rgba8>::new(&expected, w, h, w as usize, BuildOptions::default()).unwrap();
    assert_eq!(texture.texels(), fresh.texels());
    // Errors: short storage, short base; a shorter slice viewed reads zero, never panics.
    let mut short = vec![Rgba8::default(); 10];
    assert!(matches!(
        chain.build(&pixels, w as usize, &mut short, BuildOptions::default()),
        Err(Error::StorageTooShort { .. })
    ));
    assert!(matches!(chain.generate(&mut short, BuildOptions::default()), Err(Error::StorageTooShort { .. })));
    assert!(matches!(
        chain.build(&pixels[..10], w as usize, &mut material.storage, BuildOptions::default()),
        Err(Error::BaseTooShort { .. })
    ));
    let truncated = chain.texture(&short);
    assert_eq!(Sampler::TRILINEAR.sample(&truncated, [0.9, 0.9], Lod::At(3.0)), [0.0; 4]);
    assert_eq!(chain.texel_index(48, 0), None);
}

#[test]
fn debug_is_a_summary() {
    let pixels = vec![Rgba8::default(); 1024 * 1024];
    let owned = OwnedTexture::<Rgba8>::new(&pixels, 1024, 1024, 1024, BuildOptions::default()).unwrap();
    let text = format!("{owned:?}");
    assert_eq!(text, format!("OwnedTexture<Rgba8, Tiled> {{ 1024x1024, 11 levels, {} texels }}", owned.texels().len()));
    assert!(format!("{:?}", owned.texture()).starts_with("Texture<Rgba8, Tiled> { 1024x1024, 11 levels"));
    assert_eq!(
        format!("{:?}", Chain::<R8, Linear>::new_with_layout(5, 3).unwrap()),
        "Chain<R8, Linear> { 5x3, 3 levels, 18 texels }"
    );
    // The name the user wrote: `Tiled` above, `TiledN<2>` here.
    assert!(
        format!("{:?}", Chain::<R8, TiledN<2>>::new_with_layout(4, 4).unwrap()).starts_with("Chain<R8, TiledN<2>>")
    );
    assert!(format!("{:?}", Chain::<R8>::new(4, 4).unwrap()).starts_with("Chain<R8, Tiled>"));
}

/// The owning volume reports what `Volume::build` reports, for every bad
/// input, before it allocates; built, it holds what `Volume::build` builds.
#[test]
fn owned_volume_errors_and_texels_are_the_borrowed_ones() {
    let base: Vec<R8> = (0..4 * 3 * 2).map(|k| R8(k as u8 * 9)).collect();
    let cases: [(u32, u32, u32, usize, BuildOptions); 6] = [
        (4, 3, 2, 4, BuildOptions::default()),
        (4, 3, 0, 4, BuildOptions::default()),
        (4, 3, 2, 3, BuildOptions::default()),
        (4, 3, 3, 4, BuildOptions::default()),
        (4, 3, 2, 4, BuildOptions::default().with_level_count(0)),
        (4, 3, 2, 4, BuildOptions::default().with_level_count(4)),
    ];
    for (w, h, d, stride, options) in cases {
        let owned = OwnedVolume::<R8>::new(&base, w, h, d, stride, options);
        let mut storage = vec![R8(0); Volume::<R8>::required_len(4, 3, 3)];
        let borrowed = Volume::<R8>::build(&base, w, h, d, stride, &mut storage, options);
        match (owned, borrowed) {
            (Ok(owned), Ok(borrowed)) => {
                assert_eq!(owned.volume().texels(), &borrowed.texels()[..owned.volume().texels().len()]);
                assert_eq!(owned.volume().level_count(), borrowed.level_count());
            }
            (owned, borrowed) => assert_eq!(owned.err(), borrowed.err(), "{w}x{h}x{d} stride {stride}"),
        }
    }
    // Editing level 0 and regenerating: level 1 is the new mean, by hand.
    let mut owned = OwnedVolume::<R8>::new(&[R8(10); 8], 2, 2, 2, 2, BuildOptions::default()).unwrap();
    *owned.texel_mut(1, 1, 1).unwrap() = R8(90);
    assert!(owned.texel_mut(2, 0, 0).is_none());
    owned.regenerate();
    assert_eq!(owned.volume().texel(1, 0, 0, 0), Some(R8(20))); // (7 * 10 + 90) / 8
    assert_eq!(owned.clone().into_texels().len(), 9);
}

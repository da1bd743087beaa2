//! Textures with any level count from 1 to the full chain (Vulkan's
//! `mipLevels`), for every kind: 2D, arrays, cube maps and 3D, borrowed and
//! owned.
//!
//! What the spec fixes, and so what is asserted here:
//! * the levels are stored level 0 first (spec section 4), so a partial
//!   chain's storage is the full chain's first `levels` levels, bit for bit,
//!   and its length is the sum of those levels (worked by hand below);
//! * the level of detail clamps to the last level a texture has (spec
//!   section 6: `q = levels - 1`), so an isotropic filter reads a partial
//!   chain exactly as it reads the full chain with `max_lod = levels - 1`;
//! * every entry point on a partial chain agrees with the reference, and the
//!   reference with the independent f64 oracle (which counts the levels it
//!   is given);
//! * a level count of 0 or past the full chain is `Error::LevelCount`, and
//!   storage one texel short is `Error::StorageTooShort`, for every
//!   constructor.

use crate::common::strategies::{Query, config, query, sampler};
use crate::common::{Owned, every_entry_point_matches_reference, layered};
use mipfilter::*;
use proptest::prelude::*;

/// `rows` pseudo-random rows of `width` RGBA8 texels (stacked images).
fn random_rows(width: u32, rows: u32, seed: u64) -> Vec<Rgba8> {
    Owned::<Rgba8>::random::<Linear>(width, rows, seed).base
}

/// The isotropic samplers whose reads of a partial chain equal the full
/// chain's with `max_lod = levels - 1` (anisotropic plans also count the
/// levels, which the oracle checks instead).
/// Their filters for magnification and minification are the same, so that
/// the clamp of the LOD range (which also decides magnification) and the
/// clamp to the last level (which does not) choose the same texels.
fn isotropic(choice: usize, wrap: Wrap) -> Sampler {
    let filter = [Filter::Nearest, Filter::Linear][choice % 2];
    let mip = [MipMode::None, MipMode::Nearest, MipMode::Linear][choice / 2 % 3];
    Sampler::TRILINEAR.with_filters(filter, filter).with_mip_mode(mip).with_wrap(wrap, wrap).with_wrap_w(wrap)
}

/// `s` on the full chain, clamped to the partial chain's last level.
fn clamped(s: Sampler, levels: usize) -> Sampler {
    let last = (levels - 1) as f32;
    s.with_lod_range(s.min_lod().min(last), s.max_lod().min(last))
}

fn close(a: [f32; 4], b: [f32; 4], what: &str) {
    for c in 0..4 {
        assert!((a[c] - b[c]).abs() <= 1e-6, "{what}: {a:?} vs {b:?}");
    }
}

#[test]
fn partial_lengths_are_the_sums_of_their_levels() {
    // Linear 5x3: levels 5x3, 2x1, 1x1.
    assert_eq!(Texture::<R8, Linear>::required_len_partial(5, 3, 1), 15);
    assert_eq!(Texture::<R8, Linear>::required_len_partial(5, 3, 2), 15 + 2);
    assert_eq!(Texture::<R8, Linear>::required_len_partial(5, 3, 3), 15 + 2 + 1);
    assert_eq!(Texture::<R8, Linear>::required_len_partial(5, 3, 3), Texture::<R8, Linear>::required_len(5, 3));
    // Tiled 40x24: level 0 pads to 3x2 tiles of 256; 20x12 is row-major (240).
    assert_eq!(Texture::<R8>::required_len_partial(40, 24, 1), 6 * 256);
    assert_eq!(Texture::<R8>::required_len_partial(40, 24, 2), 6 * 256 + 240);
    // Arrays and cube maps: a layer's partial chain per layer.
    assert_eq!(TextureArray::<R8, Linear>::required_len_partial(5, 3, 4, 2), 4 * 17);
    assert_eq!(CubeTexture::<R8, Linear>::required_len_partial(4, 2, 2), 12 * (16 + 4));
    // 3D, Linear 4x2x2: 16, then 2x1x1 (2), then 1x1x1.
    assert_eq!(Volume::<R8, Linear>::required_len_partial(4, 2, 2, 2), 16 + 2);
    // Counts out of range, and sizes the crate rejects, need nothing.
    for levels in [0, 4, usize::MAX] {
        assert_eq!(Texture::<R8, Linear>::required_len_partial(5, 3, levels), 0, "{levels}");
    }
    assert_eq!(Texture::<R8, Linear>::required_len_partial(0, 3, 1), 0);
    assert_eq!(TextureArray::<R8, Linear>::required_len_partial(5, 3, 0, 1), 0);
    assert_eq!(Volume::<R8, Linear>::required_len_partial(4, 2, 2, 4), 0);
}

fn unit<X>(result: Result<X, Error>) -> Result<(), Error> {
    result.map(|_| ())
}

#[test]
fn every_constructor_rejects_level_counts_out_of_range() {
    let base = vec![R8(7); 64 * 64 * 6];
    let mut storage = vec![R8(0); 1 << 16];
    // 8x4: 4 levels (8x4, 4x2, 2x1, 1x1); 8x8 cube faces: 4 levels; 8x4x2 volume: 4.
    for (levels, max) in [(0, 4), (5, 4), (usize::MAX, 4)] {
        let want = Err::<(), _>(Error::LevelCount { levels, max });
        let options = BuildOptions::default().with_level_count(levels);
        assert_eq!(unit(Texture::build(&base, 8, 4, 8, &mut storage, options)), want);
        assert_eq!(unit(Texture::<R8, Linear>::build_with_layout(&base, 8, 4, 8, &mut storage, options)), want);
        assert_eq!(unit(Texture::generate_in_place(&mut storage, 8, 4, options)), want);
        assert_eq!(unit(Texture::from_partial_levels(&storage, 8, 4, levels)), want);
        assert_eq!(unit(Texture::<R8, Linear>::from_partial_levels_with_layout(&storage, 8, 4, levels)), want);
        assert_eq!(unit(Chain::<R8>::new(8, 4).unwrap().with_level_count(levels)), want);
        assert_eq!(unit(Geometry::with_level_count::<Tiled>(8, 4, levels)), want);
        assert_eq!(unit(reference::generate_levels::<R8, Linear>(&mut storage, 8, 4, options)), want);
        assert_eq!(unit(TextureArray::build(&base, 8, 4, 3, 8, &mut storage, options)), want);
        assert_eq!(unit(TextureArray::generate_in_place(&mut storage, 8, 4, 3, options)), want);
        assert_eq!(unit(TextureArray::from_partial_levels(&storage, 8, 4, 3, levels)), want);
        assert_eq!(unit(CubeTexture::build(&base, 8, 1, 8, &mut storage, options)), want);
        assert_eq!(unit(CubeTexture::from_partial_levels(&storage, 8, 1, levels)), want);
        assert_eq!(unit(Volume::build(&base, 8, 4, 2, 8, &mut storage, options)), want);
        assert_eq!(unit(Volume::from_partial_levels(&storage, 8, 4, 2, levels)), want);
        assert_eq!(unit(VolumeGeometry::with_level_count::<Linear>(8, 4, 2, levels)), want);
        assert_eq!(unit(OwnedTexture::new(&base, 8, 4, 8, options)), want);
        assert_eq!(unit(OwnedTextureArray::new(&base, 8, 4, 3, 8, options)), want);
        assert_eq!(unit(OwnedCubeTexture::new(&base, 8, 1, 8, options)), want);
    }
    // The size is checked before the count.
    let bad_size = Texture::from_partial_levels(&storage, 0, 4, 9).map(|_| ());
    assert_eq!(bad_size, Err(Error::ZeroDimension { width: 0, height: 4 }));
}

#[test]
fn partial_storage_one_texel_short_is_rejected() {
    let base = vec![R8(7); 8 * 4 * 6];
    for levels in 1..=4 {
        let options = BuildOptions::default().with_level_count(levels);
        let needed = Texture::<R8>::required_len_partial(8, 4, levels);
        let mut short = vec![R8(0); needed - 1];
        let got = Texture::build(&base, 8, 4, 8, &mut short, options).map(|_| ());
        assert_eq!(got, Err(Error::StorageTooShort { needed, got: needed - 1 }));
        let got = Texture::from_partial_levels(&short, 8, 4, levels).map(|_| ());
        assert_eq!(got, Err(Error::StorageTooShort { needed, got: needed - 1 }));
        let needed = TextureArray::<R8>::required_len_partial(8, 4, 3, levels);
        let got = TextureArray::from_partial_levels(&vec![R8(0); needed - 1], 8, 4, 3, levels).map(|_| ());
        assert_eq!(got, Err(Error::StorageTooShort { needed, got: needed - 1 }));
        let needed = CubeTexture::<R8>::required_len_partial(8, 1, levels);
        let got = CubeTexture::from_partial_levels(&vec![R8(0); needed - 1], 8, 1, levels).map(|_| ());
        assert_eq!(got, Err(Error::StorageTooShort { needed, got: needed - 1 }));
        let needed = Volume::<R8>::required_len_partial(8, 4, 2, levels);
        let got = Volume::from_partial_levels(&vec![R8(0); needed - 1], 8, 4, 2, levels).map(|_| ());
        assert_eq!(got, Err(Error::StorageTooShort { needed, got: needed - 1 }));
    }
}

#[test]
fn a_single_level_texture_has_no_level_one() {
    let level0 = random_rows(16, 8, 3);
    let texture = Texture::from_partial_levels(&level0, 16, 8, 1).unwrap();
    assert_eq!((texture.level_count(), texture.geometry().len()), (1, 16 * 8));
    assert_eq!(texture.texel(1, 0, 0), None);
    let mut out = vec![Rgba8::default(); 4];
    assert_eq!(texture.read_level(1, &mut out), Err(Error::LevelOutOfRange { level: 1, levels: 1 }));
    // Fetch at a level it does not have reads zero (spec section 11).
    assert_eq!(Sampler::NEAREST.fetch(&texture, [1, 1], 1), [0.0; 4]);
    // Every LOD reads level 0: a trilinear sample at LOD 5 is level 0's bilinear.
    let (u, v) = (0.3, 0.7);
    let at_zero = Sampler::BILINEAR.sample(&texture, [u, v], Lod::Base);
    close(Sampler::TRILINEAR.sample(&texture, [u, v], Lod::At(5.0)), at_zero, "LOD 5");
}

/// One 2D case: the partial chain built, generated in place, wrapped and
/// owned; each equal to the full chain's first levels and sampled as the
/// full chain clamped to its last level.
fn check_2d<L: Layout>(width: u32, height: u32, levels: usize, seed: u64, queries: &[Query]) {
    let base = random_rows(width, height, seed);
    let mut full_storage = vec![Rgba8::default(); Texture::<Rgba8, L>::required_len(width, height)];
    let full = Texture::<Rgba8, L>::build_with_layout(
        &base,
        width,
        height,
        width as usize,
        &mut full_storage,
        BuildOptions::default(),
    )
    .unwrap();
    let options = BuildOptions::default().with_level_count(levels);
    let len = Texture::<Rgba8, L>::required_len_partial(width, height, levels);
    if L::TILE_LOG2 == 0 {
        // Row-major: the sum of the first `levels` level sizes.
        let sum: usize = (0..levels).map(|k| level_size(width, height, k)).map(|(w, h)| (w * h) as usize).sum();
        assert_eq!(len, sum);
    }
    let mut storage = vec![Rgba8::default(); len];
    let built =
        Texture::<Rgba8, L>::build_with_layout(&base, width, height, width as usize, &mut storage, options).unwrap();
    assert_eq!(built.level_count(), levels);
    assert_eq!(built.texels(), &full.texels()[..len], "{width}x{height}, {levels} levels");
    // Generated in place from level 0 alone, and wrapped.
    let mut in_place = full.texels()[..len].to_vec();
    let level0_len = Texture::<Rgba8, L>::required_len_partial(width, height, 1);
    in_place[level0_len..].fill(Rgba8::default());
    Texture::<Rgba8, L>::generate_in_place_with_layout(&mut in_place, width, height, options).unwrap();
    assert_eq!(in_place, full.texels()[..len]);
    let wrapped = Texture::<Rgba8, L>::from_partial_levels_with_layout(&in_place, width, height, levels).unwrap();
    let owned = OwnedTexture::<Rgba8, L>::new_with_layout(&base, width, height, width as usize, options).unwrap();
    assert_eq!(owned.texels(), &full.texels()[..len]);
    // Isotropic filters: the full chain clamped to the last level.
    for choice in 0..6 {
        let s = isotropic(choice, Wrap::Repeat);
        let on_full = clamped(s, levels);
        for q in queries.iter().filter(|q| q.u.is_finite() && q.v.is_finite() && q.lod.is_finite()) {
            let want = on_full.sample(&full, [q.u, q.v], Lod::At(q.lod));
            close(s.sample(&wrapped, [q.u, q.v], Lod::At(q.lod)), want, "sample_lod");
            close(s.sample(&owned, [q.u, q.v], Lod::At(q.lod)), want, "owned sample_lod");
            let want = on_full.sample(&full, [q.u, q.v], Lod::Grad(q.ddx, q.ddy));
            close(s.sample(&wrapped, [q.u, q.v], Lod::Grad(q.ddx, q.ddy)), want, "sample_grad");
        }
        let uv: Vec<[f32; 2]> = queries.iter().map(|q| [q.u, q.v]).collect();
        let (mut got, mut want) = (vec![[0.0; 4]; uv.len()], vec![[0.0; 4]; uv.len()]);
        s.sample_batch(&wrapped, &uv, Lods::Uniform(2.5), &mut got).unwrap();
        on_full.sample_batch(&full, &uv, Lods::Uniform(2.5), &mut want).unwrap();
        for k in 0..uv.len() {
            if uv[k].iter().all(|c| c.is_finite()) {
                close(got[k], want[k], "sample_batch_at_lod");
            }
        }
    }
}

proptest! {
    #![proptest_config(config(48))]

    #[test]
    fn partial_2d_chains_are_the_full_chains_first_levels(
        width in 1u32..=70,
        height in 1u32..=70,
        levels_pick in 0usize..64,
        seed in any::<u64>(),
        queries in prop::collection::vec(query(), 1..24),
    ) {
        let levels = 1 + levels_pick % level_count(width, height);
        check_2d::<Tiled>(width, height, levels, seed, &queries);
        check_2d::<Linear>(width, height, levels, seed, &queries);
    }

    #[test]
    fn every_entry_point_on_a_partial_chain_matches_the_reference(
        width in 1u32..=40,
        height in 1u32..=40,
        levels_pick in 0usize..64,
        seed in any::<u64>(),
        s in sampler(),
        queries in prop::collection::vec(query(), 1..20),
    ) {
        let levels = 1 + levels_pick % level_count(width, height);
        let base = random_rows(width, height, seed);
        let options = BuildOptions::default().with_level_count(levels);
        let mut storage = vec![Rgba8::default(); Texture::<Rgba8>::required_len_partial(width, height, levels)];
        let t = Texture::build(&base, width, height, width as usize, &mut storage, options).unwrap();
        every_entry_point_matches_reference(&t, s, &queries)?;
        let mut storage = vec![Rgba32F::default(); Texture::<Rgba32F, Linear>::required_len_partial(width, height, levels)];
        let base: Vec<Rgba32F> = base.iter().map(|t| Rgba32F(t.to_linear())).collect();
        let t = Texture::<Rgba32F, Linear>::build_with_layout(&base, width, height, width as usize, &mut storage, options).unwrap();
        every_entry_point_matches_reference(&t, s, &queries)?;
    }

    #[test]
    fn partial_arrays_cubes_and_volumes_read_as_their_full_chains_clamped(
        size in 1u32..=33,
        depth in 1u32..=9,
        levels_pick in 0usize..64,
        seed in any::<u64>(),
        choice in 0usize..6,
        queries in prop::collection::vec(query(), 1..16),
    ) {
        let s = isotropic(choice, Wrap::ClampToEdge);
        let queries: Vec<_> = queries.into_iter().filter(|q| q.u.is_finite() && q.v.is_finite() && q.lod.is_finite()).collect();
        // Arrays of three layers, cube maps of two cubes.
        let levels = 1 + levels_pick % level_count(size, size);
        let on_full = clamped(s, levels);
        let options = BuildOptions::default().with_level_count(levels);
        let base = random_rows(size, size * 12, seed);
        let stride = size as usize;
        let mut full = vec![Rgba8::default(); TextureArray::<Rgba8>::required_len(size, size, 3)];
        let full = TextureArray::build(&base, size, size, 3, stride, &mut full, BuildOptions::default()).unwrap();
        let mut part = vec![Rgba8::default(); TextureArray::<Rgba8>::required_len_partial(size, size, 3, levels)];
        let part = TextureArray::build(&base, size, size, 3, stride, &mut part, options).unwrap();
        prop_assert_eq!(part.level_count(), levels);
        for layer in 0..3 {
            let (f, p) = (full.layer(layer).unwrap(), part.layer(layer).unwrap());
            prop_assert_eq!(p.texels(), &f.texels()[..p.geometry().len()]);
        }
        let uv: Vec<[f32; 2]> = queries.iter().map(|q| [q.u, q.v]).collect();
        let layers: Vec<f32> = (0..uv.len()).map(|k| (k % 3) as f32).collect();
        let lods: Vec<f32> = queries.iter().map(|q| q.lod).collect();
        let (mut got, mut want) = (vec![[0.0; 4]; uv.len()], vec![[0.0; 4]; uv.len()]);
        s.sample_batch(&part, &layered(&uv, &layers), Lods::PerSample(&lods), &mut got).unwrap();
        on_full.sample_batch(&full, &layered(&uv, &layers), Lods::PerSample(&lods), &mut want).unwrap();
        for k in 0..uv.len() {
            close(got[k], want[k], "array lod batch");
        }

        let mut full = vec![Rgba8::default(); CubeTexture::<Rgba8>::required_len(size, 2)];
        let full = CubeTexture::build(&base, size, 2, stride, &mut full, BuildOptions::default()).unwrap();
        let mut part = vec![Rgba8::default(); CubeTexture::<Rgba8>::required_len_partial(size, 2, levels)];
        let built = CubeTexture::build(&base, size, 2, stride, &mut part, options).unwrap().level_count();
        prop_assert_eq!(built, levels);
        let part = CubeTexture::from_partial_levels(&part, size, 2, levels).unwrap();
        let owned = OwnedCubeTexture::new(&base, size, 2, stride, options).unwrap();
        for q in &queries {
            let direction = [q.u - 0.5, q.v - 0.5, 1.0 - q.u];
            let want = on_full.sample(&full, direction, Lod::At(q.lod));
            close(s.sample(&part, direction, Lod::At(q.lod)), want, "cube lod");
            close(s.sample(&owned.cube(), direction, Lod::At(q.lod)), want, "owned cube lod");
            close(s.sample(&part, direction, Lod::At(q.lod)), reference::sample_cube_lod(&s, &part, direction, q.lod), "cube reference");
            let (ddx, ddy) = ([q.ddx[0], q.ddx[1], 0.0], [0.0, q.ddy[0], q.ddy[1]]);
            let want = on_full.sample(&full, direction, Lod::Grad(ddx, ddy));
            close(s.sample(&part, direction, Lod::Grad(ddx, ddy)), want, "cube grad");
        }

        // 3D: size x size/2 x depth.
        let (w, h, d) = (size, size.div_ceil(2), depth);
        let levels = 1 + levels_pick % (level_count(w.max(d), h));
        let on_full = clamped(s, levels);
        let base = random_rows(w, h * d, seed ^ 1);
        let mut full = vec![Rgba8::default(); Volume::<Rgba8>::required_len(w, h, d)];
        let full = Volume::build(&base, w, h, d, w as usize, &mut full, BuildOptions::default()).unwrap();
        let mut part = vec![Rgba8::default(); Volume::<Rgba8>::required_len_partial(w, h, d, levels)];
        let part = Volume::build(&base, w, h, d, w as usize, &mut part, BuildOptions::default().with_level_count(levels)).unwrap();
        prop_assert_eq!(part.level_count(), levels);
        prop_assert_eq!(part.texels(), &full.texels()[..part.geometry().len()]);
        for q in &queries {
            let uvw = [q.u, q.v, 1.0 - q.u];
            let want = on_full.sample(&full, uvw, Lod::At(q.lod));
            close(s.sample(&part, uvw, Lod::At(q.lod)), want, "volume lod");
            close(s.sample(&part, uvw, Lod::At(q.lod)), reference::sample_volume_lod(&s, &part, uvw, q.lod), "volume reference");
        }
    }
}

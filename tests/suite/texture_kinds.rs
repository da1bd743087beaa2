//! Texture arrays and cube maps (spec sections 14 and 15): the layer and face
//! rules against independent statements of Vulkan's, seamless filtering, the
//! kernels against the reference, layouts, and bad input.

use crate::common;
use crate::common::oracle::{EwaFootprint, Oracle, expected_layer};
use crate::common::{SplitMix, assert_close, layered};
use mipfilter::*;

// ---------------------------------------------------------------- arrays

#[test]
fn layer_coordinates_round_ties_to_even_and_clamp() {
    let cases = [0.0, 0.49, 0.5, 1.5, 2.5, -0.5, -7.0, 3.51, 1e30, -1e30, f32::INFINITY, f32::NEG_INFINITY, f32::NAN];
    for layers in [1, 2, 3, 4, 2048] {
        for &l in &cases {
            assert_eq!(layer_index(l, layers), expected_layer(l, layers), "l = {l}, layers = {layers}");
        }
        let mut rng = SplitMix(layers as u64);
        for _ in 0..10_000 {
            let l = (rng.unit() * 2.0 - 0.5) * layers as f32 + if rng.below(2) == 0 { 0.5 } else { 0.0 };
            assert_eq!(layer_index(l, layers), expected_layer(l, layers), "l = {l}");
        }
    }
}

/// Random stacked layer images.
fn random_layers<T: Texel>(
    width: u32,
    height: u32,
    layers: u32,
    seed: u64,
    texel: impl Fn(&mut SplitMix) -> T,
) -> Vec<T> {
    let mut rng = SplitMix(seed);
    (0..width * height * layers).map(|_| texel(&mut rng)).collect()
}

fn rgba8(rng: &mut SplitMix) -> Rgba8 {
    Rgba8([0; 4].map(|_| rng.below(256) as u8))
}

fn r32f(rng: &mut SplitMix) -> R32F {
    R32F(rng.unit())
}

/// Every layer of an array is the 2D chain built from its image alone.
fn layers_are_2d_chains<L: Layout>() {
    for (width, height, layers) in [(5, 3, 3), (16, 16, 2), (1, 7, 4), (33, 17, 1)] {
        let base = random_layers(width, height, layers, 7, rgba8);
        let mut storage = vec![Rgba8::default(); TextureArray::<Rgba8, L>::required_len(width, height, layers)];
        let array = TextureArray::<Rgba8, L>::build_with_layout(
            &base,
            width,
            height,
            layers,
            width as usize,
            &mut storage,
            BuildOptions::default(),
        )
        .unwrap();
        assert_eq!(array.layers(), layers);
        for k in 0..layers {
            let image = &base[(k * width * height) as usize..][..(width * height) as usize];
            let mut alone = vec![Rgba8::default(); Texture::<Rgba8, L>::required_len(width, height)];
            let texture = Texture::<Rgba8, L>::build_with_layout(
                image,
                width,
                height,
                width as usize,
                &mut alone,
                BuildOptions::default(),
            )
            .unwrap();
            assert_eq!(array.layer(k).unwrap().texels(), texture.texels(), "{width}x{height} layer {k}");
        }
        assert!(array.layer(layers).is_none());
    }
}

#[test]
fn array_layers_are_the_2d_chains_of_their_images() {
    layers_are_2d_chains::<Tiled>();
    layers_are_2d_chains::<Linear>();
}

/// The array batches equal the reference on the layer each sample selects.
fn array_batches_match_reference<L: Layout>(sampler: Sampler) {
    let (width, height, layers) = (13, 9, 5);
    let base = random_layers(width, height, layers, 11, r32f);
    let mut storage = vec![R32F(0.0); TextureArray::<R32F, L>::required_len(width, height, layers)];
    let array = TextureArray::<R32F, L>::build_with_layout(
        &base,
        width,
        height,
        layers,
        width as usize,
        &mut storage,
        BuildOptions::default(),
    )
    .unwrap();
    let mut rng = SplitMix(5);
    let n = 301;
    let uv: Vec<[f32; 2]> = (0..n).map(|_| [rng.unit() * 3.0 - 1.0, rng.unit() * 3.0 - 1.0]).collect();
    // Runs of one layer, single samples, and out-of-range and NaN coordinates.
    let coords: Vec<f32> = (0..n)
        .map(|k| match k % 7 {
            0 => f32::NAN,
            1 => 99.0,
            2 => -3.0,
            _ => ((k / 20) as f32) * 0.75,
        })
        .collect();
    let lod: Vec<f32> = (0..n).map(|_| rng.unit() * 5.0 - 1.0).collect();
    let ddx: Vec<[f32; 2]> = (0..n).map(|_| [rng.unit() * 0.3, rng.unit() * 0.05]).collect();
    let ddy: Vec<[f32; 2]> = (0..n).map(|_| [rng.unit() * 0.05, rng.unit() * 0.3]).collect();
    let mut out = vec![[0.0; 4]; n];
    sampler.sample_batch(&array, &layered(&uv, &coords), Lods::Base, &mut out).unwrap();
    for k in 0..n {
        let layer = array.layer(expected_layer(coords[k], layers)).unwrap();
        assert_close(out[k], reference::sample(&sampler, &layer, uv[k][0], uv[k][1]), 1e-5, "array batch");
    }
    sampler.sample_batch(&array, &layered(&uv, &coords), Lods::PerSample(&lod), &mut out).unwrap();
    for k in 0..n {
        let layer = array.layer(expected_layer(coords[k], layers)).unwrap();
        assert_close(out[k], reference::sample_lod(&sampler, &layer, uv[k][0], uv[k][1], lod[k]), 1e-5, "array lod");
    }
    sampler.sample_batch(&array, &layered(&uv, &coords), Lods::Grad(&ddx, &ddy), &mut out).unwrap();
    for k in 0..n {
        let layer = array.layer(expected_layer(coords[k], layers)).unwrap();
        let expected = reference::sample_grad(&sampler, &layer, uv[k][0], uv[k][1], ddx[k], ddy[k]);
        assert_close(out[k], expected, 1e-5, "array grad");
    }
}

#[test]
fn array_batches_equal_the_reference_on_the_selected_layer() {
    for sampler in [Sampler::NEAREST, Sampler::BILINEAR, Sampler::TRILINEAR, Sampler::anisotropic(8.0)] {
        array_batches_match_reference::<Tiled>(sampler);
        array_batches_match_reference::<Linear>(sampler);
    }
}

#[test]
fn a_constant_array_reads_its_constant_and_layouts_agree() {
    let texel = Rgba8([30, 60, 90, 255]);
    let expected = texel.to_linear();
    let constant = vec![texel; TextureArray::<Rgba8>::required_len(6, 5, 3)];
    let array = TextureArray::<Rgba8>::from_levels(&constant, 6, 5, 3).unwrap();
    let base = random_layers(6, 5, 3, 19, rgba8);
    let mut tiled_storage = vec![Rgba8::default(); TextureArray::<Rgba8, Tiled>::required_len(6, 5, 3)];
    let mut linear_storage = vec![Rgba8::default(); TextureArray::<Rgba8, Linear>::required_len(6, 5, 3)];
    let tiled =
        TextureArray::<Rgba8, Tiled>::build(&base, 6, 5, 3, 6, &mut tiled_storage, BuildOptions::default()).unwrap();
    let linear = TextureArray::<Rgba8, Linear>::build_with_layout(
        &base,
        6,
        5,
        3,
        6,
        &mut linear_storage,
        BuildOptions::default(),
    )
    .unwrap();
    let mut rng = SplitMix(29);
    let n = 257;
    let uv: Vec<[f32; 2]> = (0..n).map(|_| [rng.unit() * 3.0 - 1.0, rng.unit() * 3.0 - 1.0]).collect();
    let layers: Vec<f32> = (0..n).map(|k| if k % 9 == 0 { f32::NAN } else { rng.unit() * 4.0 - 0.5 }).collect();
    let ddx: Vec<[f32; 2]> = (0..n).map(|_| [rng.unit() * 0.5, rng.unit() * 0.1]).collect();
    let ddy: Vec<[f32; 2]> = (0..n).map(|_| [rng.unit() * 0.1, rng.unit() * 0.5]).collect();
    let (mut a, mut b) = (vec![[0.0; 4]; n], vec![[0.0; 4]; n]);
    for sampler in [Sampler::NEAREST, Sampler::TRILINEAR, Sampler::anisotropic(16.0)] {
        sampler.sample_batch(&array, &layered(&uv, &layers), Lods::Grad(&ddx, &ddy), &mut a).unwrap();
        for value in &a {
            assert_close(*value, expected, 1e-6, "constant array");
        }
        sampler.sample_batch(&tiled, &layered(&uv, &layers), Lods::Grad(&ddx, &ddy), &mut a).unwrap();
        sampler.sample_batch(&linear, &layered(&uv, &layers), Lods::Grad(&ddx, &ddy), &mut b).unwrap();
        assert_eq!(a, b, "array Tiled == Linear");
    }
}

#[test]
fn array_bad_input_is_a_typed_error() {
    let mut storage = vec![R8(0); 4096];
    let build = |layers, storage: &mut [R8], base: &[R8]| {
        TextureArray::<R8, Linear>::build_with_layout(base, 2, 2, layers, 2, storage, BuildOptions::default())
            .map(|a| a.layers())
    };
    assert_eq!(build(0, &mut storage, &[R8(0); 8]), Err(Error::LayerCount { layers: 0, max: 2048 }));
    assert_eq!(build(2049, &mut storage, &[R8(0); 8]), Err(Error::LayerCount { layers: 2049, max: 2048 }));
    assert_eq!(build(2, &mut storage[..9], &[R8(0); 8]), Err(Error::StorageTooShort { needed: 10, got: 9 }));
    assert_eq!(build(2, &mut storage, &[R8(0); 7]), Err(Error::BaseTooShort { needed: 8, got: 7 }));
    assert_eq!(build(2, &mut storage, &[R8(0); 8]), Ok(2));
    assert_eq!(TextureArray::<R8, Linear>::required_len(2, 2, 0), 0);
    assert_eq!(TextureArray::<R8, Linear>::required_len(2, 2, 2049), 0);
    assert_eq!(
        TextureArray::<R8, Linear>::from_levels_with_layout(&storage[..9], 2, 2, 2).err(),
        Some(Error::StorageTooShort { needed: 10, got: 9 })
    );
    // Batch lengths.
    let array = TextureArray::<R8, Linear>::from_levels_with_layout(&storage, 2, 2, 2).unwrap();
    let mut out = [[0.0; 4]; 2];
    let err = Sampler::BILINEAR.sample_batch(&array, &[[0.5, 0.5, 0.0]; 2], Lods::PerSample(&[0.0]), &mut out);
    assert_eq!(err, Err(Error::LengthMismatch { expected: 2, got: 1 }));
    let err = Sampler::BILINEAR.sample_batch(&array, &[[0.5, 0.5, 0.0]; 3], Lods::Base, &mut out);
    assert_eq!(err, Err(Error::OutputTooShort { needed: 3, got: 2 }));
}

#[cfg(feature = "alloc")]
#[test]
fn owned_arrays_check_before_allocating_and_edit_in_place() {
    let err = OwnedTextureArray::<R8>::new(&[R8(0); 7], 2, 2, 2, 2, BuildOptions::default()).err();
    assert_eq!(err, Some(Error::BaseTooShort { needed: 8, got: 7 }));
    let err = OwnedTextureArray::<R8>::new(&[], 2, 2, 2, 1, BuildOptions::default()).err();
    assert_eq!(err, Some(Error::StrideTooSmall { stride: 1, width: 2 }));
    let mut owned =
        OwnedTextureArray::<R8, Linear>::new_with_layout(&[R8(10); 8], 2, 2, 2, 2, BuildOptions::default()).unwrap();
    *owned.texel_mut(1, 1, 1).unwrap() = R8(50);
    assert!(owned.texel_mut(2, 0, 0).is_none());
    owned.regenerate();
    assert_eq!(owned.array().layer(1).unwrap().texel(1, 0, 0), Some(R8(20)));
    assert_eq!(owned.array().layer(0).unwrap().texel(1, 0, 0), Some(R8(10)));
}

// ---------------------------------------------------------------- cubes

/// Vulkan's face-selection table, as the spec prints it: major axis, then
/// `(sc, tc, ma)`.
fn expected_face(d: [f32; 3]) -> (CubeFace, f32, f32) {
    let [x, y, z] = d;
    let (face, sc, tc, ma) = if x.abs() >= y.abs() && x.abs() >= z.abs() {
        if x >= 0.0 { (CubeFace::PositiveX, -z, -y, x) } else { (CubeFace::NegativeX, z, -y, x) }
    } else if y.abs() >= z.abs() {
        if y >= 0.0 { (CubeFace::PositiveY, x, z, y) } else { (CubeFace::NegativeY, x, -z, y) }
    } else if z >= 0.0 {
        (CubeFace::PositiveZ, x, -y, z)
    } else {
        (CubeFace::NegativeZ, -x, -y, z)
    };
    (face, 0.5 * (sc / ma.abs() + 1.0), 0.5 * (tc / ma.abs() + 1.0))
}

fn random_direction(rng: &mut SplitMix) -> [f32; 3] {
    [0; 3].map(|_| rng.unit() * 2.0 - 1.0)
}

#[test]
fn face_selection_is_vulkans_table() {
    let mut rng = SplitMix(3);
    for _ in 0..100_000 {
        let d = random_direction(&mut rng);
        let c = cube_coords(d);
        let (face, s, t) = expected_face(d);
        assert_eq!((c.face, c.s, c.t), (face, s, t), "{d:?}");
        assert!((0.0..=1.0).contains(&c.s) && (0.0..=1.0).contains(&c.t));
    }
    // Each face's centre and its s and t directions, by hand.
    assert_eq!(cube_coords([0.0, 0.0, -1.0]).face, CubeFace::NegativeZ);
    let c = cube_coords([0.5, 1.0, 0.5]); // +Y: s along +x, t along +z
    assert_eq!((c.face, c.s, c.t), (CubeFace::PositiveY, 0.75, 0.75));
    let c = cube_coords([-0.5, -0.5, -1.0]); // -Z: s along -x, t along -y
    assert_eq!((c.face, c.s, c.t), (CubeFace::NegativeZ, 0.75, 0.75));
}

#[test]
fn nan_zero_and_infinite_directions_have_defined_faces() {
    assert_eq!(cube_coords([0.0; 3]), CubeCoords { face: CubeFace::PositiveX, s: 0.5, t: 0.5, major: 0.0 });
    assert_eq!(cube_coords([f32::NAN; 3]).face, CubeFace::PositiveX);
    let c = cube_coords([f32::NAN, -2.0, f32::NAN]);
    assert_eq!((c.face, c.s, c.t), (CubeFace::NegativeY, 0.5, 0.5));
    let c = cube_coords([1.0, f32::NEG_INFINITY, 1e30]);
    assert_eq!((c.face, c.s, c.t), (CubeFace::NegativeY, 0.5, 0.5));
    let c = cube_coords([f32::INFINITY, f32::INFINITY, 0.0]); // a tie: x first
    assert_eq!((c.face, c.s, c.t), (CubeFace::PositiveX, 0.5, 0.0));
}

#[test]
fn the_zero_direction_reads_the_centre_of_positive_x_at_the_coarsest_level() {
    let (storage, size) = random_cube::<Linear>(8, 13);
    let cube = CubeTexture::<R32F, Linear>::from_levels_with_layout(&storage, size, 1).unwrap();
    for sampler in [Sampler::TRILINEAR, Sampler::anisotropic(8.0)] {
        let coarsest = reference::sample_cube_lod(&sampler, &cube, [1.0, 0.0, 0.0], 1000.0);
        for (ddx, ddy) in [([0.0; 3], [0.0; 3]), ([0.1, 0.0, 0.0], [0.0, 0.1, 0.0])] {
            assert_eq!(sampler.sample(&cube, [0.0; 3], Lod::Grad(ddx, ddy)), coarsest);
            assert_eq!(reference::sample_cube_grad(&sampler, &cube, [0.0; 3], ddx, ddy), coarsest);
        }
        // Without derivatives: LOD 0 at +X's centre.
        assert_eq!(sampler.sample(&cube, [0.0; 3], Lod::Base), sampler.sample(&cube, [1.0, 0.0, 0.0], Lod::Base));
        let nan = sampler.sample(&cube, [f32::NAN; 3], Lod::Grad([f32::NAN; 3], [f32::INFINITY; 3]));
        assert!(nan.iter().all(|c| c.is_finite()));
    }
}

/// A cube of `size x size` faces of random texels.
fn random_cube<L: Layout>(size: u32, seed: u64) -> (Vec<R32F>, u32) {
    let base = random_layers(size, size, 6, seed, r32f);
    let mut storage = vec![R32F(0.0); CubeTexture::<R32F, L>::required_len(size, 1)];
    CubeTexture::<R32F, L>::build_with_layout(&base, size, 1, size as usize, &mut storage, BuildOptions::default())
        .unwrap();
    (storage, size)
}

#[test]
fn a_corner_reads_the_average_of_its_three_texels() {
    // 1x1 faces holding their index: at the +X/+Y/+Z corner, bilinear reads
    // the face's texel (0), +Y across the top edge (2), +Z across the left
    // edge (4) and the corner, (0 + 2 + 4) / 3, a quarter each.
    let texels: Vec<R32F> = (0..6).map(|k| R32F(k as f32)).collect();
    let cube = CubeTexture::<R32F, Linear>::from_levels_with_layout(&texels, 1, 1).unwrap();
    let c = Sampler::BILINEAR.sample(&cube, [1.0, 1.0, 1.0], Lod::Base);
    assert_eq!(c[0], 0.25 * (0.0 + 2.0 + 4.0 + 2.0));
    // The opposite corner, -X/-Y/-Z: faces 1, 3 and 5, from -X's side.
    let c = Sampler::BILINEAR.sample(&cube, [-1.0, -1.0, -1.0], Lod::Base);
    assert!((c[0] - 0.25 * (1.0 + 3.0 + 5.0 + 3.0)).abs() < 1e-6, "{c:?}");
}

/// A direction on the edge between two faces, read from each side: the face
/// rule picks one, and the reference's seamless filter on the other face, at
/// that face's coordinates of the same direction, reads the same footprint.
#[test]
fn a_footprint_on_an_edge_equals_the_one_from_the_adjacent_face() {
    let (storage, size) = random_cube::<Tiled>(8, 21);
    let cube = CubeTexture::<R32F, Tiled>::from_levels(&storage, size, 1).unwrap();
    let mut rng = SplitMix(9);
    for _ in 0..5000 {
        // A random point on one of the twelve edges: two components ±1.
        let mut d = random_direction(&mut rng);
        let (a, b) = match rng.below(3) {
            0 => (0, 1),
            1 => (1, 2),
            _ => (0, 2),
        };
        d[a] = if rng.below(2) == 0 { 1.0 } else { -1.0 };
        d[b] = if rng.below(2) == 0 { 1.0 } else { -1.0 };
        let lod = rng.unit() * 3.0;
        let sampler = Sampler::TRILINEAR;
        let picked = reference::sample_cube_lod(&sampler, &cube, d, lod);
        // The other face: the one whose major axis is the other ±1 component.
        let (chosen, _, _) = expected_face(d);
        let other_axis = if chosen.index() / 2 == a { b } else { a };
        let other = CubeFace::ALL[2 * other_axis + usize::from(d[other_axis] < 0.0)];
        let mut nudged = d;
        // The other face's coordinates of the same direction.
        nudged[other_axis] *= 1.0 + 1e-7;
        let (face, s, t) = expected_face(nudged);
        assert_eq!(face, other);
        let from_other = reference::sample_lod(&sampler, &reference::CubeFaceSource::new(&cube, other), s, t, lod);
        assert_close(picked, from_other, 1e-5, "edge from both sides");
        // The sampler's fast path agrees.
        assert_close(sampler.sample(&cube, d, Lod::At(lod)), picked, 1e-5, "edge, sampler");
    }
}

#[test]
fn a_constant_cube_reads_its_constant_everywhere() {
    let texels = vec![Rgba8([10, 200, 30, 255]); CubeTexture::<Rgba8>::required_len(8, 2)];
    let expected = Rgba8([10, 200, 30, 255]).to_linear();
    let cube = CubeTexture::<Rgba8>::from_levels(&texels, 8, 2).unwrap();
    let mut rng = SplitMix(4);
    for sampler in [
        Sampler::NEAREST,
        Sampler::BILINEAR,
        Sampler::TRILINEAR,
        Sampler::anisotropic(16.0),
        Sampler::anisotropic(16.0).with_anisotropy(Anisotropy::Ewa),
    ] {
        for _ in 0..500 {
            let d = random_direction(&mut rng);
            let dd = [random_direction(&mut rng).map(|c| c * 0.3), random_direction(&mut rng).map(|c| c * 0.01)];
            let one = cube.cube_at(rng.unit() * 2.0);
            for value in [
                sampler.sample(&one, d, Lod::Base),
                sampler.sample(&one, d, Lod::At(rng.unit() * 5.0)),
                sampler.sample(&one, d, Lod::Grad(dd[0], dd[1])),
            ] {
                assert_close(value, expected, 1e-6, "constant cube");
            }
        }
    }
}

#[test]
fn a_direction_scaled_by_a_positive_factor_samples_the_same_texel() {
    let (storage, size) = random_cube::<Linear>(16, 5);
    let cube = CubeTexture::<R32F, Linear>::from_levels_with_layout(&storage, size, 1).unwrap();
    let mut rng = SplitMix(6);
    for _ in 0..20_000 {
        let d = random_direction(&mut rng);
        let base = Sampler::NEAREST.sample(&cube, d, Lod::Base);
        // Powers of two scale exactly: the very same result, any filter.
        for k in [-100i32, -3, 1, 7, 100] {
            let f = 2f32.powi(k);
            assert_eq!(Sampler::NEAREST.sample(&cube, d.map(|c| c * f), Lod::Base), base);
            let scaled = d.map(|c| c * f);
            assert_eq!(
                Sampler::TRILINEAR.sample(&cube, scaled, Lod::At(0.7)),
                Sampler::TRILINEAR.sample(&cube, d, Lod::At(0.7))
            );
        }
        // Any other factor: the same texel unless the point is within
        // rounding of a texel boundary.
        let f = 0.01 + rng.unit() * 100.0;
        let c = cube_coords(d);
        let (x, y) = (c.s * size as f32, c.t * size as f32);
        let near_boundary = |v: f32| (v - v.round()).abs() < 1e-3;
        if !near_boundary(x) && !near_boundary(y) {
            assert_eq!(Sampler::NEAREST.sample(&cube, d.map(|c| c * f), Lod::Base), base, "{d:?} x {f}");
        }
        assert_close(
            Sampler::BILINEAR.sample(&cube, d.map(|c| c * f), Lod::Base),
            Sampler::BILINEAR.sample(&cube, d, Lod::Base),
            1e-4,
            "bilinear, scaled",
        );
    }
}

/// Every cube entry point and batch against the reference.
fn cube_kernels_match_reference<L: Layout>(sampler: Sampler) {
    let (storage, size) = random_cube::<L>(16, 8);
    let cube = CubeTexture::<R32F, L>::from_levels_with_layout(&storage, size, 1).unwrap();
    let mut rng = SplitMix(12);
    let n = 400;
    let dirs: Vec<[f32; 3]> = (0..n)
        .map(|k| {
            let mut d = random_direction(&mut rng);
            // Runs on one face, edges and corners, and bad directions.
            match k % 11 {
                0 => d = [f32::NAN, 0.0, 1.0],
                1 => d[rng.below(3) as usize] = 1.0,
                2 => d = [1.0, 1.0, -1.0],
                3 => d = [0.0; 3],
                4 => d = [f32::INFINITY, 1.0, 0.0],
                _ if k % 40 < 20 => d[2] = 2.0,
                _ => {}
            }
            d
        })
        .collect();
    let lods: Vec<f32> = (0..n).map(|_| rng.unit() * 6.0 - 1.0).collect();
    let ddx: Vec<[f32; 3]> = (0..n).map(|_| random_direction(&mut rng).map(|c| c * 0.2)).collect();
    let ddy: Vec<[f32; 3]> = (0..n).map(|_| random_direction(&mut rng).map(|c| c * 0.02)).collect();
    let mut out = vec![[0.0; 4]; n];
    sampler.sample_batch(&cube, &dirs, Lods::Base, &mut out).unwrap();
    for k in 0..n {
        let expected = reference::sample_cube(&sampler, &cube, dirs[k]);
        assert_close(out[k], expected, 1e-5, "cube batch");
        assert_close(sampler.sample(&cube, dirs[k], Lod::Base), expected, 1e-5, "sample_cube");
    }
    sampler.sample_batch(&cube, &dirs, Lods::PerSample(&lods), &mut out).unwrap();
    for k in 0..n {
        let expected = reference::sample_cube_lod(&sampler, &cube, dirs[k], lods[k]);
        assert_close(out[k], expected, 1e-5, "cube lod batch");
        assert_close(sampler.sample(&cube, dirs[k], Lod::At(lods[k])), expected, 1e-5, "sample_cube_lod");
    }
    sampler.sample_batch(&cube, &dirs, Lods::Grad(&ddx, &ddy), &mut out).unwrap();
    for k in 0..n {
        let expected = reference::sample_cube_grad(&sampler, &cube, dirs[k], ddx[k], ddy[k]);
        assert_close(out[k], expected, 1e-5, "cube grad batch");
        assert_close(sampler.sample(&cube, dirs[k], Lod::Grad(ddx[k], ddy[k])), expected, 1e-5, "sample_cube_grad");
        assert!(out[k].iter().all(|c| c.is_finite()));
    }
}

#[test]
fn cube_kernels_equal_the_reference() {
    for sampler in [Sampler::NEAREST, Sampler::BILINEAR, Sampler::TRILINEAR, Sampler::anisotropic(8.0)] {
        cube_kernels_match_reference::<Tiled>(sampler);
        cube_kernels_match_reference::<Linear>(sampler);
    }
}

#[test]
fn cube_layouts_give_identical_results() {
    let (tiled, size) = random_cube::<Tiled>(12, 30);
    let (linear, _) = random_cube::<Linear>(12, 30);
    let tiled = CubeTexture::<R32F, Tiled>::from_levels(&tiled, size, 1).unwrap();
    let linear = CubeTexture::<R32F, Linear>::from_levels_with_layout(&linear, size, 1).unwrap();
    let mut rng = SplitMix(2);
    let dirs: Vec<[f32; 3]> = (0..500).map(|_| random_direction(&mut rng)).collect();
    let ddx: Vec<[f32; 3]> = (0..500).map(|_| random_direction(&mut rng).map(|c| c * 0.1)).collect();
    let (mut a, mut b) = (vec![[0.0; 4]; 500], vec![[0.0; 4]; 500]);
    for sampler in [Sampler::BILINEAR, Sampler::anisotropic(4.0)] {
        sampler
            .sample_batch(
                &tiled,
                &dirs,
                Lods::Grad(&ddx, &dirs.iter().map(|d| d.map(|c| c * 0.01)).collect::<Vec<_>>()),
                &mut a,
            )
            .unwrap();
        sampler
            .sample_batch(
                &linear,
                &dirs,
                Lods::Grad(&ddx, &dirs.iter().map(|d| d.map(|c| c * 0.01)).collect::<Vec<_>>()),
                &mut b,
            )
            .unwrap();
        assert_eq!(a, b);
    }
}

#[test]
fn cube_bad_input_is_a_typed_error() {
    let mut storage = vec![R8(0); 10_000];
    let base = [R8(0); 6 * 8];
    let err =
        CubeTexture::<R8, Linear>::build_faces_with_layout(&base, 4, 2, 1, 4, &mut storage, BuildOptions::default())
            .err();
    assert_eq!(err, Some(Error::NotSquare { width: 4, height: 2 }));
    let err = CubeTexture::<R8, Linear>::build_with_layout(&base, 0, 1, 4, &mut storage, BuildOptions::default()).err();
    assert_eq!(err, Some(Error::ZeroDimension { width: 0, height: 0 }));
    let err = CubeTexture::<R8, Linear>::from_levels_with_layout(&storage, 1, 342).err();
    assert_eq!(err, Some(Error::LayerCount { layers: 2052, max: 2048 }));
    let err = CubeTexture::<R8, Linear>::from_levels_with_layout(&storage, 1, 0).err();
    assert_eq!(err, Some(Error::LayerCount { layers: 0, max: 2048 }));
    let err = CubeTexture::<R8, Linear>::from_levels_with_layout(&storage[..29], 2, 1).err();
    assert_eq!(err, Some(Error::StorageTooShort { needed: 30, got: 29 }));
    let err =
        CubeTexture::<R8, Linear>::build_with_layout(&base[..23], 2, 1, 2, &mut storage, BuildOptions::default()).err();
    assert_eq!(err, Some(Error::BaseTooShort { needed: 24, got: 23 }));
    assert_eq!(CubeTexture::<R8, Linear>::required_len(2, u32::MAX), 0);
    let err = CubeTexture::<R8, Linear>::from_levels_with_layout(&storage, 1, u32::MAX).err();
    assert!(matches!(err, Some(Error::LayerCount { .. })));
}

// ---------------------------------------------------------------- volumes

/// The area weights of destination texel `i` along an axis `src -> dst`,
/// from the overlap of `[i src / dst, (i + 1) src / dst)` with each source
/// texel, scaled by `dst` to integers (spec section 4's rule, derived here
/// independently of `AxisWeights`).
fn overlap_weights(src: u32, i: u32) -> Vec<(u32, u64)> {
    let dst = (src / 2).max(1);
    let (lo, hi) = (u64::from(i) * u64::from(src), u64::from(i + 1) * u64::from(src)); // in units of 1/dst
    (0..src)
        .filter_map(|t| {
            let (a, b) = (u64::from(t) * u64::from(dst), u64::from(t + 1) * u64::from(dst));
            let overlap = hi.min(b).saturating_sub(lo.max(a));
            (overlap > 0).then_some((t, overlap))
        })
        .collect()
}

fn round_ties_even(n: u128, d: u128) -> u128 {
    let (q, r) = (n / d, n % d);
    if 2 * r > d || (2 * r == d && q % 2 == 1) { q + 1 } else { q }
}

#[test]
fn volume_levels_are_exact_area_averages() {
    for (w, h, d) in [(5, 3, 7), (4, 4, 4), (1, 2, 9), (7, 1, 1), (6, 5, 3)] {
        let base = random_layers(w, h, d, 17, |rng| R8(rng.below(256) as u8));
        for layout in 0..2 {
            let texels = if layout == 0 {
                let mut s = vec![R8(0); Volume::<R8, Tiled>::required_len(w, h, d)];
                let v =
                    Volume::<R8, Tiled>::build(&base, w, h, d, w as usize, &mut s, BuildOptions::default()).unwrap();
                (0..v.level_count())
                    .map(|k| level_of(|x, y, z| v.texel(k, x, y, z), v.geometry().level(k).unwrap()))
                    .collect::<Vec<_>>()
            } else {
                let mut s = vec![R8(0); Volume::<R8, Linear>::required_len(w, h, d)];
                let v = Volume::<R8, Linear>::build_with_layout(
                    &base,
                    w,
                    h,
                    d,
                    w as usize,
                    &mut s,
                    BuildOptions::default(),
                )
                .unwrap();
                (0..v.level_count())
                    .map(|k| level_of(|x, y, z| v.texel(k, x, y, z), v.geometry().level(k).unwrap()))
                    .collect::<Vec<_>>()
            };
            assert_eq!(texels[0], base.iter().map(|t| t.0).collect::<Vec<_>>());
            for k in 1..texels.len() {
                let (sw, sh, sd) = (w >> (k - 1), h >> (k - 1), d >> (k - 1));
                let (sw, sh, sd) = (sw.max(1), sh.max(1), sd.max(1));
                let (dw, dh, dd) = ((sw / 2).max(1), (sh / 2).max(1), (sd / 2).max(1));
                let src = &texels[k - 1];
                let mut expected = Vec::new();
                for z in 0..dd {
                    for y in 0..dh {
                        for x in 0..dw {
                            let (mut sum, mut total) = (0u128, 0u128);
                            let axis = |n: u32, i: u32| if n == 1 { vec![(0, 1)] } else { overlap_weights(n, i) };
                            for &(tz, wz) in &axis(sd, z) {
                                for &(ty, wy) in &axis(sh, y) {
                                    for &(tx, wx) in &axis(sw, x) {
                                        let weight = u128::from(wx) * u128::from(wy) * u128::from(wz);
                                        sum += weight * u128::from(src[((tz * sh + ty) * sw + tx) as usize]);
                                        total += weight;
                                    }
                                }
                            }
                            expected.push(round_ties_even(sum, total) as u8);
                        }
                    }
                }
                assert_eq!(texels[k], expected, "{w}x{h}x{d} level {k}");
            }
        }
    }
}

/// A volume level as row-major bytes.
fn level_of(texel: impl Fn(u32, u32, u32) -> Option<R8>, level: &VolumeLevel) -> Vec<u8> {
    let mut out = Vec::new();
    for z in 0..level.depth {
        for y in 0..level.height {
            for x in 0..level.width {
                out.push(texel(x, y, z).unwrap().0);
            }
        }
    }
    out
}

#[test]
fn the_volume_chain_keeps_the_base_mean() {
    let (w, h, d) = (16, 8, 32);
    let base = random_layers(w, h, d, 23, r32f);
    let mut storage = vec![R32F(0.0); Volume::<R32F>::required_len(w, h, d)];
    let v = Volume::<R32F>::build(&base, w, h, d, w as usize, &mut storage, BuildOptions::default()).unwrap();
    let mean = base.iter().map(|t| f64::from(t.0)).sum::<f64>() / base.len() as f64;
    for (k, level) in v.geometry().levels().iter().enumerate() {
        let mut sum = 0.0f64;
        for z in 0..level.depth {
            for y in 0..level.height {
                for x in 0..level.width {
                    sum += f64::from(v.texel(k, x, y, z).unwrap().0);
                }
            }
        }
        let level_mean = sum / f64::from(level.width * level.height * level.depth);
        assert!((level_mean - mean).abs() < 1e-5 * mean.abs().max(1.0), "level {k}: {level_mean} vs {mean}");
    }
    assert_eq!(v.level_count(), 6);
}

fn random_volume<T: Texel, L: Layout>(size: [u32; 3], seed: u64, texel: impl Fn(&mut SplitMix) -> T) -> Vec<T> {
    let base = random_layers(size[0], size[1], size[2], seed, texel);
    let mut storage = vec![T::zeroed(); Volume::<T, L>::required_len(size[0], size[1], size[2])];
    Volume::<T, L>::build_with_layout(
        &base,
        size[0],
        size[1],
        size[2],
        size[0] as usize,
        &mut storage,
        BuildOptions::default(),
    )
    .unwrap();
    storage
}

/// The volume entry points against the reference, and both layouts alike.
fn volume_kernels_match_reference<T: Texel>(sampler: Sampler, texel: impl Fn(&mut SplitMix) -> T + Copy) {
    let size = [9, 6, 5];
    let tiled = random_volume::<T, Tiled>(size, 31, texel);
    let linear = random_volume::<T, Linear>(size, 31, texel);
    let tiled = Volume::<T, Tiled>::from_levels(&tiled, size[0], size[1], size[2]).unwrap();
    let linear = Volume::<T, Linear>::from_levels_with_layout(&linear, size[0], size[1], size[2]).unwrap();
    let mut rng = SplitMix(41);
    let n = 203;
    let uvw: Vec<[f32; 3]> = (0..n)
        .map(|k| match k % 13 {
            0 => [f32::NAN, 0.5, f32::INFINITY],
            1 => [0.5, -1e30, f32::NAN],
            _ => [0; 3].map(|_| rng.unit() * 3.0 - 1.0),
        })
        .collect();
    let lod: Vec<f32> = (0..n).map(|k| if k % 17 == 0 { f32::NAN } else { rng.unit() * 5.0 - 1.0 }).collect();
    let ddx: Vec<[f32; 3]> = (0..n).map(|_| [0; 3].map(|_| rng.unit() * 0.3)).collect();
    let ddy: Vec<[f32; 3]> = (0..n).map(|_| [0; 3].map(|_| rng.unit() * 0.05)).collect();
    let (mut a, mut b) = (vec![[0.0; 4]; n], vec![[0.0; 4]; n]);
    sampler.sample_batch(&tiled, &uvw, Lods::Base, &mut a).unwrap();
    sampler.sample_batch(&linear, &uvw, Lods::Base, &mut b).unwrap();
    assert_eq!(a, b, "Tiled == Linear");
    for k in 0..n {
        let expected = reference::sample_volume(&sampler, &linear, uvw[k]);
        assert_close(a[k], expected, 1e-5, "volume batch");
        assert_close(sampler.sample(&tiled, uvw[k], Lod::Base), expected, 1e-5, "sample_volume");
    }
    sampler.sample_batch(&tiled, &uvw, Lods::PerSample(&lod), &mut a).unwrap();
    sampler.sample_batch(&linear, &uvw, Lods::PerSample(&lod), &mut b).unwrap();
    assert_eq!(a, b, "Tiled == Linear, lod");
    for k in 0..n {
        assert_close(a[k], reference::sample_volume_lod(&sampler, &linear, uvw[k], lod[k]), 1e-5, "volume lod");
    }
    sampler.sample_batch(&tiled, &uvw, Lods::Grad(&ddx, &ddy), &mut a).unwrap();
    for k in 0..n {
        let expected = reference::sample_volume_grad(&sampler, &linear, uvw[k], ddx[k], ddy[k]);
        assert_close(a[k], expected, 1e-5, "volume grad");
        assert_close(sampler.sample(&linear, uvw[k], Lod::Grad(ddx[k], ddy[k])), expected, 1e-5, "sample_volume_grad");
    }
}

#[test]
fn volume_kernels_equal_the_reference() {
    let border = [0.25, 2.0, -1.0, 0.5];
    for (k, base) in [Sampler::NEAREST, Sampler::BILINEAR, Sampler::TRILINEAR].into_iter().enumerate() {
        for (i, wrap) in common::WRAPS.into_iter().enumerate() {
            let other = common::WRAPS[(i + k + 1) % 5];
            let sampler = base.with_wrap(wrap, other).with_wrap_w(common::WRAPS[(i + 2) % 5]).with_border(border);
            volume_kernels_match_reference(sampler, r32f);
            volume_kernels_match_reference(sampler.with_offset([-2, 3]).with_offset_w(1), rgba8);
        }
    }
}

#[test]
fn a_constant_volume_reads_its_constant() {
    let texels = vec![Rgba8([9, 99, 199, 255]); Volume::<Rgba8>::required_len(7, 4, 3)];
    let v = Volume::<Rgba8>::from_levels(&texels, 7, 4, 3).unwrap();
    let expected = Rgba8([9, 99, 199, 255]).to_linear();
    let mut rng = SplitMix(8);
    for sampler in [Sampler::NEAREST, Sampler::TRILINEAR] {
        for _ in 0..2000 {
            let p = [0; 3].map(|_| rng.unit() * 4.0 - 2.0);
            assert_close(sampler.sample(&v, p, Lod::At(rng.unit() * 4.0)), expected, 1e-6, "constant volume");
        }
    }
}

#[test]
fn volume_bad_input_is_a_typed_error() {
    let mut storage = vec![R8(0); 100];
    let build = |size: [u32; 3], base: &[R8], stride: usize, storage: &mut [R8]| {
        Volume::<R8, Linear>::build_with_layout(
            base,
            size[0],
            size[1],
            size[2],
            stride,
            storage,
            BuildOptions::default(),
        )
        .map(|v| v.depth())
    };
    let too_big = Error::VolumeSize { width: 2049, height: 1, depth: 1, max: 2048 };
    assert_eq!(build([2049, 1, 1], &[], 2049, &mut storage), Err(too_big));
    assert_eq!(
        build([1, 1, 0], &[], 1, &mut storage).err(),
        Some(Error::VolumeSize { width: 1, height: 1, depth: 0, max: 2048 })
    );
    assert_eq!(build([2, 2, 2], &[R8(0); 8], 2, &mut storage[..8]), Err(Error::StorageTooShort { needed: 9, got: 8 }));
    assert_eq!(build([2, 2, 2], &[R8(0); 7], 2, &mut storage), Err(Error::BaseTooShort { needed: 8, got: 7 }));
    assert_eq!(build([2, 2, 2], &[R8(0); 8], 1, &mut storage), Err(Error::StrideTooSmall { stride: 1, width: 2 }));
    assert_eq!(build([2, 2, 2], &[R8(0); 8], 2, &mut storage), Ok(2));
    assert_eq!(Volume::<R8, Linear>::required_len(0, 1, 1), 0);
    // Sampling never fails and stays finite.
    let v = Volume::<R8, Linear>::from_levels_with_layout(&storage, 2, 2, 2).unwrap();
    for p in [[f32::NAN; 3], [f32::INFINITY, f32::NEG_INFINITY, 1e38], [-1e-45, 0.0, 1.0]] {
        for s in [Sampler::NEAREST, Sampler::TRILINEAR] {
            assert!(s.sample(&v, p, Lod::At(f32::NAN)).iter().all(|c| c.is_finite()));
            assert!(s.sample(&v, p, Lod::Grad([f32::NAN; 3], [f32::INFINITY; 3])).iter().all(|c| c.is_finite()));
        }
    }
    let mut out = [[0.0; 4]; 1];
    assert_eq!(
        Sampler::NEAREST.sample_batch(&v, &[[0.0; 3]; 2], Lods::Base, &mut out),
        Err(Error::OutputTooShort { needed: 2, got: 1 })
    );
}

// ------------------------------------- cube edges, against a model here

/// An axis (0 = x, 1 = y, 2 = z) and a sign.
type SignedAxis = (usize, f64);

/// Vulkan's face table, one row per face in layer order: the major axis and
/// its sign, then `(axis, sign)` of `sc` and of `tc`.
const FACE_TABLE: [(SignedAxis, SignedAxis, SignedAxis); 6] = [
    ((0, 1.0), (2, -1.0), (1, -1.0)),
    ((0, -1.0), (2, 1.0), (1, -1.0)),
    ((1, 1.0), (0, 1.0), (2, 1.0)),
    ((1, -1.0), (0, 1.0), (2, -1.0)),
    ((2, 1.0), (0, 1.0), (1, -1.0)),
    ((2, -1.0), (0, -1.0), (1, -1.0)),
];

/// The face a direction selects (ties x before y before z) and its `s, t`,
/// in f64 (the model's own reads across edges).
fn select_face64(r: [f64; 3]) -> (usize, f64, f64) {
    let [ax, ay, az] = r.map(f64::abs);
    let axis = if ax >= ay && ax >= az {
        0
    } else if ay >= az {
        1
    } else {
        2
    };
    let face = 2 * axis + usize::from(r[axis] < 0.0);
    let (_, (sa, ss), (ta, ts)) = FACE_TABLE[face];
    let ma = r[axis].abs();
    (face, 0.5 * (ss * r[sa] / ma + 1.0), 0.5 * (ts * r[ta] / ma + 1.0))
}

/// The seamless model of one cube (R32F faces) from docs/spec.md section 15
/// and Vulkan's cube rules, independent of the crate's cube code: it reads
/// only the stored texels.
struct CubeModel<'c, 'a, L: Layout> {
    cube: &'c CubeTexture<'a, R32F, L>,
}

impl<L: Layout> CubeModel<'_, '_, L> {
    fn stored(&self, face: usize, level: usize, x: i64, y: i64) -> f64 {
        let t = self.cube.face(0, CubeFace::ALL[face]).unwrap();
        f64::from(t.texel(level, x as u32, y as u32).unwrap().0)
    }

    fn size(&self, level: usize) -> i64 {
        i64::from(self.cube.geometry().level(level).unwrap().width)
    }

    /// Texel `(i, j)` of a face, any integers: inside, stored; outside on
    /// one axis, the texel the direction through its centre meets; outside
    /// on both (a corner), the mean of the corner texel and the two across.
    fn seamless(&self, face: usize, level: usize, i: i64, j: i64) -> f64 {
        let n = self.size(level);
        let inside = |c: i64| (0..n).contains(&c);
        let across = |i: i64, j: i64| {
            let ((ma, ms), (sa, ss), (ta, ts)) = FACE_TABLE[face];
            let mut r = [0.0; 3];
            r[ma] = ms;
            r[sa] = ss * (2 * i + 1 - n) as f64 / n as f64;
            r[ta] = ts * (2 * j + 1 - n) as f64 / n as f64;
            let (f, s, t) = select_face64(r);
            let texel = |c: f64| ((c * n as f64).floor() as i64).clamp(0, n - 1);
            self.stored(f, level, texel(s), texel(t))
        };
        match (inside(i), inside(j)) {
            (true, true) => self.stored(face, level, i, j),
            (false, false) => {
                let (ci, cj) = (i.clamp(0, n - 1), j.clamp(0, n - 1));
                (self.stored(face, level, ci, cj) + across(i, cj) + across(ci, j)) / 3.0
            }
            _ => across(i, j),
        }
    }

    /// Nearest within a level: clamped to the face (Vulkan).
    fn nearest(&self, face: usize, level: usize, s: f64, t: f64) -> f64 {
        let n = self.size(level);
        let texel = |c: f64| ((c * n as f64).floor() as i64).clamp(0, n - 1);
        self.stored(face, level, texel(s), texel(t))
    }

    fn bilinear(&self, face: usize, level: usize, s: f64, t: f64) -> f64 {
        let n = self.size(level) as f64;
        let (x, y) = (s * n - 0.5, t * n - 0.5);
        let (x0, y0) = (x.floor(), y.floor());
        let (a, b) = (x - x0, y - y0);
        let (i, j) = (x0 as i64, y0 as i64);
        let tap = |di: i64, dj: i64| self.seamless(face, level, i + di, j + dj);
        (1.0 - a) * (1.0 - b) * tap(0, 0) + a * (1.0 - b) * tap(1, 0) + (1.0 - a) * b * tap(0, 1) + a * b * tap(1, 1)
    }

    /// spec sections 5 and 6 at an explicit LOD (no bias, default range).
    fn sample_lod(&self, sampler: &Sampler, direction: [f32; 3], lod: f32) -> f64 {
        self.sample_lambda(sampler, direction, f64::from(lod).max(0.0))
    }

    /// The filter at a lambda already clamped to `[0, inf)`.
    fn sample_lambda(&self, sampler: &Sampler, direction: [f32; 3], lambda: f64) -> f64 {
        let (face, s, t) = expected_face(sanitised(direction));
        self.on_face(sampler, face, f64::from(s), f64::from(t), lambda)
    }

    /// The filter at `(s, t)` of `face` at a clamped lambda, seamless.
    fn on_face(&self, sampler: &Sampler, face: CubeFace, s: f64, t: f64, lambda: f64) -> f64 {
        let taps = level_taps(sampler, lambda, self.cube.level_count());
        taps.iter()
            .map(|&(filter, level, weight)| {
                weight
                    * match filter {
                        Filter::Nearest => self.nearest(face.index(), level, s, t),
                        Filter::Linear => self.bilinear(face.index(), level, s, t),
                    }
            })
            .sum()
    }

    /// spec sections 7 and 15: the face derivatives (f32, as the crate's
    /// public `cube_derivative` gives them, held to the f64 transform by
    /// the test above), the oracle's anisotropic plan of them on a face, its
    /// taps along the major axis each filtered seamlessly, their mean.
    /// `None` where the plan is within rounding of a decision.
    fn sample_anisotropic(
        &self,
        oracle: &Oracle,
        sampler: &Sampler,
        direction: [f32; 3],
        ddx: [f32; 3],
        ddy: [f32; 3],
    ) -> Option<f64> {
        let coords = cube_coords(direction);
        let (dx, dy) = (cube_derivative(direction, &coords, ddx), cube_derivative(direction, &coords, ddy));
        let plan = oracle.plan(dx, dy, f64::from(sampler.max_anisotropy()));
        if plan.sensitive || !plan.finite {
            return None;
        }
        let (face, s, t) = expected_face(sanitised(direction));
        let (s, t) = (f64::from(s), f64::from(t));
        let n = f64::from(plan.taps);
        let sum: f64 = (0..plan.taps)
            .map(|k| {
                let along = (f64::from(k) + 0.5) / n - 0.5;
                self.on_face(sampler, face, s + along * plan.major[0], t + along * plan.major[1], plan.lambda)
            })
            .sum();
        Some(sum / n)
    }

    /// spec sections 7b and 15: the face derivatives (f32, as for the
    /// anisotropic model), the oracle's EWA ellipse and levels of them, on
    /// each level the model's Gaussian over seamless texels: the range the
    /// crate's value may take (`Oracle::ewa_level`). `None` where the
    /// ellipse is degenerate, magnified, or on a level decision.
    fn sample_ewa(&self, oracle: &Oracle, direction: [f32; 3], ddx: [f32; 3], ddy: [f32; 3]) -> Option<(f64, f64)> {
        let coords = cube_coords(direction);
        let (dx, dy) = (cube_derivative(direction, &coords, ddx), cube_derivative(direction, &coords, ddy));
        let EwaFootprint::Ellipse(footprint) = oracle.ewa_footprint(dx, dy) else {
            return None;
        };
        if footprint.sensitive || footprint.lambda <= 0.0 {
            return None;
        }
        let (face, s, t) = expected_face(sanitised(direction));
        let read = |level: usize, i: i64, j: i64| [self.seamless(face.index(), level, i, j), 0.0, 0.0, 1.0];
        let (low, high) = oracle.ewa_blend(&footprint, f64::from(s), f64::from(t), &read);
        Some((low[0], high[0]))
    }

    /// spec sections 5 and 15 for a trilinear (isotropic) sampler: the
    /// direction derivatives on the face by the quotient rule, then
    /// `lambda = log2(max |(ds n, dt n)|)`, all in f64.
    fn sample_grad(&self, sampler: &Sampler, direction: [f32; 3], ddx: [f32; 3], ddy: [f32; 3]) -> f64 {
        let n = self.size(0) as f64;
        let [dx, dy] = [ddx, ddy].map(|d| face_derivative64(sanitised(direction), d));
        let rho2 = |d: [f64; 2]| (d[0] * n).powi(2) + (d[1] * n).powi(2);
        let lambda = 0.5 * rho2(dx).max(rho2(dy)).log2();
        self.sample_lambda(sampler, direction, if lambda.is_nan() { f64::INFINITY } else { lambda.max(0.0) })
    }
}

/// Vulkan's cube derivative transform in f64: `ds = (|ma| dsc - sc d|ma|) /
/// (2 ma^2)`, `dt` alike, on the face the direction selects.
fn face_derivative64(direction: [f32; 3], d: [f32; 3]) -> [f64; 2] {
    let r = direction.map(f64::from);
    let d = d.map(f64::from);
    let (face, _, _) = select_face64(r);
    let ((ma, ms), (sa, ss), (ta, ts)) = FACE_TABLE[face];
    let major = r[ma].abs();
    let dmajor = ms * d[ma];
    let along = |axis: usize, sign: f64| (major * sign * d[axis] - sign * r[axis] * dmajor) / (2.0 * major * major);
    [along(sa, ss), along(ta, ts)]
}

/// The levels a lambda (already biased and clamped) reads, with the filter
/// and weight of each (spec sections 5 and 6, Vulkan's rounding for nearest
/// mip selection): the model of `LevelChoice`, written from the spec.
fn level_taps(sampler: &Sampler, lambda: f64, levels: usize) -> Vec<(Filter, usize, f64)> {
    if lambda <= 0.0 {
        return vec![(sampler.mag_filter(), 0, 1.0)];
    }
    let last = (levels - 1) as f64;
    let lambda = lambda.min(last);
    let min = sampler.min_filter();
    match sampler.mip_mode() {
        MipMode::None => vec![(min, 0, 1.0)],
        MipMode::Nearest => vec![(min, ((lambda + 0.5).ceil() as usize).saturating_sub(1).min(levels - 1), 1.0)],
        MipMode::Linear => {
            let l0 = lambda.floor();
            let f = lambda - l0;
            if f == 0.0 {
                vec![(min, l0 as usize, 1.0)]
            } else {
                vec![(min, l0 as usize, 1.0 - f), (min, l0 as usize + 1, f)]
            }
        }
    }
}

/// A direction as face selection reads it (spec section 15): NaN
/// components as 0; where any component is infinite, the infinite ones as
/// ±1 and the others 0; the zero direction as +X.
fn sanitised(d: [f32; 3]) -> [f32; 3] {
    let d = d.map(|c| if c.is_nan() { 0.0 } else { c });
    if d.iter().any(|c| c.is_infinite()) {
        return d.map(|c| if c.is_infinite() { c.signum() } else { 0.0 });
    }
    if d == [0.0; 3] { [1.0, 0.0, 0.0] } else { d }
}

/// `1 - k` ulps below 1.
fn below_one(k: u32) -> f32 {
    f32::from_bits(1.0f32.to_bits() - k)
}

/// Directions 1 to 6 ulps inside every side of every face (the other face
/// coordinate random, or itself near a corner), at three scales; exact
/// two- and three-way ties; NaN and infinite components beside them.
fn edge_directions(rng: &mut SplitMix) -> Vec<[f32; 3]> {
    let mut dirs = Vec::new();
    for &((ma, ms), (sa, ss), (ta, ts)) in &FACE_TABLE {
        for k in 1..=6 {
            for side in 0..4 {
                for other in [rng.unit() * 2.0 - 1.0, below_one(k), -below_one(7 - k), 0.0] {
                    let edge = if side % 2 == 0 { below_one(k) } else { -below_one(k) };
                    let (sc, tc) = if side < 2 { (edge, other) } else { (other, edge) };
                    for scale in [1.0f32, 0.37, 3.0] {
                        let mut r = [0.0f32; 3];
                        r[ma] = ms as f32 * scale;
                        r[sa] = ss as f32 * sc * scale;
                        r[ta] = ts as f32 * tc * scale;
                        dirs.push(r);
                    }
                }
            }
        }
    }
    for signs in 0..8 {
        let sign = |bit: u32| if signs & (1 << bit) == 0 { 1.0 } else { -1.0 };
        dirs.push([sign(0), sign(1), sign(2)]);
        dirs.push([sign(0), sign(1), 0.3]);
        dirs.push([0.5 * sign(0), sign(1), sign(2)]);
    }
    let more: Vec<[f32; 3]> = dirs
        .iter()
        .step_by(7)
        .flat_map(|&d| [[d[0], d[1], f32::NAN], [f32::INFINITY, d[1], d[2]], [d[0], f32::NEG_INFINITY, f32::NAN]])
        .collect();
    dirs.extend(more);
    dirs
}

/// Issue: a direction one ulp inside a face's `s = 1` or `t = 1` edge,
/// where `s` rounds to exactly 1, read another face under nearest
/// filtering (or the mean of three at a corner, and at exact three-way
/// ties). Nearest within a level now clamps to the selected face, as Vulkan
/// says; bilinear and trilinear stay seamless. Every filter combination,
/// single samples and batches, the reference too, against the model above.
#[test]
fn cube_edges_and_ties_match_the_model() {
    let (storage, size) = random_cube::<Tiled>(4, 41);
    let cube = CubeTexture::<R32F>::from_levels(&storage, size, 1).unwrap();
    let model = CubeModel { cube: &cube };
    let mut rng = SplitMix(42);
    let dirs = edge_directions(&mut rng);
    let n = dirs.len();
    let lods: Vec<f32> = (0..n).map(|k| [-1.0, 0.0, 0.5, 1.0, 1.5, 1.75, 2.0, 9.0][k % 8]).collect();
    let zero = vec![[0.0f32; 3]; n];
    for s in CUBE_FILTERS {
        let nearest_only = s.mag_filter() == Filter::Nearest && s.min_filter() == Filter::Nearest;
        // Nearest reads one stored texel (or blends two levels' texels):
        // exact but for the blend's rounding; bilinear within 1e-5.
        let tolerance = if nearest_only { 1e-6 } else { 1e-5 };
        let check = |got: [f32; 4], want: f64, what: &str, d: [f32; 3]| {
            assert!(
                (f64::from(got[0]) - want).abs() <= tolerance,
                "{what}: {got:?} vs model {want} at {d:?} ({:?}/{:?}/{:?})",
                s.mag_filter(),
                s.min_filter(),
                s.mip_mode()
            );
        };
        let mut lod_batch = vec![[0.0; 4]; n];
        let mut base_batch = vec![[0.0; 4]; n];
        let mut grad_batch = vec![[0.0; 4]; n];
        s.sample_batch(&cube, &dirs, Lods::PerSample(&lods), &mut lod_batch).unwrap();
        s.sample_batch(&cube, &dirs, Lods::Base, &mut base_batch).unwrap();
        s.sample_batch(&cube, &dirs, Lods::Grad(&zero, &zero), &mut grad_batch).unwrap();
        for k in 0..n {
            let d = dirs[k];
            let at_lod = model.sample_lod(&s, d, lods[k]);
            let magnified = model.sample_lod(&s, d, -1.0);
            check(s.sample(&cube, d, Lod::At(lods[k])), at_lod, "sample_cube_lod", d);
            check(reference::sample_cube_lod(&s, &cube, d, lods[k]), at_lod, "reference", d);
            check(lod_batch[k], at_lod, "sample_cube_lod_batch", d);
            check(s.sample(&cube, d, Lod::Base), magnified, "sample_cube", d);
            check(base_batch[k], magnified, "sample_cube_batch", d);
            check(s.sample(&cube, d, Lod::Grad([0.0; 3], [0.0; 3])), magnified, "sample_cube_grad", d);
            check(grad_batch[k], magnified, "sample_cube_grad_batch", d);
        }
    }
}

/// Issue: `cube_derivative`'s only independent check was at +X's centre,
/// where the quotient rule's second term is zero, and the cube tests held
/// the sampler to the reference, which calls the same function. Here both
/// the transform and the LOD it gives are held to the f64 model: the face
/// derivatives within f32 rounding of the terms, and trilinear from
/// derivatives (single, batch, reference) within what the crate's `log2`
/// (2^-12 in lambda) allows on [0, 1] data.
#[test]
fn cube_derivatives_and_their_lods_match_the_model() {
    let (storage, size) = random_cube::<Tiled>(16, 51);
    let cube = CubeTexture::<R32F>::from_levels(&storage, size, 1).unwrap();
    let model = CubeModel { cube: &cube };
    let mut rng = SplitMix(52);
    let n = 3000;
    let dirs: Vec<[f32; 3]> = (0..n).map(|_| random_direction(&mut rng)).collect();
    let scaled = |rng: &mut SplitMix| {
        let scale = 2f32.powf(rng.unit() * 9.0 - 10.0);
        random_direction(rng).map(|c| c * scale)
    };
    let ddx: Vec<[f32; 3]> = (0..n).map(|_| scaled(&mut rng)).collect();
    let ddy: Vec<[f32; 3]> = (0..n).map(|_| scaled(&mut rng)).collect();
    for k in 0..n {
        let coords = cube_coords(dirs[k]);
        for d in [ddx[k], ddy[k]] {
            let got = cube_derivative(dirs[k], &coords, d);
            let want = face_derivative64(dirs[k], d);
            // The two terms' size bounds the f32 rounding of their difference.
            let r = dirs[k].map(f64::from);
            let scale = r.iter().map(|c| c.abs()).fold(0.0, f64::max);
            let terms = d.iter().map(|c| f64::from(*c).abs()).fold(0.0, f64::max) / scale;
            for c in 0..2 {
                assert!(
                    (f64::from(got[c]) - want[c]).abs() <= 1e-6 * terms + 1e-30,
                    "{:?} {d:?}: {got:?} vs {want:?}",
                    dirs[k]
                );
            }
        }
    }
    let s = Sampler::TRILINEAR;
    let mut out = vec![[0.0; 4]; n];
    s.sample_batch(&cube, &dirs, Lods::Grad(&ddx, &ddy), &mut out).unwrap();
    for k in 0..n {
        let want = model.sample_grad(&s, dirs[k], ddx[k], ddy[k]);
        let what = format!("{:?} {:?} {:?}", dirs[k], ddx[k], ddy[k]);
        for (got, name) in [
            (out[k], "batch"),
            (s.sample(&cube, dirs[k], Lod::Grad(ddx[k], ddy[k])), "single"),
            (reference::sample_cube_grad(&s, &cube, dirs[k], ddx[k], ddy[k]), "reference"),
        ] {
            assert!((f64::from(got[0]) - want).abs() <= 5e-4, "{name}: {} vs model {want} at {what}", got[0]);
        }
    }
}

/// A 3D model from docs/spec.md section 16, in f64, reading only the
/// stored texels: texel space, the wrap on each axis (border included),
/// offsets, nearest and trilinear within a level, levels as section 6.
struct VolumeModel<'v, 'a, L: Layout> {
    volume: &'v Volume<'a, R32F, L>,
    sampler: Sampler,
}

impl<L: Layout> VolumeModel<'_, '_, L> {
    fn texel(&self, level: usize, index: [i64; 3]) -> f64 {
        let info = self.volume.geometry().level(level).unwrap();
        let size = [info.width, info.height, info.depth].map(i64::from);
        let (wu, wv) = self.sampler.wrap();
        let modes = [wu, wv, self.sampler.wrap_w()];
        let [ox, oy] = self.sampler.offset();
        let offsets = [ox, oy, self.sampler.offset_w()].map(|o| i64::from(o.clamp(-8, 7)));
        let mut at = [0u32; 3];
        for c in 0..3 {
            match common::oracle::wrap_index(modes[c], index[c] + offsets[c], size[c]) {
                Some(i) => at[c] = i as u32,
                None => return f64::from(self.sampler.border()[0]),
            }
        }
        f64::from(self.volume.texel(level, at[0], at[1], at[2]).unwrap().0)
    }

    /// Texel-space position on `level` (`offset` 0 for nearest, 0.5 for
    /// linear), NaN as 0, clamped to ±2^24.
    fn position(&self, level: usize, uvw: [f32; 3], offset: f64) -> [f64; 3] {
        let info = self.volume.geometry().level(level).unwrap();
        let size = [info.width, info.height, info.depth].map(f64::from);
        let limit = 16_777_216.0;
        core::array::from_fn(|c| {
            let u = if uvw[c].is_nan() { 0.0 } else { f64::from(uvw[c]) };
            (u * size[c] - offset).clamp(-limit, limit)
        })
    }

    fn filter(&self, filter: Filter, level: usize, uvw: [f32; 3]) -> f64 {
        match filter {
            Filter::Nearest => self.texel(level, self.position(level, uvw, 0.0).map(|x| x.floor() as i64)),
            Filter::Linear => {
                let p = self.position(level, uvw, 0.5);
                let base = p.map(|x| x.floor() as i64);
                let frac: [f64; 3] = core::array::from_fn(|c| p[c] - base[c] as f64);
                let mut sum = 0.0;
                for corner in 0..8 {
                    let bit = |c: usize| (corner >> c) & 1;
                    let weight: f64 = (0..3).map(|c| if bit(c) == 1 { frac[c] } else { 1.0 - frac[c] }).product();
                    sum += weight * self.texel(level, core::array::from_fn(|c| base[c] + bit(c) as i64));
                }
                sum
            }
        }
    }

    /// The sampler's lambda of an explicit LOD: bias (one f32 addition, as
    /// the spec's `lod + bias` is stated for f32 inputs), then its range.
    fn clamp_lambda(&self, lod: f64) -> f64 {
        let lambda = f64::from(lod as f32 + self.sampler.lod_bias());
        let (low, high) = (f64::from(self.sampler.min_lod()), f64::from(self.sampler.max_lod()));
        if lambda.is_nan() { high } else { lambda.clamp(low, high) }
    }

    /// section 16's isotropic LOD: `rho = |(du W, dv H, dw D)|`.
    fn lambda(&self, ddx: [f32; 3], ddy: [f32; 3]) -> f64 {
        let size = [self.volume.width(), self.volume.height(), self.volume.depth()].map(f64::from);
        let rho2 = |d: [f32; 3]| (0..3).map(|c| (f64::from(d[c]) * size[c]).powi(2)).sum::<f64>();
        let rho2 = rho2(ddx).max(rho2(ddy));
        self.clamp_lambda(if rho2.is_finite() { 0.5 * rho2.log2() } else { f64::INFINITY })
    }

    /// The result at a clamped lambda, and whether a decision lies within
    /// rounding of its threshold (such results are not compared).
    fn sample(&self, uvw: [f32; 3], lambda: f64) -> (f64, bool) {
        let taps = level_taps(&self.sampler, lambda, self.volume.level_count());
        // Within rounding of a threshold, but not on it (a clamped lambda
        // sits exactly on 0 or on a half, and both sides decide alike there).
        let near = |distance: f64| distance != 0.0 && distance.abs() < 1e-4;
        let mut sensitive = self.sampler.mag_filter() != self.sampler.min_filter() && near(lambda);
        if self.sampler.mip_mode() == MipMode::Nearest && lambda > 0.0 {
            sensitive |= near((lambda - lambda.floor()) - 0.5);
        }
        let mut value = 0.0;
        for (filter, level, weight) in taps {
            if filter == Filter::Nearest {
                let p = self.position(level, uvw, 0.0);
                sensitive |= p.iter().any(|x| (x - x.round()).abs() < 1e-4);
            }
            value += weight * self.filter(filter, level, uvw);
        }
        (value, sensitive)
    }
}

/// Issue: the 3D LOD (`reference::volume_lambda`, the production one) and
/// the 3D filters had no independent model. Every filter combination, wrap
/// per axis, border, offsets, bias and LOD range, on volumes of unequal and
/// odd sizes: `volume_lambda` within the crate's `log2` bound of the f64
/// formula; explicit-LOD sampling (single, batch, reference) within 1e-5 of
/// the model wherever no decision sits on its threshold (at least 90% of
/// queries); trilinear from derivatives within what the LOD bound allows.
#[test]
fn volume_lods_and_filters_match_the_model() {
    let mut rng = SplitMix(61);
    let (mut total, mut compared) = (0u32, 0u32);
    for (case, size) in [[16u32, 4, 32], [5, 9, 3], [1, 7, 12]].into_iter().enumerate() {
        let storage = random_volume::<R32F, Linear>(size, 62 + case as u64, r32f);
        let volume = Volume::<R32F, Linear>::from_levels_with_layout(&storage, size[0], size[1], size[2]).unwrap();
        for combo in 0..36u32 {
            let (t, c) = volume_case(&volume, size, combo, &mut rng);
            total += t;
            compared += c;
        }
    }
    assert!(compared * 10 >= total * 9, "only {compared} of {total} volume queries compared by value");
}

/// One sampler of the volume model test: `combo` picks the filters, the mip
/// mode, and whether bias, LOD range and offsets are set (the rest from
/// `rng`); 64 queries. Returns (queries, compared by value); panics on a
/// mismatch.
fn volume_case<L: Layout>(volume: &Volume<'_, R32F, L>, size: [u32; 3], combo: u32, rng: &mut SplitMix) -> (u32, u32) {
    let (mut total, mut compared) = (0u32, 0u32);
    let filter = |bit: u32| if combo & bit == 0 { Filter::Nearest } else { Filter::Linear };
    let mip = [MipMode::None, MipMode::Nearest, MipMode::Linear][(combo / 4 % 3) as usize];
    let wraps = common::WRAPS;
    let sampler = Sampler::new(filter(1), filter(2), mip)
        .with_wrap(wraps[rng.below(5) as usize], wraps[rng.below(5) as usize])
        .with_wrap_w(wraps[rng.below(5) as usize])
        .with_border([rng.unit(), 0.0, 0.0, 1.0])
        .with_lod_bias(if combo.is_multiple_of(3) { 0.0 } else { rng.unit() * 3.0 - 1.5 })
        .with_lod_range(
            if combo.is_multiple_of(5) { 1.0 } else { 0.0 },
            if combo.is_multiple_of(7) { 1.5 } else { 20.0 },
        )
        .with_offset(if combo >= 24 { [rng.below(5) as i32 - 2, 1] } else { [0, 0] })
        .with_offset_w(if combo >= 30 { -1 } else { 0 });
    let model = VolumeModel { volume, sampler };
    let n = 64;
    let uvw: Vec<[f32; 3]> = (0..n).map(|_| [0; 3].map(|_| rng.unit() * 3.0 - 1.0)).collect();
    let lod: Vec<f32> = (0..n).map(|_| rng.unit() * 7.0 - 2.0).collect();
    let deriv = |rng: &mut SplitMix| {
        let scale = 2f32.powf(rng.unit() * 8.0 - 8.0);
        [0; 3].map(|_| (rng.unit() * 2.0 - 1.0) * scale)
    };
    let ddx: Vec<[f32; 3]> = (0..n).map(|_| deriv(rng)).collect();
    let ddy: Vec<[f32; 3]> = (0..n).map(|_| deriv(rng)).collect();
    let mut lod_out = vec![[0.0; 4]; n];
    let mut grad_out = vec![[0.0; 4]; n];
    sampler.sample_batch(volume, &uvw, Lods::PerSample(&lod), &mut lod_out).unwrap();
    sampler.sample_batch(volume, &uvw, Lods::Grad(&ddx, &ddy), &mut grad_out).unwrap();
    let what = |k: usize| {
        format!(
            "{:?}/{:?}/{:?} wraps {:?} {:?} bias {} range {}..{} offset {:?} {}; {:?} lod {} size {size:?}",
            sampler.mag_filter(),
            sampler.min_filter(),
            sampler.mip_mode(),
            sampler.wrap(),
            sampler.wrap_w(),
            sampler.lod_bias(),
            sampler.min_lod(),
            sampler.max_lod(),
            sampler.offset(),
            sampler.offset_w(),
            uvw[k],
            lod[k]
        )
    };
    for k in 0..n {
        // The LOD of derivatives, against the formula.
        let want_lambda = model.lambda(ddx[k], ddy[k]);
        let got_lambda = f64::from(reference::volume_lambda(&sampler, volume, ddx[k], ddy[k]));
        assert!(
            (got_lambda - want_lambda).abs() <= 1.0 / 4096.0 + 1e-6 * want_lambda.abs(),
            "volume_lambda {got_lambda} vs {want_lambda}: {}",
            what(k)
        );
        // Explicit LODs: exact decisions, values within 1e-5.
        let (want, sensitive) = model.sample(uvw[k], model.clamp_lambda(f64::from(lod[k])));
        total += 1;
        if !sensitive {
            compared += 1;
            for (got, name) in [
                (lod_out[k], "sample_volume_lod_batch"),
                (sampler.sample(volume, uvw[k], Lod::At(lod[k])), "sample_volume_lod"),
                (reference::sample_volume_lod(&sampler, volume, uvw[k], lod[k]), "reference"),
            ] {
                assert!((f64::from(got[0]) - want).abs() <= 1e-5, "{name}: {} vs model {want}: {}", got[0], what(k));
            }
        }
        // Derivatives: the LOD's bound, where the filter is
        // continuous in lambda (linear everywhere).
        let continuous =
            sampler.mag_filter() == Filter::Linear && sampler.min_filter() == Filter::Linear && mip != MipMode::Nearest;
        let (want, _) = model.sample(uvw[k], want_lambda);
        if continuous {
            for (got, name) in [
                (grad_out[k], "sample_volume_grad_batch"),
                (sampler.sample(volume, uvw[k], Lod::Grad(ddx[k], ddy[k])), "sample_volume_grad"),
            ] {
                assert!((f64::from(got[0]) - want).abs() <= 5e-4, "{name}: {} vs model {want}: {}", got[0], what(k));
            }
        }
    }
    (total, compared)
}

proptest::proptest! {
    #![proptest_config(common::strategies::config(48))]
    /// The volume model test on random volumes: odd and unequal sizes
    /// (1 to 17 per axis), both layouts, every filter combination, bias and
    /// LOD range (`combo`), at least 80% of each case's queries compared.
    #[test]
    fn random_volumes_match_the_model(
        size in [1u32..=17, 1u32..=17, 1u32..=17], seed in proptest::prelude::any::<u64>(), combo in 0u32..36,
        tiled in proptest::prelude::any::<bool>()
    ) {
        let mut rng = SplitMix(seed);
        let (total, compared) = if tiled {
            let storage = random_volume::<R32F, Tiled>(size, seed, r32f);
            let volume = Volume::<R32F, Tiled>::from_levels_with_layout(&storage, size[0], size[1], size[2]).unwrap();
            volume_case(&volume, size, combo, &mut rng)
        } else {
            let storage = random_volume::<R32F, Linear>(size, seed, r32f);
            let volume = Volume::<R32F, Linear>::from_levels_with_layout(&storage, size[0], size[1], size[2]).unwrap();
            volume_case(&volume, size, combo, &mut rng)
        };
        proptest::prop_assert!(compared * 10 >= total * 8, "only {} of {} compared", compared, total);
    }
}

/// Issue: cube footprints that reach an edge run the reference's seamless
/// filter, so the kernel-vs-reference test compared it with itself; long
/// anisotropic taps read far across an edge. Directions near the edges with
/// footprints up to 16 taps long crossing them, against the model's taps
/// (the oracle's plan on the face, each tap seamless), single, batch and
/// reference, within the LOD bound (5e-4 on [0, 1] data), where the plan is
/// not on a decision (at least 90% of them).
#[test]
fn anisotropic_cube_footprints_across_edges_match_the_model() {
    let (storage, size) = random_cube::<Linear>(16, 71);
    let cube = CubeTexture::<R32F, Linear>::from_levels_with_layout(&storage, size, 1).unwrap();
    let model = CubeModel { cube: &cube };
    let mut rng = SplitMix(72);
    let n = 2000;
    let mut dirs = Vec::new();
    let (mut ddx, mut ddy) = (Vec::new(), Vec::new());
    for _ in 0..n {
        // Within a tenth of an edge (or a corner), footprints along s or t.
        let face = rng.below(6) as usize;
        dirs.push(near_an_edge(&mut rng, face, 0.1));
        let (_, (sa, _), (ta, _)) = FACE_TABLE[face];
        let long = 2f32.powf(rng.unit() * 4.0 - 5.0);
        let short = long / (1.0 + rng.unit() * 20.0);
        let (mut x, mut y) = ([0.0f32; 3], [0.0f32; 3]);
        let (along, across) = if rng.below(2) == 0 { (sa, ta) } else { (ta, sa) };
        x[along] = long;
        y[across] = short;
        x[across] = short * (rng.unit() - 0.5);
        ddx.push(x);
        ddy.push(y);
    }
    let (mut total, mut compared) = (0u32, 0u32);
    for s in [Sampler::anisotropic(16.0), Sampler::anisotropic(4.0).with_lod_bias(0.5)] {
        let oracle = Oracle::new(&cube.face(0, CubeFace::PositiveX).unwrap(), &s);
        let mut out = vec![[0.0; 4]; n];
        s.sample_batch(&cube, &dirs, Lods::Grad(&ddx, &ddy), &mut out).unwrap();
        for k in 0..n {
            total += 1;
            let Some(want) = model.sample_anisotropic(&oracle, &s, dirs[k], ddx[k], ddy[k]) else {
                continue;
            };
            compared += 1;
            let what = format!("{}x: {:?} {:?} {:?}", s.max_anisotropy(), dirs[k], ddx[k], ddy[k]);
            for (got, name) in grad_entry_points(&s, &cube, out[k], dirs[k], ddx[k], ddy[k]) {
                assert!((f64::from(got[0]) - want).abs() <= 5e-4, "{name}: {} vs model {want} at {what}", got[0]);
            }
        }
    }
    assert!(compared * 10 >= total * 9, "only {compared} of {total} cube footprints compared");
}

/// A cube sample from derivatives through the batch (its result given),
/// the single call and the reference, each with its name.
fn grad_entry_points(
    s: &Sampler,
    cube: &CubeTexture<'_, R32F, Linear>,
    batch: [f32; 4],
    d: [f32; 3],
    ddx: [f32; 3],
    ddy: [f32; 3],
) -> [([f32; 4], &'static str); 3] {
    [
        (batch, "batch"),
        (s.sample(cube, d, Lod::Grad(ddx, ddy)), "single"),
        (reference::sample_cube_grad(s, cube, d, ddx, ddy), "reference"),
    ]
}

/// EWA on cube maps (spec sections 7b and 15) near edges and corners:
/// ellipses of up to 8:1 that cross into the neighbouring faces, against the
/// model's Gaussian over seamless texels (the range the weight table allows,
/// plus 1e-5 for f32), single, batch and reference; at least 90% compared.
#[test]
fn ewa_cube_footprints_across_edges_match_the_model() {
    let (storage, size) = random_cube::<Linear>(16, 73);
    let cube = CubeTexture::<R32F, Linear>::from_levels_with_layout(&storage, size, 1).unwrap();
    let model = CubeModel { cube: &cube };
    let mut rng = SplitMix(74);
    let n = 600;
    let (mut dirs, mut ddx, mut ddy) = (Vec::new(), Vec::new(), Vec::new());
    for _ in 0..n {
        let face = rng.below(6) as usize;
        dirs.push(near_an_edge(&mut rng, face, 0.15));
        let (_, (sa, _), (ta, _)) = FACE_TABLE[face];
        // On a 16-texel face a direction derivative of 1/8 is about a texel:
        // major axes of 2 to 16 texels, minor ones of at least 1.2 (EWA
        // minifies).
        let long = 2f32.powf(rng.unit() * 3.0 - 2.0);
        let short = (long / (1.0 + rng.unit() * 7.0)).max(0.15);
        let angle = rng.unit() * std::f32::consts::PI;
        let (mut x, mut y) = ([0.0f32; 3], [0.0f32; 3]);
        x[sa] = long * angle.cos();
        x[ta] = long * angle.sin();
        y[sa] = -short * angle.sin();
        y[ta] = short * angle.cos();
        ddx.push(x);
        ddy.push(y);
    }
    let (mut total, mut compared) = (0u32, 0u32);
    for s in [
        Sampler::anisotropic(16.0).with_anisotropy(Anisotropy::Ewa),
        Sampler::anisotropic(4.0).with_anisotropy(Anisotropy::Ewa).with_lod_bias(0.5),
    ] {
        let oracle = Oracle::new(&cube.face(0, CubeFace::PositiveX).unwrap(), &s);
        let mut out = vec![[0.0; 4]; n];
        s.sample_batch(&cube, &dirs, Lods::Grad(&ddx, &ddy), &mut out).unwrap();
        for k in 0..n {
            total += 1;
            let Some((low, high)) = model.sample_ewa(&oracle, dirs[k], ddx[k], ddy[k]) else {
                continue;
            };
            compared += 1;
            let what = format!("{}x: {:?} {:?} {:?}", s.max_anisotropy(), dirs[k], ddx[k], ddy[k]);
            for (got, name) in grad_entry_points(&s, &cube, out[k], dirs[k], ddx[k], ddy[k]) {
                let g = f64::from(got[0]);
                assert!(
                    g >= low - 1e-5 && g <= high + 1e-5,
                    "{name}: {g} outside the model's [{low}, {high}] at {what}"
                );
            }
        }
    }
    assert!(compared * 10 >= total * 9, "only {compared} of {total} EWA cube footprints compared");
}

/// Every texel of every level of every face of two cube textures.
fn same_cube_texels<T: Texel + PartialEq + core::fmt::Debug, L: Layout>(
    a: &CubeTexture<'_, T, L>,
    b: &CubeTexture<'_, T, L>,
    what: &str,
) {
    assert_eq!(a.level_count(), b.level_count(), "{what}");
    for face in CubeFace::ALL {
        let (fa, fb) = (a.face(0, face).unwrap(), b.face(0, face).unwrap());
        for level in 0..a.level_count() {
            let n = a.geometry().level(level).unwrap().width;
            for y in 0..n {
                for x in 0..n {
                    assert_eq!(
                        fa.texel(level, x, y),
                        fb.texel(level, x, y),
                        "{what}: {face:?} level {level} ({x}, {y})"
                    );
                }
            }
        }
    }
}

/// `cube_at` picks cube `clamp(round_ties_even(l), 0, cubes - 1)` (the
/// layer rule written out above) of a cube array: each cube, every level,
/// equals the cube built alone from its six images, and samples as it. An
/// `OwnedCubeTexture` edited through `texel_mut` and regenerated equals the
/// cubes built from the edited images; out-of-range edits are `None`.
fn cube_arrays_and_owned_cubes<L: Layout>() {
    let (size, cubes) = (6u32, 3u32);
    let face_len = (size * size) as usize;
    let mut base = random_layers(size, size, 6 * cubes, 91, r32f);
    let alone = |base: &[R32F], c: u32| {
        let images = &base[c as usize * 6 * face_len..][..6 * face_len];
        let mut storage = vec![R32F(0.0); CubeTexture::<R32F, L>::required_len(size, 1)];
        CubeTexture::<R32F, L>::build_with_layout(
            images,
            size,
            1,
            size as usize,
            &mut storage,
            BuildOptions::default(),
        )
        .unwrap();
        storage
    };
    let mut storage = vec![R32F(0.0); CubeTexture::<R32F, L>::required_len(size, cubes)];
    let array = CubeTexture::<R32F, L>::build_with_layout(
        &base,
        size,
        cubes,
        size as usize,
        &mut storage,
        BuildOptions::default(),
    )
    .unwrap();
    let singles: Vec<Vec<R32F>> = (0..cubes).map(|c| alone(&base, c)).collect();
    // Each face of each cube, as a texture: the face of the cube built alone;
    // none past the last cube.
    for c in 0..cubes {
        let single = CubeTexture::<R32F, L>::from_levels_with_layout(&singles[c as usize], size, 1).unwrap();
        for face in CubeFace::ALL {
            let (got, want) = (array.face(c, face).unwrap(), single.face(0, face).unwrap());
            for level in 0..want.level_count() {
                let mut texels = [vec![], vec![]];
                for (out, t) in texels.iter_mut().zip([&got, &want]) {
                    *out = vec![R32F(0.0); face_len];
                    t.read_level(level, out).unwrap();
                }
                assert_eq!(texels[0], texels[1], "face({c}, {face:?}) level {level}");
            }
        }
        assert!(array.face(cubes, CubeFace::ALL[c as usize]).is_none(), "face({cubes}, ..) past the last cube");
    }
    // Debug names the kind and its shape.
    let debug = format!("{array:?}");
    assert!(
        debug.starts_with("CubeTexture<R32F, ") && debug.contains("6x6") && debug.ends_with("x 3 cubes"),
        "{debug}"
    );
    let mut rng = SplitMix(92);
    for l in [-3.0, -0.5, 0.0, 0.49, 0.5, 0.51, 1.0, 1.5, 2.0, 2.5, 2.6, 40.0, f32::NAN, f32::INFINITY, -f32::INFINITY]
    {
        let want = expected_layer(l, cubes);
        let single = CubeTexture::<R32F, L>::from_levels_with_layout(&singles[want as usize], size, 1).unwrap();
        let got = array.cube_at(l);
        same_cube_texels(&got, &single, &format!("cube_at({l})"));
        for _ in 0..20 {
            let d = random_direction(&mut rng);
            let lod = rng.unit() * 3.0;
            assert_eq!(
                Sampler::TRILINEAR.sample(&got, d, Lod::At(lod)),
                Sampler::TRILINEAR.sample(&single, d, Lod::At(lod)),
                "cube_at({l}) at {d:?}"
            );
        }
    }
    let mut owned =
        OwnedCubeTexture::<R32F, L>::new_with_layout(&base, size, cubes, size as usize, BuildOptions::default())
            .unwrap();
    for (c, face, x, y, value) in
        [(0, CubeFace::PositiveX, 0, 0, 5.0), (1, CubeFace::NegativeY, 5, 2, -3.0), (2, CubeFace::NegativeZ, 3, 5, 9.0)]
    {
        *owned.texel_mut(c, face, x, y).unwrap() = R32F(value);
        base[(c * 6 + face.index() as u32) as usize * face_len + (y * size + x) as usize] = R32F(value);
    }
    assert!(owned.texel_mut(cubes, CubeFace::PositiveX, 0, 0).is_none());
    assert!(owned.texel_mut(0, CubeFace::PositiveX, size, 0).is_none());
    assert!(owned.texel_mut(0, CubeFace::PositiveX, 0, size).is_none());
    assert!(owned.texel_mut(u32::MAX, CubeFace::NegativeZ, 0, 0).is_none());
    owned.regenerate();
    let view = owned.cube();
    for c in 0..cubes {
        let edited = alone(&base, c);
        let single = CubeTexture::<R32F, L>::from_levels_with_layout(&edited, size, 1).unwrap();
        same_cube_texels(&view.cube_at(c as f32), &single, &format!("owned cube {c} after regenerate"));
    }
}

#[test]
fn cube_arrays_select_and_owned_cubes_edit_the_right_texels() {
    cube_arrays_and_owned_cubes::<Linear>();
    cube_arrays_and_owned_cubes::<Tiled>();
}

/// The filter combinations the cube tests run: nearest, bilinear,
/// trilinear, nearest with linear and with nearest mips, and both mixed
/// mag/min filters.
const CUBE_FILTERS: [Sampler; 7] = [
    Sampler::NEAREST,
    Sampler::BILINEAR,
    Sampler::TRILINEAR,
    Sampler::new(Filter::Nearest, Filter::Nearest, MipMode::Linear),
    Sampler::new(Filter::Nearest, Filter::Nearest, MipMode::Nearest),
    Sampler::new(Filter::Linear, Filter::Nearest, MipMode::Linear),
    Sampler::new(Filter::Nearest, Filter::Linear, MipMode::Nearest),
];

/// Directions for the cube proptest: anywhere; within a tenth of an edge or
/// a corner; a few ulps inside an edge (where `s` rounds to 1); at any scale.
fn cube_direction() -> impl proptest::strategy::Strategy<Value = [f32; 3]> {
    use proptest::prelude::*;
    (0usize..6, 0u32..4, 0u32..3, 0.0f32..1.0, 0.0f32..1.0, 1u32..=6, prop_oneof![Just(1.0f32), 0.01f32..100.0])
        .prop_map(|(face, side, kind, a, b, ulps, scale)| {
            let ((ma, ms), (sa, ss), (ta, ts)) = FACE_TABLE[face];
            let toward = |x: f32| if side % 2 == 0 { x } else { -x };
            let (edge, other) = match kind {
                0 => (a * 2.0 - 1.0, b * 2.0 - 1.0),
                1 => (toward(1.0 - a * 0.1), if b < 0.3 { toward(1.0 - b) } else { b * 2.0 - 1.0 }),
                _ => (toward(below_one(ulps)), b * 2.0 - 1.0),
            };
            let (sc, tc) = if side < 2 { (edge, other) } else { (other, edge) };
            let mut r = [0.0f32; 3];
            r[ma] = ms as f32 * scale;
            r[sa] = ss as f32 * sc * scale;
            r[ta] = ts as f32 * tc * scale;
            r
        })
}

/// A direction, an explicit LOD, and two direction derivatives.
type CubeQuery = ([f32; 3], f32, [f32; 3], [f32; 3]);

/// Random cubes (1 to 20 texels a side, both layouts) against the seamless
/// model: every filter combination at explicit LODs (with a bias) and
/// trilinear from derivatives whose lengths span the levels, on directions
/// near edges and corners.
fn random_cube_matches<L: Layout>(
    size: u32,
    seed: u64,
    choice: usize,
    bias: f32,
    queries: &[CubeQuery],
) -> Result<(), proptest::test_runner::TestCaseError> {
    let (storage, size) = random_cube::<L>(size, seed);
    let cube = CubeTexture::<R32F, L>::from_levels_with_layout(&storage, size, 1).unwrap();
    let model = CubeModel { cube: &cube };
    let s = CUBE_FILTERS[choice].with_lod_bias(bias);
    let dirs: Vec<[f32; 3]> = queries.iter().map(|q| q.0).collect();
    let lods: Vec<f32> = queries.iter().map(|q| q.1).collect();
    let mut batch = vec![[0.0; 4]; queries.len()];
    s.sample_batch(&cube, &dirs, Lods::PerSample(&lods), &mut batch).unwrap();
    for (k, &(d, lod, _, _)) in queries.iter().enumerate() {
        // lambda = lod + bias (one f32 addition), clamped to [0, inf).
        let lambda = f64::from(lod + bias).max(0.0);
        let taps = level_taps(&s, lambda, cube.level_count());
        // A nearest-mip tie or a mag/min switch within rounding: not compared.
        let frac = lambda - lambda.floor();
        if (s.mip_mode() == MipMode::Nearest && (frac - 0.5).abs() < 1e-4) || (lambda > 0.0 && lambda < 1e-4) {
            continue;
        }
        let (face, fs, ft) = expected_face(sanitised(d));
        // Within rounding of a texel boundary inside the face (at the face's
        // own edges nearest clamps, so both sides read the same texel).
        let on_edge = |c: f32, n: u32| {
            let x = f64::from(c) * f64::from(n);
            (x - x.round()).abs() < 1e-4 && x.round() > 0.0 && x.round() < f64::from(n)
        };
        let nearest_edge = taps.iter().any(|&(f, level, _)| {
            let n = cube.geometry().level(level).unwrap().width;
            f == Filter::Nearest && (on_edge(fs, n) || on_edge(ft, n))
        });
        if nearest_edge {
            continue;
        }
        let want = model.on_face(&s, face, f64::from(fs), f64::from(ft), lambda);
        for (got, name) in [
            (batch[k], "sample_cube_lod_batch"),
            (s.sample(&cube, d, Lod::At(lod)), "sample_cube_lod"),
            (reference::sample_cube_lod(&s, &cube, d, lod), "reference"),
        ] {
            proptest::prop_assert!(
                (f64::from(got[0]) - want).abs() <= 1e-5,
                "{}: {} vs model {} at {:?} lod {} ({:?}/{:?}/{:?} bias {})",
                name,
                got[0],
                want,
                d,
                lod,
                s.mag_filter(),
                s.min_filter(),
                s.mip_mode(),
                bias
            );
        }
    }
    let t = Sampler::TRILINEAR;
    let (ddx, ddy): (Vec<_>, Vec<_>) = queries.iter().map(|q| (q.2, q.3)).unzip();
    s.sample_batch(&cube, &dirs, Lods::Grad(&ddx, &ddy), &mut batch).unwrap();
    t.sample_batch(&cube, &dirs, Lods::Grad(&ddx, &ddy), &mut batch).unwrap();
    for (k, &(d, _, dx, dy)) in queries.iter().enumerate() {
        let want = model.sample_grad(&t, d, dx, dy);
        for (got, name) in
            [(batch[k], "sample_cube_grad_batch"), (t.sample(&cube, d, Lod::Grad(dx, dy)), "sample_cube_grad")]
        {
            proptest::prop_assert!(
                (f64::from(got[0]) - want).abs() <= 5e-4,
                "{}: {} vs model {} at {:?} {:?} {:?}",
                name,
                got[0],
                want,
                d,
                dx,
                dy
            );
        }
    }
    Ok(())
}

/// A direction derivative: each component in `[-1, 1]`, scaled by `2^e`,
/// `e` in `[-12, 0]`.
fn direction_derivative() -> impl proptest::strategy::Strategy<Value = [f32; 3]> {
    use proptest::prelude::*;
    ([-1.0f32..1.0, -1.0f32..1.0, -1.0f32..1.0], -12.0f32..0.0).prop_map(|(d, e)| d.map(|c| c * 2f32.powf(e)))
}

proptest::proptest! {
    #![proptest_config(common::strategies::config(64))]
    #[test]
    fn random_cubes_match_the_model(
        size in 1u32..=20, seed in proptest::prelude::any::<u64>(), tiled in proptest::prelude::any::<bool>(),
        choice in 0..CUBE_FILTERS.len(),
        bias in proptest::prop_oneof![proptest::strategy::Just(0.0f32), -1.0f32..1.5],
        queries in proptest::collection::vec(
            (cube_direction(), -1.0f32..6.0,
             // Derivatives from 2^-12 to 1: footprints across every level.
             direction_derivative(), direction_derivative()),
            1..24)
    ) {
        if tiled {
            random_cube_matches::<Tiled>(size, seed, choice, bias, &queries)?;
        } else {
            random_cube_matches::<Linear>(size, seed, choice, bias, &queries)?;
        }
    }
}

/// Inside a face (footprints two texels or more from every edge), a cube
/// sample is the 2D sample of that face at the face coordinates, bit for
/// bit, for every cube entry point: the seamless path only matters where a
/// footprint crosses an edge (spec section 15). This pins the routing too: a
/// footprint sent through the seamless reference when it need not be gives
/// other bits.
#[test]
fn cube_samples_inside_a_face_are_the_faces_2d_samples() {
    let size = 32;
    let base = random_layers(size, size, 6, 93, r32f);
    let mut storage = vec![R32F(0.0); CubeTexture::<R32F, Tiled>::required_len(size, 1)];
    let cube = CubeTexture::build(&base, size, 1, size as usize, &mut storage, BuildOptions::default()).unwrap();
    let mut rng = SplitMix(94);
    let mut compared = 0;
    for sampler in [Sampler::BILINEAR, Sampler::TRILINEAR, Sampler::anisotropic(4.0), Sampler::anisotropic(16.0)] {
        let s = sampler.with_wrap(Wrap::ClampToEdge, Wrap::ClampToEdge);
        for _ in 0..400 {
            // A direction whose face coordinates lie in [0.25, 0.75].
            let face = CubeFace::ALL[(rng.unit() * 6.0) as usize % 6];
            let (fs, ft) = (0.25 + rng.unit() * 0.5, 0.25 + rng.unit() * 0.5);
            let d = direction_of(face, fs, ft);
            let coords = cube_coords(d);
            let texture = cube.face(0, coords.face).unwrap();
            let lod = rng.unit() * 2.0;
            let bits = |p: [f32; 4]| p.map(f32::to_bits);
            let want = bits(s.sample(&texture, [coords.s, coords.t], Lod::At(lod)));
            assert_eq!(bits(s.sample(&cube, d, Lod::At(lod))), want, "sample_cube_lod {d:?} {s:?}");
            let mut out = [[0.0f32; 4]; 20];
            s.sample_batch(&cube, &[d; 20], Lods::PerSample(&[lod; 20]), &mut out).unwrap();
            assert!(out.iter().all(|&p| bits(p) == want), "sample_cube_lod_batch {d:?} {s:?}");
            // Derivatives of up to a texel at level 0 along random directions,
            // so that anisotropic footprints stay well inside.
            let small = |rng: &mut SplitMix| [0, 1, 2].map(|_| (rng.unit() - 0.5) * 2.0 / size as f32);
            let (ddx, ddy) = (small(&mut rng), small(&mut rng));
            let (face_ddx, face_ddy) = (cube_derivative(d, &coords, ddx), cube_derivative(d, &coords, ddy));
            let want = bits(s.sample(&texture, [coords.s, coords.t], Lod::Grad(face_ddx, face_ddy)));
            assert_eq!(bits(s.sample(&cube, d, Lod::Grad(ddx, ddy))), want, "sample_cube_grad {d:?} {s:?}");
            s.sample_batch(&cube, &[d; 20], Lods::Grad(&[ddx; 20], &[ddy; 20]), &mut out).unwrap();
            assert!(out.iter().all(|&p| bits(p) == want), "sample_cube_grad_batch {d:?} {s:?}");
            compared += 1;
        }
    }
    assert_eq!(compared, 1600);
}

/// The direction through face coordinates `(s, t)` of `face` (Vulkan's
/// table: `s = (sc / |ma| + 1) / 2`, the major component 1).
fn direction_of(face: CubeFace, s: f32, t: f32) -> [f32; 3] {
    direction_of_sc_tc(face.index(), 2.0 * s - 1.0, 2.0 * t - 1.0)
}

/// The direction whose major axis is face `face`'s (index into Vulkan's
/// order) with `sc / |ma| = sc`, `tc / |ma| = tc` (each in [-1, 1]).
fn direction_of_sc_tc(face: usize, sc: f32, tc: f32) -> [f32; 3] {
    let ((ma, ms), (sa, ss), (ta, ts)) = FACE_TABLE[face];
    let mut r = [0.0f32; 3];
    r[ma] = ms as f32;
    r[sa] = ss as f32 * sc;
    r[ta] = ts as f32 * tc;
    r
}

/// A direction on `face` within `margin` (in `sc`, `tc` units) of one of
/// its edges, and of a corner one time in three.
fn near_an_edge(rng: &mut SplitMix, face: usize, margin: f32) -> [f32; 3] {
    let edge = |rng: &mut SplitMix| {
        if rng.below(2) == 0 { 1.0 - rng.unit() * margin } else { -1.0 + rng.unit() * margin }
    };
    let sc = edge(rng);
    let tc = if rng.below(3) == 0 { edge(rng) } else { rng.unit() * 2.0 - 1.0 };
    direction_of_sc_tc(face, sc, tc)
}

//! One test per row of the "Bad input" table in the crate docs and README:
//! every construction error, and what every degenerate sampling input gets.

use crate::common::*;
use mipfilter::__testing::{lod, wrap};
use mipfilter::*;

fn texture_4x4() -> Owned<R32F> {
    Owned::<R32F>::from_fn::<Tiled>(4, 4, |x, y| R32F((x + 4 * y) as f32))
}

// ---- Construction ----

#[test]
fn zero_dimension_is_an_error() {
    let mut storage = [R8(0); 8];
    let e = Texture::<R8>::build(&[], 0, 3, 0, &mut storage, BuildOptions::default()).err();
    assert_eq!(e, Some(Error::ZeroDimension { width: 0, height: 3 }));
    assert_eq!(Texture::<R8>::from_levels(&storage, 3, 0).err(), Some(Error::ZeroDimension { width: 3, height: 0 }));
}

#[test]
fn oversized_dimension_is_an_error() {
    let storage = [R8(0); 8];
    let e = Texture::<R8>::from_levels(&storage, MAX_DIMENSION + 1, 1).err();
    assert_eq!(e, Some(Error::TooLarge { width: MAX_DIMENSION + 1, height: 1, max: MAX_DIMENSION }));
    assert_eq!(Tiled::required_len(u32::MAX, u32::MAX), 0);
}

#[test]
fn size_overflow_only_where_usize_is_narrow() {
    // 65536 x 65536 needs about 5.7e9 texels: fine on 64-bit targets, a typed
    // `SizeOverflow` on 32-bit ones (thumbv7em), never a panic.
    let len = Linear::try_required_len(MAX_DIMENSION, MAX_DIMENSION);
    if usize::BITS >= 64 {
        assert_eq!(len, Ok((0..17).map(|k| (65536usize >> k).pow(2)).sum()));
    } else {
        assert_eq!(len, Err(Error::SizeOverflow { width: MAX_DIMENSION, height: MAX_DIMENSION }));
    }
}

#[test]
fn short_storage_is_an_error() {
    let mut storage = [R8(0); 20];
    let e =
        Texture::<R8, Linear>::build_with_layout(&[R8(0); 16], 4, 4, 4, &mut storage, BuildOptions::default()).err();
    assert_eq!(e, Some(Error::StorageTooShort { needed: 21, got: 20 }));
}

#[test]
fn small_stride_is_an_error() {
    let mut storage = [R8(0); 21];
    let e =
        Texture::<R8, Linear>::build_with_layout(&[R8(0); 16], 4, 4, 2, &mut storage, BuildOptions::default()).err();
    assert_eq!(e, Some(Error::StrideTooSmall { stride: 2, width: 4 }));
}

#[test]
fn short_base_is_an_error() {
    let mut storage = [R8(0); 21];
    let e =
        Texture::<R8, Linear>::build_with_layout(&[R8(0); 15], 4, 4, 4, &mut storage, BuildOptions::default()).err();
    assert_eq!(e, Some(Error::BaseTooShort { needed: 16, got: 15 }));
}

#[test]
fn missing_level_and_short_output_are_errors() {
    let mut owned = texture_4x4();
    let t = owned.build::<Tiled>(BuildOptions::default());
    let mut out = [R32F(0.0); 4];
    assert_eq!(t.read_level(7, &mut out), Err(Error::LevelOutOfRange { level: 7, levels: 3 }));
    assert_eq!(t.read_level(0, &mut out), Err(Error::OutputTooShort { needed: 16, got: 4 }));
    assert_eq!(t.texel(0, 4, 0), None);
}

#[test]
fn batch_length_mismatch_and_short_output_are_errors() {
    let mut owned = texture_4x4();
    let t = owned.build::<Tiled>(BuildOptions::default());
    let mut out = [[0.0; 4]; 1];
    assert_eq!(
        Sampler::BILINEAR.sample_batch(&t, &[[0.0; 2]; 2], Lods::PerSample(&[0.0; 3]), &mut out),
        Err(Error::LengthMismatch { expected: 2, got: 3 })
    );
    assert_eq!(
        Sampler::BILINEAR.sample_batch(&t, &[[0.0; 2]; 2], Lods::Base, &mut out),
        Err(Error::OutputTooShort { needed: 2, got: 1 })
    );
}

// ---- Sampling ----

#[test]
fn nan_coordinate_reads_as_zero() {
    let mut owned = texture_4x4();
    let t = owned.build::<Tiled>(BuildOptions::default());
    for s in [Sampler::NEAREST, Sampler::BILINEAR, Sampler::TRILINEAR, Sampler::anisotropic(16.0)] {
        assert_eq!(s.sample(&t, [f32::NAN, 0.6], Lod::Base), s.sample(&t, [0.0, 0.6], Lod::Base));
        assert_eq!(s.sample(&t, [0.3, f32::NAN], Lod::At(0.5)), s.sample(&t, [0.3, 0.0], Lod::At(0.5)));
    }
}

#[test]
fn infinite_and_huge_coordinates_clamp_to_the_coordinate_limit() {
    let mut owned = texture_4x4();
    let t = owned.build::<Tiled>(BuildOptions::default());
    // x = u * 4 - 0.5 is clamped to 2^24 texels: the same result for +inf, 1e30
    // and any u beyond the limit; finite, and the edge texel under ClampToEdge.
    let s = Sampler::BILINEAR;
    let at_limit = s.sample(&t, [(wrap::COORD_LIMIT + 0.5) / 4.0, 0.1], Lod::Base);
    assert_eq!(s.sample(&t, [f32::INFINITY, 0.1], Lod::Base), at_limit);
    assert_eq!(s.sample(&t, [1.0e30, 0.1], Lod::Base), at_limit);
    let clamp = Sampler::BILINEAR.with_wrap(Wrap::ClampToEdge, Wrap::ClampToEdge);
    assert_eq!(clamp.sample(&t, [f32::NEG_INFINITY, f32::INFINITY], Lod::Base)[0], 12.0); // texel (0, 3)
    let border = Sampler::BILINEAR.with_wrap(Wrap::ClampToBorder, Wrap::Repeat).with_border([7.0; 4]);
    assert_eq!(border.sample(&t, [f32::INFINITY, 0.3], Lod::Base), [7.0; 4]);
}

#[test]
fn nan_and_infinite_lod_read_the_coarsest_allowed_level() {
    let mut owned = texture_4x4();
    let t = owned.build::<Tiled>(BuildOptions::default());
    let s = Sampler::TRILINEAR;
    let last = reference::bilinear(&s, &t, 2, 0.3, 0.3);
    assert_eq!(last, [7.5, 0.0, 0.0, 1.0]); // the 1x1 level: the mean
    for lod in [f32::NAN, f32::INFINITY, 1.0e30] {
        assert_eq!(s.sample(&t, [0.3, 0.3], Lod::At(lod)), last, "{lod}");
    }
    let clamped = s.with_lod_range(0.0, 1.0);
    assert_eq!(clamped.sample(&t, [0.3, 0.3], Lod::At(f32::NAN)), clamped.sample(&t, [0.3, 0.3], Lod::At(1.0)));
}

#[test]
fn negative_infinite_lod_reads_min_lod() {
    let mut owned = texture_4x4();
    let t = owned.build::<Tiled>(BuildOptions::default());
    let s = Sampler::TRILINEAR;
    assert_eq!(s.sample(&t, [0.3, 0.3], Lod::At(f32::NEG_INFINITY)), s.sample(&t, [0.3, 0.3], Lod::At(0.0)));
    let raised = s.with_lod_range(1.0, 2.0);
    assert_eq!(raised.sample(&t, [0.3, 0.3], Lod::At(f32::NEG_INFINITY)), raised.sample(&t, [0.3, 0.3], Lod::At(1.0)));
}

#[test]
fn nan_or_infinite_derivatives_read_the_coarsest_level() {
    let mut owned = texture_4x4();
    let t = owned.build::<Tiled>(BuildOptions::default());
    for s in
        [Sampler::TRILINEAR, Sampler::anisotropic(16.0), Sampler::anisotropic(16.0).with_anisotropy(Anisotropy::Ewa)]
    {
        let coarsest = s.sample(&t, [0.3, 0.3], Lod::At(f32::INFINITY));
        for bad in [f32::NAN, f32::INFINITY, f32::NEG_INFINITY] {
            assert_eq!(s.sample(&t, [0.3, 0.3], Lod::Grad([bad, 0.1], [0.0, 0.1])), coarsest);
            assert_eq!(s.sample(&t, [0.3, 0.3], Lod::Grad([0.1, 0.0], [0.0, bad])), coarsest);
        }
        assert_eq!(lod::anisotropic_plan(&s, [f32::NAN, 0.0], [0.0, 0.0], 4, 4, 3).taps, 1);
    }
}

#[test]
fn zero_and_tiny_derivatives_magnify() {
    let mut owned = texture_4x4();
    let t = owned.build::<Tiled>(BuildOptions::default());
    let s = Sampler::new(Filter::Nearest, Filter::Linear, MipMode::Linear).with_max_anisotropy(16.0);
    let magnified = s.sample(&t, [0.3, 0.3], Lod::At(-1.0)); // the mag filter (nearest) on level 0
    assert_eq!(magnified, [5.0, 0.0, 0.0, 1.0]); // texel (1, 1)
    assert_eq!(s.sample(&t, [0.3, 0.3], Lod::Grad([0.0; 2], [0.0; 2])), magnified);
    assert_eq!(s.sample(&t, [0.3, 0.3], Lod::Grad([1.0e-30, 0.0], [0.0, 1.0e-38])), magnified);
}

#[test]
fn huge_derivatives_take_one_tap_of_the_coarsest_level() {
    let mut owned = texture_4x4();
    let t = owned.build::<Tiled>(BuildOptions::default());
    let s = Sampler::anisotropic(16.0);
    let plan = lod::anisotropic_plan(&s, [1.0e30, 0.0], [0.0, 1.0e20], 4, 4, 3);
    assert_eq!(plan.taps, 1);
    assert_eq!(s.sample(&t, [0.3, 0.3], Lod::Grad([1.0e30, 0.0], [0.0, 1.0e20])), [7.5, 0.0, 0.0, 1.0]);
}

/// The samplers the quad rows check: trilinear, 16x anisotropic, EWA.
fn quad_samplers() -> [Sampler; 3] {
    [Sampler::TRILINEAR, Sampler::anisotropic(16.0), Sampler::anisotropic(16.0).with_anisotropy(Anisotropy::Ewa)]
}

/// `sample_quad` and a quad batch (the quad between two good ones) give,
/// per pixel, `sample_grad` with the quad's coarse derivatives: finite,
/// inside the texels' hull.
fn quad_is_defined(t: &Texture<'_, R32F, Tiled>, s: &Sampler, quad: [[f32; 2]; 4], what: &str) -> [[f32; 4]; 4] {
    let ddx = [quad[1][0] - quad[0][0], quad[1][1] - quad[0][1]];
    let ddy = [quad[2][0] - quad[0][0], quad[2][1] - quad[0][1]];
    let single = s.quad(t, quad);
    let good = [[0.1, 0.1], [0.12, 0.1], [0.1, 0.12], [0.12, 0.12]];
    let mut batch = [[[f32::NAN; 4]; 4]; 3];
    s.quad_batch(t, &[good, quad, good], &mut batch).unwrap();
    assert_eq!(batch[1], single, "{what}: batch");
    assert_eq!(batch[0], s.quad(t, good), "{what}: the quad before");
    let hull = hull(t, s);
    for k in 0..4 {
        let want = s.sample(t, [quad[k][0], quad[k][1]], Lod::Grad(ddx, ddy));
        assert_close(single[k], want, 1e-5, what);
        assert_in_hull(single[k], &hull, what);
    }
    single
}

#[test]
fn a_quad_with_a_nan_corner_reads_the_coarsest_level() {
    let mut owned = texture_4x4();
    let t = owned.build::<Tiled>(BuildOptions::default());
    for s in quad_samplers() {
        let coarsest = s.sample(&t, [0.0, 0.0], Lod::At(f32::INFINITY));
        // A NaN in the top-right (or bottom-left) corner makes ddx (ddy) NaN;
        // the NaN pixel itself reads at (0, 0).
        let quad = [[0.3, 0.3], [f32::NAN, 0.3], [0.3, 0.35], [0.35, 0.35]];
        let got = quad_is_defined(&t, &s, quad, "NaN top-right corner");
        assert!(got.iter().all(|p| *p == coarsest), "{got:?}");
        // A NaN bottom-right corner is not in the coarse derivatives: only
        // that pixel is odd (it reads at (0, 0)).
        let quad = [[0.3, 0.3], [0.31, 0.3], [0.3, 0.31], [f32::NAN, f32::NAN]];
        quad_is_defined(&t, &s, quad, "NaN bottom-right corner");
    }
}

#[test]
fn a_degenerate_quad_of_four_equal_points_magnifies() {
    let mut owned = texture_4x4();
    let t = owned.build::<Tiled>(BuildOptions::default());
    for s in quad_samplers() {
        let p = [0.3, 0.3];
        let got = quad_is_defined(&t, &s, [p; 4], "four equal points");
        // Zero derivatives: lambda = -inf, the mag filter on level 0, every pixel alike.
        let magnified = s.sample(&t, [0.3, 0.3], Lod::At(-1.0));
        assert!(got.iter().all(|q| *q == magnified), "{got:?} vs {magnified:?}");
    }
}

#[test]
fn an_enormous_quad_takes_one_tap_of_the_coarsest_level() {
    let mut owned = texture_4x4();
    let t = owned.build::<Tiled>(BuildOptions::default());
    for s in quad_samplers() {
        let quad = [[-3.0e30, -1.0e30], [3.0e30, -1.0e30], [-3.0e30, 2.0e30], [3.0e30, 2.0e30]];
        let got = quad_is_defined(&t, &s, quad, "enormous quad");
        // The coarsest level is the 1x1 mean (7.5), whatever the coordinates.
        assert!(got.iter().all(|q| q[0] == 7.5), "{got:?}");
    }
}

#[test]
fn subnormal_and_huge_derivative_quads_are_defined() {
    let mut owned = texture_4x4();
    let t = owned.build::<Tiled>(BuildOptions::default());
    for s in quad_samplers() {
        let tiny = f32::from_bits(5);
        quad_is_defined(&t, &s, [[0.3, 0.3], [0.3 + tiny, 0.3], [0.3, 0.3 + tiny], [0.3, 0.3]], "subnormal");
        let quad = [[0.3, 0.3], [1.0e19, 0.3], [0.3, 0.3], [0.3, 0.3]];
        quad_is_defined(&t, &s, quad, "square of a derivative overflows");
        let quad = [[0.3, 0.3], [0.3, 0.3], [0.3, 0.3], [f32::INFINITY, 0.3]];
        quad_is_defined(&t, &s, quad, "an infinite pixel outside the coarse derivatives");
    }
}

#[test]
fn footprints_beyond_max_anisotropy_take_max_anisotropy_taps() {
    let s = Sampler::anisotropic(4.0);
    let plan = lod::anisotropic_plan(&s, [64.0 / 256.0, 0.0], [0.0, 1.0 / 256.0], 256, 256, 9);
    assert_eq!((plan.taps, plan.lambda), (4, 4.0)); // log2(64 / 4)
}

#[test]
fn nan_sampler_settings_take_the_defaults() {
    let s = Sampler::TRILINEAR
        .with_lod_bias(f32::NAN)
        .with_max_anisotropy(f32::NAN)
        .with_lod_range(f32::NAN, f32::NAN)
        .with_border([f32::NAN; 4]);
    assert_eq!(
        (s.lod_bias(), s.max_anisotropy(), s.min_lod(), s.max_lod(), s.border()),
        (0.0, 1.0, 0.0, MAX_LOD, [0.0; 4])
    );
}

#[test]
fn out_of_range_sampler_settings_are_clamped() {
    let s = Sampler::TRILINEAR.with_lod_bias(1.0e9).with_max_anisotropy(100.0).with_lod_range(5.0, -5.0).with_border([
        f32::INFINITY,
        f32::NEG_INFINITY,
        2.0,
        -1.0,
    ]);
    assert_eq!(s.lod_bias(), MAX_LOD);
    assert_eq!(s.max_anisotropy(), 16.0);
    assert_eq!((s.min_lod(), s.max_lod()), (5.0, 5.0));
    assert_eq!(s.border(), [MAX_BORDER, -MAX_BORDER, 2.0, -1.0]);
    assert_eq!(Sampler::anisotropic(0.0).max_anisotropy(), 1.0);
}

#[test]
fn non_finite_float_texels_propagate() {
    // Texels are data: a NaN texel with weight gives NaN, one with none does not.
    let mut owned = Owned::<R32F>::from_fn::<Linear>(2, 1, |x, _| R32F(if x == 0 { f32::NAN } else { 1.0 }));
    let t = owned.build::<Linear>(BuildOptions::default());
    let s = Sampler::NEAREST.with_wrap(Wrap::ClampToEdge, Wrap::ClampToEdge);
    assert!(s.sample(&t, [0.25, 0.5], Lod::Base)[0].is_nan());
    assert_eq!(s.sample(&t, [0.75, 0.5], Lod::Base)[0], 1.0);
}

/// The scalar mip generation checks its storage like the constructors do:
/// too short is an error (nothing written), exactly long enough or longer is fine.
#[test]
fn reference_generation_into_short_storage_is_an_error() {
    let needed = Linear::required_len(4, 4);
    let mut short = vec![R8(7); needed - 1];
    assert_eq!(
        reference::generate_levels::<R8, Linear>(&mut short, 4, 4, BuildOptions::default()),
        Err(Error::StorageTooShort { needed, got: needed - 1 })
    );
    assert!(short.iter().all(|&t| t == R8(7)), "nothing is written on error");
    for len in [needed, needed + 3] {
        // Linear: level 0 is the first 16 texels; the rest starts at 0.
        let mut storage: Vec<R8> = (0..len).map(|k| R8(if k < 16 { 8 } else { 0 })).collect();
        assert_eq!(reference::generate_levels::<R8, Linear>(&mut storage, 4, 4, BuildOptions::default()), Ok(()));
        assert_eq!(storage[needed - 1], R8(8)); // the 1x1 level: the mean of 8s, generated
    }
}

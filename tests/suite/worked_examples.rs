//! The textbook worked examples (with docs/spec.md's corrections) and cases
//! computed by hand.

use crate::common::*;
use mipfilter::__testing::lod;
use mipfilter::*;

#[test]
fn a_256_texture_has_nine_levels_down_to_one_texel() {
    let geometry = Geometry::new::<Tiled>(256, 256).unwrap();
    assert_eq!(geometry.level_count(), 9);
    let sizes: Vec<u32> = geometry.levels().iter().map(|l| l.width).collect();
    assert_eq!(sizes, [256, 128, 64, 32, 16, 8, 4, 2, 1]);
    assert!(geometry.levels().iter().all(|l| l.width == l.height));
}

#[test]
fn level_sizes_of_non_square_and_odd_bases() {
    let g = Geometry::new::<Linear>(5, 3).unwrap();
    let sizes: Vec<(u32, u32)> = g.levels().iter().map(|l| (l.width, l.height)).collect();
    assert_eq!(sizes, [(5, 3), (2, 1), (1, 1)]);
    let g = Geometry::new::<Linear>(1, 37).unwrap();
    assert_eq!(g.level_count(), 6); // 37, 18, 9, 4, 2, 1
    assert_eq!(g.level(5).map(|l| (l.width, l.height)), Some((1, 1)));
    let g = Geometry::new::<Tiled>(16384, 16384).unwrap();
    assert_eq!(g.level_count(), 15);
    assert_eq!(g.len(), Tiled::required_len(16384, 16384));
    // Linear needs exactly the sum of the level areas.
    let expected: usize = (0..15).map(|k| (16384usize >> k).pow(2)).sum();
    assert_eq!(Linear::required_len(16384, 16384), expected);
}

/// Tiled storage is at most Linear's plus level 0's padding to whole 16x16
/// tiles (spec section 4a), and exactly Linear's for square powers of two
/// and whenever level 0 is whole tiles and the rest packs; both computed
/// here from the level sizes, not by the crate.
#[test]
fn tiled_storage_is_at_most_linear_plus_level0_padding() {
    let linear = |w: u32, h: u32| -> usize {
        let levels = 32 - w.max(h).leading_zeros();
        (0..levels).map(|k| ((w >> k).max(1) * (h >> k).max(1)) as usize).sum()
    };
    let padded0 = |w: u32, h: u32| (w.div_ceil(16) * 16 * h.div_ceil(16) * 16 - w * h) as usize;
    let mut sizes: Vec<(u32, u32)> = (1..=70).flat_map(|w| [1, 2, 3, 7, 16, 17, 33, 64, 100].map(|h| (w, h))).collect();
    sizes.extend([(100, 100), (1000, 1000), (1, 256), (64, 4), (4, 64), (1920, 1080), (4095, 3), (65_536, 1)]);
    for (w, h) in sizes {
        let tiled = Tiled::required_len(w, h);
        assert_eq!(Linear::required_len(w, h), linear(w, h), "{w}x{h}");
        assert!(tiled <= linear(w, h) + padded0(w, h), "{w}x{h}: {tiled} > {} + {}", linear(w, h), padded0(w, h));
        assert!(tiled >= linear(w, h), "{w}x{h}");
    }
    for log2 in 0..=12 {
        let n = 1u32 << log2;
        assert_eq!(Tiled::required_len(n, n), linear(n, n), "{n}x{n}");
    }
    // Figures of the storage table in the layout docs.
    assert_eq!((Tiled::required_len(100, 100), Tiled::required_len(64, 4)), (15_859, 1_119));
}

/// The textbook bilinear example at texel-space (2.65, 2.23), with the weights
/// corrected as spec section 3 says: each belongs to the texel diagonally
/// opposite the one the textbook formula gives it to.
#[test]
fn seed_bilinear_example_with_corrected_weights() {
    // Distinct powers of ten per texel make every weight readable from the sum.
    let value = |x: u32, y: u32| match (x, y) {
        (2, 2) => 1.0,    // Q
        (3, 2) => 10.0,   // R
        (2, 3) => 100.0,  // S
        (3, 3) => 1000.0, // T
        _ => 0.0,
    };
    let mut owned = Owned::<R32F>::from_fn::<Linear>(4, 4, |x, y| R32F(value(x, y)));
    let texture = owned.build::<Linear>(BuildOptions::default());
    let got = Sampler::BILINEAR.with_wrap(Wrap::ClampToEdge, Wrap::ClampToEdge).sample(
        &texture,
        texture.to_uv([2.65, 2.23]),
        Lod::Base,
    )[0];
    let expected = 0.35 * 0.77 * 1.0 + 0.65 * 0.77 * 10.0 + 0.35 * 0.23 * 100.0 + 0.65 * 0.23 * 1000.0;
    assert!((got - expected).abs() < 1e-3, "got {got}, expected {expected}");
    // The textbook's (uncorrected) assignment would give this instead:
    let wrong = 0.65 * 0.23 * 1.0 + 0.35 * 0.23 * 10.0 + 0.65 * 0.77 * 100.0 + 0.35 * 0.77 * 1000.0;
    assert!((got - wrong).abs() > 100.0);
    // The reference's texel-space function gives the same.
    let r = reference::bilinear_texel_space(&Sampler::BILINEAR, &texture, 0, 2.65, 2.23)[0];
    assert!((r - expected).abs() < 1e-3);
}

/// Each wrap mode at both edges of a 4x4 texture whose texel (i, j) holds
/// `i + 10 j`: bilinear straddling each edge and nearest beyond it.
#[test]
fn wrap_modes_at_both_edges_of_a_4x4() {
    let mut owned = Owned::<R32F>::from_fn::<Tiled>(4, 4, |x, y| R32F(x as f32 + 10.0 * y as f32));
    let texture = owned.build::<Tiled>(BuildOptions::default());
    let border = 100.0;
    // (mode, bilinear at u = 0, bilinear at u = 1, nearest at u = -0.3, nearest at u = 1.3)
    // Row j = 1 (v = 0.375), so every value has +10.
    // u = 0 is x = -0.5: taps -1 and 0 weighted 1/2; u = 1 is x = 3.5: taps 3 and 4.
    // u = -0.3: floor(-1.2) = -2; u = 1.3: floor(5.2) = 5.
    let cases = [
        (Wrap::Repeat, (3.0 + 0.0) / 2.0, (3.0 + 0.0) / 2.0, 2.0, 1.0),
        (Wrap::MirroredRepeat, 0.0, 3.0, 1.0, 2.0),
        (Wrap::ClampToEdge, 0.0, 3.0, 0.0, 3.0),
        (Wrap::ClampToBorder, (border - 10.0 + 0.0) / 2.0, (3.0 + border - 10.0) / 2.0, border - 10.0, border - 10.0),
        (Wrap::MirrorClampToEdge, 0.0, 3.0, 1.0, 3.0),
    ];
    for (mode, at0, at1, below, above) in cases {
        let bilinear = Sampler::BILINEAR.with_wrap(mode, Wrap::ClampToEdge).with_border([border; 4]);
        let nearest = Sampler::NEAREST.with_wrap(mode, Wrap::ClampToEdge).with_border([border; 4]);
        let v = 0.375;
        let check = |got: f32, want: f32, what: &str| {
            assert!((got - (want + 10.0)).abs() < 1e-5, "{mode:?} {what}: got {got}, want {}", want + 10.0)
        };
        check(bilinear.sample(&texture, [0.0, v], Lod::Base)[0], at0, "bilinear u=0");
        check(bilinear.sample(&texture, [1.0, v], Lod::Base)[0], at1, "bilinear u=1");
        check(nearest.sample(&texture, [-0.3, v], Lod::Base)[0], below, "nearest u=-0.3");
        check(nearest.sample(&texture, [1.3, v], Lod::Base)[0], above, "nearest u=1.3");
        // The v axis behaves the same: column i = 1, rows -1/0 and 3/4.
        let vertical = Sampler::BILINEAR.with_wrap(Wrap::ClampToEdge, mode).with_border([border; 4]);
        let at_top = vertical.sample(&texture, [0.375, 0.0], Lod::Base)[0];
        let want_top = match mode {
            Wrap::Repeat => (31.0 + 1.0) / 2.0,
            Wrap::ClampToBorder => (border + 1.0) / 2.0,
            _ => 1.0,
        };
        assert!((at_top - want_top).abs() < 1e-5, "{mode:?} v=0: {at_top} vs {want_top}");
    }
}

/// A 5x3 texture's chain: 2x1, then 1x1, with the area weights written out.
#[test]
fn five_by_three_chain_with_area_weights() {
    // t(i, j) = i + 5 j, so the mean is 7.
    let mut owned = Owned::<R32F>::from_fn::<Linear>(5, 3, |x, y| R32F(x as f32 + 5.0 * y as f32));
    let texture = owned.build::<Linear>(BuildOptions::default());
    // Width 5 -> 2: texel 0 covers [0, 2.5): weights 1, 1, 0.5 (2/5, 2/5, 1/5);
    // texel 1 covers [2.5, 5): 0.5, 1, 1 over columns 2, 3, 4.
    // Height 3 -> 1: the one row covers all three, 1/3 each: row mean adds 5.
    let level1_0 = (2.0 * 0.0 + 2.0 * 1.0 + 1.0 * 2.0) / 5.0 + 5.0; // 5.8
    let level1_1 = (1.0 * 2.0 + 2.0 * 3.0 + 2.0 * 4.0) / 5.0 + 5.0; // 8.2
    let got0 = texture.texel(1, 0, 0).unwrap().0;
    let got1 = texture.texel(1, 1, 0).unwrap().0;
    assert!((got0 - level1_0).abs() < 1e-5 && (got1 - level1_1).abs() < 1e-5, "{got0} {got1}");
    let last = texture.texel(2, 0, 0).unwrap().0;
    assert!((last - 7.0).abs() < 1e-5, "last level {last}");

    // The same in 8 bits: weights as integers, one rounding.
    let mut owned = Owned::<R8>::from_fn::<Tiled>(5, 3, |x, y| R8((x * 10 + y * 50) as u8));
    let texture = owned.build::<Tiled>(BuildOptions::default());
    // Texel 0: (2*0 + 2*10 + 1*20)/5 + 50 = 58; texel 1: (20 + 60 + 80)/5 + 50 = 82.
    assert_eq!(texture.texel(1, 0, 0), Some(R8(58)));
    assert_eq!(texture.texel(1, 1, 0), Some(R8(82)));
    assert_eq!(texture.texel(2, 0, 0), Some(R8(70)));
}

#[test]
fn eight_bit_rounding_is_to_nearest_ties_to_even() {
    // 2x2 sums 1, 2, 3, 6 -> means 0.25, 0.5, 0.75, 1.5 -> 0, 0 (tie, even), 1, 2 (tie, even).
    for (texels, expected) in
        [([1u8, 0, 0, 0], 0u8), ([1, 1, 0, 0], 0), ([1, 1, 1, 0], 1), ([2, 2, 1, 1], 2), ([3, 2, 0, 0], 1)]
    {
        let base: Vec<R8> = texels.iter().map(|&b| R8(b)).collect();
        let mut owned = Owned::from_base::<Linear>(base, 2, 2);
        let texture = owned.build::<Linear>(BuildOptions::default());
        assert_eq!(texture.texel(1, 0, 0), Some(R8(expected)), "{texels:?}");
    }
}

/// A black/white checker's first sRGB mip is linear 0.5, which encodes to
/// about 188 of 255, not 128 (the average of the encoded bytes).
#[test]
fn srgb_checker_averages_in_linear_light() {
    let mut owned = Owned::<Rgba8Srgb>::from_fn::<Tiled>(8, 8, |x, y| {
        if (x + y) % 2 == 0 { Rgba8Srgb([255, 255, 255, 255]) } else { Rgba8Srgb([0, 0, 0, 255]) }
    });
    let texture = owned.build::<Tiled>(BuildOptions::default());
    for level in 1..texture.level_count() {
        assert_eq!(texture.texel(level, 0, 0), Some(Rgba8Srgb([188, 188, 188, 255])), "level {level}");
    }
    // Independently: 1.055 * 0.5^(1/2.4) - 0.055 = 0.7354, * 255 = 187.5 -> 188.
    let encoded = (1.055 * 0.5f64.powf(1.0 / 2.4) - 0.055) * 255.0;
    assert_eq!(encoded.round() as u8, 188);
    // The unorm format averages the bytes instead.
    let mut unorm =
        Owned::<Rgba8>::from_fn::<Tiled>(
            2,
            2,
            |x, y| if (x + y) % 2 == 0 { Rgba8([255; 4]) } else { Rgba8([0, 0, 0, 255]) },
        );
    let texture = unorm.build::<Tiled>(BuildOptions::default());
    assert_eq!(texture.texel(1, 0, 0), Some(Rgba8([128, 128, 128, 255]))); // 127.5 -> 128 (even)
}

#[test]
fn straight_alpha_averages_colour_weighted_by_alpha() {
    // Opaque red beside transparent green: straight alpha keeps the colour red.
    let base = vec![Rgba8([255, 0, 0, 255]), Rgba8([0, 255, 0, 0])];
    let mut owned = Owned::from_base::<Linear>(base.clone(), 2, 1);
    let straight = owned.build::<Linear>(BuildOptions::default().with_alpha(AlphaMode::Straight));
    assert_eq!(straight.texel(1, 0, 0), Some(Rgba8([255, 0, 0, 128])));
    let mut owned = Owned::from_base::<Linear>(base, 2, 1);
    let premultiplied = owned.build::<Linear>(BuildOptions::default());
    assert_eq!(premultiplied.texel(1, 0, 0), Some(Rgba8([128, 128, 0, 128])));
}

/// A footprint with ratio 4 takes four taps at log2(P_max / 4); one beyond
/// max_anisotropy takes max_anisotropy taps at log2(P_max / max_aniso).
#[test]
fn anisotropic_tap_count_and_positions() {
    let (w, h) = (256u32, 256u32);
    // du/dx = 16 texels, dv/dy = 4 texels: ratio 4.
    let ddx = [16.0 / w as f32, 0.0];
    let ddy = [0.0, 4.0 / h as f32];
    let plan = lod::anisotropic_plan(&Sampler::anisotropic(16.0), ddx, ddy, w, h, 9);
    assert_eq!(plan.taps, 4);
    assert_eq!(plan.lambda, 2.0); // log2(16 / 4)
    assert_eq!(plan.major, ddx);
    let positions: Vec<f32> = (0..4).map(|k| 0.5 + lod::tap_fraction(k, 4) * ddx[0]).collect();
    let texel_positions: Vec<f32> = positions.iter().map(|u| (u - 0.5) * w as f32).collect();
    assert_eq!(texel_positions, [-6.0, -2.0, 2.0, 6.0]); // evenly along 16 texels

    // Ratio 64 with max 8: 8 taps at log2(64 / 8) = 3.
    let ddx = [0.0, 64.0 / h as f32];
    let ddy = [1.0 / w as f32, 0.0];
    let plan = lod::anisotropic_plan(&Sampler::anisotropic(8.0), ddy, ddx, w, h, 9);
    assert_eq!((plan.taps, plan.lambda, plan.major), (8, 3.0, ddx));

    // The filter really averages those taps: on a texture varying only along
    // u the result is the mean of the 4 trilinear taps.
    let mut owned = Owned::<R32F>::from_fn::<Tiled>(64, 64, |x, _| R32F(x as f32));
    let texture = owned.build::<Tiled>(BuildOptions::default());
    let s = Sampler::anisotropic(16.0).with_wrap(Wrap::ClampToEdge, Wrap::ClampToEdge);
    let ddx = [8.0 / 64.0, 0.0];
    let ddy = [0.0, 2.0 / 64.0];
    let got = s.sample(&texture, [0.5, 0.5], Lod::Grad(ddx, ddy))[0];
    let taps: f32 =
        (0..4).map(|k| s.sample(&texture, [0.5 + lod::tap_fraction(k, 4) * ddx[0], 0.5], Lod::At(1.0))[0]).sum();
    assert!((got - taps / 4.0).abs() < 1e-5, "{got} vs {}", taps / 4.0);
}

#[test]
fn construction_errors_carry_their_numbers() {
    let base = [R8(0); 16];
    let mut storage = [R8(0); 64];
    let build = |w, h, stride, base: &[R8], storage: &mut [R8]| {
        Texture::<R8, Linear>::build_with_layout(base, w, h, stride, storage, BuildOptions::default()).map(|_| ())
    };
    assert_eq!(build(0, 4, 4, &base, &mut storage), Err(Error::ZeroDimension { width: 0, height: 4 }));
    assert_eq!(build(4, 0, 4, &base, &mut storage), Err(Error::ZeroDimension { width: 4, height: 0 }));
    assert_eq!(
        build(MAX_DIMENSION + 1, 1, 1, &base, &mut storage),
        Err(Error::TooLarge { width: MAX_DIMENSION + 1, height: 1, max: MAX_DIMENSION })
    );
    assert_eq!(build(4, 4, 3, &base, &mut storage), Err(Error::StrideTooSmall { stride: 3, width: 4 }));
    assert_eq!(build(4, 4, 5, &base, &mut storage), Err(Error::BaseTooShort { needed: 19, got: 16 }));
    assert_eq!(build(8, 8, 8, &base, &mut storage), Err(Error::StorageTooShort { needed: 85, got: 64 }));
    assert_eq!(
        Texture::<R8, Linear>::from_levels_with_layout(&storage[..20], 4, 4).map(|_| ()),
        Err(Error::StorageTooShort { needed: 21, got: 20 })
    );
    let texture = Texture::<R8, Linear>::from_levels_with_layout(&storage, 4, 4).unwrap();
    let mut out = [R8(0); 4];
    assert_eq!(texture.read_level(3, &mut out), Err(Error::LevelOutOfRange { level: 3, levels: 3 }));
    assert_eq!(texture.read_level(0, &mut out), Err(Error::OutputTooShort { needed: 16, got: 4 }));
    assert_eq!(Tiled::required_len(0, 1), 0);
    assert_eq!(Tiled::try_required_len(1, 0), Err(Error::ZeroDimension { width: 1, height: 0 }));
}

#[test]
fn read_level_and_wrap_existing_levels_round_trip() {
    let mut owned = Owned::<Rgba8>::random::<Tiled>(13, 7, 5);
    let texture = owned.build::<Tiled>(BuildOptions::default());
    let mut level0 = vec![Rgba8::default(); 13 * 7];
    texture.read_level(0, &mut level0).unwrap();
    assert_eq!(level0, owned_base(13, 7, 5));
    // Re-wrap the built buffer: same texels, nothing regenerated.
    let copy: Vec<Rgba8> = texture.texels().to_vec();
    let wrapped = Texture::<Rgba8, Tiled>::from_levels(&copy, 13, 7).unwrap();
    for level in 0..texture.level_count() {
        let l = texture.geometry().level(level).unwrap();
        for y in 0..l.height {
            for x in 0..l.width {
                assert_eq!(wrapped.texel(level, x, y), texture.texel(level, x, y));
            }
        }
    }
}

fn owned_base(w: u32, h: u32, seed: u64) -> Vec<Rgba8> {
    Owned::<Rgba8>::random::<Linear>(w, h, seed).base
}

#[test]
fn generate_in_place_matches_build() {
    let mut owned = Owned::<Rgba8Srgb>::random::<Tiled>(19, 10, 9);
    let built: Vec<Rgba8Srgb> = owned.build::<Tiled>(BuildOptions::default()).texels().to_vec();
    let geometry = Geometry::new::<Tiled>(19, 10).unwrap();
    let mut storage = vec![Rgba8Srgb::default(); geometry.len()];
    let level0 = *geometry.level(0).unwrap();
    for y in 0..10 {
        for x in 0..19 {
            storage[Tiled::texel_index(&level0, x, y)] = owned.base[(y * 19 + x) as usize];
        }
    }
    let texture = Texture::<Rgba8Srgb>::generate_in_place(&mut storage, 19, 10, BuildOptions::default()).unwrap();
    assert_eq!(texture.texels(), &built[..]);
}

/// `lerp` keeps its result inside `[min(a, b), max(a, b)]` where the
/// arithmetic rounds outside it: `1 + (1e-8 - 1)` rounds to 0, below both.
#[test]
fn lerp_is_clamped_where_rounding_leaves_the_hull() {
    let (a, b) = (1.0f32, 1.0e-8f32);
    assert_eq!(a + 1.0 * (b - a), 0.0, "the unclamped formula rounds below b");
    assert_eq!(reference::lerp(a, b, 1.0), b);
    assert_eq!(reference::lerp(b, a, 0.0), b);
    assert_eq!(reference::lerp(-b, -a, 1.0), -a);
    assert_eq!(reference::lerp(-a, -b, 1.0), -b, "and above the upper end");
}

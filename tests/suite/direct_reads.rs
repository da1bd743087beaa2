//! Texel fetch, gather and constant offsets (spec: "Texel fetch", "Gather",
//! "Constant offsets"): fetch is the stored texel (zero outside); gather is
//! the four texels bilinear weighs, in Vulkan's order, found here by an
//! independent computation; an offset is the coordinate moved by whole
//! texels; the batches equal the single calls bit for bit, on both layouts.

use crate::common::oracle::wrap_index;
use crate::common::strategies::*;
use crate::common::*;
use mipfilter::*;
use proptest::prelude::*;
use proptest::test_runner::TestCaseError;

/// Fetch of every texel of every level and of coordinates around and far
/// outside, with and without offsets, single and batched.
fn fetch_is_the_stored_texel<T: TestTexel, L: Layout>(w: u32, h: u32, seed: u64, offset: [i32; 2]) {
    let mut owned = Owned::<T>::random::<L>(w, h, seed);
    let t = owned.build::<L>(BuildOptions::default());
    let s = Sampler::TRILINEAR.with_offset(offset);
    let [dx, dy] = offset.map(|d| d.clamp(-8, 7));
    for level in 0..t.level_count() as u32 + 2 {
        let (lw, lh) = t.geometry().level(level as usize).map_or((1, 1), |l| (l.width as i32, l.height as i32));
        let mut xy = vec![];
        for y in -3..lh + 3 {
            for x in -3..lw + 3 {
                xy.push([x, y]);
            }
        }
        xy.extend([[i32::MIN, 0], [i32::MAX, 0], [0, i32::MAX], [i32::MAX - 3, i32::MIN + 2]]);
        let mut batch = vec![[f32::NAN; 4]; xy.len()];
        s.fetch_batch(&t, &xy, level, &mut batch).unwrap();
        for (&[x, y], got) in xy.iter().zip(&batch) {
            let (x, y) = (i64::from(x) + i64::from(dx), i64::from(y) + i64::from(dy));
            let stored = match (u32::try_from(x), u32::try_from(y)) {
                (Ok(x), Ok(y)) => t.texel(level as usize, x, y),
                _ => None,
            };
            let want = stored.map_or([0.0; 4], |texel| texel.to_linear());
            let bits = |v: [f32; 4]| v.map(f32::to_bits);
            assert_eq!(bits(*got), bits(want), "{} fetch_batch ({x}, {y}) level {level}", T::NAME);
            let single = s.fetch(&t, [(x - i64::from(dx)) as i32, (y - i64::from(dy)) as i32], level);
            assert_eq!(bits(single), bits(want), "{} fetch ({x}, {y}) level {level}", T::NAME);
        }
    }
    assert_eq!(s.fetch(&t, [0, 0], u32::MAX), [0.0; 4]);
}

#[test]
fn fetch_returns_the_stored_texel_and_zero_outside() {
    for (w, h) in [(1, 1), (5, 3), (16, 16), (33, 7), (1, 40)] {
        for offset in [[0, 0], [1, -2], [-8, 7], [20, -20]] {
            fetch_is_the_stored_texel::<Rgba8, Tiled>(w, h, 1, offset);
            fetch_is_the_stored_texel::<Rgba8Srgb, Linear>(w, h, 2, offset);
            fetch_is_the_stored_texel::<R32F, Tiled>(w, h, 3, offset);
            fetch_is_the_stored_texel::<Rgba16F, Linear>(w, h, 4, offset);
            fetch_is_the_stored_texel::<Rgb565, Tiled>(w, h, 5, offset);
            fetch_is_the_stored_texel::<Bgra8, Linear>(w, h, 6, offset);
            fetch_is_the_stored_texel::<Rg8, Tiled>(w, h, 7, offset);
            fetch_is_the_stored_texel::<R16, Linear>(w, h, 8, offset);
            fetch_is_the_stored_texel::<Rgb10a2, Tiled>(w, h, 9, offset);
            fetch_is_the_stored_texel::<Rgba4444, Linear>(w, h, 10, offset);
            fetch_is_the_stored_texel::<R8, Tiled>(w, h, 11, offset);
            fetch_is_the_stored_texel::<Rgba32F, Linear>(w, h, 12, offset);
        }
    }
}

/// The footprint's four texels by an independent computation (f64 texel
/// space, the oracle's wraps), or `None` where a tap index is within 1e-4
/// of an integer (f32 rounding may decide it).
fn gathered_by_hand<T: Texel, L: Layout>(
    t: &Texture<'_, T, L>,
    s: &Sampler,
    u: f32,
    v: f32,
    c: usize,
) -> Option<[f32; 4]> {
    let (w, h) = (i64::from(t.width()), i64::from(t.height()));
    let position = |p: f32, n: i64| {
        let p = if p.is_nan() { 0.0 } else { f64::from(p) };
        (p * n as f64 - 0.5).clamp(-16_777_216.0, 16_777_216.0)
    };
    let (x, y) = (position(u, w), position(v, h));
    // Positions within rounding of a texel boundary are left out: the
    // sampler's `u w - 0.5` is `f32`, which is 2^-23 relative (or 2^-24
    // per rounding) off the exact value here (at u = -852.0379, w = 66 it
    // moved the footprint by one texel, found by CI's +avx2,+fma run).
    let near_boundary = |p: f64| (p - p.round()).abs() < 1e-4f64.max(p.abs() * f64::powi(2.0, -21));
    if near_boundary(x) || near_boundary(y) {
        return None;
    }
    let [dx, dy] = s.offset().map(i64::from);
    let (i0, j0) = (x.floor() as i64 + dx, y.floor() as i64 + dy);
    let (wrap_u, wrap_v) = s.wrap();
    let texel = |i: i64, j: i64| match (wrap_index(wrap_u, i, w), wrap_index(wrap_v, j, h)) {
        (Some(i), Some(j)) => t.texel(0, i as u32, j as u32).unwrap().to_linear()[c.min(3)],
        _ => s.border()[c.min(3)],
    };
    Some([texel(i0, j0 + 1), texel(i0 + 1, j0 + 1), texel(i0 + 1, j0), texel(i0, j0)])
}

fn gather_is_the_footprint<T: TestTexel, L: Layout>(
    w: u32,
    h: u32,
    seed: u64,
    s: Sampler,
    queries: &[Query],
    component: usize,
) -> Result<Vec<u32>, TestCaseError> {
    let mut owned = Owned::<T>::random::<L>(w, h, seed);
    let t = owned.build::<L>(BuildOptions::default());
    let uv: Vec<[f32; 2]> = queries.iter().map(|q| [q.u, q.v]).collect();
    let mut batch = vec![[f32::NAN; 4]; uv.len()];
    s.gather_batch(&t, &uv, component, &mut batch).unwrap();
    let mut bits = vec![];
    for (q, got) in queries.iter().zip(&batch) {
        let single = s.gather(&t, [q.u, q.v], component);
        prop_assert_eq!(got.map(f32::to_bits), single.map(f32::to_bits), "gather_batch vs gather at {:?}", q);
        if let Some(want) = gathered_by_hand(&t, &s, q.u, q.v, component) {
            prop_assert_eq!(single, want, "{} gather at {:?}", T::NAME, q);
        }
        // The texels bilinear weighs: its value is their weighted sum.
        let bilinear =
            Sampler::BILINEAR.with_wrap(s.wrap().0, s.wrap().1).with_border(s.border()).with_offset(s.offset());
        let value = reference::sample(&bilinear, &t, q.u, q.v)[component.min(3)];
        let x = texel_position(q.u, w);
        let y = texel_position(q.v, h);
        if let (Some((_, a)), Some((_, b))) = (x, y) {
            let [t01, t11, t10, t00] = single.map(f64::from);
            let sum = (1.0 - a) * (1.0 - b) * t00 + a * (1.0 - b) * t10 + (1.0 - a) * b * t01 + a * b * t11;
            let scale = 1.0 + single.iter().fold(0.0f64, |m, x| m.max(f64::from(*x).abs()));
            prop_assert!((sum - f64::from(value)).abs() <= 1e-5 * scale, "{sum} vs bilinear {value} at {q:?}");
        }
        bits.extend(single.map(f32::to_bits));
    }
    Ok(bits)
}

/// The fraction of a coordinate in texel space, as the spec computes it
/// (`x = u W - 0.5` in f32, `x - floor(x)`), away from the coordinate clamp.
fn texel_position(u: f32, n: u32) -> Option<(f64, f64)> {
    let x = u * n as f32 - 0.5;
    (u.is_finite() && x.abs() < 1e6).then(|| (f64::from(x.floor()), f64::from(x - x.floor())))
}

proptest! {
    #![proptest_config(config(256))]
    #[test]
    fn gather_returns_the_four_texels_bilinear_weighs(
        w in dimension(), h in dimension(), format in 0u8..4, seed in any::<u64>(), component in 0usize..6,
        s in sampler(), queries in prop::collection::vec(query(), 1..10)
    ) {
        let (tiled, linear) = match format {
            0 => (gather_is_the_footprint::<Rgba8, Tiled>(w, h, seed, s, &queries, component)?,
                  gather_is_the_footprint::<Rgba8, Linear>(w, h, seed, s, &queries, component)?),
            1 => (gather_is_the_footprint::<R32F, Tiled>(w, h, seed, s, &queries, component)?,
                  gather_is_the_footprint::<R32F, Linear>(w, h, seed, s, &queries, component)?),
            2 => (gather_is_the_footprint::<Rgba16F, Tiled>(w, h, seed, s, &queries, component)?,
                  gather_is_the_footprint::<Rgba16F, Linear>(w, h, seed, s, &queries, component)?),
            _ => (gather_is_the_footprint::<Bgra8Srgb, Tiled>(w, h, seed, s, &queries, component)?,
                  gather_is_the_footprint::<Bgra8Srgb, Linear>(w, h, seed, s, &queries, component)?),
        };
        prop_assert_eq!(tiled, linear, "Tiled and Linear differ");
    }

    /// An offset `(dx, dy)` on level `k` samples what the coordinate moved by
    /// `(dx / W_k, dy / H_k)` samples without it, bit for bit (coordinates on
    /// a dyadic grid, so the moved coordinate is exact), for nearest and
    /// bilinear, single and batched.
    #[test]
    fn an_offset_is_the_coordinate_moved_by_whole_texels(
        log_w in 0u32..7, log_h in 0u32..7, seed in any::<u64>(), linear_filter in any::<bool>(),
        dx in -8i32..=7, dy in -8i32..=7, wrap_u in 0usize..5, wrap_v in 0usize..5,
        level_pick in 0usize..8, points in prop::collection::vec((-300i32..300, -300i32..300), 1..12)
    ) {
        let (w, h) = (1u32 << log_w, 1u32 << log_h);
        let mut owned = Owned::<Rgba8>::random::<Tiled>(w, h, seed);
        let t = owned.build::<Tiled>(BuildOptions::default());
        let level = level_pick % t.level_count();
        let (lw, lh) = (t.geometry().level(level).unwrap().width, t.geometry().level(level).unwrap().height);
        let filter = if linear_filter { Filter::Linear } else { Filter::Nearest };
        let plain = Sampler::new(filter, filter, MipMode::Nearest).with_wrap(WRAPS[wrap_u], WRAPS[wrap_v])
            .with_border([0.25, 0.5, 0.75, 1.0]);
        let moved = plain.with_offset([dx, dy]);
        let lod = level as f32;
        for &(i, j) in &points {
            // On a grid of 1/16 texel: exact in f32, and so is the move.
            let (u, v) = (i as f32 / (16.0 * lw as f32), j as f32 / (16.0 * lh as f32));
            let (u2, v2) = (u + dx as f32 / lw as f32, v + dy as f32 / lh as f32);
            prop_assert_eq!(moved.sample(&t, [u, v], Lod::At(lod)), plain.sample(&t, [u2, v2], Lod::At(lod)), "({}, {})", u, v);
            prop_assert_eq!(reference::sample_lod(&moved, &t, u, v, lod), reference::sample_lod(&plain, &t, u2, v2, lod));
            let mut out = [[0.0; 4]; 2];
            moved.sample_batch(&t, &[[u, v], [u, v]], Lods::Uniform(lod), &mut out).unwrap();
            prop_assert_eq!(out[1], plain.sample(&t, [u2, v2], Lod::At(lod)));
            if level == 0 {
                prop_assert_eq!(moved.gather(&t, [u, v], 1), plain.gather(&t, [u2, v2], 1));
            }
        }
    }
}

/// NaN and infinite coordinates in gather read as the coordinate clamp
/// does (NaN as 0), never panic, and stay finite on finite textures.
#[test]
fn gather_and_fetch_bad_input_is_defined() {
    let mut owned = Owned::<R32F>::from_fn::<Tiled>(4, 4, |x, y| R32F((x + 4 * y) as f32));
    let t = owned.build::<Tiled>(BuildOptions::default());
    for wrap in WRAPS {
        let s = Sampler::BILINEAR.with_wrap(wrap, wrap).with_border([9.0; 4]);
        for (u, v) in [(f32::NAN, 0.5), (f32::INFINITY, f32::NEG_INFINITY), (1e30, -1e30), (f32::NAN, f32::NAN)] {
            let got = s.gather(&t, [u, v], 0);
            assert!(got.iter().all(|x| x.is_finite()), "{wrap:?} ({u}, {v}): {got:?}");
            let mut out = [[0.0; 4]; 1];
            s.gather_batch(&t, &[[u, v]], 0, &mut out).unwrap();
            assert_eq!(out[0], got);
        }
        // NaN reads as 0: texel space -0.5, i0 = -1.
        assert_eq!(s.gather(&t, [f32::NAN, f32::NAN], 0), s.gather(&t, [0.0, 0.0], 0));
    }
    let s = Sampler::NEAREST;
    assert_eq!(s.fetch(&t, [0, 0], 99), [0.0; 4]);
    assert_eq!(s.fetch(&t, [i32::MAX, i32::MIN], 0), [0.0; 4]);
    let mut out = [[1.0; 4]; 2];
    s.fetch_batch(&t, &[[0, 0], [1, 1]], 99, &mut out).unwrap();
    assert_eq!(out, [[0.0; 4]; 2]);
    assert_eq!(s.fetch_batch(&t, &[[0, 0]; 3], 0, &mut out), Err(Error::OutputTooShort { needed: 3, got: 2 }));
    assert_eq!(s.gather_batch(&t, &[[0.0; 2]; 3], 0, &mut out), Err(Error::OutputTooShort { needed: 3, got: 2 }));
    // Offsets past the supported range are clamped to -8..=7, not refused.
    assert_eq!(Sampler::NEAREST.with_offset([9, -9]).offset(), [7, -8]);
    assert_eq!(Sampler::NEAREST.with_offset([i32::MIN, i32::MAX]).offset(), [-8, 7]);
}

//! The query model's combinations that earlier versions did not have, each
//! against a definition computed here: depth comparison on arrays, cube maps
//! and cube arrays at every LOD control (comparison, then filtering: the
//! same filter over a texture of the comparisons, built here texel by
//! texel), compare batches at any LOD, gathers on arrays and cube maps (the
//! four texels found here, across face edges by `cube_texel_across_edge`),
//! fetch on arrays and 3D textures (against `texel`), quads on every kind
//! (the derivatives of the quad, by hand), shared batch derivatives (the
//! per-sample form, repeated), single against batch forms, and the owning
//! volume against its view.

#![allow(clippy::needless_range_loop)] // the tests index several slices by one sample number

use crate::common::SplitMix;
use crate::depth_compare::holds;
use mipfilter::*;

const TOLERANCE: f32 = 1e-5;

fn close(a: f32, b: f32, what: &str) {
    assert!((a - b).abs() <= TOLERANCE || (a.is_nan() && b.is_nan()), "{what}: {a} vs {b}");
}

fn close4(a: [f32; 4], b: [f32; 4], what: &str) {
    for c in 0..4 {
        close(a[c], b[c], what);
    }
}

/// Random depths in `[0, 1)`, `len` of them.
fn depths(len: usize, seed: u64) -> Vec<D32F> {
    let mut rng = SplitMix(seed);
    (0..len).map(|_| D32F(rng.unit())).collect()
}

/// Every stored texel (all levels) of a depth buffer as its comparison with
/// `reference` by `op`: 1 or 0 (Vulkan's table, written out in
/// `depth_compare.rs`), in an `R32F`
/// buffer of the same shape.
fn compared(storage: &[D32F], op: CompareOp, reference: f32) -> Vec<R32F> {
    storage.iter().map(|d| R32F(if holds(op, reference, d.0) { 1.0 } else { 0.0 })).collect()
}

/// The samplers the comparisons are checked under.
fn samplers() -> Vec<Sampler> {
    let clamp = Wrap::ClampToEdge;
    vec![
        Sampler::NEAREST.with_compare(CompareOp::Less),
        Sampler::BILINEAR.with_wrap(clamp, clamp).with_compare(CompareOp::LessOrEqual),
        Sampler::TRILINEAR.with_compare(CompareOp::Greater),
        Sampler::TRILINEAR.with_lod_bias(0.75).with_wrap(Wrap::MirroredRepeat, clamp),
        Sampler::anisotropic(4.0).with_compare(CompareOp::GreaterOrEqual),
        Sampler::new(Filter::Nearest, Filter::Linear, MipMode::Nearest).with_compare(CompareOp::Less),
    ]
}

/// One random query of a kind: coordinates, an explicit LOD, derivatives.
struct Queries<C, D> {
    coords: Vec<C>,
    lods: Vec<f32>,
    ddx: Vec<D>,
    ddy: Vec<D>,
    references: Vec<f32>,
}

fn queries<C, D>(
    n: usize,
    seed: u64,
    coord: impl Fn(&mut SplitMix) -> C,
    deriv: impl Fn(&mut SplitMix) -> D,
) -> Queries<C, D> {
    let mut rng = SplitMix(seed);
    let mut q = Queries { coords: vec![], lods: vec![], ddx: vec![], ddy: vec![], references: vec![] };
    for _ in 0..n {
        q.coords.push(coord(&mut rng));
        q.lods.push(rng.unit() * 4.0 - 0.5);
        q.ddx.push(deriv(&mut rng));
        q.ddy.push(deriv(&mut rng));
        q.references.push(rng.unit());
    }
    q
}

/// For a kind of depths and the same kind of their comparisons (`plain`,
/// made for each reference by `of_comparisons`): every LOD control of
/// `compare` and `compare_batch` equals `sample`'s on the comparisons.
fn compare_is_filtered_comparisons<K, P>(
    depth: &K,
    of_comparisons: impl Fn(CompareOp, f32) -> P,
    q: &Queries<K::Coord, K::Deriv>,
    what: &str,
) where
    K: CompareKind,
    K::Deriv: core::fmt::Debug,
    P: TextureKind<Coord = K::Coord, Deriv = K::Deriv>,
{
    for s in samplers() {
        let n = q.coords.len();
        for k in 0..n {
            let (c, r) = (q.coords[k], q.references[k]);
            let plain = of_comparisons(s.compare_op(), r);
            let controls = [Lod::Base, Lod::At(q.lods[k]), Lod::Grad(q.ddx[k], q.ddy[k])];
            for lod in controls {
                let want = s.sample(&plain, c, lod)[0];
                close(s.compare(depth, c, r, lod), want, &format!("{what} compare {lod:?} {s:?}"));
            }
        }
        // Batches, every control, against the single forms.
        let mut out = vec![0.0; n];
        let shared = (q.ddx[0], q.ddy[0]);
        let controls = [
            (Lods::Base, None),
            (Lods::Uniform(q.lods[0]), None),
            (Lods::PerSample(&q.lods), None),
            (Lods::Grad(&q.ddx, &q.ddy), None),
            (Lods::SharedGrad(shared.0, shared.1), Some(shared)),
        ];
        for (lods, shared) in controls {
            s.compare_batch(depth, &q.coords, &q.references, lods, &mut out).unwrap();
            for k in 0..n {
                let lod = match (lods, shared) {
                    (_, Some((ddx, ddy))) => Lod::Grad(ddx, ddy),
                    (Lods::Base, _) => Lod::Base,
                    (Lods::Uniform(lod), _) => Lod::At(lod),
                    (Lods::PerSample(lods), _) => Lod::At(lods[k]),
                    (Lods::Grad(ddx, ddy), _) => Lod::Grad(ddx[k], ddy[k]),
                    _ => unreachable!(),
                };
                let want = s.compare(depth, q.coords[k], q.references[k], lod);
                close(out[k], want, &format!("{what} compare_batch {lods:?} sample {k}"));
            }
        }
    }
}

#[test]
fn compare_on_2d_textures_at_every_lod_control() {
    let (w, h) = (13, 8);
    let base = depths((w * h) as usize, 1);
    let mut storage = vec![D32F(0.0); Tiled::required_len(w, h)];
    Texture::<D32F>::build(&base, w, h, w as usize, &mut storage, BuildOptions::default()).unwrap();
    let shadow = Texture::<D32F>::from_levels(&storage, w, h).unwrap();
    let q = queries(40, 2, |r| [r.unit() * 1.4 - 0.2, r.unit()], |r| [r.unit() * 0.3 - 0.15, r.unit() * 0.3 - 0.15]);
    // The comparison texture shares the depth chain's shape.
    let of = |op, r| Texture::<R32F>::from_levels(leaked(compared(&storage, op, r)), w, h).unwrap();
    compare_is_filtered_comparisons(&shadow, of, &q, "2D");
    // Compare batches at more single LODs (percentage-closer filtering in lanes).
    for s in samplers() {
        let mut out = vec![0.0; q.coords.len()];
        for lod in [0.6, 1.5, 2.25, -1.0] {
            s.compare_batch(&shadow, &q.coords, &q.references, Lods::Uniform(lod), &mut out).unwrap();
            for k in 0..q.coords.len() {
                let want = s.compare(&shadow, q.coords[k], q.references[k], Lod::At(lod));
                close(out[k], want, &format!("2D compare_batch at LOD {lod}"));
            }
        }
    }
}

#[test]
fn compare_on_arrays_at_every_lod_control() {
    let (w, h, layers) = (9, 6, 3);
    let base = depths((w * h * layers) as usize, 3);
    let mut storage = vec![D32F(0.0); TextureArray::<D32F>::required_len(w, h, layers)];
    TextureArray::<D32F>::build(&base, w, h, layers, w as usize, &mut storage, BuildOptions::default()).unwrap();
    let array = TextureArray::<D32F>::from_levels(&storage, w, h, layers).unwrap();
    let q = queries(
        30,
        4,
        |r| [r.unit() * 1.2 - 0.1, r.unit(), r.unit() * 3.4 - 0.2],
        |r| [r.unit() * 0.4 - 0.2, r.unit() * 0.4 - 0.2],
    );
    let of = |op, r| TextureArray::<R32F>::from_levels(leaked(compared(&storage, op, r)), w, h, layers).unwrap();
    compare_is_filtered_comparisons(&array, of, &q, "array");
}

/// A buffer that lives as long as the test (leaked: the tests are short),
/// so that a view of it can leave the closure that made it.
fn leaked<T>(v: Vec<T>) -> &'static [T] {
    Box::leak(v.into_boxed_slice())
}

/// A random unit-ish direction (components in [-1, 1), never all tiny).
fn direction(r: &mut SplitMix) -> [f32; 3] {
    let d = [r.unit() * 2.0 - 1.0, r.unit() * 2.0 - 1.0, r.unit() * 2.0 - 1.0];
    if d.iter().all(|c| c.abs() < 0.05) { [1.0, d[1], d[2]] } else { d }
}

#[test]
fn compare_on_cube_maps_and_cube_arrays_at_every_lod_control() {
    let (size, cubes) = (8, 2);
    let base = depths((size * size * 6 * cubes) as usize, 5);
    let mut storage = vec![D32F(0.0); CubeTexture::<D32F>::required_len(size, cubes)];
    CubeTexture::<D32F>::build(&base, size, cubes, size as usize, &mut storage, BuildOptions::default()).unwrap();
    let cube = CubeTexture::<D32F>::from_levels(&storage, size, cubes).unwrap();
    let q = queries(40, 6, direction, |r| [r.unit() * 0.2 - 0.1, r.unit() * 0.2 - 0.1, r.unit() * 0.2 - 0.1]);
    let of = |op, r| CubeTexture::<R32F>::from_levels(leaked(compared(&storage, op, r)), size, cubes).unwrap();
    compare_is_filtered_comparisons(&cube, of, &q, "cube");

    let qa = queries(
        30,
        7,
        |r| {
            let d = direction(r);
            [d[0], d[1], d[2], r.unit() * 2.6 - 0.3]
        },
        |r| [r.unit() * 0.2 - 0.1, r.unit() * 0.2 - 0.1, r.unit() * 0.2 - 0.1],
    );
    let of = |op, r| {
        CubeTexture::<R32F>::from_levels(leaked(compared(&storage, op, r)), size, cubes).unwrap().as_cube_array()
    };
    compare_is_filtered_comparisons(&cube.as_cube_array(), of, &qa, "cube array");
}

/// The texel `(i, j)` of level 0 of `face` of `cube` as a seamless filter
/// reads it, found here: inside the face, its own; outside on one axis,
/// the adjacent face's (`cube_texel_across_edge`); outside on both (a
/// corner), the mean of the face's corner texel and the two across its edges.
fn seamless_texel(cube: &CubeTexture<'_, R32F>, face: CubeFace, i: i32, j: i32) -> f32 {
    let n = cube.size();
    let last = n as i32 - 1;
    let stored = |face: CubeFace, x: u32, y: u32| cube.face(0, face).unwrap().texel(0, x, y).unwrap().0;
    let across = |i: i32, j: i32| {
        let (face, x, y) = cube_texel_across_edge(face, i, j, n);
        stored(face, x, y)
    };
    let inside = |c: i32| (0..=last).contains(&c);
    match (inside(i), inside(j)) {
        (true, true) => stored(face, i as u32, j as u32),
        (false, false) => {
            let (ci, cj) = (i.clamp(0, last), j.clamp(0, last));
            (stored(face, ci as u32, cj as u32) + across(i, cj) + across(ci, j)) / 3.0
        }
        _ => across(i, j),
    }
}

#[test]
fn gather_on_cube_maps_reads_across_the_edges() {
    let size = 4;
    let mut rng = SplitMix(8);
    let base: Vec<R32F> = (0..size * size * 6).map(|_| R32F(rng.unit())).collect();
    let mut storage = vec![R32F(0.0); CubeTexture::<R32F>::required_len(size, 1)];
    let cube =
        CubeTexture::<R32F>::build(&base, size, 1, size as usize, &mut storage, BuildOptions::default()).unwrap();
    let s = Sampler::BILINEAR;
    let mut edges = 0;
    for _ in 0..400 {
        let d = direction(&mut rng);
        let coords = cube_coords(d);
        let n = size as f32;
        let (i0, j0) = ((coords.s * n - 0.5).floor() as i32, (coords.t * n - 0.5).floor() as i32);
        let texel = |i, j| seamless_texel(&cube, coords.face, i, j);
        let want = [texel(i0, j0 + 1), texel(i0 + 1, j0 + 1), texel(i0 + 1, j0), texel(i0, j0)];
        edges += usize::from(i0 < 0 || j0 < 0 || i0 + 1 >= size as i32 || j0 + 1 >= size as i32);
        let got = s.gather(&cube, d, 0);
        close4(got, want, &format!("gather at {d:?}"));
        // Alpha of R32F is 1; the batch equals the single form.
        assert_eq!(s.gather(&cube, d, 3), [1.0; 4]);
        let mut out = [[0.0; 4]; 1];
        s.gather_batch(&cube, &[d], 0, &mut out).unwrap();
        assert_eq!(out[0], got);
        // On a cube array, cube 0 is this cube.
        assert_eq!(s.gather(&cube.as_cube_array(), [d[0], d[1], d[2], -3.0], 0), got);
    }
    assert!(edges > 100, "the directions reach the edges ({edges})");
}

#[test]
fn gather_compare_on_cube_maps_and_arrays_is_the_gather_of_comparisons() {
    let size = 4;
    let base = depths((size * size * 6) as usize, 9);
    let mut storage = vec![D32F(0.0); CubeTexture::<D32F>::required_len(size, 1)];
    CubeTexture::<D32F>::build(&base, size, 1, size as usize, &mut storage, BuildOptions::default()).unwrap();
    let cube = CubeTexture::<D32F>::from_levels(&storage, size, 1).unwrap();
    let mut rng = SplitMix(10);
    let s = Sampler::BILINEAR.with_compare(CompareOp::Less);
    for _ in 0..200 {
        let (d, r) = (direction(&mut rng), rng.unit());
        let texels = compared(&storage, CompareOp::Less, r);
        let plain = CubeTexture::<R32F>::from_levels(&texels, size, 1).unwrap();
        assert_eq!(s.gather_compare(&cube, d, r), s.gather(&plain, d, 0), "at {d:?}");
        let mut out = [[0.0; 4]; 1];
        s.gather_compare_batch(&cube, &[d], &[r], &mut out).unwrap();
        assert_eq!(out[0], s.gather(&plain, d, 0));
    }
    // Arrays: the layer's 2D gather, single and batch.
    let (w, h, layers) = (5, 4, 3);
    let base = depths((w * h * layers) as usize, 11);
    let mut storage = vec![D32F(0.0); TextureArray::<D32F>::required_len(w, h, layers)];
    let array =
        TextureArray::<D32F>::build(&base, w, h, layers, w as usize, &mut storage, BuildOptions::default()).unwrap();
    let coords: Vec<[f32; 3]> = (0..50).map(|_| [rng.unit() * 1.2 - 0.1, rng.unit(), rng.unit() * 3.0]).collect();
    let references: Vec<f32> = (0..50).map(|_| rng.unit()).collect();
    let (mut a, mut b) = (vec![[0.0; 4]; 50], vec![[0.0; 4]; 50]);
    s.gather_batch(&array, &coords, 1, &mut a).unwrap();
    s.gather_compare_batch(&array, &coords, &references, &mut b).unwrap();
    for k in 0..50 {
        let [u, v, l] = coords[k];
        let layer = array.layer_at(l);
        assert_eq!(a[k], s.gather(&layer, [u, v], 1));
        assert_eq!(s.gather(&array, coords[k], 1), a[k]);
        assert_eq!(b[k], s.gather_compare(&layer, [u, v], references[k]));
        assert_eq!(s.gather_compare(&array, coords[k], references[k]), b[k]);
    }
}

#[test]
fn fetch_on_arrays_and_volumes() {
    let (w, h, layers) = (5, 3, 4);
    let base: Vec<R32F> = (0..w * h * layers).map(|k| R32F(k as f32)).collect();
    let mut storage = vec![R32F(0.0); TextureArray::<R32F>::required_len(w, h, layers)];
    let array =
        TextureArray::<R32F>::build(&base, w, h, layers, w as usize, &mut storage, BuildOptions::default()).unwrap();
    let s = Sampler::NEAREST.with_offset([1, -1]);
    let mut texels = vec![];
    for layer in -1..=layers as i32 {
        for y in -1..=h as i32 + 1 {
            for x in -2..=w as i32 {
                texels.push([x, y, layer]);
            }
        }
    }
    let mut out = vec![[9.0; 4]; texels.len()];
    for level in 0..3 {
        s.fetch_batch(&array, &texels, level, &mut out).unwrap();
        for (k, &[x, y, layer]) in texels.iter().enumerate() {
            // The offset moves x and y, never the layer; outside is zero.
            let (x, y) = (x + 1, y - 1);
            let want = u32::try_from(layer)
                .ok()
                .and_then(|l| array.layer(l))
                .zip(u32::try_from(x).ok().zip(u32::try_from(y).ok()))
                .and_then(|(t, (x, y))| t.texel(level as usize, x, y))
                .map_or([0.0; 4], |t| [t.0, 0.0, 0.0, 1.0]);
            assert_eq!(out[k], want, "array fetch {:?} level {level}", texels[k]);
            assert_eq!(s.fetch(&array, texels[k], level), want);
        }
    }
    // 3D: every texel of every level, offsets on all three axes.
    let (w, h, d) = (4, 3, 5);
    let base: Vec<R32F> = (0..w * h * d).map(|k| R32F(k as f32)).collect();
    let mut storage = vec![R32F(0.0); Volume::<R32F>::required_len(w, h, d)];
    let volume = Volume::<R32F>::build(&base, w, h, d, w as usize, &mut storage, BuildOptions::default()).unwrap();
    let s = Sampler::NEAREST.with_offset([-1, 2]).with_offset_w(1);
    let mut texels = vec![];
    for z in -2..=d as i32 {
        for y in -3..=h as i32 {
            for x in -1..=w as i32 + 1 {
                texels.push([x, y, z]);
            }
        }
    }
    let mut out = vec![[9.0; 4]; texels.len()];
    for level in 0..4 {
        s.fetch_batch(&volume, &texels, level, &mut out).unwrap();
        for (k, &[x, y, z]) in texels.iter().enumerate() {
            let (x, y, z) = (x - 1, y + 2, z + 1);
            let want = match (u32::try_from(x), u32::try_from(y), u32::try_from(z)) {
                (Ok(x), Ok(y), Ok(z)) => {
                    volume.texel(level as usize, x, y, z).map_or([0.0; 4], |t| [t.0, 0.0, 0.0, 1.0])
                }
                _ => [0.0; 4],
            };
            assert_eq!(out[k], want, "volume fetch {:?} level {level}", texels[k]);
            assert_eq!(s.fetch(&volume, texels[k], level), want);
        }
    }
    // Level 0 of the volume is its base, by hand.
    assert_eq!(Sampler::NEAREST.fetch(&volume, [3, 2, 4], 0)[0], (4 * w * h + 2 * w + 3) as f32);
}

/// Quads on every kind: each pixel is the sample with the quad's coarse
/// derivatives (top-right minus top-left, bottom-left minus top-left, of
/// the filtered part of the coordinate).
#[test]
fn quads_on_every_kind_use_the_quads_derivatives() {
    let mut rng = SplitMix(12);
    let s = Sampler::anisotropic(4.0);
    // Arrays: the layer coordinate has no derivative.
    let (w, h, layers) = (16, 8, 3);
    let base: Vec<Rgba8> = (0..w * h * layers).map(|_| Rgba8([rng.below(256) as u8, 7, 200, 255])).collect();
    let mut storage = vec![Rgba8::default(); TextureArray::<Rgba8>::required_len(w, h, layers)];
    let array =
        TextureArray::<Rgba8>::build(&base, w, h, layers, w as usize, &mut storage, BuildOptions::default()).unwrap();
    let mut quads = vec![];
    for _ in 0..20 {
        let (u, v, l) = (rng.unit(), rng.unit(), rng.unit() * 3.0);
        let (du, dv) = (rng.unit() * 0.2, rng.unit() * 0.05);
        quads.push([[u, v, l], [u + du, v, l + 0.4], [u, v + dv, l - 0.3], [u + du, v + dv, l]]);
    }
    let mut out = vec![[[0.0; 4]; 4]; quads.len()];
    s.quad_batch(&array, &quads, &mut out).unwrap();
    for (quad, pixels) in quads.iter().zip(&out) {
        let ddx = [quad[1][0] - quad[0][0], quad[1][1] - quad[0][1]];
        let ddy = [quad[2][0] - quad[0][0], quad[2][1] - quad[0][1]];
        for p in 0..4 {
            assert_eq!(pixels[p], s.sample(&array, quad[p], Lod::Grad(ddx, ddy)));
        }
        assert_eq!(s.quad(&array, *quad), *pixels);
    }
    // Cube maps and 3D textures: direction and point differences.
    let size = 8;
    let base: Vec<Rgba8> = (0..size * size * 6).map(|_| Rgba8([rng.below(256) as u8, 1, 2, 255])).collect();
    let mut storage = vec![Rgba8::default(); CubeTexture::<Rgba8>::required_len(size, 1)];
    let cube =
        CubeTexture::<Rgba8>::build(&base, size, 1, size as usize, &mut storage, BuildOptions::default()).unwrap();
    let base: Vec<Rgba8> = (0..512).map(|_| Rgba8([rng.below(256) as u8, 1, 2, 255])).collect();
    let mut storage = vec![Rgba8::default(); Volume::<Rgba8>::required_len(8, 8, 8)];
    let volume = Volume::<Rgba8>::build(&base, 8, 8, 8, 8, &mut storage, BuildOptions::default()).unwrap();
    for _ in 0..20 {
        let d = direction(&mut rng);
        let quad = [d, [d[0] + 0.05, d[1], d[2]], [d[0], d[1] + 0.02, d[2] - 0.03], [d[0] + 0.05, d[1] + 0.02, d[2]]];
        let ddx = [quad[1][0] - quad[0][0], quad[1][1] - quad[0][1], quad[1][2] - quad[0][2]];
        let ddy = [quad[2][0] - quad[0][0], quad[2][1] - quad[0][1], quad[2][2] - quad[0][2]];
        let pixels = s.quad(&cube, quad);
        for p in 0..4 {
            assert_eq!(pixels[p], s.sample(&cube, quad[p], Lod::Grad(ddx, ddy)), "cube quad");
        }
        let point = [rng.unit(), rng.unit(), rng.unit()];
        let quad = [point, [point[0] + 0.3, point[1], point[2]], [point[0], point[1], point[2] + 0.2], point];
        let pixels = Sampler::TRILINEAR.quad(&volume, quad);
        for p in 0..4 {
            let want = Sampler::TRILINEAR.sample(&volume, quad[p], Lod::Grad([0.3, 0.0, 0.0], [0.0, 0.0, 0.2]));
            close4(pixels[p], want, "volume quad");
        }
    }
}

/// Shared derivatives are the per-sample ones repeated, bit for bit, on
/// every kind (batches longer than the runs they go in).
#[test]
fn shared_derivatives_are_per_sample_derivatives_repeated() {
    let mut rng = SplitMix(13);
    let n = 150;
    let s = Sampler::anisotropic(8.0).with_wrap(Wrap::MirroredRepeat, Wrap::Repeat);
    let mut storage = vec![Rgba8::default(); Tiled::required_len(32, 32)];
    let base: Vec<Rgba8> = (0..32 * 32).map(|_| Rgba8([rng.below(256) as u8, 3, 9, 255])).collect();
    let texture = Texture::<Rgba8>::build(&base, 32, 32, 32, &mut storage, BuildOptions::default()).unwrap();
    let uv: Vec<[f32; 2]> = (0..n).map(|_| [rng.unit(), rng.unit()]).collect();
    let (ddx, ddy) = ([0.09, 0.01], [-0.004, 0.02]);
    let (mut a, mut b) = (vec![[0.0; 4]; n], vec![[0.0; 4]; n]);
    s.sample_batch(&texture, &uv, Lods::SharedGrad(ddx, ddy), &mut a).unwrap();
    s.sample_batch(&texture, &uv, Lods::Grad(&vec![ddx; n], &vec![ddy; n]), &mut b).unwrap();
    assert_eq!(a, b);
    let mut storage = vec![Rgba8::default(); CubeTexture::<Rgba8>::required_len(8, 1)];
    let base: Vec<Rgba8> = (0..8 * 8 * 6).map(|_| Rgba8([rng.below(256) as u8, 3, 9, 255])).collect();
    let cube = CubeTexture::<Rgba8>::build(&base, 8, 1, 8, &mut storage, BuildOptions::default()).unwrap();
    let dirs: Vec<[f32; 3]> = (0..n).map(|_| direction(&mut rng)).collect();
    let (ddx, ddy) = ([0.02, 0.0, 0.01], [0.0, 0.03, 0.0]);
    s.sample_batch(&cube, &dirs, Lods::SharedGrad(ddx, ddy), &mut a).unwrap();
    s.sample_batch(&cube, &dirs, Lods::Grad(&vec![ddx; n], &vec![ddy; n]), &mut b).unwrap();
    assert_eq!(a, b);
}

/// Every kind's single forms against its batch forms, at every LOD control.
#[test]
fn single_samples_equal_batches_on_every_kind() {
    let mut rng = SplitMix(14);
    let n = 70;
    let s = Sampler::TRILINEAR.with_wrap(Wrap::Repeat, Wrap::ClampToBorder).with_border([0.5, 0.0, 1.0, 1.0]);
    let (w, h, layers) = (12, 10, 4);
    let base: Vec<Rgba8> = (0..w * h * layers).map(|_| Rgba8([rng.below(256) as u8, 3, 9, 255])).collect();
    let mut storage = vec![Rgba8::default(); TextureArray::<Rgba8>::required_len(w, h, layers)];
    let array =
        TextureArray::<Rgba8>::build(&base, w, h, layers, w as usize, &mut storage, BuildOptions::default()).unwrap();
    let coords: Vec<[f32; 3]> = (0..n).map(|k| [rng.unit(), rng.unit() * 1.2 - 0.1, (k / 9) as f32 * 0.7]).collect();
    let lods: Vec<f32> = (0..n).map(|_| rng.unit() * 3.0).collect();
    let ddx: Vec<[f32; 2]> = (0..n).map(|_| [rng.unit() * 0.2, 0.0]).collect();
    let ddy: Vec<[f32; 2]> = (0..n).map(|_| [0.0, rng.unit() * 0.2]).collect();
    let mut out = vec![[0.0; 4]; n];
    for (lods, single) in [
        (Lods::Base, (0..n).map(|_| Lod::Base).collect::<Vec<_>>()),
        (Lods::Uniform(1.3), (0..n).map(|_| Lod::At(1.3)).collect()),
        (Lods::PerSample(&lods), lods.iter().map(|&l| Lod::At(l)).collect()),
        (Lods::Grad(&ddx, &ddy), (0..n).map(|k| Lod::Grad(ddx[k], ddy[k])).collect()),
    ] {
        s.sample_batch(&array, &coords, lods, &mut out).unwrap();
        for k in 0..n {
            close4(out[k], s.sample(&array, coords[k], single[k]), &format!("array {lods:?}"));
            // A layer of the array is a 2D texture.
            let [u, v, l] = coords[k];
            close4(out[k], s.sample(&array.layer_at(l), [u, v], single[k]), "array layer");
        }
    }
    // The owning volume samples and fetches as its view.
    let base: Vec<R32F> = (0..6 * 4 * 5).map(|_| R32F(rng.unit())).collect();
    let owned = OwnedVolume::<R32F>::new(&base, 6, 4, 5, 6, BuildOptions::default()).unwrap();
    let view = owned.volume();
    let uvw: Vec<[f32; 3]> = (0..n).map(|_| [rng.unit(), rng.unit(), rng.unit()]).collect();
    let (mut a, mut b) = (vec![[0.0; 4]; n], vec![[0.0; 4]; n]);
    s.sample_batch(&owned, &uvw, Lods::PerSample(&lods), &mut a).unwrap();
    s.sample_batch(&view, &uvw, Lods::PerSample(&lods), &mut b).unwrap();
    assert_eq!(a, b);
    for k in 0..n {
        assert_eq!(s.sample(&owned, uvw[k], Lod::At(lods[k])), s.sample(&view, uvw[k], Lod::At(lods[k])));
    }
    assert_eq!(s.fetch(&owned, [5, 3, 4], 0), [base[4 * 24 + 3 * 6 + 5].0, 0.0, 0.0, 1.0]);
}

#[test]
fn batch_lengths_are_checked_for_every_operation() {
    let storage = [R32F(0.0); 6];
    let cube = CubeTexture::<R32F>::from_levels(&storage, 1, 1).unwrap();
    let s = Sampler::BILINEAR;
    let mut out = [[0.0; 4]; 2];
    let mut lit = [0.0; 2];
    let two = [[1.0, 0.0, 0.0]; 2];
    assert_eq!(
        s.sample_batch(&cube, &two, Lods::PerSample(&[0.0]), &mut out),
        Err(Error::LengthMismatch { expected: 2, got: 1 })
    );
    assert_eq!(
        s.sample_batch(&cube, &two, Lods::Grad(&[[0.0; 3]; 2], &[[0.0; 3]; 3]), &mut out),
        Err(Error::LengthMismatch { expected: 2, got: 3 })
    );
    assert_eq!(
        s.compare_batch(&cube, &two, &[0.5], Lods::Base, &mut lit),
        Err(Error::LengthMismatch { expected: 2, got: 1 })
    );
    assert_eq!(
        s.compare_batch(&cube, &two, &[0.5; 2], Lods::Base, &mut lit[..1]),
        Err(Error::OutputTooShort { needed: 2, got: 1 })
    );
    assert_eq!(
        s.gather_compare_batch(&cube, &two, &[0.5; 3], &mut out),
        Err(Error::LengthMismatch { expected: 2, got: 3 })
    );
    assert_eq!(
        s.gather_batch(&cube, &[[1.0, 0.0, 0.0]; 3], 0, &mut out),
        Err(Error::OutputTooShort { needed: 3, got: 2 })
    );
    assert_eq!(
        s.quad_batch(&cube, &[[[1.0, 0.0, 0.0]; 4]; 2], &mut [[[0.0; 4]; 4]; 1]),
        Err(Error::OutputTooShort { needed: 2, got: 1 })
    );
    let volume = Volume::<R32F>::from_levels(&storage[..1], 1, 1, 1).unwrap();
    assert_eq!(s.fetch_batch(&volume, &[[0, 0, 0]; 3], 0, &mut out), Err(Error::OutputTooShort { needed: 3, got: 2 }));
    // The tail of a longer output is left alone.
    let mut long = [[7.0; 4]; 3];
    s.sample_batch(&cube, &two, Lods::Base, &mut long).unwrap();
    assert_eq!(long[2], [7.0; 4]);
}

/// A cube array's cube coordinate rounds and clamps as an array's layer
/// (spec section 14): NaN cube 0, infinities the last and first cubes,
/// ties to even; each then samples as that cube alone.
#[test]
fn cube_array_coordinates_select_cubes_as_layers() {
    let size = 2;
    let base: Vec<R8> = (0..size * size * 6 * 3).map(|k| R8((k % 251) as u8)).collect();
    let mut storage = vec![R8(0); CubeTexture::<R8>::required_len(size, 3)];
    CubeTexture::<R8>::build(&base, size, 3, size as usize, &mut storage, BuildOptions::default()).unwrap();
    let cubes = CubeTexture::<R8>::from_levels(&storage, size, 3).unwrap();
    let array = cubes.as_cube_array();
    let s = Sampler::TRILINEAR;
    let d = [0.3, -1.0, 0.6];
    let len = CubeTexture::<R8>::required_len(size, 1);
    for (coordinate, cube) in
        [(f32::NAN, 0), (f32::INFINITY, 2), (f32::NEG_INFINITY, 0), (0.5, 0), (1.5, 2), (2.5, 2), (-7.0, 0), (1.49, 1)]
    {
        // Cube `cube` alone, from its own part of the buffer.
        let alone = CubeTexture::<R8>::from_levels(&storage[cube * len..(cube + 1) * len], size, 1).unwrap();
        let coord = [d[0], d[1], d[2], coordinate];
        assert_eq!(s.sample(&array, coord, Lod::At(0.5)), s.sample(&alone, d, Lod::At(0.5)), "cube {coordinate}");
        assert_eq!(s.gather(&array, coord, 0), s.gather(&alone, d, 0), "gather {coordinate}");
        let mut out = [[0.0; 4]; 2];
        s.sample_batch(&array, &[coord, coord], Lods::Base, &mut out).unwrap();
        assert_eq!(out[1], s.sample(&alone, d, Lod::Base));
    }
}

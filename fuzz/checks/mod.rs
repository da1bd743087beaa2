//! The checks behind the fuzz targets, shared with `tests/fuzz_corpus.rs`,
//! which replays the committed corpus through them (`cargo test --features
//! fuzz-corpus-replay`).
//! Arbitrary bytes become structured input through `arbitrary`; each check
//! asserts (a panic is a finding), it does not only run the code.
#![allow(dead_code)]

use arbitrary::{Arbitrary, Unstructured};
use mipfilter::*;

/// Largest storage the construction check allocates (texels).
const STORAGE_CAP: usize = 1 << 18;

#[derive(Arbitrary, Debug)]
struct ConstructionInput {
    format: u8,
    tiled: bool,
    /// When false, sizes are folded into 0..130 (buildable); when true they
    /// are taken whole (zero, huge, past MAX_DIMENSION).
    raw_sizes: bool,
    width: u32,
    height: u32,
    stride_delta: i8,
    base_delta: i16,
    storage_delta: i16,
    straight_alpha: bool,
    level: u8,
    /// 0: the full chain; `n > 0`: `n - 1` folded into `0..=full + 1`, so
    /// that 0 and one past the full chain (errors) come up too.
    level_count: u8,
    texel_bytes: Vec<u8>,
}

/// What a constructor must answer, computed independently of the crate's
/// code: the size, then the level count asked for (`None`: the full
/// chain), then the storage, the stride and the base.
fn expected_error(
    w: u32,
    h: u32,
    levels: Option<usize>,
    needed: Option<usize>,
    storage: usize,
    base: Option<(usize, usize)>,
) -> Option<Error> {
    if w == 0 || h == 0 {
        return Some(Error::ZeroDimension { width: w, height: h });
    }
    if w > MAX_DIMENSION || h > MAX_DIMENSION {
        return Some(Error::TooLarge { width: w, height: h, max: MAX_DIMENSION });
    }
    let full = full_level_count(w, h);
    if let Some(levels) = levels.filter(|&n| n == 0 || n > full) {
        return Some(Error::LevelCount { levels, max: full });
    }
    let needed = needed?;
    if storage < needed {
        return Some(Error::StorageTooShort { needed, got: storage });
    }
    let (stride, base) = base?;
    if stride < w as usize {
        return Some(Error::StrideTooSmall { stride, width: w });
    }
    let base_needed = stride.saturating_mul(h as usize - 1).saturating_add(w as usize);
    if base < base_needed {
        return Some(Error::BaseTooShort { needed: base_needed, got: base });
    }
    None
}

/// Level `k` of size `lw x lh`: its texel count by the spec's formula
/// (padded to whole tiles of `tile`, except that a level inside one tile
/// takes its Morton span).
fn level_len(lw: u64, lh: u64, k: u32, tile: u64) -> u64 {
    let tiled = if tile > 1 && lw <= tile && lh <= tile {
        // A level inside one tile is packed to its Morton span: one
        // past the index of its last texel, x's bits at even places
        // and y's at odd ones.
        let (x, y) = (lw - 1, lh - 1);
        let interleaved: u64 = (0..16).map(|b| ((x >> b) & 1) << (2 * b) | ((y >> b) & 1) << (2 * b + 1)).sum();
        interleaved + 1
    } else {
        lw.div_ceil(tile) * tile * lh.div_ceil(tile) * tile
    };
    // Level 0 is tiled whatever its padding; a later level only when
    // tiles cost nothing, else it is stored row-major.
    if k == 0 { tiled } else { tiled.min(lw * lh) }
}

/// `floor(log2(max(w, h))) + 1`.
fn full_level_count(w: u32, h: u32) -> usize {
    (32 - w.max(h).leading_zeros()) as usize
}

/// The chain's texel count (level k is max(1, w >> k) x max(1, h >> k)).
fn chain_len(w: u32, h: u32, tile: u64) -> usize {
    prefix_len(w, h, tile, full_level_count(w, h))
}

/// The texel count of the chain's first `levels` levels (stored level 0
/// first, spec section 4).
fn prefix_len(w: u32, h: u32, tile: u64, levels: usize) -> usize {
    (0..levels as u32).map(|k| level_len(u64::from((w >> k).max(1)), u64::from((h >> k).max(1)), k, tile)).sum::<u64>()
        as usize
}

/// A volume's texel count (spec section 16): level k halves all three axes
/// (`floor(log2(max(w, h, d))) + 1` levels), each of its slices laid out as
/// the 2D level k of that size.
fn volume_len(w: u32, h: u32, d: u32, tile: u64) -> usize {
    let levels = 32 - w.max(h).max(d).leading_zeros();
    (0..levels)
        .map(|k| {
            let half = |n: u32| u64::from((n >> k).max(1));
            level_len(half(w), half(h), k, tile) * half(d)
        })
        .sum::<u64>() as usize
}

/// An array batch's coordinates `[u, v, layer]`.
fn layered(uv: &[[f32; 2]], layers: &[f32]) -> Vec<[f32; 3]> {
    uv.iter().zip(layers).map(|(&[u, v], &layer)| [u, v, layer]).collect()
}

fn texels_from<T: Texel>(bytes: &[u8], len: usize) -> Vec<T> {
    let size = core::mem::size_of::<T>();
    (0..len)
        .map(|k| {
            let mut raw = vec![0u8; size];
            for (i, b) in raw.iter_mut().enumerate() {
                *b = bytes.get((k * size + i) % bytes.len().max(1)).copied().unwrap_or(0);
            }
            bytemuck::pod_read_unaligned(&raw)
        })
        .collect()
}

fn construct<T: Texel, L: Layout>(input: &ConstructionInput, tile: u64) {
    let (w, h) = if input.raw_sizes { (input.width, input.height) } else { (input.width % 130, input.height % 130) };
    let size_ok = w > 0 && h > 0 && w <= MAX_DIMENSION && h <= MAX_DIMENSION;
    let full = if size_ok { full_level_count(w, h) } else { 0 };
    let levels = (input.level_count > 0).then(|| usize::from(input.level_count - 1) % (full + 2));
    let in_range = levels.is_none_or(|n| (1..=full).contains(&n));
    let needed = (size_ok && in_range).then(|| prefix_len(w, h, tile, levels.unwrap_or(full)));
    let stride = (i64::from(w) + i64::from(input.stride_delta)).max(0) as usize;
    let base_len = if h == 0 || w > 4096 || h > 4096 {
        0
    } else {
        ((stride * (h as usize).saturating_sub(1) + w as usize) as i64 + i64::from(input.base_delta)).max(0) as usize
    }
    .min(STORAGE_CAP);
    let storage_len =
        (needed.unwrap_or(16) as i64 + i64::from(input.storage_delta)).clamp(0, STORAGE_CAP as i64) as usize;
    let base: Vec<T> = texels_from(&input.texel_bytes, base_len);
    let mut storage: Vec<T> = vec![T::zeroed(); storage_len];
    let alpha = if input.straight_alpha { AlphaMode::Straight } else { AlphaMode::Premultiplied };
    let options = BuildOptions { alpha, level_count: levels };
    let expected = expected_error(w, h, levels, needed, storage_len, Some((stride, base_len)));
    // required_len agrees with the formula.
    let required = if L::TILE_LOG2 == 0 { Linear::required_len(w, h) } else { Tiled::required_len(w, h) };
    assert_eq!(required, if size_ok { chain_len(w, h, tile) } else { 0 }, "required_len");
    let partial = Texture::<T, L>::required_len_partial(w, h, levels.unwrap_or(full));
    assert_eq!(partial, needed.unwrap_or(0), "required_len_partial");
    let built =
        Texture::<T, L>::build_with_layout(&base, w, h, stride, &mut storage, options).map(|t| t.texels().to_vec());
    match (&built, expected) {
        (Err(e), Some(x)) => assert_eq!(*e, x, "build error"),
        (Ok(_), None) => {}
        (got, want) => panic!("build gave {:?}, expected {want:?}", got.as_ref().map(|_| "Ok")),
    }
    // Wrapping existing levels: only the size, the level count and the
    // storage length matter.
    let wrap_expected = expected_error(w, h, levels, needed, storage_len, None);
    let wrapped = match levels {
        None => Texture::<T, L>::from_levels_with_layout(&storage, w, h).map(|_| ()),
        Some(n) => Texture::<T, L>::from_partial_levels_with_layout(&storage, w, h, n).map(|_| ()),
    };
    assert_eq!(wrapped.err(), wrap_expected, "from_levels");
    let mut again = storage.clone();
    let in_place =
        Texture::<T, L>::generate_in_place_with_layout(&mut again, w, h, options).map(|t| t.texels().to_vec());
    assert_eq!(in_place.as_ref().err().copied(), wrap_expected, "generate_in_place");
    if let (Ok(built), Ok(regenerated)) = (&built, &in_place) {
        // Generating again from the same level 0 reproduces the chain.
        assert!(bytemuck::cast_slice::<T, u8>(built) == bytemuck::cast_slice::<T, u8>(regenerated));
        let texture =
            Texture::<T, L>::from_partial_levels_with_layout(built, w, h, levels.unwrap_or(full)).expect("valid chain");
        assert_eq!(texture.level_count(), levels.unwrap_or(full));
        if levels.is_some() {
            // A partial chain is the full chain's first levels.
            let mut whole = vec![T::zeroed(); chain_len(w, h, tile)];
            let options = BuildOptions { level_count: None, ..options };
            let whole = Texture::<T, L>::build_with_layout(&base, w, h, stride, &mut whole, options).expect("valid");
            let prefix = needed.unwrap_or(0);
            let (part, whole) = (&built[..prefix], &whole.texels()[..prefix]);
            assert!(bytemuck::cast_slice::<T, u8>(part) == bytemuck::cast_slice::<T, u8>(whole));
        }
        let level = usize::from(input.level) % (texture.level_count() + 1);
        let (lw, lh) = level_size(w, h, level);
        let mut out = vec![T::zeroed(); (lw * lh) as usize];
        let read = texture.read_level(level, &mut out);
        if level >= texture.level_count() {
            assert_eq!(read, Err(Error::LevelOutOfRange { level, levels: texture.level_count() }));
        } else {
            assert_eq!(read, Ok(()));
            if level == 0 {
                for y in 0..h as usize {
                    for x in 0..w as usize {
                        assert!(
                            bytemuck::bytes_of(&out[y * w as usize + x]) == bytemuck::bytes_of(&base[y * stride + x])
                        );
                    }
                }
            }
            if !out.is_empty() {
                let short = texture.read_level(level, &mut out[1..]);
                assert_eq!(short, Err(Error::OutputTooShort { needed: out.len(), got: out.len() - 1 }));
            }
        }
    }
}

/// Arrays, cube maps and volumes built from the same input: the layer
/// count from `level`, the depth from `stride_delta`; every error is the one
/// the rules give (computed here), and a built array's layers are the 2D
/// chains of their images.
fn construct_kinds<T: Texel, L: Layout>(input: &ConstructionInput, tile: u64) {
    let (w, h) = if input.raw_sizes { (input.width, input.height) } else { (input.width % 40, input.height % 40) };
    let size_ok = w > 0 && h > 0 && w <= MAX_DIMENSION && h <= MAX_DIMENSION;
    let layers = if input.raw_sizes { u32::from(input.level) * 16 } else { u32::from(input.level % 5) };
    let chain = size_ok.then(|| chain_len(w, h, tile));
    let options = BuildOptions::default();
    // Arrays.
    let needed = chain.map(|c| c * layers as usize);
    let storage_len = (needed.unwrap_or(16).min(STORAGE_CAP) as i64 + i64::from(input.storage_delta))
        .clamp(0, STORAGE_CAP as i64) as usize;
    let texels = (w as usize).saturating_mul(h as usize).saturating_mul(layers as usize);
    let base_len = if size_ok && texels <= STORAGE_CAP {
        (texels as i64 + i64::from(input.base_delta % 4)).max(0) as usize
    } else {
        0
    };
    let base: Vec<T> = texels_from(&input.texel_bytes, base_len);
    let mut storage: Vec<T> = vec![T::zeroed(); storage_len];
    let expected = if !size_ok {
        expected_error(w, h, None, None, 0, None)
    } else if layers == 0 || layers > MAX_LAYERS {
        Some(Error::LayerCount { layers, max: MAX_LAYERS })
    } else if storage_len < needed.unwrap_or(0) {
        Some(Error::StorageTooShort { needed: needed.unwrap_or(0), got: storage_len })
    } else if base_len < texels {
        Some(Error::BaseTooShort { needed: texels, got: base_len })
    } else {
        None
    };
    let expected_len = if size_ok && (1..=MAX_LAYERS).contains(&layers) { needed.unwrap_or(0) } else { 0 };
    assert_eq!(TextureArray::<T, L>::required_len(w, h, layers), expected_len, "array required_len");
    match TextureArray::<T, L>::build_with_layout(&base, w, h, layers, w as usize, &mut storage, options) {
        Err(e) => assert_eq!(Some(e), expected, "array build"),
        Ok(array) => {
            assert_eq!(expected, None, "array build succeeded");
            let per_layer = (w as usize) * (h as usize);
            for k in 0..layers as usize {
                let image = &base[k * per_layer..][..per_layer];
                let mut alone = vec![T::zeroed(); chain.unwrap_or(0)];
                let texture =
                    Texture::<T, L>::build_with_layout(image, w, h, w as usize, &mut alone, options).expect("valid");
                let layer = array.layer(k as u32).expect("in range");
                assert!(
                    bytemuck::cast_slice::<T, u8>(layer.texels()) == bytemuck::cast_slice::<T, u8>(texture.texels())
                );
            }
        }
    }
    // Cube maps of `layers` cubes of w x w faces: the size first, then the
    // cube count, then the storage.
    let cubes = layers;
    let cube = CubeTexture::<T, L>::from_levels_with_layout(&storage, w, cubes).map(|c| c.cubes());
    let square_ok = w > 0 && w <= MAX_DIMENSION;
    let wanted = if !square_ok {
        expected_error(w, w, None, None, 0, None)
    } else if cubes == 0 || cubes.saturating_mul(6) > MAX_LAYERS {
        Some(Error::LayerCount { layers: cubes.saturating_mul(6), max: MAX_LAYERS })
    } else {
        let needed = chain_len(w, w, tile) * 6 * cubes as usize;
        (storage_len < needed).then_some(Error::StorageTooShort { needed, got: storage_len })
    };
    assert_eq!(cube.err(), wanted, "cube from_levels");
    let mut face_storage = vec![T::zeroed(); 64];
    let faces = CubeTexture::<T, L>::build_faces_with_layout(&base, w, h, 1, w as usize, &mut face_storage, options);
    if w != h {
        assert_eq!(faces.err(), Some(Error::NotSquare { width: w, height: h }), "non-square faces");
    }
    // Volumes: depth from stride_delta.
    let d = if input.raw_sizes {
        u32::from(input.stride_delta as u8) * 40
    } else {
        u32::from(input.stride_delta as u8 % 9)
    };
    let bad = |n: u32| n == 0 || n > MAX_VOLUME_DIMENSION;
    let volume = Volume::<T, L>::from_levels_with_layout(&storage, w, h, d).map(|v| v.depth());
    if bad(w) || bad(h) || bad(d) {
        assert_eq!(volume, Err(Error::VolumeSize { width: w, height: h, depth: d, max: MAX_VOLUME_DIMENSION }));
        assert_eq!(Volume::<T, L>::required_len(w, h, d), 0);
    } else {
        let needed = volume_len(w, h, d, tile);
        assert_eq!(Volume::<T, L>::required_len(w, h, d), needed, "volume required_len");
        assert_eq!(volume.err(), (storage_len < needed).then_some(Error::StorageTooShort { needed, got: storage_len }));
    }
}

/// Edge of the default layout's tiles.
const TILE: u64 = 1 << <Tiled as Layout>::TILE_LOG2;

/// Fuzz target `construction`.
pub fn check_construction(data: &[u8]) {
    let Ok(input) = ConstructionInput::arbitrary(&mut Unstructured::new(data)) else { return };
    // Format bit 3 picks the other kinds of texture (two formats, both layouts).
    if input.format & 8 != 0 {
        match (input.format & 1, input.tiled) {
            (0, true) => construct_kinds::<Rgba8, Tiled>(&input, TILE),
            (0, false) => construct_kinds::<Rgba8, Linear>(&input, 1),
            (_, true) => construct_kinds::<R32F, Tiled>(&input, TILE),
            (_, false) => construct_kinds::<R32F, Linear>(&input, 1),
        }
        return;
    }
    match (input.format % 5, input.tiled) {
        (0, true) => construct::<Rgba8, Tiled>(&input, TILE),
        (1, true) => construct::<Rgba8Srgb, Tiled>(&input, TILE),
        (2, true) => construct::<R8, Tiled>(&input, TILE),
        (3, true) => construct::<Rgba32F, Tiled>(&input, TILE),
        (_, true) => construct::<R32F, Tiled>(&input, TILE),
        (0, false) => construct::<Rgba8, Linear>(&input, 1),
        (1, false) => construct::<Rgba8Srgb, Linear>(&input, 1),
        (2, false) => construct::<R8, Linear>(&input, 1),
        (3, false) => construct::<Rgba32F, Linear>(&input, 1),
        (_, false) => construct::<R32F, Linear>(&input, 1),
    }
}

#[derive(Arbitrary, Debug, Clone, Copy)]
struct Query {
    u: f32,
    v: f32,
    lod: f32,
    ddx: [f32; 2],
    ddy: [f32; 2],
}

#[derive(Arbitrary, Debug)]
struct SamplingInput {
    format: u8,
    tiled: bool,
    width: u8,
    height: u8,
    texel_bytes: Vec<u8>,
    mag_nearest: bool,
    min_nearest: bool,
    mip: u8,
    wrap_u: u8,
    wrap_v: u8,
    border: [f32; 4],
    max_anisotropy: f32,
    ewa: bool,
    lod_bias: f32,
    min_lod: f32,
    max_lod: f32,
    offset: [i8; 2],
    gather_component: u8,
    queries: Vec<Query>,
}

const WRAPS: [Wrap; 5] =
    [Wrap::Repeat, Wrap::MirroredRepeat, Wrap::ClampToEdge, Wrap::ClampToBorder, Wrap::MirrorClampToEdge];

/// A texel from bytes with its values in [0, 1] (spec section 8, item 8's data range).
trait UnitTexel: Texel {
    fn from_bytes(bytes: [u8; 4]) -> Self;
}
impl UnitTexel for Rgba8 {
    fn from_bytes(b: [u8; 4]) -> Self {
        Rgba8(b)
    }
}
impl UnitTexel for Rgba8Srgb {
    fn from_bytes(b: [u8; 4]) -> Self {
        Rgba8Srgb(b)
    }
}
impl UnitTexel for R8 {
    fn from_bytes(b: [u8; 4]) -> Self {
        R8(b[0])
    }
}
impl UnitTexel for Rgba32F {
    fn from_bytes(b: [u8; 4]) -> Self {
        Rgba32F(b.map(|c| f32::from(c) / 255.0))
    }
}
impl UnitTexel for R32F {
    fn from_bytes(b: [u8; 4]) -> Self {
        R32F(f32::from(b[0]) / 255.0)
    }
}
/// The further formats, encoded from the bytes as unit values.
macro_rules! unit_texel_by_from_linear {
    ($($name:ident),*) => {$(
        impl UnitTexel for $name {
            fn from_bytes(b: [u8; 4]) -> Self {
                $name::from_linear(b.map(|c| f32::from(c) / 255.0))
            }
        }
    )*};
}
unit_texel_by_from_linear!(Bgra8, Bgra8Srgb, Rg8, R16, Rgb565, Rgba4444, Rgba5551, Rgb10a2, Rgba16F, D16, D32F);

fn sample_all<T: UnitTexel, L: Layout>(input: &SamplingInput) {
    let (w, h) = (1 + u32::from(input.width % 24), 1 + u32::from(input.height % 24));
    let bytes = &input.texel_bytes;
    let base: Vec<T> = (0..(w * h) as usize)
        .map(|k| {
            T::from_bytes(core::array::from_fn(|c| bytes.get((4 * k + c) % bytes.len().max(1)).copied().unwrap_or(0)))
        })
        .collect();
    let mut storage = vec![T::zeroed(); chain_len(w, h, 1 << L::TILE_LOG2)];
    let texture = Texture::<T, L>::build_with_layout(&base, w, h, w as usize, &mut storage, BuildOptions::default())
        .expect("valid");
    let filter = |nearest: bool| if nearest { Filter::Nearest } else { Filter::Linear };
    let mip = [MipMode::None, MipMode::Nearest, MipMode::Linear][usize::from(input.mip % 3)];
    let sampler = |border: [f32; 4]| {
        Sampler::new(filter(input.mag_nearest), filter(input.min_nearest), mip)
            .with_wrap(WRAPS[usize::from(input.wrap_u % 5)], WRAPS[usize::from(input.wrap_v % 5)])
            .with_border(border)
            .with_max_anisotropy(input.max_anisotropy)
            .with_anisotropy(if input.ewa { Anisotropy::Ewa } else { Anisotropy::Footprint })
            .with_lod_bias(input.lod_bias)
            .with_lod_range(input.min_lod, input.max_lod)
            .with_offset(input.offset.map(i32::from))
    };
    // The main check: a border in [-4, 4], so every value read is within 4
    // of 0 and the tolerance is that of f32 blending on such data.
    let bounded = input.border.map(|b| b.clamp(-BOUNDED_BORDER, BOUNDED_BORDER));
    sample_with(&texture, &sampler(bounded), input, w, h, 1e-5 * BOUNDED_BORDER);
    // Extreme border colours (up to MAX_BORDER) on their own: the results
    // that blend one are as exact as f32 is at its magnitude.
    if input.border.iter().any(|b| b.abs() > BOUNDED_BORDER) {
        let extreme = sampler(input.border);
        let scale = extreme.border().iter().fold(1.0f32, |m, b| m.max(b.abs()));
        sample_with(&texture, &extreme, input, w, h, 1e-5 * scale);
    }
    // GPU precision on the 8-bit formats: within 1/255 of the reference
    // (plus the sRGB table's 1/8190), the border clamped to [0, 1] as the
    // mode stores it.
    if T::GPU8_MAX.is_some() {
        let gpu = sampler(input.border.map(|b| b.clamp(0.0, 1.0))).with_precision(Precision::Gpu8);
        sample_with(&texture, &gpu, input, w, h, 1.0 / 255.0 + 1.0 / 8190.0 + 1e-6);
    }
}

/// Vulkan's wrap of an integer texel index (`None`: the border), written
/// here from the spec, not the crate's.
fn wrap_index(mode: Wrap, i: i64, n: i64) -> Option<i64> {
    let mirror = |a: i64| if a >= 0 { a } else { -(1 + a) };
    match mode {
        Wrap::Repeat => Some(i.rem_euclid(n)),
        Wrap::MirroredRepeat => Some((n - 1) - mirror(i.rem_euclid(2 * n) - n)),
        Wrap::ClampToEdge => Some(i.clamp(0, n - 1)),
        Wrap::ClampToBorder => (0..n).contains(&i).then_some(i),
        Wrap::MirrorClampToEdge => Some(mirror(i).clamp(0, n - 1)),
    }
}

/// Compare-then-filter (spec section 13): each texel's first channel
/// compared with the reference depth `q.lod` (clamped to [0, 1] for unorm
/// formats), the border's red alike, into an R32F chain of 0s and 1s,
/// filtered by the plain reference: at LOD 0 (`sample_compare`) and from
/// the query's derivatives (`sample_compare_grad`).
fn compare_then_filter<T: Texel, L: Layout>(texture: &Texture<'_, T, L>, sampler: &Sampler, q: &Query) -> (f32, f32) {
    let lit = |depth: f32| lit_by_hand::<T>(sampler.compare_op(), q.lod, depth);
    let level0 = *texture.geometry().level(0).expect("level 0");
    let (w, h) = (level0.width, level0.height);
    let geometry = Geometry::new::<Linear>(w, h).expect("valid size");
    let mut chain = vec![R32F(0.0); geometry.len()];
    for (k, level) in geometry.levels().iter().enumerate() {
        for y in 0..level.height {
            for x in 0..level.width {
                let depth = texture.texel(k, x, y).expect("inside").to_linear()[0];
                chain[Linear::texel_index(level, x, y)] = R32F(lit(depth));
            }
        }
    }
    let lit_chain = Texture::<R32F, Linear>::from_levels_with_layout(&chain, w, h).expect("sized");
    let on_lit = sampler.with_border([lit(sampler.border()[0]), 0.0, 0.0, 1.0]);
    (
        reference::sample(&on_lit, &lit_chain, q.u, q.v)[0],
        reference::sample_grad(&on_lit, &lit_chain, q.u, q.v, q.ddx, q.ddy)[0],
    )
}

/// One comparison (spec section 13): 1 where `reference op depth` holds,
/// the reference clamped to [0, 1] for unorm formats (NaN kept); written
/// here, not the crate's `CompareOp::passes`.
fn lit_by_hand<T: Texel>(op: CompareOp, reference: f32, depth: f32) -> f32 {
    let r = if T::UNIT_RANGE && !reference.is_nan() { reference.clamp(0.0, 1.0) } else { reference };
    let passes = match op {
        CompareOp::Never => false,
        CompareOp::Less => r < depth,
        CompareOp::Equal => r == depth,
        CompareOp::LessOrEqual => r <= depth,
        CompareOp::Greater => r > depth,
        CompareOp::NotEqual => r != depth,
        CompareOp::GreaterOrEqual => r >= depth,
        CompareOp::Always => true,
    };
    if passes { 1.0 } else { 0.0 }
}

/// Border channels of the main sampling check lie within this of 0.
const BOUNDED_BORDER: f32 = 4.0;

/// Every entry point against the reference within `tolerance`, and inside the
/// convex hull of the chain and the border (the fuzz target's coarse hull;
/// tests/suite/oracles.rs holds the footprint's own).
fn sample_with<T: UnitTexel, L: Layout>(
    texture: &Texture<'_, T, L>,
    sampler: &Sampler,
    input: &SamplingInput,
    w: u32,
    h: u32,
    tolerance: f32,
) {
    let sampler = *sampler;
    let texture = *texture;
    // The convex hull: every texel of every level, plus a reachable border.
    let (mut low, mut high) = ([f32::INFINITY; 4], [f32::NEG_INFINITY; 4]);
    let mut widen = |c: [f32; 4]| {
        for k in 0..4 {
            low[k] = low[k].min(c[k]);
            high[k] = high[k].max(c[k]);
        }
    };
    for (k, level) in texture.geometry().levels().iter().enumerate() {
        for y in 0..level.height {
            for x in 0..level.width {
                widen(texture.texel(k, x, y).expect("in range").to_linear());
            }
        }
    }
    let (wu, wv) = sampler.wrap();
    if wu == Wrap::ClampToBorder || wv == Wrap::ClampToBorder {
        widen(sampler.border());
    }
    let check = |fast: [f32; 4], spec: [f32; 4], what: &str, q: &Query| {
        for k in 0..4 {
            assert!(fast[k].is_finite(), "{what}: not finite {fast:?} at {q:?}");
            assert!(
                fast[k] >= low[k] - tolerance && fast[k] <= high[k] + tolerance,
                "{what}: {fast:?} outside hull at {q:?}"
            );
            assert!(
                (fast[k] - spec[k]).abs() <= tolerance,
                "{what}: fast {fast:?} vs reference {spec:?} at {q:?} with {sampler:?}"
            );
        }
    };
    let queries = &input.queries[..input.queries.len().min(24)];
    for q in queries {
        let (s, t) = (&sampler, &texture);
        check(s.sample(t, [q.u, q.v], Lod::Base), reference::sample(s, t, q.u, q.v), "sample", q);
        check(s.sample(t, [q.u, q.v], Lod::At(q.lod)), reference::sample_lod(s, t, q.u, q.v, q.lod), "sample_lod", q);
        check(
            s.sample(t, [q.u, q.v], Lod::Grad(q.ddx, q.ddy)),
            reference::sample_grad(s, t, q.u, q.v, q.ddx, q.ddy),
            "sample_grad",
            q,
        );
        let (x, y) = (q.u, q.v);
        let (u, v) = ((x + 0.5) / w as f32, (y + 0.5) / h as f32);
        check(s.sample(t, (t).to_uv([x, y]), Lod::Base), reference::sample(s, t, u, v), "sample_texel", q);
        check(
            s.sample(t, (t).to_uv([x, y]), Lod::At(q.lod)),
            reference::sample_lod(s, t, u, v, q.lod),
            "sample_texel_lod",
            q,
        );
        let (dx, dy) = ([q.ddx[0] / w as f32, q.ddx[1] / h as f32], [q.ddy[0] / w as f32, q.ddy[1] / h as f32]);
        check(
            s.sample(t, (t).to_uv([x, y]), Lod::Grad((t).to_uv_derivative(q.ddx), (t).to_uv_derivative(q.ddy))),
            reference::sample_grad(s, t, u, v, dx, dy),
            "sample_texel_grad",
            q,
        );
    }
    let uv: Vec<[f32; 2]> = queries.iter().map(|q| [q.u, q.v]).collect();
    let lod: Vec<f32> = queries.iter().map(|q| q.lod).collect();
    let ddx: Vec<[f32; 2]> = queries.iter().map(|q| q.ddx).collect();
    let ddy: Vec<[f32; 2]> = queries.iter().map(|q| q.ddy).collect();
    let mut out = vec![[0.0f32; 4]; queries.len()];
    sampler.sample_batch(&texture, &uv, Lods::Base, &mut out).expect("lengths match");
    for (q, got) in queries.iter().zip(&out) {
        check(*got, reference::sample(&sampler, &texture, q.u, q.v), "sample_batch", q);
    }
    sampler.sample_batch(&texture, &uv, Lods::PerSample(&lod), &mut out).expect("lengths match");
    for (q, got) in queries.iter().zip(&out) {
        check(*got, reference::sample_lod(&sampler, &texture, q.u, q.v, q.lod), "sample_lod_batch", q);
    }
    sampler.sample_batch(&texture, &uv, Lods::Grad(&ddx, &ddy), &mut out).expect("lengths match");
    for (q, got) in queries.iter().zip(&out) {
        check(*got, reference::sample_grad(&sampler, &texture, q.u, q.v, q.ddx, q.ddy), "sample_grad_batch", q);
    }
    // Gather: the batch, the single call and the reference equal the four
    // footprint texels read here (spec section 12: level 0, Vulkan's order
    // i0j1 i1j1 i1j0 i0j0, each wrapped by the rule written below), where
    // the footprint is not within rounding of a texel boundary.
    let component = usize::from(input.gather_component);
    sampler.gather_batch(&texture, &uv, component, &mut out).expect("lengths match");
    let level0 = *texture.geometry().level(0).expect("level 0");
    let [dx, dy] = sampler.offset();
    let (wrap_u, wrap_v) = sampler.wrap();
    let read = |i: i64, j: i64| -> [f32; 4] {
        match (wrap_index(wrap_u, i, i64::from(w)), wrap_index(wrap_v, j, i64::from(h))) {
            // Wrapped into the level: the casts are exact.
            (Some(x), Some(y)) => texture.texel(0, x as u32, y as u32).expect("inside").to_linear(),
            _ => sampler.border(),
        }
    };
    // The four texels of a query's footprint in gather order, unless it is
    // within rounding of a texel boundary.
    let footprint = |q: &Query| -> Option<[[f32; 4]; 4]> {
        let position = |u: f32, n: u32| {
            let x = if u.is_nan() { 0.0 } else { f64::from(u) * f64::from(n) - 0.5 };
            x.clamp(-16_777_216.0, 16_777_216.0)
        };
        let (x, y) = (position(q.u, level0.width), position(q.v, level0.height));
        // Within rounding: the sampler's f32 `u w - 0.5` is off the exact
        // value by up to about 2^-23 |c| (two roundings), which at a
        // million texels is 1/16 texel (found by the fuzzer at y = -2^20 -
        // 1/16, where f32 rounds to -2^20 and the floor moves a row).
        let near = |c: f64| (c - c.round()).abs() < 1e-3f64.max(c.abs() / 4_194_304.0);
        // Past 2^22 texels the sampler's f32 texel space (u w - 0.5) no
        // longer holds the half texel, so its footprint is not this exact
        // one (such queries are still held to the reference above).
        let exact = |c: f64| c.abs() < 4_194_304.0;
        if near(x) || near(y) || !exact(x) || !exact(y) {
            return None;
        }
        let (i0, j0) = (x.floor() as i64 + i64::from(dx), y.floor() as i64 + i64::from(dy));
        Some([read(i0, j0 + 1), read(i0 + 1, j0 + 1), read(i0 + 1, j0), read(i0, j0)])
    };
    for (q, got) in queries.iter().zip(&out) {
        let single = sampler.gather(&texture, [q.u, q.v], component);
        assert!(got.map(f32::to_bits) == single.map(f32::to_bits), "gather_batch {got:?} vs {single:?} at {q:?}");
        assert!(got.iter().all(|x| x.is_finite()), "gather {got:?} at {q:?}");
        let spec = reference::gather(&sampler, &texture, q.u, q.v, component);
        assert!(spec.map(f32::to_bits) == single.map(f32::to_bits), "gather {single:?} vs reference {spec:?}");
        if let Some(texels) = footprint(q) {
            let by_hand = texels.map(|t| t[component.min(3)]);
            assert!(
                got.map(f32::to_bits) == by_hand.map(f32::to_bits),
                "gather {got:?} vs texels {by_hand:?} at {q:?}"
            );
        }
    }
    // Depth comparison (the LOD as the reference depth): the batches within
    // the tolerance of the compare-then-filter reference, in [0, 1].
    let compared = sampler.with_compare(CompareOp::ALL[usize::from(input.gather_component) % 8]);
    let mut lit = vec![0.0f32; queries.len()];
    compared.compare_batch(&texture, &uv, &lod, Lods::Base, &mut lit).expect("lengths match");
    compared.gather_compare_batch(&texture, &uv, &lod, &mut out).expect("lengths match");
    for ((q, got), gathered) in queries.iter().zip(&lit).zip(&out) {
        // Compare-then-filter, done here: an R32F chain of this texture's
        // 0/1 comparisons (every level), filtered by the plain reference.
        let (at_zero, from_grad) = compare_then_filter(&texture, &compared, q);
        let single = compared.compare(&texture, [q.u, q.v], q.lod, Lod::Base);
        assert!(
            (0.0..=1.0).contains(got) && (got - single).abs() <= tolerance.max(1e-5),
            "compare {got} vs {single} at {q:?}"
        );
        assert!((single - at_zero).abs() <= 1e-5, "compare {single} vs compare-then-filter {at_zero} at {q:?}");
        let single_gather = compared.gather_compare(&texture, [q.u, q.v], q.lod);
        assert!(
            gathered.map(f32::to_bits) == single_gather.map(f32::to_bits),
            "gather_compare_batch {gathered:?} vs gather_compare {single_gather:?}"
        );
        // The four footprint texels read here, each compared by hand.
        if let Some(texels) = footprint(q) {
            let by_hand = texels.map(|t| lit_by_hand::<T>(compared.compare_op(), q.lod, t[0]));
            assert!(
                gathered.map(f32::to_bits) == by_hand.map(f32::to_bits),
                "gather_compare {gathered:?} vs the texels compared here {by_hand:?} at {q:?}"
            );
        }
        let lod_value = compared.compare(&texture, [q.u, q.v], q.lod, Lod::Grad(q.ddx, q.ddy));
        assert!((0.0..=1.0).contains(&lod_value), "compare_grad {lod_value} at {q:?}");
        assert!(
            (lod_value - from_grad).abs() <= 1e-5,
            "compare_grad {lod_value} vs compare-then-filter {from_grad} at {q:?}"
        );
    }
    // Fetch: a level of the texture (one past the last now and then) and
    // coordinates inside it mostly (outside for a query's negative LOD),
    // against the stored texel read here, moved by the offset; zero outside.
    // At most 17 levels: the casts are exact.
    let levels = texture.level_count() as u32;
    let level = u32::from(input.mip) % (levels + 1);
    let size = texture.geometry().level(level as usize).map_or((1, 1), |l| (l.width, l.height));
    let xy: Vec<[i32; 2]> = queries
        .iter()
        .map(|q| {
            let inside = |c: f32, n: u32| (c.abs().fract() * n as f32) as i32;
            if q.lod < 0.0 { [q.u as i32, q.v as i32] } else { [inside(q.u, size.0), inside(q.v, size.1)] }
        })
        .collect();
    sampler.fetch_batch(&texture, &xy, level, &mut out).expect("lengths match");
    for (p, got) in xy.iter().zip(&out) {
        let single = reference::fetch(&sampler, &texture, p[0], p[1], level);
        assert!(got.map(f32::to_bits) == single.map(f32::to_bits), "fetch_batch {got:?} vs {single:?} at {p:?}");
        let (x, y) = (i64::from(p[0]) + i64::from(dx), i64::from(p[1]) + i64::from(dy));
        let stored = match (u32::try_from(x), u32::try_from(y)) {
            (Ok(x), Ok(y)) => texture.texel(level as usize, x, y).map_or([0.0; 4], |t| t.to_linear()),
            _ => [0.0; 4],
        };
        assert!(got.map(f32::to_bits) == stored.map(f32::to_bits), "fetch {got:?} vs stored {stored:?} at {p:?}");
    }
    // Quads of four consecutive queries (and one more of the queries
    // rotated, so each query is also a quad's first pixel): one at a time,
    // and all of them as one batch.
    let quads: Vec<[[f32; 2]; 4]> = (0..queries.len())
        .map(|i| [0, 1, 2, 3].map(|k| queries[(i + k) % queries.len()]).map(|q| [q.u, q.v]))
        .collect();
    let mut by_batch = vec![[[0.0f32; 4]; 4]; quads.len()];
    sampler.quad_batch(&texture, &quads, &mut by_batch).expect("lengths match");
    for (i, uv) in quads.iter().enumerate() {
        let uv = *uv;
        let ddx = [uv[1][0] - uv[0][0], uv[1][1] - uv[0][1]];
        let ddy = [uv[2][0] - uv[0][0], uv[2][1] - uv[0][1]];
        let got = sampler.quad(&texture, uv);
        assert!(
            bytemuck::cast_slice::<_, u32>(&got) == bytemuck::cast_slice::<_, u32>(&by_batch[i]),
            "sample_quad_batch {:?} vs sample_quad {got:?} at {uv:?}",
            by_batch[i]
        );
        let quad = [0, 1, 2, 3].map(|k| queries[(i + k) % queries.len()]);
        for k in 0..4 {
            check(
                got[k],
                reference::sample_grad(&sampler, &texture, uv[k][0], uv[k][1], ddx, ddy),
                "sample_quad",
                &quad[k],
            );
        }
    }
}

/// Finite, inside `[low, high]` widened by `tolerance`, and within
/// `tolerance` of the reference, channel by channel.
fn check_against(fast: [f32; 4], spec: [f32; 4], hull: ([f32; 4], [f32; 4]), tolerance: f32, what: &str) {
    for k in 0..4 {
        assert!(fast[k].is_finite(), "{what}: not finite {fast:?}");
        assert!(fast[k] >= hull.0[k] - tolerance && fast[k] <= hull.1[k] + tolerance, "{what}: {fast:?} outside hull");
        assert!((fast[k] - spec[k]).abs() <= tolerance, "{what}: fast {fast:?} vs reference {spec:?}");
    }
}

/// The hull of a set of texels (and the border when it can be read).
fn hull_of(texels: impl Iterator<Item = [f32; 4]>, border: Option<[f32; 4]>) -> ([f32; 4], [f32; 4]) {
    let (mut low, mut high) = ([f32::INFINITY; 4], [f32::NEG_INFINITY; 4]);
    for c in texels.chain(border) {
        for k in 0..4 {
            low[k] = low[k].min(c[k]);
            high[k] = high[k].max(c[k]);
        }
    }
    (low, high)
}

/// Arrays, cube maps and volumes (spec sections 14 to 16), from the same
/// input: every entry point and batch against the reference and the hull.
/// The queries' `lod` doubles as the layer coordinate (arrays), the third
/// direction component (cubes) and `w` (volumes).
fn sample_kinds<T: UnitTexel, L: Layout>(input: &SamplingInput, kind: u8) {
    let (w, h) = (1 + u32::from(input.width % 12), 1 + u32::from(input.height % 12));
    let bytes = &input.texel_bytes;
    let texels = |n: u32| -> Vec<T> {
        (0..n as usize)
            .map(|k| {
                T::from_bytes(core::array::from_fn(|c| {
                    bytes.get((4 * k + c) % bytes.len().max(1)).copied().unwrap_or(0)
                }))
            })
            .collect()
    };
    let filter = |nearest: bool| if nearest { Filter::Nearest } else { Filter::Linear };
    let mip = [MipMode::None, MipMode::Nearest, MipMode::Linear][usize::from(input.mip % 3)];
    let border = input.border.map(|b| b.clamp(-BOUNDED_BORDER, BOUNDED_BORDER));
    let sampler = Sampler::new(filter(input.mag_nearest), filter(input.min_nearest), mip)
        .with_wrap(WRAPS[usize::from(input.wrap_u % 5)], WRAPS[usize::from(input.wrap_v % 5)])
        .with_wrap_w(WRAPS[usize::from(input.gather_component % 5)])
        .with_border(border)
        .with_max_anisotropy(input.max_anisotropy)
        .with_anisotropy(if input.ewa { Anisotropy::Ewa } else { Anisotropy::Footprint })
        .with_lod_bias(input.lod_bias)
        .with_lod_range(input.min_lod, input.max_lod)
        .with_offset(input.offset.map(i32::from))
        .with_offset_w(i32::from(input.offset[0] / 2));
    let tolerance = 1e-5 * BOUNDED_BORDER;
    let queries = &input.queries;
    let n = queries.len();
    let mut out = vec![[0.0; 4]; n];
    match kind {
        1 => {
            let layers = 1 + u32::from(input.format / 64 % 4);
            let base = texels(w * h * layers);
            let mut storage = vec![T::zeroed(); chain_len(w, h, 1 << L::TILE_LOG2) * layers as usize];
            let array = TextureArray::<T, L>::build_with_layout(
                &base,
                w,
                h,
                layers,
                w as usize,
                &mut storage,
                BuildOptions::default(),
            )
            .expect("valid");
            let hull = hull_of(array.texels().iter().map(|t| t.to_linear()), Some(sampler.border()));
            let uv: Vec<[f32; 2]> = queries.iter().map(|q| [q.u, q.v]).collect();
            let coordinate: Vec<f32> = queries.iter().map(|q| q.lod).collect();
            let lods: Vec<f32> = queries.iter().map(|q| q.ddx[0]).collect();
            let (ddx, ddy): (Vec<[f32; 2]>, Vec<[f32; 2]>) = queries.iter().map(|q| (q.ddx, q.ddy)).unzip();
            sampler.sample_batch(&array, &layered(&uv, &coordinate), Lods::Base, &mut out).expect("lengths");
            for k in 0..n {
                let layer = array.layer_at(coordinate[k]);
                let spec = reference::sample(&sampler, &layer, uv[k][0], uv[k][1]);
                check_against(out[k], spec, hull, tolerance, "array batch");
            }
            sampler
                .sample_batch(&array, &layered(&uv, &coordinate), Lods::PerSample(&lods), &mut out)
                .expect("lengths");
            for k in 0..n {
                let layer = array.layer_at(coordinate[k]);
                check_against(
                    out[k],
                    reference::sample_lod(&sampler, &layer, uv[k][0], uv[k][1], lods[k]),
                    hull,
                    tolerance,
                    "array lod",
                );
            }
            sampler
                .sample_batch(&array, &layered(&uv, &coordinate), Lods::Grad(&ddx, &ddy), &mut out)
                .expect("lengths");
            for k in 0..n {
                let layer = array.layer_at(coordinate[k]);
                let spec = reference::sample_grad(&sampler, &layer, uv[k][0], uv[k][1], ddx[k], ddy[k]);
                check_against(out[k], spec, hull, tolerance, "array grad");
            }
            // Depth comparison, gathers and fetches: the layer's reference.
            let coords = layered(&uv, &coordinate);
            let references: Vec<f32> = queries.iter().map(|q| q.ddy[0]).collect();
            let mut lit = vec![0.0; n];
            sampler.compare_batch(&array, &coords, &references, Lods::PerSample(&lods), &mut lit).expect("lengths");
            let mut gathered = vec![[0.0; 4]; n];
            sampler.gather_batch(&array, &coords, usize::from(input.gather_component), &mut gathered).expect("lengths");
            let texels: Vec<[i32; 3]> = queries.iter().map(|q| [q.u as i32, q.v as i32, q.lod as i32]).collect();
            let mut fetched = vec![[0.0; 4]; n];
            sampler.fetch_batch(&array, &texels, u32::from(input.mip % 4), &mut fetched).expect("lengths");
            for k in 0..n {
                let layer = array.layer_at(coordinate[k]);
                let compared = reference::Compared::new(&layer, sampler.compare_op(), references[k]);
                let spec = reference::sample_lod(&sampler, &compared, uv[k][0], uv[k][1], lods[k])[0];
                assert!((lit[k] - spec).abs() <= 1e-5 && (0.0..=1.0).contains(&lit[k]), "array compare");
                let spec = reference::gather(&sampler, &layer, uv[k][0], uv[k][1], usize::from(input.gather_component));
                assert_eq!(gathered[k].map(f32::to_bits), spec.map(f32::to_bits), "array gather");
                let [x, y, l] = texels[k];
                let spec = match u32::try_from(l).ok().and_then(|l| array.layer(l)) {
                    Some(layer) => reference::fetch(&sampler, &layer, x, y, u32::from(input.mip % 4)),
                    None => [0.0; 4],
                };
                assert_eq!(fetched[k].map(f32::to_bits), spec.map(f32::to_bits), "array fetch");
            }
        }
        2 => {
            let base = texels(w * w * 6);
            let mut storage = vec![T::zeroed(); chain_len(w, w, 1 << L::TILE_LOG2) * 6];
            let cube =
                CubeTexture::<T, L>::build_with_layout(&base, w, 1, w as usize, &mut storage, BuildOptions::default())
                    .expect("valid");
            // Seamless filtering reads no border: the hull is the texels'.
            let hull = hull_of(cube.as_array().texels().iter().map(|t| t.to_linear()), None);
            let dirs: Vec<[f32; 3]> = queries.iter().map(|q| [q.u, q.v, q.lod]).collect();
            let ddx: Vec<[f32; 3]> = queries.iter().map(|q| [q.ddx[0], q.ddx[1], q.ddy[0]]).collect();
            let ddy: Vec<[f32; 3]> = queries.iter().map(|q| [q.ddy[1], q.ddx[0], q.ddy[0]]).collect();
            let lods: Vec<f32> = queries.iter().map(|q| q.ddy[1]).collect();
            sampler.sample_batch(&cube, &dirs, Lods::Base, &mut out).expect("lengths");
            for k in 0..n {
                let spec = reference::sample_cube(&sampler, &cube, dirs[k]);
                check_against(out[k], spec, hull, tolerance, "cube batch");
                check_against(sampler.sample(&cube, dirs[k], Lod::Base), spec, hull, tolerance, "cube");
            }
            sampler.sample_batch(&cube, &dirs, Lods::PerSample(&lods), &mut out).expect("lengths");
            for k in 0..n {
                let spec = reference::sample_cube_lod(&sampler, &cube, dirs[k], lods[k]);
                check_against(out[k], spec, hull, tolerance, "cube lod batch");
                check_against(sampler.sample(&cube, dirs[k], Lod::At(lods[k])), spec, hull, tolerance, "cube lod");
            }
            sampler.sample_batch(&cube, &dirs, Lods::Grad(&ddx, &ddy), &mut out).expect("lengths");
            for k in 0..n {
                let spec = reference::sample_cube_grad(&sampler, &cube, dirs[k], ddx[k], ddy[k]);
                check_against(out[k], spec, hull, tolerance, "cube grad batch");
                let single = sampler.sample(&cube, dirs[k], Lod::Grad(ddx[k], ddy[k]));
                check_against(single, spec, hull, tolerance, "cube grad");
            }
            // Point-light shadows and seamless gathers: batches as the single
            // forms, comparisons in [0, 1].
            let references: Vec<f32> = queries.iter().map(|q| q.ddy[0]).collect();
            let mut lit = vec![0.0; n];
            sampler.compare_batch(&cube, &dirs, &references, Lods::Grad(&ddx, &ddy), &mut lit).expect("lengths");
            sampler.gather_compare_batch(&cube, &dirs, &references, &mut out).expect("lengths");
            for k in 0..n {
                let single = sampler.compare(&cube, dirs[k], references[k], Lod::Grad(ddx[k], ddy[k]));
                assert!(lit[k].to_bits() == single.to_bits() && (0.0..=1.0).contains(&single), "cube compare");
                let spec = reference::gather_cube(&sampler, &cube, dirs[k], 0, Some(references[k]));
                assert_eq!(out[k].map(f32::to_bits), spec.map(f32::to_bits), "cube gather compare");
                assert!(spec.iter().all(|c| (0.0..=1.0).contains(c)), "cube gather compare in [0, 1]");
            }
        }
        _ => {
            let d = 1 + u32::from(input.format / 64 % 8);
            let base = texels(w * h * d);
            let mut storage = vec![T::zeroed(); volume_len(w, h, d, 1 << L::TILE_LOG2)];
            let volume =
                Volume::<T, L>::build_with_layout(&base, w, h, d, w as usize, &mut storage, BuildOptions::default())
                    .expect("valid");
            let hull = hull_of(volume.texels().iter().map(|t| t.to_linear()), Some(sampler.border()));
            let uvw: Vec<[f32; 3]> = queries.iter().map(|q| [q.u, q.v, q.lod]).collect();
            let lods: Vec<f32> = queries.iter().map(|q| q.ddx[0]).collect();
            sampler.sample_batch(&volume, &uvw, Lods::Base, &mut out).expect("lengths");
            for k in 0..n {
                let spec = reference::sample_volume(&sampler, &volume, uvw[k]);
                check_against(out[k], spec, hull, tolerance, "volume batch");
                check_against(sampler.sample(&volume, uvw[k], Lod::Base), spec, hull, tolerance, "volume");
            }
            let (ddx, ddy): (Vec<[f32; 3]>, Vec<[f32; 3]>) =
                queries.iter().map(|q| ([q.ddx[0], q.ddx[1], q.ddy[0]], [q.ddy[1], q.ddy[0], q.ddx[1]])).unzip();
            sampler.sample_batch(&volume, &uvw, Lods::Grad(&ddx, &ddy), &mut out).expect("lengths");
            for k in 0..n {
                let spec = reference::sample_volume_grad(&sampler, &volume, uvw[k], ddx[k], ddy[k]);
                check_against(out[k], spec, hull, tolerance, "volume grad batch");
            }
            sampler.sample_batch(&volume, &uvw, Lods::PerSample(&lods), &mut out).expect("lengths");
            for k in 0..n {
                let spec = reference::sample_volume_lod(&sampler, &volume, uvw[k], lods[k]);
                check_against(out[k], spec, hull, tolerance, "volume lod batch");
                let q = &queries[k];
                let (ddx, ddy) = ([q.ddx[0], q.ddx[1], q.ddy[0]], [q.ddy[1], q.ddy[0], q.ddx[1]]);
                let spec = reference::sample_volume_grad(&sampler, &volume, uvw[k], ddx, ddy);
                check_against(
                    sampler.sample(&volume, uvw[k], Lod::Grad(ddx, ddy)),
                    spec,
                    hull,
                    tolerance,
                    "volume grad",
                );
            }
            let texels: Vec<[i32; 3]> = queries.iter().map(|q| [q.u as i32, q.v as i32, q.lod as i32]).collect();
            sampler.fetch_batch(&volume, &texels, u32::from(input.mip % 4), &mut out).expect("lengths");
            for k in 0..n {
                let [x, y, z] = texels[k];
                let spec = reference::volume_fetch(&sampler, &volume, x, y, z, u32::from(input.mip % 4));
                assert_eq!(out[k].map(f32::to_bits), spec.map(f32::to_bits), "volume fetch");
            }
        }
    }
}

/// Fuzz target `sampling`.
pub fn check_sampling(data: &[u8]) {
    let Ok(input) = SamplingInput::arbitrary(&mut Unstructured::new(data)) else { return };
    // Bits 4 and 5 of the format byte pick an array, a cube map or a
    // volume instead of a 2D texture (two formats, both layouts).
    let kind = input.format / 16 % 4;
    if kind != 0 {
        match (input.format % 2, input.tiled) {
            (0, true) => sample_kinds::<Rgba8, Tiled>(&input, kind),
            (0, false) => sample_kinds::<Rgba8, Linear>(&input, kind),
            (_, true) => sample_kinds::<R32F, Tiled>(&input, kind),
            (_, false) => sample_kinds::<R32F, Linear>(&input, kind),
        }
        return;
    }
    // The first five formats on both layouts; the others, whose layout
    // addressing is the same code, on the default one (each instance of
    // `sample_all` is a large function to compile).
    match (input.format % 16, input.tiled) {
        (0, true) => sample_all::<Rgba8, Tiled>(&input),
        (0, false) => sample_all::<Rgba8, Linear>(&input),
        (1, true) => sample_all::<Rgba8Srgb, Tiled>(&input),
        (1, false) => sample_all::<Rgba8Srgb, Linear>(&input),
        (2, true) => sample_all::<R8, Tiled>(&input),
        (2, false) => sample_all::<R8, Linear>(&input),
        (3, true) => sample_all::<Rgba32F, Tiled>(&input),
        (3, false) => sample_all::<Rgba32F, Linear>(&input),
        (4, true) => sample_all::<R32F, Tiled>(&input),
        (4, false) => sample_all::<R32F, Linear>(&input),
        (5, _) => sample_all::<Bgra8, Tiled>(&input),
        (6, _) => sample_all::<Bgra8Srgb, Tiled>(&input),
        (7, _) => sample_all::<Rg8, Tiled>(&input),
        (8, _) => sample_all::<R16, Tiled>(&input),
        (9, _) => sample_all::<Rgb565, Tiled>(&input),
        (10, _) => sample_all::<Rgba4444, Tiled>(&input),
        (11, _) => sample_all::<Rgba5551, Tiled>(&input),
        (12, _) => sample_all::<Rgb10a2, Tiled>(&input),
        (13, _) => sample_all::<Rgba16F, Tiled>(&input),
        (14, _) => sample_all::<D16, Tiled>(&input),
        _ => sample_all::<D32F, Tiled>(&input),
    }
}

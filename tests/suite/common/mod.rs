//! Shared test helpers: texels from unit values, textures of every format,
//! and the convex hull of a chain.
#![allow(dead_code)]

use mipfilter::*;

pub mod entry_points;
pub mod oracle;
pub mod strategies;

#[allow(unused_imports)]
pub use entry_points::every_entry_point_matches_reference;

/// An array batch's coordinates `[u, v, layer]` from `uv` and `layers`
/// (as long as the shorter).
pub fn layered(uv: &[[f32; 2]], layers: &[f32]) -> Vec<[f32; 3]> {
    uv.iter().zip(layers).map(|(&[u, v], &layer)| [u, v, layer]).collect()
}

/// A format the tests can fill from unit-range values.
pub trait TestTexel: Texel + Default {
    const NAME: &'static str;
    /// The texel closest to linear-ish unit values `v` (8-bit: `round(v * 255)` bytes).
    fn from_unit(v: [f32; 4]) -> Self;
}

fn byte(x: f32) -> u8 {
    (x.clamp(0.0, 1.0) * 255.0).round() as u8
}

impl TestTexel for Rgba8 {
    const NAME: &'static str = "Rgba8";
    fn from_unit(v: [f32; 4]) -> Self {
        Rgba8(v.map(byte))
    }
}
impl TestTexel for Rgba8Srgb {
    const NAME: &'static str = "Rgba8Srgb";
    fn from_unit(v: [f32; 4]) -> Self {
        Rgba8Srgb(v.map(byte))
    }
}
impl TestTexel for R8 {
    const NAME: &'static str = "R8";
    fn from_unit(v: [f32; 4]) -> Self {
        R8(byte(v[0]))
    }
}
impl TestTexel for Rgba32F {
    const NAME: &'static str = "Rgba32F";
    fn from_unit(v: [f32; 4]) -> Self {
        Rgba32F(v)
    }
}
impl TestTexel for R32F {
    const NAME: &'static str = "R32F";
    fn from_unit(v: [f32; 4]) -> Self {
        R32F(v[0])
    }
}

/// The formats whose `from_linear` rounds unit values as tests want them.
macro_rules! test_texel_by_from_linear {
    ($($name:ident),*) => {$(
        impl TestTexel for $name {
            const NAME: &'static str = stringify!($name);
            fn from_unit(v: [f32; 4]) -> Self {
                $name::from_linear(v)
            }
        }
    )*};
}
test_texel_by_from_linear!(Rg8, R16, Rgb565, Rgba4444, Rgba5551, Rgb10a2, Rgba16F, Bgra8, D16, D32F);
impl TestTexel for Bgra8Srgb {
    const NAME: &'static str = "Bgra8Srgb";
    fn from_unit(v: [f32; 4]) -> Self {
        Bgra8Srgb(v.map(byte))
    }
}

/// A base image and its chain storage, owned.
pub struct Owned<T> {
    pub base: Vec<T>,
    pub storage: Vec<T>,
    pub width: u32,
    pub height: u32,
}

impl<T: TestTexel> Owned<T> {
    /// Base from a deterministic pseudo-random stream seeded by `seed`.
    pub fn random<L: Layout>(width: u32, height: u32, seed: u64) -> Self {
        let mut rng = SplitMix(seed);
        let base = (0..width as usize * height as usize)
            .map(|_| T::from_unit([rng.unit(), rng.unit(), rng.unit(), rng.unit()]))
            .collect();
        Self::from_base::<L>(base, width, height)
    }

    pub fn from_fn<L: Layout>(width: u32, height: u32, f: impl Fn(u32, u32) -> T) -> Self {
        let base = (0..height).flat_map(|y| (0..width).map(move |x| (x, y))).map(|(x, y)| f(x, y)).collect();
        Self::from_base::<L>(base, width, height)
    }

    pub fn from_base<L: Layout>(base: Vec<T>, width: u32, height: u32) -> Self {
        let len = Geometry::new::<L>(width, height).unwrap().len();
        Owned { base, storage: vec![T::default(); len], width, height }
    }

    pub fn build<L: Layout>(&mut self, options: BuildOptions) -> Texture<'_, T, L> {
        Texture::build_with_layout(&self.base, self.width, self.height, self.width as usize, &mut self.storage, options)
            .unwrap()
    }
}

/// Small deterministic generator (SplitMix64).
pub struct SplitMix(pub u64);
impl SplitMix {
    pub fn next(&mut self) -> u64 {
        self.0 = self.0.wrapping_add(0x9e37_79b9_7f4a_7c15);
        let mut z = self.0;
        z = (z ^ (z >> 30)).wrapping_mul(0xbf58_476d_1ce4_e5b9);
        z = (z ^ (z >> 27)).wrapping_mul(0x94d0_49bb_1331_11eb);
        z ^ (z >> 31)
    }
    pub fn unit(&mut self) -> f32 {
        (self.next() >> 40) as f32 / (1u64 << 24) as f32
    }
    pub fn below(&mut self, n: u32) -> u32 {
        (self.next() % u64::from(n)) as u32
    }
}

/// Per-channel [min, max] over every texel of every level, plus the border
/// colour when a wrap mode can read it.
pub fn hull<T: Texel, L: Layout>(texture: &Texture<'_, T, L>, sampler: &Sampler) -> ([f32; 4], [f32; 4]) {
    let mut low = [f32::INFINITY; 4];
    let mut high = [f32::NEG_INFINITY; 4];
    let mut add = |c: [f32; 4]| {
        for k in 0..4 {
            low[k] = low[k].min(c[k]);
            high[k] = high[k].max(c[k]);
        }
    };
    for (k, level) in texture.geometry().levels().iter().enumerate() {
        for y in 0..level.height {
            for x in 0..level.width {
                add(texture.texel(k, x, y).unwrap().to_linear());
            }
        }
    }
    let (wu, wv) = sampler.wrap();
    if wu == Wrap::ClampToBorder || wv == Wrap::ClampToBorder {
        add(sampler.border());
    }
    (low, high)
}

pub fn assert_in_hull(value: [f32; 4], hull: &([f32; 4], [f32; 4]), what: &str) {
    for c in 0..4 {
        assert!(value[c].is_finite(), "{what}: channel {c} not finite: {value:?}");
        assert!(
            value[c] >= hull.0[c] - 1e-6 && value[c] <= hull.1[c] + 1e-6,
            "{what}: channel {c} = {} outside [{}, {}]",
            value[c],
            hull.0[c],
            hull.1[c]
        );
    }
}

pub fn assert_close(a: [f32; 4], b: [f32; 4], tolerance: f32, what: &str) {
    for c in 0..4 {
        assert!((a[c] - b[c]).abs() <= tolerance, "{what}: channel {c}: {} vs {} (tolerance {tolerance})", a[c], b[c]);
    }
}

pub const WRAPS: [Wrap; 5] =
    [Wrap::Repeat, Wrap::MirroredRepeat, Wrap::ClampToEdge, Wrap::ClampToBorder, Wrap::MirrorClampToEdge];

/// A sampler covering every filter and mip mode, chosen by small integers.
pub fn sampler_from(choice: u32, wrap_u: usize, wrap_v: usize, border: [f32; 4], aniso: f32) -> Sampler {
    let filters = [Filter::Nearest, Filter::Linear];
    let mips = [MipMode::None, MipMode::Nearest, MipMode::Linear];
    let mag = filters[(choice % 2) as usize];
    let min = filters[(choice / 2 % 2) as usize];
    let mip = mips[(choice / 4 % 3) as usize];
    let mode = if choice / 12 % 4 == 3 { Anisotropy::Ewa } else { Anisotropy::Footprint };
    Sampler::new(mag, min, mip)
        .with_wrap(WRAPS[wrap_u % 5], WRAPS[wrap_v % 5])
        .with_border(border)
        .with_max_anisotropy(aniso)
        .with_anisotropy(mode)
}

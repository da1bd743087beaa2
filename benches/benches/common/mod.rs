//! Workloads shared by the benchmarks: textures and the screen-space access
//! patterns of the SIMD issue (magnified, rotated-minified, ground plane, and
//! uniformly random), as coordinate and derivative arrays.
#![allow(dead_code)]

use criterion::Criterion;
use std::time::Duration;

/// The benchmark screen is `SCREEN x SCREEN` samples.
pub const SCREEN: usize = 1024;

/// Criterion settings sized for a 2-core machine: a few seconds a benchmark.
pub fn criterion() -> Criterion {
    Criterion::default()
        .sample_size(10)
        .warm_up_time(Duration::from_millis(500))
        .measurement_time(Duration::from_secs(2))
        .configure_from_args()
}

/// Deterministic noise texels (SplitMix64).
pub fn noise(len: usize, seed: u64) -> Vec<[u8; 4]> {
    let mut state = seed;
    (0..len)
        .map(|_| {
            state = state.wrapping_add(0x9e37_79b9_7f4a_7c15);
            let mut z = state;
            z = (z ^ (z >> 30)).wrapping_mul(0xbf58_476d_1ce4_e5b9);
            z = (z ^ (z >> 27)).wrapping_mul(0x94d0_49bb_1331_11eb);
            (z ^ (z >> 31)).to_le_bytes()[..4].try_into().unwrap()
        })
        .collect()
}

/// One access pattern: a coordinate and its screen derivatives per pixel.
pub struct Pattern {
    pub name: &'static str,
    pub u: Vec<f32>,
    pub v: Vec<f32>,
    pub ddx: Vec<[f32; 2]>,
    pub ddy: Vec<[f32; 2]>,
}

impl Pattern {
    /// The coordinates as `[u, v]` pairs, the batch entry points' shape.
    pub fn uv(&self) -> Vec<[f32; 2]> {
        self.u.iter().zip(&self.v).map(|(&u, &v)| [u, v]).collect()
    }

    fn from_fn(name: &'static str, f: impl Fn(f32, f32) -> ([f32; 2], [f32; 2], [f32; 2])) -> Self {
        let mut p = Pattern { name, u: vec![], v: vec![], ddx: vec![], ddy: vec![] };
        for y in 0..SCREEN {
            for x in 0..SCREEN {
                let (uv, ddx, ddy) = f(x as f32 + 0.5, y as f32 + 0.5);
                p.u.push(uv[0]);
                p.v.push(uv[1]);
                p.ddx.push(ddx);
                p.ddy.push(ddy);
            }
        }
        p
    }

    /// About 4 screen pixels per texel: the screen shows 512x512 texels of a
    /// 1024 texture.
    pub fn magnified(texture: u32) -> Self {
        let step = 0.5 / texture as f32;
        Self::from_fn("magnified", |x, y| ([0.25 + x * step, 0.25 + y * step], [step, 0.0], [0.0, step]))
    }

    /// A quad rotated by 30 degrees and minified to about 2 texels a pixel;
    /// coordinates folded into [0, 1) so every implementation sees the same.
    pub fn rotated_minified(texture: u32) -> Self {
        let (sin, cos) = 30f32.to_radians().sin_cos();
        let scale = 2.0 / texture as f32;
        let centre = SCREEN as f32 / 2.0;
        Self::from_fn("rotated-minified", |x, y| {
            let (dx, dy) = (x - centre, y - centre);
            let u = 0.5 + (cos * dx - sin * dy) * scale;
            let v = 0.5 + (sin * dx + cos * dy) * scale;
            ([u.rem_euclid(1.0), v.rem_euclid(1.0)], [cos * scale, sin * scale], [-sin * scale, cos * scale])
        })
    }

    /// A ground plane from a camera 1 unit above it, horizon just above the
    /// screen: strongly anisotropic footprints in the distance. Derivatives
    /// from the perspective mapping.
    pub fn ground_plane(_texture: u32) -> Self {
        let horizon = -24.0f32;
        let focal = SCREEN as f32 / 2.0;
        let repeat = 0.125; // texture repeats per world unit
        Self::from_fn("ground-plane", |x, y| {
            let below = y - horizon;
            let depth = focal / below;
            let side = x - SCREEN as f32 / 2.0;
            let uv = [side / below * repeat, depth * repeat];
            let ddx = [repeat / below, 0.0];
            let ddy = [-side / (below * below) * repeat, -focal / (below * below) * repeat];
            (uv, ddx, ddy)
        })
    }

    /// A plane seen at a grazing angle, its horizon at the top edge of the
    /// screen, the texture stretched 16x along the view direction: the far
    /// half of the screen has footprints 16x anisotropic or more (16 taps,
    /// from the coarsest levels down to level 0), the near half 8x to 16x,
    /// slightly magnified at the bottom.
    pub fn grazing(_texture: u32) -> Self {
        let horizon = -0.5f32;
        let focal = SCREEN as f32 / 2.0;
        let (across, along) = (0.5f32, 8.0f32); // texture repeats per world unit
        Self::from_fn("grazing", |x, y| {
            let below = y - horizon;
            let depth = focal / below;
            let side = x - SCREEN as f32 / 2.0;
            let uv = [side / below * across, depth * along];
            let ddx = [across / below, 0.0];
            let ddy = [-side / (below * below) * across, -focal / (below * below) * along];
            (uv, ddx, ddy)
        })
    }

    /// [`Pattern::ground_plane`] with the camera turned 30 degrees about the
    /// vertical: the same footprints, but screen rows no longer run along
    /// texture rows (the axis-aligned plane is the one view where they do).
    pub fn ground_plane_turned(texture: u32) -> Self {
        let plane = Self::ground_plane(texture);
        let (sin, cos) = 30f32.to_radians().sin_cos();
        let turn = |p: [f32; 2]| [cos * p[0] - sin * p[1], sin * p[0] + cos * p[1]];
        let mut p = Pattern { name: "ground-plane-turned-30", u: vec![], v: vec![], ddx: vec![], ddy: vec![] };
        for i in 0..plane.len() {
            let [u, v] = turn([plane.u[i], plane.v[i]]);
            p.u.push(u);
            p.v.push(v);
            p.ddx.push(turn(plane.ddx[i]));
            p.ddy.push(turn(plane.ddy[i]));
        }
        p
    }

    /// Uniformly random coordinates in [0, 1) at the base level's footprint.
    pub fn random(texture: u32) -> Self {
        let bits = noise(SCREEN * SCREEN * 2, 99);
        let step = 1.0 / texture as f32;
        let mut k = 0;
        let mut p = Self::from_fn("random", |_, _| ([0.0, 0.0], [step, 0.0], [0.0, step]));
        for i in 0..SCREEN * SCREEN {
            p.u[i] = u32::from_le_bytes(bits[k]) as f32 / 4_294_967_296.0;
            p.v[i] = u32::from_le_bytes(bits[k + 1]) as f32 / 4_294_967_296.0;
            k += 2;
        }
        p
    }

    pub fn len(&self) -> usize {
        self.u.len()
    }
}

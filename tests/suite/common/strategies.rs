//! Proptest strategies shared by the property tests: sizes, coordinates,
//! LODs and derivatives that include far-away values, exact edges, NaN and
//! infinities, and samplers covering every filter, mip mode, wrap and method.

use super::sampler_from;
use mipfilter::Sampler;
use proptest::prelude::*;

/// Sizes with 1 and small odd values over-represented (1x1, 1xN, odd, non-square).
pub fn dimension() -> impl Strategy<Value = u32> {
    prop_oneof![Just(1u32), 1u32..=9, 1u32..=70]
}

pub fn coordinate() -> impl Strategy<Value = f32> {
    prop_oneof![
        6 => -0.25f32..1.25,
        1 => -1.0e3f32..1.0e3,
        1 => prop::sample::select(vec![0.0f32, 1.0, -1.0, 0.5, 1.0 - f32::EPSILON, f32::NAN, f32::INFINITY, f32::NEG_INFINITY, 1.0e30, -1.0e30, 2.0e7]),
    ]
}

pub fn lod_value() -> impl Strategy<Value = f32> {
    prop_oneof![
        6 => -2.0f32..10.0,
        1 => prop::sample::select(vec![0.0f32, 0.5, 1.0, 1.5, 2.0, 100.0, -1.0e6, f32::NAN, f32::INFINITY, f32::NEG_INFINITY]),
    ]
}

pub fn derivative() -> impl Strategy<Value = f32> {
    prop_oneof![
        6 => -0.3f32..0.3,
        1 => prop::sample::select(vec![0.0f32, 1.0e-30, -1.0e-30, 1.0e-7, 1.0e30, f32::NAN, f32::INFINITY, 5.0]),
    ]
}

/// Border colours, mostly in [0, 1], some outside it (reachable by 8-bit
/// textures only through the border, spec section 8, item 2).
pub fn border() -> impl Strategy<Value = [f32; 4]> {
    prop_oneof![
        3 => [0.0f32..=1.0, 0.0f32..=1.0, 0.0f32..=1.0, 0.0f32..=1.0],
        1 => [-2.0f32..3.0, -2.0f32..3.0, -2.0f32..3.0, -2.0f32..3.0],
    ]
}

/// Samplers over every filter, mip mode, wrap and anisotropy method, with
/// LOD biases and ranges that include negative values.
pub fn sampler() -> impl Strategy<Value = Sampler> {
    (
        0u32..48,
        0usize..5,
        0usize..5,
        border(),
        // The constants users pass (1 is `TRILINEAR`'s isotropic path) with
        // real probability, and anything between.
        prop_oneof![2 => 1.0f32..=16.0, 1 => Just(1.0f32), 1 => prop::sample::select(vec![2.0f32, 4.0, 8.0, 16.0])],
        prop_oneof![3 => -1.0f32..1.0, 1 => -4.0f32..4.0],
        prop_oneof![3 => 0.0f32..3.0, 1 => -3.0f32..0.0],
        prop_oneof![3 => 0.0f32..12.0, 1 => -2.0f32..2.0],
        // Constant texel offsets: mostly none; some past the -8..=7 clamp.
        prop_oneof![3 => Just([0, 0]), 1 => [-10i32..=9, -10i32..=9]],
    )
        .prop_map(|(choice, wu, wv, border, aniso, bias, min_lod, max_lod, offset)| {
            sampler_from(choice, wu, wv, border, aniso)
                .with_lod_bias(bias)
                .with_lod_range(min_lod, max_lod)
                .with_offset(offset)
        })
}

#[derive(Clone, Copy, Debug)]
pub struct Query {
    pub u: f32,
    pub v: f32,
    pub lod: f32,
    pub ddx: [f32; 2],
    pub ddy: [f32; 2],
}

impl Query {
    /// The 2x2 quad around the query: the query at the top-left, its
    /// derivatives to the right and down (top-left, top-right, bottom-left,
    /// bottom-right, the order `sample_quad` takes).
    pub fn quad(&self) -> [[f32; 2]; 4] {
        let (q, dx, dy) = (self, self.ddx, self.ddy);
        [[q.u, q.v], [q.u + dx[0], q.v + dx[1]], [q.u + dy[0], q.v + dy[1]], [q.u + dx[0] + dy[0], q.v + dx[1] + dy[1]]]
    }
}

/// A quad's coarse derivatives as GPUs take them (spec section 5):
/// top-right minus top-left, bottom-left minus top-left.
pub fn coarse_derivatives(uv: &[[f32; 2]; 4]) -> ([f32; 2], [f32; 2]) {
    ([uv[1][0] - uv[0][0], uv[1][1] - uv[0][1]], [uv[2][0] - uv[0][0], uv[2][1] - uv[0][1]])
}

/// The queries as the batch entry points take them.
pub struct Batch {
    pub uv: Vec<[f32; 2]>,
    pub lod: Vec<f32>,
    pub ddx: Vec<[f32; 2]>,
    pub ddy: Vec<[f32; 2]>,
    pub quads: Vec<[[f32; 2]; 4]>,
}

impl Batch {
    pub fn of(queries: &[Query]) -> Self {
        Batch {
            uv: queries.iter().map(|q| [q.u, q.v]).collect(),
            lod: queries.iter().map(|q| q.lod).collect(),
            ddx: queries.iter().map(|q| q.ddx).collect(),
            ddy: queries.iter().map(|q| q.ddy).collect(),
            quads: queries.iter().map(Query::quad).collect(),
        }
    }
}

pub fn query() -> impl Strategy<Value = Query> {
    (coordinate(), coordinate(), lod_value(), [derivative(), derivative()], [derivative(), derivative()])
        .prop_map(|(u, v, lod, ddx, ddy)| Query { u, v, lod, ddx, ddy })
}

/// `cases` property cases, or `PROPTEST_CASES` when set (for longer local
/// runs). A failing case is kept in `tests/<binary>.proptest-regressions`
/// and replayed first on every later run: commit that file with the fix.
pub fn config(cases: u32) -> ProptestConfig {
    let cases = std::env::var("PROPTEST_CASES").ok().and_then(|c| c.parse().ok()).unwrap_or(cases);
    let persistence = proptest::test_runner::FileFailurePersistence::WithSource("proptest-regressions");
    ProptestConfig { cases, failure_persistence: Some(Box::new(persistence)), ..ProptestConfig::default() }
}

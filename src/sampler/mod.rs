//! The sampler stage: [`Sampler`]'s settings (`settings.rs`), the wrap modes
//! (`wrap.rs`), the level of detail (`lod.rs` for one sample over the
//! arithmetic of `lod_math.rs`, written once for `f32` and lanes) and the
//! cube-map rules (`cube.rs`: direction to face, derivatives, edges). It
//! reads the storage below it (sizes) and knows nothing of the kernels or
//! the entry points above it.

pub(crate) mod cube;
pub mod lod;
pub(crate) mod lod_math;
mod settings;
pub mod wrap;

pub use settings::{
    Anisotropy, CompareOp, Filter, MAX_BORDER, MAX_LOD, MAX_TEXEL_OFFSET, MIN_TEXEL_OFFSET, MipMode, Precision, Sampler,
};

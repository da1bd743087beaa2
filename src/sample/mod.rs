//! The public operations: [`query`] defines them once, as methods of
//! [`Sampler`](crate::Sampler) generic over the texture kinds and the LOD
//! control; one file per kind (`texture.rs` 2D, `array.rs`, `cube.rs` cube
//! maps and cube arrays, `volume.rs`) implements them over the kernels or
//! the reference below.

mod array;
mod cube;
pub(crate) mod query;
mod texture;
mod volume;

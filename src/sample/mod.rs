//! The public operations, as methods of [`Sampler`](crate::Sampler), one file
//! per texture kind: `texture.rs` (2D, and the batch-argument checks every
//! kind shares), `array.rs`, `cube.rs`, `volume.rs`. They check their
//! arguments, then call the kernels or the reference below them.

mod array;
mod cube;
pub(crate) mod texture;
mod volume;

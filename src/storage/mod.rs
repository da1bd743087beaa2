//! Storage: where texel `(layer, level, x, y)` lives in the caller's one
//! buffer (the layouts and level geometry, `layout.rs`), the texture kinds
//! over it (`texture.rs` for 2D, `array.rs`, `cube.rs`, `volume.rs`), their
//! owning forms (`owned.rs`, with `alloc`), `image` interop, and the walk
//! that fills a chain level by level (`build.rs`, through the formats'
//! averaging hooks).

pub(crate) mod array;
pub(crate) mod build;
pub(crate) mod cube;
#[cfg(feature = "image")]
pub(crate) mod image_interop;
pub(crate) mod layout;
#[cfg(feature = "alloc")]
pub(crate) mod owned;
pub(crate) mod texture;
pub(crate) mod volume;

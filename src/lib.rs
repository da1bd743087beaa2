//! # mipfilter
//!
//! What a GPU's texture unit does, on the CPU: build a mip chain into one
//! buffer you own, and filter it — nearest, bilinear, trilinear, anisotropic
//! (up to 16x, adaptive to the footprint) and an EWA quality mode. `no_std`,
//! no allocation, no `unsafe`, no panics on any input.
//!
//! ```
//! use mipfilter::{BuildOptions, Rgba8Srgb, Sampler, Texture, Tiled, Wrap};
//!
//! // A 64x64 sRGB checkerboard.
//! let base: Vec<Rgba8Srgb> = (0..64 * 64)
//!     .map(|i| if (i % 64 + i / 64) % 2 == 0 { Rgba8Srgb([255; 4]) } else { Rgba8Srgb([0, 0, 0, 255]) })
//!     .collect();
//! // One buffer holds every level; `required_len` is a const fn.
//! let mut storage = vec![Rgba8Srgb::default(); Tiled::required_len(64, 64)];
//! let texture = Texture::<Rgba8Srgb>::build(&base, 64, 64, 64, &mut storage, BuildOptions::default())?;
//!
//! let sampler = Sampler::anisotropic(16.0).with_wrap(Wrap::Repeat, Wrap::ClampToEdge);
//! // A pixel whose footprint is 8 texels along u and 1 along v.
//! let [r, g, b, a] = sampler.sample_grad(&texture, 0.5, 0.5, [8.0 / 64.0, 0.0], [0.0, 1.0 / 64.0]);
//! assert!((r - 0.5).abs() < 0.01 && r == g && g == b && a == 1.0); // linear mid-grey
//! # Ok::<(), mipfilter::Error>(())
//! ```
//!
//! ## Shape
//!
//! * [`Texel`] formats decode to linear RGBA `f32`: [`Rgba8`], [`Rgba8Srgb`],
//!   [`R8`], [`Rgba32F`], [`R32F`].
//! * [`Layout`] places texel `(level, x, y)` in the buffer: [`Tiled`] (8x8
//!   Morton tiles, the default) or [`Linear`] (row-major).
//! * [`Texture`] borrows the buffer; [`Texture::build`] generates levels with
//!   an exact area filter (SPEC section 4).
//! * [`Sampler`] describes filtering and is the entry point for sampling.
//! * [`reference`](mod@reference) is the executable spec every fast path is tested against.
//!
//! Conventions follow the Vulkan specification: `u` right, `v` down, texel
//! `(i, j)` centred at `((i + 0.5) / W, (j + 0.5) / H)`.
#![no_std]
#![forbid(unsafe_code)]
#![warn(missing_docs)]

mod area;
mod box_filter;
mod build;
mod error;
pub mod kernel;
mod layout;
pub mod lod;
pub mod reference;
mod sampler;
pub mod srgb;
mod texel;
mod texture;
pub mod wrap;

pub use area::{AxisWeights, div_round_ties_even};
pub use build::BuildOptions;
pub use error::Error;
pub use layout::{Geometry, Layout, Level, Linear, MAX_DIMENSION, MAX_LEVELS, Tiled, TiledN, level_count, level_size};
pub use sampler::{Anisotropy, Filter, MAX_BORDER, MAX_LOD, MipMode, Sampler};
pub use texel::{AlphaMode, AreaTaps, R8, R32F, Rgba8, Rgba8Srgb, Rgba32F, Texel};
pub use texture::Texture;
pub use wrap::Wrap;

/// The README's example is compiled and run as a doctest.
#[cfg(doctest)]
#[doc = include_str!("../README.md")]
struct ReadmeDoctests;

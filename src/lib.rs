//! # mipfilter
//!
//! What a GPU's texture unit does, on the CPU: build a mip chain into one
//! buffer you own, and filter it — nearest, bilinear, trilinear, anisotropic
//! (up to 16x, adaptive to the footprint) and an EWA quality mode. `no_std`,
//! no allocation, no panics on any input; `unsafe` only in the AVX2 texel
//! fetch (x86-64 with `std` or AVX2 enabled), `forbid(unsafe_code)` in
//! every other build (README, "Where `unsafe` is").
//!
//! ```
//! use mipfilter::{BuildOptions, Lod, Rgba8Srgb, Sampler, Texture, Tiled, Wrap};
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
//! let [r, g, b, a] = sampler.sample(&texture, [0.5, 0.5], Lod::Grad([8.0 / 64.0, 0.0], [0.0, 1.0 / 64.0]));
//! assert!((r - 0.5).abs() < 0.01 && r == g && g == b && a == 1.0); // linear mid-grey
//! # Ok::<(), mipfilter::Error>(())
//! ```
//!
//! ## Shape
//!
//! * [`Texel`] formats decode to linear RGBA `f32` by Vulkan's conversion
//!   formulas: [`Rgba8`], [`Rgba8Srgb`], [`Bgra8`], [`Bgra8Srgb`], [`R8`],
//!   [`Rg8`], [`R16`], [`Rgb565`], [`Rgba4444`], [`Rgba5551`], [`Rgb10a2`],
//!   [`Rgba16F`], [`Rgba32F`], [`R32F`], and the depth formats [`D16`],
//!   [`D32F`].
//! * [`Layout`] places texel `(level, x, y)` in the buffer: [`Tiled`] (16x16
//!   Morton tiles, the default) or [`Linear`] (row-major).
//! * [`Texture`] borrows the buffer; [`Texture::build`] generates levels with
//!   an exact area filter (spec section 4).
//! * [`Sampler`] describes filtering and is the entry point for sampling,
//!   and for the reads that do not filter (texel fetch, gather), with
//!   constant texel offsets and depth comparison ([`CompareOp`]).
//! * [`TextureArray`] (layers of one size), [`CubeTexture`] (six faces a
//!   cube, cube arrays, seamless filtering by direction) and [`Volume`] (3D
//!   textures) hold the other kinds of texture in one buffer each, with
//!   owning forms [`OwnedTextureArray`] and [`OwnedCubeTexture`].
//! * [`reference`](mod@reference) is the executable spec every fast path is tested against.
//!
//! The behaviour contract, section by section (the docs cite it as "spec
//! section N"), is `docs/spec.md` in the repository.
//!
//! ## Bad input
//!
//! Nothing reachable through the public API panics. Construction reports a typed
//! [`Error`]; sampling has a defined, finite result for every input (docs/spec.md
//! section 8, item 10). Each row has a test in `tests/suite/bad_input.rs` (the owning-texture and chain rows in `tests/suite/owned.rs`, the `image` row in `tests/image_interop.rs`, the fetch, gather and offset rows in `tests/suite/direct_reads.rs`, the depth rows in `tests/suite/depth_compare.rs`, the level-count rows in `tests/suite/partial_chains.rs`, the array, cube-map and 3D rows in `tests/suite/texture_kinds.rs`).
//!
//! | input | what it gets |
//! |---|---|
//! | width or height 0 | `Error::ZeroDimension { width, height }` |
//! | width or height > `MAX_DIMENSION` (65536) | `Error::TooLarge { width, height, max }`; `required_len` returns 0 |
//! | a chain that does not fit `usize` (32-bit targets only) | `Error::SizeOverflow { width, height }` |
//! | storage shorter than `required_len` | `Error::StorageTooShort { needed, got }` |
//! | a level count (`BuildOptions::level_count`, `from_partial_levels`) of 0 or more than the size's full chain | `Error::LevelCount { levels, max }` (the size is checked first); `required_len_partial` returns 0 |
//! | partial-chain storage shorter than `required_len_partial` | `Error::StorageTooShort { needed, got }` |
//! | row stride < width | `Error::StrideTooSmall { stride, width }` |
//! | base image shorter than `stride * (height - 1) + width` | `Error::BaseTooShort { needed, got }` |
//! | `read_level` of a level that does not exist / into a short slice | `Error::LevelOutOfRange { level, levels }` / `Error::OutputTooShort { needed, got }` |
//! | batch slices of different lengths / a short output | `Error::LengthMismatch { expected, got }` / `Error::OutputTooShort { needed, got }` |
//! | `OwnedTexture::new` with a bad size, stride or base | the same errors as `Texture::build`, checked before anything is allocated |
//! | an owning texture's storage the allocator refuses | `Error::AllocationFailed { texels }` (never an abort) |
//! | `OwnedTexture::write_level0` with a short base | `Error::BaseTooShort { needed, got }`; the texture is unchanged |
//! | `Chain::build` / `Chain::generate` into short storage | `Error::StorageTooShort { needed, got }` |
//! | `Chain::texture` over a slice shorter than the chain | texels past its end read as zero (no panic) |
//! | an `image` buffer of zero width or height | `Error::ZeroDimension { width, height }` |
//! | NaN `u` or `v` | reads as 0 |
//! | infinite or huge `u`, `v` (beyond 2^24 texels) | clamped to ±2^24 texels, then wrapped as usual (the edge under clamp modes, the border under `ClampToBorder`) |
//! | NaN, +infinite or huge LOD | the coarsest allowed level (`max_lod`, then the last level) |
//! | -infinite or very negative LOD | `min_lod` (magnification when that is ≤ 0) |
//! | NaN or infinite derivative | the coarsest allowed level, one tap |
//! | zero, tiny or subnormal derivatives | magnification: the mag filter on level 0 |
//! | huge finite derivatives (a footprint larger than the texture) | the coarsest level, one tap (never N taps of the 1x1 level) |
//! | a quad with a NaN or infinite corner | its coarse derivatives (top-right and bottom-left minus top-left) decide: NaN ones read the coarsest allowed level for all four pixels; a NaN pixel reads at (0, 0) |
//! | a degenerate quad (four equal points) | zero derivatives: magnification for all four pixels |
//! | an enormous quad (derivatives whose squares overflow) | the coarsest level, one tap, for all four pixels |
//! | a footprint more anisotropic than `max_anisotropy` | `max_anisotropy` taps, LOD `log2(P_max / max_anisotropy)` |
//! | NaN sampler settings | the defaults: bias 0, `max_anisotropy` 1, LOD range `[0, MAX_LOD]`, border channel 0 |
//! | out-of-range sampler settings | clamped: anisotropy to [1, 16], bias and LODs to ±`MAX_LOD`, border to ±`MAX_BORDER`; `max_lod < min_lod` is raised to `min_lod` |
//! | NaN or infinite texels in a float texture | data: a tap that reads one makes that channel of the result non-finite, whatever its weight (even 0); other channels and other samples stay finite |
//! | `fetch` outside the level, at a level the texture does not have, or at coordinates that overflow with the offset | `[0, 0, 0, 0]` |
//! | `gather` at NaN or infinite `u`, `v` | as sampling: NaN reads as 0, infinities clamp to ±2^24 texels, then wrap |
//! | `gather` of a component above 3 | reads alpha (component 3) |
//! | a constant offset outside -8..=7 (`with_offset`) | clamped to -8..=7, never an error |
//! | a NaN reference depth (`*_compare`) | IEEE comparisons: passes only `NotEqual` and `Always`; results stay in `[0, 1]` |
//! | a reference depth outside `[0, 1]` on a unorm depth format (`D16`) | clamped to `[0, 1]` first (Vulkan); float depth (`D32F`) compares it as given |
//! | any of the sampling rows above with `Precision::Gpu8` | the same rule; results in `[0, 1]` and within 1/255 of the `f32` ones (the border clamped to `[0, 1]`) |
//! | an array with 0 or more than `MAX_LAYERS` (2048) layers, a cube array of 0 or more than 341 cubes | `Error::LayerCount { layers, max }` (six layers a cube) |
//! | cube-map faces that are not square | `Error::NotSquare { width, height }` |
//! | a 3D texture with an axis of 0 or more than `MAX_VOLUME_DIMENSION` (2048) | `Error::VolumeSize { width, height, depth, max }`; `required_len` returns 0 |
//! | an array's, cube map's or volume's storage or base too short | `Error::StorageTooShort` / `Error::BaseTooShort`, as for 2D |
//! | a NaN or infinite layer coordinate | NaN: layer 0; `+inf` the last layer, `-inf` the first |
//! | a NaN, infinite or zero cube direction | NaN components read as 0; infinite components as ±1 and the finite ones as 0; the zero direction reads the centre of +X (with derivatives: the coarsest level) |
//! | NaN or infinite 3D coordinates | as in 2D, per axis: NaN reads as 0, infinities clamp to ±2^24 texels, then wrap |
//!
//! Conventions follow the Vulkan specification: `u` right, `v` down, texel
//! `(i, j)` centred at `((i + 0.5) / W, (j + 0.5) / H)`.
#![no_std]
// `unsafe` lives in one module, `kernel::hw_gather` (the AVX2 texel fetch,
// compiled on x86-64 with `std` or AVX2 enabled at compile time), which
// allows it for itself; every other build forbids it outright.
#![cfg_attr(not(all(target_arch = "x86_64", any(feature = "std", target_feature = "avx2"))), forbid(unsafe_code))]
#![cfg_attr(all(target_arch = "x86_64", any(feature = "std", target_feature = "avx2")), deny(unsafe_code))]
#![warn(missing_docs)]

#[cfg(feature = "alloc")]
extern crate alloc;
#[cfg(feature = "std")]
extern crate std;

// The stages, top to bottom: each module reads only the stages below it
// (README, "How the code is laid out").
mod arrays; // small fixed arrays mapped and built element by element
mod error;
mod format; // texel formats: decode, encode, how each averages
mod kernel; // the fast paths
mod mipgen; // mip generation's arithmetic
pub mod reference; // the executable spec
mod sample; // the public operations, as methods of `Sampler`
mod sampler; // settings, wrap modes, level of detail, cube-map rules
mod storage; // layouts, the texture kinds, owned forms, the chain walk

pub use error::Error;
pub use format::half::Rgba16F;
pub use format::packed::{D16, R16, Rg8, Rgb10a2, Rgb565, Rgba4444, Rgba5551};
pub use format::srgb;
pub use format::texel::{Bgra8, Bgra8Srgb, D32F, R8, R32F, Rgba8, Rgba8Srgb, Rgba32F, Texel};
pub use mipgen::average::AlphaMode;
pub use sample::query::{CompareKind, FetchKind, GatherKind, Lod, Lods, TextureKind};
pub use sampler::cube::CubeCoords;
pub use sampler::cube::{cube_coords, cube_derivative, cube_texel_across_edge};
pub use sampler::wrap::Wrap;
pub use sampler::{
    Anisotropy, CompareOp, Filter, MAX_BORDER, MAX_LOD, MAX_TEXEL_OFFSET, MIN_TEXEL_OFFSET, MipMode, Precision, Sampler,
};
pub use storage::array::{MAX_LAYERS, TextureArray, layer_index};
pub use storage::build::BuildOptions;
pub use storage::cube::{CubeArray, CubeFace, CubeTexture};
#[cfg(feature = "image")]
pub use storage::image_interop::ImageTexture;
pub use storage::layout::{
    Geometry, Layout, Level, Linear, MAX_DIMENSION, MAX_LEVELS, Tiled, TiledN, level_count, level_size,
};
#[cfg(feature = "alloc")]
pub use storage::owned::{OwnedCubeTexture, OwnedTexture, OwnedTextureArray, OwnedVolume};
pub use storage::texture::{Chain, Texture};
pub use storage::volume::{MAX_VOLUME_DIMENSION, MAX_VOLUME_LEVELS, Volume, VolumeGeometry, VolumeLevel};

/// Not part of the API: what the test suite reaches inside for (the LOD
/// math, wrap rules and area weights it checks against its own oracle,
/// the LOD clamp), and the switches by which it holds the
/// hardware texel fetch (AVX2, `kernel::hw_gather`) to the safe path bit
/// for bit through the public entry points.
#[doc(hidden)]
pub mod __testing {
    #[cfg(all(target_arch = "x86_64", any(feature = "std", target_feature = "avx2")))]
    pub use crate::kernel::hw_gather::active as hw_gather_active;
    #[cfg(all(target_arch = "x86_64", feature = "std"))]
    pub use crate::kernel::hw_gather::with_safe_path;

    pub use crate::mipgen::area;
    pub use crate::sampler::{lod, wrap};

    /// [`Sampler`](crate::Sampler)'s LOD clamp (spec section 5):
    /// `clamp(lambda + bias, min_lod, max_lod)`, a NaN lambda as +infinity.
    ///
    /// ```
    /// use mipfilter::{Sampler, __testing::clamp_lambda};
    /// let s = Sampler::TRILINEAR.with_lod_bias(1.0).with_lod_range(0.0, 4.0);
    /// assert_eq!(clamp_lambda(&s, 2.0), 3.0);
    /// assert_eq!(clamp_lambda(&s, f32::NAN), 4.0);
    /// assert_eq!(clamp_lambda(&s, f32::NEG_INFINITY), 0.0);
    /// ```
    #[must_use]
    pub fn clamp_lambda(sampler: &crate::Sampler, lambda: f32) -> f32 {
        sampler.clamp_lambda(lambda)
    }

    /// Whether batches on this thread take the hardware path where it
    /// applies (never: this build has none).
    #[cfg(not(all(target_arch = "x86_64", any(feature = "std", target_feature = "avx2"))))]
    pub fn hw_gather_active() -> bool {
        false
    }

    /// Run `f` with the hardware path off (this build has none).
    #[cfg(not(all(target_arch = "x86_64", feature = "std")))]
    pub fn with_safe_path<R>(f: impl FnOnce() -> R) -> R {
        f()
    }
}

/// The README's example is compiled and run as a doctest.
#[cfg(doctest)]
#[doc = include_str!("../README.md")]
struct ReadmeDoctests;

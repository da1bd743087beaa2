//! Formats: how a stored texel decodes to linear RGBA `f32` and encodes back
//! (Vulkan's conversion formulas, spec sections 3 and 12), and how each
//! format averages its texels for mip generation (through `mipgen/`'s
//! arithmetic, the stage below this one).
//!
//! * `texel.rs`: the [`Texel`](crate::Texel) trait, the unorm conversions,
//!   the 8-bit and 32-bit float formats;
//! * `packed.rs`: the packed and 16-bit unorm formats and `D16`;
//! * `half.rs`: half floats;
//! * `srgb.rs`: the sRGB transfer as `const fn` tables.

pub(crate) mod half;
pub(crate) mod packed;
pub mod srgb;
pub(crate) mod texel;

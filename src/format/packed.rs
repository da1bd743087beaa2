//! The packed and small unsigned-normalised formats (Vulkan's "Conversion
//! Formulas"): each channel a field of `b` bits in one little-endian word,
//! decoded as `code / (2^b - 1)` (one correctly rounded division), encoded
//! as the nearest code to `clamp(x, 0, 1) * (2^b - 1)` (the exact product;
//! halves up, NaN to 0), as the 8-bit formats are. Levels are
//! averaged on the codes, exactly, rounded once to nearest with ties to even
//! (`average::area_average_codes`); the kernels read the codes as raw units.
//! Missing channels read as Vulkan substitutes them: green and blue 0,
//! alpha 1.

use crate::arrays::{Each, build4};
use crate::format::texel::{Texel, unorm_from_f32, unorm_to_f32};
use crate::mipgen::area::{AreaTaps, AxisWeights};
use crate::mipgen::average::{AlphaMode, area_average_codes};
use bytemuck::{Pod, Zeroable};
use wide::{i32x4, u32x4};

/// One channel's field in the word: `bits` wide from bit `shift` up.
#[derive(Clone, Copy)]
struct Field {
    shift: u32,
    bits: u32,
}

impl Field {
    /// The field's largest code, `2^bits - 1`.
    const fn max(self) -> u32 {
        (1 << self.bits) - 1
    }

    /// The field's code in `word`.
    #[inline(always)]
    const fn code(self, word: u32) -> u32 {
        (word >> self.shift) & self.max()
    }
}

/// The substitute of a missing channel: 0 for colour, 1 for alpha.
const fn substitute(channel: usize) -> f32 {
    if channel == 3 { 1.0 } else { 0.0 }
}

macro_rules! packed_unorm {
    (
        $(#[$doc:meta])*
        $name:ident($inner:ty), word: |$t:ident| $word:expr, from_word: |$w:ident| $from:expr,
        channels: $channels:expr, fields: [$($field:expr),*]
    ) => {
        $(#[$doc])*
        #[derive(Clone, Copy, Debug, Default, PartialEq, Pod, Zeroable)]
        #[repr(transparent)]
        pub struct $name(pub $inner);

        impl $name {
            /// The red, green, blue and alpha fields (`None`: not stored).
            const FIELDS: [Option<Field>; 4] = [$($field),*];

            /// The texel as one little-endian word.
            #[inline(always)]
            fn word(self) -> u32 {
                let $t = self;
                $word
            }

            /// The texel of a word (bits outside the fields dropped).
            #[inline(always)]
            fn from_word($w: u32) -> Self {
                $from
            }

            /// The channels' codes; a missing alpha reads as the largest code
            /// of nothing, 1 (so straight-alpha averaging weighs evenly).
            #[inline(always)]
            fn codes(self) -> [u32; 4] {
                let word = self.word();
                build4(|c| match Self::FIELDS[c] {
                    Some(field) => field.code(word),
                    None => u32::from(c == 3),
                })
            }

            /// The texel of the channels' codes (each within its field).
            #[inline(always)]
            fn from_codes(codes: [u32; 4]) -> Self {
                let mut word = 0;
                for (field, code) in Self::FIELDS.iter().zip(codes) {
                    if let Some(field) = field {
                        word |= (code & field.max()) << field.shift;
                    }
                }
                Self::from_word(word)
            }
        }

        impl Texel for $name {
            const CHANNELS: usize = $channels;
            const UNIT_RANGE: bool = true;
            const RAW_IS_CODES: bool = true;
            const RAW_DIVISOR: [f32; 4] = {
                let mut divisor = [1.0; 4];
                let mut c = 0;
                while c < 4 {
                    if let Some(field) = Self::FIELDS[c] {
                        // At most 65535: exact in f32.
                        divisor[c] = field.max() as f32;
                    }
                    c += 1;
                }
                divisor
            };
            #[inline]
            fn to_linear(self) -> [f32; 4] {
                let word = self.word();
                build4(|c| match Self::FIELDS[c] {
                    Some(field) => unorm_to_f32(field.code(word), field.max()),
                    None => substitute(c),
                })
            }
            #[inline]
            fn from_linear(linear: [f32; 4]) -> Self {
                let mut codes = [0; 4];
                for c in 0..4 {
                    if let Some(field) = Self::FIELDS[c] {
                        codes[c] = unorm_from_f32(linear[c], field.max());
                    }
                }
                Self::from_codes(codes)
            }
            #[inline]
            fn to_raw(self) -> [f32; 4] {
                let word = self.word();
                // Codes are below 2^16: exact in f32.
                build4(|c| match Self::FIELDS[c] {
                    Some(field) => field.code(word) as f32,
                    None => substitute(c),
                })
            }
            #[inline]
            fn to_raw_lanes(texels: [Self; 4]) -> [[f32; 4]; 4] {
                // One word per texel; each field a shift and a mask for all
                // four (a loop over constant fields: it unrolls and folds).
                let [a, b, c, d] = texels;
                let words = u32x4::from([a.word(), b.word(), c.word(), d.word()]);
                let mut raw = [[0.0; 4]; 4];
                for (channel, lanes) in raw.iter_mut().enumerate() {
                    *lanes = match Self::FIELDS[channel & 3] {
                        Some(field) => {
                            let codes = (words >> field.shift) & u32x4::splat(field.max());
                            // Codes are below 2^16: exact as i32 and f32.
                            bytemuck::cast::<u32x4, i32x4>(codes).round_float().to_array()
                        }
                        None => [substitute(channel); 4],
                    };
                }
                raw
            }
            fn area_average(taps: &AreaTaps<Self>, wx: &AxisWeights, wy: &AxisWeights, alpha: AlphaMode) -> Self {
                Self::from_codes(area_average_codes(&taps.each(|row| row.each(Self::codes)), wx, wy, alpha))
            }
        }
    };
}

/// The field `bits` wide from bit `shift`.
const fn field(shift: u32, bits: u32) -> Option<Field> {
    Some(Field { shift, bits })
}

packed_unorm!(
    /// 8-bit unsigned normalised red and green, bytes in R, G order
    /// (Vulkan `R8G8_UNORM`); reads as `[r, g, 0, 1]`.
    ///
    /// ```
    /// use mipfilter::{Rg8, Texel};
    /// assert_eq!(Rg8([255, 51]).to_linear(), [1.0, 0.2, 0.0, 1.0]);
    /// ```
    Rg8([u8; 2]), word: |t| u32::from(u16::from_le_bytes(t.0)), from_word: |w| Rg8((w as u16).to_le_bytes()),
    channels: 2, fields: [field(0, 8), field(8, 8), None, None]
);

packed_unorm!(
    /// 16-bit unsigned normalised single channel (Vulkan `R16_UNORM`); reads
    /// as `[r, 0, 0, 1]`.
    ///
    /// ```
    /// use mipfilter::{R16, Texel};
    /// assert_eq!(R16(65535).to_linear(), [1.0, 0.0, 0.0, 1.0]);
    /// assert_eq!(R16::from_linear([0.5, 0.0, 0.0, 1.0]), R16(32768));
    /// ```
    R16(u16), word: |t| u32::from(t.0), from_word: |w| R16(w as u16),
    channels: 1, fields: [field(0, 16), None, None, None]
);

packed_unorm!(
    /// 5-6-5-bit RGB in one 16-bit word, red in the high bits (Vulkan
    /// `R5G6B5_UNORM_PACK16`; embedded displays); alpha reads as 1.
    ///
    /// ```
    /// use mipfilter::{Rgb565, Texel};
    /// assert_eq!(Rgb565(0b11111_000000_00000).to_linear(), [1.0, 0.0, 0.0, 1.0]);
    /// assert_eq!(Rgb565::from_linear([0.0, 1.0, 0.0, 1.0]), Rgb565(0b00000_111111_00000));
    /// ```
    Rgb565(u16), word: |t| u32::from(t.0), from_word: |w| Rgb565(w as u16),
    channels: 3, fields: [field(11, 5), field(5, 6), field(0, 5), None]
);

packed_unorm!(
    /// 4-bit RGBA in one 16-bit word, red in the high bits (Vulkan
    /// `R4G4B4A4_UNORM_PACK16`).
    ///
    /// ```
    /// use mipfilter::{Rgba4444, Texel};
    /// assert_eq!(Rgba4444(0xf00f).to_linear(), [1.0, 0.0, 0.0, 1.0]);
    /// ```
    Rgba4444(u16), word: |t| u32::from(t.0), from_word: |w| Rgba4444(w as u16),
    channels: 4, fields: [field(12, 4), field(8, 4), field(4, 4), field(0, 4)]
);

packed_unorm!(
    /// 5-5-5-bit RGB and 1-bit alpha in one 16-bit word, red in the high bits
    /// (Vulkan `R5G5B5A1_UNORM_PACK16`).
    ///
    /// ```
    /// use mipfilter::{Rgba5551, Texel};
    /// assert_eq!(Rgba5551(0b00000_00000_11111_1).to_linear(), [0.0, 0.0, 1.0, 1.0]);
    /// ```
    Rgba5551(u16), word: |t| u32::from(t.0), from_word: |w| Rgba5551(w as u16),
    channels: 4, fields: [field(11, 5), field(6, 5), field(1, 5), field(0, 1)]
);

packed_unorm!(
    /// 10-bit RGB and 2-bit alpha in one 32-bit word, red in the low bits
    /// (Vulkan `A2B10G10R10_UNORM_PACK32`, DXGI `R10G10B10A2_UNORM`, OpenGL
    /// `GL_RGB10_A2`; HDR displays).
    ///
    /// ```
    /// use mipfilter::{Rgb10a2, Texel};
    /// assert_eq!(Rgb10a2(0x3ff | 3 << 30).to_linear(), [1.0, 0.0, 0.0, 1.0]);
    /// assert_eq!(Rgb10a2::from_linear([0.0, 0.0, 1.0, 0.0]), Rgb10a2(0x3ff << 20));
    /// ```
    Rgb10a2(u32), word: |t| t.0, from_word: |w| Rgb10a2(w),
    channels: 4, fields: [field(0, 10), field(10, 10), field(20, 10), field(30, 2)]
);

packed_unorm!(
    /// 16-bit unsigned normalised depth (Vulkan `D16_UNORM`): `d / 65535`,
    /// read as `[d, 0, 0, 1]`; the compare entry points compare it (the
    /// reference depth clamped to `[0, 1]`).
    ///
    /// ```
    /// use mipfilter::{D16, Texel};
    /// assert_eq!(D16::from_linear([0.25, 0.0, 0.0, 1.0]), D16(16384));
    /// ```
    D16(u16), word: |t| u32::from(t.0), from_word: |w| D16(w as u16),
    channels: 1, fields: [field(0, 16), None, None, None]
);

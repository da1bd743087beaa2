//! Texel formats: how a stored texel decodes to linear RGBA `f32` and
//! encodes back; the averaging of mip levels is in `mipgen/average.rs`.
//!
//! Missing channels decode as Vulkan substitutes them: `R8` and `R32F` read as
//! `[r, 0, 0, 1]`.

use crate::arrays::{Each, build4};
use crate::format::srgb;
use crate::mipgen::area::{AreaTaps, AxisWeights, div_round_ties_even};
use crate::mipgen::average::{
    AlphaMode, area_average_codes, average_linear, volume_average_codes, volume_average_linear, weighted_mean_f32,
    weighted_sum_u64,
};
use crate::mipgen::box_filter;
use bytemuck::{Pod, Zeroable};
use core::fmt::Debug;
use wide::{f32x4, i16x8, i32x4, u8x16};

/// A texel format.
///
/// Implement it to add a format: `to_linear` and `from_linear` are all that is
/// required; the default `area_average` averages in linear `f32`. The built-in
/// 8-bit formats override it to round exactly once, to nearest with ties to even.
///
/// ```
/// use mipfilter::{Texel, Rgba8, Rgba8Srgb, R8};
/// assert_eq!(Rgba8([255, 0, 0, 255]).to_linear(), [1.0, 0.0, 0.0, 1.0]);
/// assert_eq!(R8(255).to_linear(), [1.0, 0.0, 0.0, 1.0]);
/// assert!((Rgba8Srgb([188, 188, 188, 255]).to_linear()[0] - 0.5029).abs() < 1e-4);
/// ```
///
/// A format of your own, RGB332 (3-3-2 bits in a byte, as old consoles
/// stored it): decode and encode are all it needs; mip generation and every
/// filter then work.
///
/// ```
/// use mipfilter::{BuildOptions, Lod, OwnedTexture, Sampler, Texel};
///
/// #[derive(Clone, Copy, Debug, Default, PartialEq, bytemuck::Pod, bytemuck::Zeroable)]
/// #[repr(transparent)]
/// struct Rgb332(u8);
///
/// impl Texel for Rgb332 {
///     const CHANNELS: usize = 3;
///     fn to_linear(self) -> [f32; 4] {
///         let (r, g, b) = (self.0 >> 5, (self.0 >> 2) & 7, self.0 & 3);
///         [f32::from(r) / 7.0, f32::from(g) / 7.0, f32::from(b) / 3.0, 1.0]
///     }
///     fn from_linear(c: [f32; 4]) -> Self {
///         let q = |x: f32, max: f32| (x.clamp(0.0, 1.0) * max).round() as u8;
///         Rgb332(q(c[0], 7.0) << 5 | q(c[1], 7.0) << 2 | q(c[2], 3.0))
///     }
/// }
///
/// let red = Rgb332(7 << 5);
/// let texture = OwnedTexture::<Rgb332>::new(&[red; 16], 4, 4, 4, BuildOptions::default())?;
/// assert_eq!(texture.texel(2, 0, 0), Some(red)); // the 1x1 level
/// assert_eq!(Sampler::TRILINEAR.sample(&texture, [0.5, 0.5], Lod::At(1.5)), [1.0, 0.0, 0.0, 1.0]);
/// # Ok::<(), mipfilter::Error>(())
/// ```
pub trait Texel: Pod + PartialEq + Debug + Send + Sync + 'static {
    /// How many channels the format stores (1 to 4); single-channel formats
    /// read the others as Vulkan substitutes them.
    const CHANNELS: usize;

    /// Decode to linear RGBA.
    fn to_linear(self) -> [f32; 4];

    /// Encode linear RGBA (rounding to nearest; out-of-range values saturate).
    fn from_linear(linear: [f32; 4]) -> Self;

    /// For the kernels: the texel in "raw" units, where linear light is
    /// `raw / RAW_DIVISOR` channel by channel. Unorm formats keep the integer
    /// code so the division is made once per sample, after blending. The
    /// default is [`Texel::to_linear`] (scale 1); only the built-in formats
    /// need more.
    #[doc(hidden)]
    #[inline]
    fn to_raw(self) -> [f32; 4] {
        self.to_linear()
    }

    /// For the kernels: four texels in raw units, structure of arrays:
    /// `[red, green, blue, alpha]`, element `k` of each from `texels[k]`.
    #[doc(hidden)]
    #[inline]
    fn to_raw_lanes(texels: [Self; 4]) -> [[f32; 4]; 4] {
        f32x4::transpose(texels.each(|t| f32x4::from(t.to_raw()))).each(|channel| channel.to_array())
    }

    /// From [`Texel::to_raw`] units to linear light: [`Texel::to_linear`]
    /// is `to_raw / RAW_DIVISOR` channel by channel, bit for bit (the unorm
    /// maxima; 1 where raw units are linear already). Every kernel decodes
    /// through it, once per sample after blending (spec section 4b: one
    /// correctly rounded division, never a multiply by a rounded reciprocal).
    #[doc(hidden)]
    const RAW_DIVISOR: [f32; 4] = [1.0; 4];

    /// For GPU precision (spec section 7a): each channel's largest integer
    /// code, `None` for formats without that path (they filter in `f32`).
    #[doc(hidden)]
    const GPU8_MAX: Option<[u32; 4]> = None;

    /// For GPU precision: the texel's integer codes, linear in light, in the
    /// ranges of [`Texel::GPU8_MAX`].
    #[doc(hidden)]
    #[inline]
    fn gpu8_codes(self) -> [u32; 4] {
        [0; 4]
    }

    /// Whether every decoded value lies in `[0, 1]` (the 8-bit formats): the
    /// kernels then clamp results there, so rounding never leaves the range.
    #[doc(hidden)]
    const UNIT_RANGE: bool = false;

    /// The 2x2 box of mip generation for many destination texels at once:
    /// `dst[k]` is the average of `src[4k..4k + 4]`, the texels `(0,0)`,
    /// `(1,0)`, `(0,1)`, `(1,1)` of its footprint (the order a Morton tile
    /// stores them in). Must equal [`Texel::area_average`] with weights
    /// `[1, 1]` on both axes bit for bit; the default calls it. The built-in
    /// formats override it with SIMD code (a property test holds them equal).
    #[doc(hidden)]
    fn box_2x2(src: &[Self], dst: &mut [Self], alpha: AlphaMode) {
        box_2x2_by_area_average(src, dst, alpha);
    }

    /// Whether [`Texel::to_raw`] gives each channel's integer code (the
    /// unorm formats), which 3D mip generation then averages exactly.
    #[doc(hidden)]
    const RAW_IS_CODES: bool = false;

    /// The area average of 3D mip generation (spec section 16): taps
    /// `planes[z][y][x]`, weights `wx[x] wy[y] wz[z]`, rounded once. Formats
    /// whose raw units are integer codes average the codes exactly (ties
    /// to even, as [`Texel::area_average`] does for them); the others
    /// average in linear `f32`, in a fixed order, and encode the mean.
    #[doc(hidden)]
    fn volume_average(
        planes: &[AreaTaps<Self>; 3],
        wx: &AxisWeights,
        wy: &AxisWeights,
        wz: &AxisWeights,
        alpha: AlphaMode,
    ) -> Self {
        if Self::RAW_IS_CODES {
            // Codes are below 2^24: exact in f32 and back.
            let codes = planes.each(|plane| plane.each(|row| row.each(|t| t.to_raw().each(|c| c as u32))));
            let mean = volume_average_codes(&codes, wx, wy, wz, alpha);
            Self::from_linear(build4(|c| unorm_to_f32(mean[c], Self::RAW_DIVISOR[c] as u32)))
        } else {
            let linear = planes.each(|plane| plane.each(|row| row.each(Texel::to_linear)));
            Self::from_linear(volume_average_linear(&linear, wx, wy, wz, alpha))
        }
    }

    /// The area-weighted average of `taps` (spec section 4): weight
    /// `wx.weights[i] * wy.weights[j]` for `taps[j][i]`, divided by
    /// `wx.total * wy.total`. A hook of the built-in formats, like the other
    /// hidden ones: its argument types are the crate's own (not nameable
    /// outside it), so a user's format keeps this default, which averages
    /// through [`Texel::to_linear`] and [`Texel::from_linear`].
    #[doc(hidden)]
    #[must_use]
    fn area_average(taps: &AreaTaps<Self>, wx: &AxisWeights, wy: &AxisWeights, alpha: AlphaMode) -> Self {
        let linear = taps.each(|row| row.each(Texel::to_linear));
        Self::from_linear(average_linear(&linear, wx, wy, alpha))
    }
}

/// [`Texel::box_2x2`] through [`Texel::area_average`]: the definition.
fn box_2x2_by_area_average<T: Texel>(src: &[T], dst: &mut [T], alpha: AlphaMode) {
    let pair = AxisWeights::new(2, 1, 0);
    for (out, group) in dst.iter_mut().zip(src.chunks_exact(4)) {
        // The third row and column are unused (weight length 2).
        let taps = [[group[0], group[1], group[1]], [group[2], group[3], group[3]], [group[2], group[3], group[3]]];
        *out = T::area_average(&taps, &pair, &pair, alpha);
    }
}

/// A unorm code as a value in `[0, 1]`: `code / max`, one correctly
/// rounded division (Vulkan's conversion formula).
#[inline(always)]
pub(crate) fn unorm_to_f32(code: u32, max: u32) -> f32 {
    // Codes and maxima are below 2^24: exact in f32.
    code as f32 / max as f32
}

/// `x` as the nearest of the unorm codes `0..=max` (`max < 2^24`): clamped
/// to `[0, 1]`, halves rounded up, NaN to 0: `floor(x max + 1/2)` of the
/// exact product, in integers on the float's fields (no floating-point
/// operation: firmware without an FPU, or with only a single-precision one,
/// pays no software float here).
#[inline]
pub(crate) fn unorm_from_f32(x: f32, max: u32) -> u32 {
    /// The bits of `1.0` and of `+inf`: positive floats order as their bits.
    const ONE: u32 = 0x3f80_0000;
    const INFINITY: u32 = 0x7f80_0000;
    let bits = x.to_bits();
    if bits > INFINITY {
        // NaN, and every value with the sign bit (-0 included).
        return 0;
    }
    if bits >= ONE {
        return max;
    }
    // 0 <= x < 1: x = m 2^-shift with a 24-bit m (subnormals: the raw
    // fraction at 2^-149), shift >= 24.
    let exponent = bits >> 23;
    let fraction = bits & 0x007f_ffff;
    let (m, shift) = if exponent == 0 { (fraction, 149) } else { (fraction | 0x0080_0000, 150 - exponent) };
    // m max < 2^48: from shift 49 on, x max < 1/2 and the code is 0.
    if shift > 48 {
        return 0;
    }
    let product = u64::from(m) * u64::from(max);
    // At most max (x < 1), so the cast is exact.
    ((product + (1u64 << (shift - 1))) >> shift) as u32
}

/// `x` in `[0, 1]` to the nearest of 256 steps (NaN to 0).
#[inline]
fn unorm8_from_f32(x: f32) -> u8 {
    // At most 255: the cast is exact.
    unorm_from_f32(x, 255) as u8
}

macro_rules! pod_texel {
    ($(#[$doc:meta])* $name:ident($inner:ty)) => {
        $(#[$doc])*
        #[derive(Clone, Copy, Debug, Default, PartialEq, Pod, Zeroable)]
        #[repr(transparent)]
        pub struct $name(pub $inner);
    };
}

pod_texel!(
    /// 8-bit unsigned normalised RGBA, bytes in R, G, B, A order.
    Rgba8([u8; 4])
);
pod_texel!(
    /// 8-bit RGBA with sRGB-encoded colour and linear alpha; decodes to linear
    /// light, and mip levels are averaged in linear light.
    Rgba8Srgb([u8; 4])
);
pod_texel!(
    /// 8-bit unsigned normalised single channel (reads as `[r, 0, 0, 1]`).
    R8(u8)
);
pod_texel!(
    /// 32-bit float RGBA.
    Rgba32F([f32; 4])
);
pod_texel!(
    /// 32-bit float single channel (reads as `[r, 0, 0, 1]`).
    R32F(f32)
);

/// Four bytes widened to four `f32` lanes: two unpacks with zero
/// (`punpcklbw`), one conversion; what `Rgba8::to_raw` costs per texel.
#[inline(always)]
fn bytes_to_lanes(bytes: [u8; 4]) -> f32x4 {
    let word: u8x16 = bytemuck::cast(i32x4::from([i32::from_le_bytes(bytes), 0, 0, 0]));
    let halves: u8x16 = bytemuck::cast(i16x8::from_u8x16_low(word));
    bytemuck::cast::<i16x8, i32x4>(i16x8::from_u8x16_low(halves)).round_float()
}

impl Texel for Rgba8 {
    const CHANNELS: usize = 4;
    const RAW_DIVISOR: [f32; 4] = [255.0; 4];
    const RAW_IS_CODES: bool = true;
    const UNIT_RANGE: bool = true;
    const GPU8_MAX: Option<[u32; 4]> = Some([255; 4]);
    #[inline]
    fn gpu8_codes(self) -> [u32; 4] {
        self.0.each(u32::from)
    }
    #[inline]
    fn to_raw(self) -> [f32; 4] {
        bytes_to_lanes(self.0).to_array()
    }
    #[inline]
    fn to_raw_lanes(texels: [Self; 4]) -> [[f32; 4]; 4] {
        // One 32-bit word per texel, channels separated with shifts and masks.
        let words = i32x4::from(texels.each(|t| i32::from_le_bytes(t.0)));
        let byte = i32x4::splat(0xff);
        [
            (words & byte).round_float().to_array(),
            ((words >> 8_i32) & byte).round_float().to_array(),
            ((words >> 16_i32) & byte).round_float().to_array(),
            ((words >> 24_i32) & byte).round_float().to_array(),
        ]
    }
    #[inline]
    fn to_linear(self) -> [f32; 4] {
        self.0.each(|c| unorm_to_f32(u32::from(c), 255))
    }
    #[inline]
    fn from_linear(linear: [f32; 4]) -> Self {
        Rgba8(linear.each(unorm8_from_f32))
    }
    fn area_average(taps: &AreaTaps<Self>, wx: &AxisWeights, wy: &AxisWeights, alpha: AlphaMode) -> Self {
        // Bytes are at most 255: the casts back are exact.
        Rgba8(area_average_codes(&taps.each(|row| row.each(|t| t.0.each(u32::from))), wx, wy, alpha).each(|c| c as u8))
    }
    fn box_2x2(src: &[Self], dst: &mut [Self], alpha: AlphaMode) {
        match alpha {
            AlphaMode::Premultiplied => box_filter::rgba8(bytemuck::cast_slice(src), bytemuck::cast_slice_mut(dst)),
            AlphaMode::Straight => box_2x2_by_area_average(src, dst, alpha),
        }
    }
}

impl Texel for Rgba8Srgb {
    const CHANNELS: usize = 4;
    const RAW_DIVISOR: [f32; 4] = [1.0, 1.0, 1.0, 255.0];
    const UNIT_RANGE: bool = true;
    const GPU8_MAX: Option<[u32; 4]> = Some([4095, 4095, 4095, 255]);
    #[inline]
    fn gpu8_codes(self) -> [u32; 4] {
        let [r, g, b, a] = self.0;
        let linear = |c: u8| u32::from(srgb::DECODE_12[usize::from(c)]);
        [linear(r), linear(g), linear(b), u32::from(a)]
    }
    #[inline]
    fn to_raw(self) -> [f32; 4] {
        let [r, g, b, a] = self.0;
        [srgb::decode(r), srgb::decode(g), srgb::decode(b), f32::from(a)]
    }
    #[inline]
    fn to_raw_lanes(texels: [Self; 4]) -> [[f32; 4]; 4] {
        let channel = |c: usize| texels.each(|t| srgb::decode(t.0[c]));
        let alpha = i32x4::from(texels.each(|t| i32::from(t.0[3]))).round_float().to_array();
        [channel(0), channel(1), channel(2), alpha]
    }
    #[inline]
    fn to_linear(self) -> [f32; 4] {
        let [r, g, b, a] = self.0;
        [srgb::decode(r), srgb::decode(g), srgb::decode(b), unorm_to_f32(u32::from(a), 255)]
    }
    #[inline]
    fn from_linear(linear: [f32; 4]) -> Self {
        let [r, g, b, a] = linear;
        Rgba8Srgb([srgb::encode(r), srgb::encode(g), srgb::encode(b), unorm8_from_f32(a)])
    }
    fn area_average(taps: &AreaTaps<Self>, wx: &AxisWeights, wy: &AxisWeights, alpha: AlphaMode) -> Self {
        // Colour in linear light (f32), weighted by the alpha byte when straight;
        // alpha is linear already, so it is averaged exactly in integers.
        let bytes = taps.each(|row| row.each(|t| t.0));
        let codes = bytes.each(|row| row.each(|t| t.each(u32::from)));
        // At most 255: the cast is exact.
        let alpha_byte = area_average_codes(&codes, wx, wy, AlphaMode::Premultiplied)[3] as u8;
        let alpha_weight = weighted_mean_f32(|j, i| f32::from(bytes[j][i][3]), wx, wy);
        let colour = |c: usize| {
            let linear = match alpha {
                AlphaMode::Straight if alpha_weight > 0.0 => {
                    weighted_mean_f32(|j, i| srgb::decode(bytes[j][i][c]) * f32::from(bytes[j][i][3]), wx, wy)
                        / alpha_weight
                }
                _ => weighted_mean_f32(|j, i| srgb::decode(bytes[j][i][c]), wx, wy),
            };
            srgb::encode(linear)
        };
        Rgba8Srgb([colour(0), colour(1), colour(2), alpha_byte])
    }
    fn box_2x2(src: &[Self], dst: &mut [Self], alpha: AlphaMode) {
        match alpha {
            AlphaMode::Premultiplied => srgb::box_2x2_rgba8(bytemuck::cast_slice(src), bytemuck::cast_slice_mut(dst)),
            AlphaMode::Straight => box_2x2_by_area_average(src, dst, alpha),
        }
    }
}

impl Texel for R8 {
    const CHANNELS: usize = 1;
    const RAW_DIVISOR: [f32; 4] = [255.0, 1.0, 1.0, 1.0];
    const RAW_IS_CODES: bool = true;
    const UNIT_RANGE: bool = true;
    const GPU8_MAX: Option<[u32; 4]> = Some([255; 4]);
    #[inline]
    fn gpu8_codes(self) -> [u32; 4] {
        // Vulkan's substitutes: green and blue 0, alpha 1.
        [u32::from(self.0), 0, 0, 255]
    }
    #[inline]
    fn to_raw(self) -> [f32; 4] {
        [f32::from(self.0), 0.0, 0.0, 1.0]
    }
    #[inline]
    fn to_raw_lanes(texels: [Self; 4]) -> [[f32; 4]; 4] {
        let red = i32x4::from(texels.each(|t| i32::from(t.0))).round_float().to_array();
        [red, [0.0; 4], [0.0; 4], [1.0; 4]]
    }
    #[inline]
    fn to_linear(self) -> [f32; 4] {
        [unorm_to_f32(u32::from(self.0), 255), 0.0, 0.0, 1.0]
    }
    #[inline]
    fn from_linear(linear: [f32; 4]) -> Self {
        R8(unorm8_from_f32(linear[0]))
    }
    fn area_average(taps: &AreaTaps<Self>, wx: &AxisWeights, wy: &AxisWeights, _alpha: AlphaMode) -> Self {
        let denominator = u64::from(wx.total) * u64::from(wy.total);
        let sum = weighted_sum_u64(|j, i| u64::from(taps[j][i].0), wx, wy);
        R8(div_round_ties_even(sum, denominator) as u8) // a mean of bytes fits a byte
    }
    fn box_2x2(src: &[Self], dst: &mut [Self], _alpha: AlphaMode) {
        box_filter::r8(bytemuck::cast_slice(src), bytemuck::cast_slice_mut(dst));
    }
}

impl Texel for Rgba32F {
    const CHANNELS: usize = 4;
    #[inline]
    fn to_linear(self) -> [f32; 4] {
        self.0
    }
    #[inline]
    fn from_linear(linear: [f32; 4]) -> Self {
        Rgba32F(linear)
    }
    fn box_2x2(src: &[Self], dst: &mut [Self], alpha: AlphaMode) {
        match alpha {
            AlphaMode::Premultiplied => box_filter::rgba32f(bytemuck::cast_slice(src), bytemuck::cast_slice_mut(dst)),
            AlphaMode::Straight => box_2x2_by_area_average(src, dst, alpha),
        }
    }
}

impl Texel for R32F {
    const CHANNELS: usize = 1;
    #[inline]
    fn to_raw_lanes(texels: [Self; 4]) -> [[f32; 4]; 4] {
        [texels.each(|t| t.0), [0.0; 4], [0.0; 4], [1.0; 4]]
    }
    #[inline]
    fn to_linear(self) -> [f32; 4] {
        [self.0, 0.0, 0.0, 1.0]
    }
    #[inline]
    fn from_linear(linear: [f32; 4]) -> Self {
        R32F(linear[0])
    }
    fn area_average(taps: &AreaTaps<Self>, wx: &AxisWeights, wy: &AxisWeights, _alpha: AlphaMode) -> Self {
        R32F(weighted_mean_f32(|j, i| taps[j][i].0, wx, wy))
    }
    fn box_2x2(src: &[Self], dst: &mut [Self], _alpha: AlphaMode) {
        box_filter::r32f(bytemuck::cast_slice(src), bytemuck::cast_slice_mut(dst));
    }
}

pod_texel!(
    /// 8-bit unsigned normalised BGRA, bytes in B, G, R, A order (Vulkan
    /// `B8G8R8A8_UNORM`: display and Windows surfaces). Everything as
    /// [`Rgba8`], red and blue swapped.
    ///
    /// ```
    /// use mipfilter::{Bgra8, Texel};
    /// assert_eq!(Bgra8([255, 0, 0, 255]).to_linear(), [0.0, 0.0, 1.0, 1.0]);
    /// ```
    Bgra8([u8; 4])
);
pod_texel!(
    /// 8-bit BGRA with sRGB-encoded colour and linear alpha, bytes in B, G,
    /// R, A order (Vulkan `B8G8R8A8_SRGB`). Everything as [`Rgba8Srgb`], red
    /// and blue swapped.
    ///
    /// ```
    /// use mipfilter::{Bgra8Srgb, Texel};
    /// assert_eq!(Bgra8Srgb([0, 0, 255, 255]).to_linear(), [1.0, 0.0, 0.0, 1.0]);
    /// ```
    Bgra8Srgb([u8; 4])
);

/// Bytes `[b, g, r, a]` as `[r, g, b, a]` (and back: the swap is its own inverse).
#[inline(always)]
fn swap_red_blue([first, g, third, a]: [u8; 4]) -> [u8; 4] {
    [third, g, first, a]
}

/// A BGRA format as its RGBA twin `$rgba`: decoding swaps red and blue;
/// averaging does not need to (it treats the three colour bytes alike and
/// alpha is the fourth byte in both).
macro_rules! bgra_as_rgba {
    ($bgra:ident, $rgba:ident) => {
        impl Texel for $bgra {
            const CHANNELS: usize = 4;
            // Raw texels are in RGBA order (`to_raw` swaps first).
            const RAW_DIVISOR: [f32; 4] = $rgba::RAW_DIVISOR;
            const RAW_IS_CODES: bool = $rgba::RAW_IS_CODES;
            const UNIT_RANGE: bool = true;
            const GPU8_MAX: Option<[u32; 4]> = $rgba::GPU8_MAX;
            #[inline]
            fn gpu8_codes(self) -> [u32; 4] {
                $rgba(swap_red_blue(self.0)).gpu8_codes()
            }
            #[inline]
            fn to_raw(self) -> [f32; 4] {
                $rgba(swap_red_blue(self.0)).to_raw()
            }
            #[inline]
            fn to_raw_lanes(texels: [Self; 4]) -> [[f32; 4]; 4] {
                let [b, g, r, a] = $rgba::to_raw_lanes(texels.each(|t| $rgba(t.0)));
                [r, g, b, a]
            }
            #[inline]
            fn to_linear(self) -> [f32; 4] {
                $rgba(swap_red_blue(self.0)).to_linear()
            }
            #[inline]
            fn from_linear(linear: [f32; 4]) -> Self {
                $bgra(swap_red_blue($rgba::from_linear(linear).0))
            }
            fn area_average(taps: &AreaTaps<Self>, wx: &AxisWeights, wy: &AxisWeights, alpha: AlphaMode) -> Self {
                $bgra($rgba::area_average(&taps.each(|row| row.each(|t| $rgba(t.0))), wx, wy, alpha).0)
            }
            fn box_2x2(src: &[Self], dst: &mut [Self], alpha: AlphaMode) {
                $rgba::box_2x2(bytemuck::cast_slice(src), bytemuck::cast_slice_mut(dst), alpha);
            }
        }
    };
}

bgra_as_rgba!(Bgra8, Rgba8);
bgra_as_rgba!(Bgra8Srgb, Rgba8Srgb);

pod_texel!(
    /// 32-bit float depth (Vulkan `D32_SFLOAT`), read as `[d, 0, 0, 1]`;
    /// the compare entry points compare it. Everything as [`R32F`].
    ///
    /// ```
    /// use mipfilter::{D32F, Texel};
    /// assert_eq!(D32F(0.75).to_linear(), [0.75, 0.0, 0.0, 1.0]);
    /// ```
    D32F(f32)
);

impl Texel for D32F {
    const CHANNELS: usize = 1;
    #[inline]
    fn to_raw_lanes(texels: [Self; 4]) -> [[f32; 4]; 4] {
        R32F::to_raw_lanes(texels.each(|t| R32F(t.0)))
    }
    #[inline]
    fn to_linear(self) -> [f32; 4] {
        R32F(self.0).to_linear()
    }
    #[inline]
    fn from_linear(linear: [f32; 4]) -> Self {
        D32F(R32F::from_linear(linear).0)
    }
    fn area_average(taps: &AreaTaps<Self>, wx: &AxisWeights, wy: &AxisWeights, alpha: AlphaMode) -> Self {
        D32F(R32F::area_average(&taps.each(|row| row.each(|t| R32F(t.0))), wx, wy, alpha).0)
    }
    fn box_2x2(src: &[Self], dst: &mut [Self], alpha: AlphaMode) {
        R32F::box_2x2(bytemuck::cast_slice(src), bytemuck::cast_slice_mut(dst), alpha);
    }
}

#[cfg(test)]
mod unorm_tests {
    use super::unorm_from_f32;

    /// The rule in `f64`, as the encode computed it before: the product of a
    /// 24-bit float and a code below 2^24 is exact there, and so is adding
    /// 1/2 to it (the sum needs at most 50 bits).
    fn by_f64(x: f32, max: u32) -> u32 {
        (f64::from(x.clamp(0.0, 1.0)) * f64::from(max) + 0.5) as u32
    }

    fn neighbours(x: f32) -> impl Iterator<Item = f32> {
        let bits = x.to_bits();
        (bits.saturating_sub(3)..=bits.saturating_add(3)).map(f32::from_bits)
    }

    /// Every code of every format's maximum (and of 2^24 - 1, the largest
    /// allowed), its exact value `k / max` and the half-way points
    /// `(k + 1/2) / max`, each with three floats either side; dense random
    /// floats in [0, 1.25); and the specials.
    #[test]
    fn the_integer_encode_equals_the_f64_rule() {
        let mut checked = 0u64;
        let mut check = |x: f32, max: u32| {
            assert_eq!(unorm_from_f32(x, max), by_f64(x, max), "{x:e} ({:#x}) at max {max}", x.to_bits());
            checked += 1;
        };
        let maxima = [1, 3, 7, 15, 31, 63, 255, 1023, 4095, 65_535, (1 << 24) - 1];
        for max in maxima {
            let step = (max / 70_000).max(1);
            for k in (0..=max).step_by(step as usize) {
                for x in [k as f32 / max as f32, (k as f32 + 0.5) / max as f32] {
                    neighbours(x).for_each(|x| check(x, max));
                }
                // The half-way point computed without rounding the
                // quotient: the nearest floats on each side of it.
                let half = (f64::from(k) + 0.5) / f64::from(max);
                neighbours(half as f32).for_each(|x| check(x, max));
            }
            for x in [
                0.0,
                -0.0,
                1.0,
                -1.0,
                0.5,
                f32::NAN,
                -f32::NAN,
                f32::INFINITY,
                f32::NEG_INFINITY,
                1e-45,
                1e-38,
                1.5e-8,
                3.0e-8,
                2.0,
                f32::MAX,
            ] {
                check(x, max);
            }
        }
        let mut state = 0x2545_f491_4f6c_dd1du64;
        for _ in 0..400_000 {
            state ^= state << 13;
            state ^= state >> 7;
            state ^= state << 17;
            let x = (state >> 40) as f32 / (1u64 << 24) as f32 * 1.25;
            let max = maxima[(state % maxima.len() as u64) as usize];
            check(x, max);
            // And floats of every exponent, tiny ones included.
            check(f32::from_bits((state as u32) & 0x3fff_ffff), max);
        }
        assert!(checked > 3_000_000, "{checked}");
    }

    /// Every float from 0 to 1 at every format's maximum (about 10^10
    /// encodes: `cargo test --release --lib -- --ignored every_float`).
    #[test]
    #[ignore = "exhaustive: minutes in release"]
    fn every_float_in_the_unit_range_encodes_as_in_f64() {
        for max in [1, 3, 15, 31, 63, 255, 1023, 65_535] {
            for bits in 0..=1.0f32.to_bits() {
                let x = f32::from_bits(bits);
                assert_eq!(unorm_from_f32(x, max), by_f64(x, max), "{x:e} at max {max}");
            }
        }
    }
}

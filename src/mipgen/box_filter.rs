//! The fast 2x2 box of mip generation, with `wide`: the built-in formats'
//! [`Texel::box_2x2`](crate::Texel::box_2x2). Every function here computes
//! exactly what the scalar area average computes for weights `[1, 1] x [1, 1]`
//! (8-bit: one rounding, to nearest, ties to even; floats:
//! `((a + b) + (c + d)) / 4`), only many texels at a time.

use crate::arrays::Each;
use wide::{f32x4, u32x4};

/// `s / 4` rounded to nearest, ties to even, in each 16-bit half of each lane
/// (`s <= 1020` per half): `(s + 1 + bit2(s)) >> 2`.
#[inline(always)]
fn quarter_ties_even_u16_pairs(s: u32x4) -> u32x4 {
    let ones = u32x4::splat(0x0001_0001);
    ((s + ones + ((s >> 2_u32) & ones)) >> 2_u32) & u32x4::splat(0x00ff_00ff)
}

/// Four groups of four RGBA8 texels (group `g` = `groups[g]`, texel k in
/// lane k, as little-endian words) to the four averaged texels.
#[inline(always)]
fn rgba8_groups(groups: [u32x4; 4]) -> u32x4 {
    // After the transpose, vector k holds texel k of every group.
    let [t0, t1, t2, t3] = f32x4::transpose(groups.each(f32x4::from_bits)).each(f32x4::to_bits);
    let even = u32x4::splat(0x00ff_00ff);
    // Red and blue (even bytes) and green and alpha (odd bytes) in 16-bit halves.
    let low = (t0 & even) + (t1 & even) + (t2 & even) + (t3 & even);
    let high = ((t0 >> 8_u32) & even) + ((t1 >> 8_u32) & even) + ((t2 >> 8_u32) & even) + ((t3 >> 8_u32) & even);
    quarter_ties_even_u16_pairs(low) | (quarter_ties_even_u16_pairs(high) << 8_u32)
}

/// Four little-endian words from a slice of at least four.
#[inline(always)]
fn words4(words: &[u32]) -> u32x4 {
    match words {
        [a, b, c, d, ..] => u32x4::from([*a, *b, *c, *d]),
        _ => u32x4::ZERO,
    }
}

/// RGBA8 (unorm bytes): `dst[k]` from `src[4k..4k+4]`.
pub(crate) fn rgba8(src: &[[u8; 4]], dst: &mut [[u8; 4]]) {
    // Aligned buffers (the usual case) are read and written as whole words.
    if let (Ok(src_words), Ok(dst_words)) =
        (bytemuck::try_cast_slice::<[u8; 4], u32>(src), bytemuck::try_cast_slice_mut::<[u8; 4], u32>(dst))
    {
        let mut out = dst_words.chunks_exact_mut(4);
        let mut groups = src_words.chunks_exact(16);
        for (out, group) in (&mut out).zip(&mut groups) {
            // Both chunk lengths are exact (16 and 4), so the conversions succeed.
            if let (Ok(group), Ok(out)) = (<&[u32; 16]>::try_from(group), <&mut [u32; 4]>::try_from(out)) {
                *out = rgba8_groups(bytemuck::cast::<[u32; 16], [u32x4; 4]>(*group)).to_array();
            }
        }
        if !groups.remainder().is_empty() {
            rgba8_tail(groups.remainder().iter().copied(), out.into_remainder());
        }
        return;
    }
    let mut out = dst.chunks_exact_mut(4);
    let mut groups = src.chunks_exact(16);
    for (out, group) in (&mut out).zip(&mut groups) {
        let mut words = [0u32; 16];
        for (word, texel) in words.iter_mut().zip(group) {
            *word = u32::from_le_bytes(*texel);
        }
        let averaged = rgba8_groups([words4(&words), words4(&words[4..]), words4(&words[8..]), words4(&words[12..])]);
        for (slot, word) in out.iter_mut().zip(averaged.to_array()) {
            *slot = word.to_le_bytes();
        }
    }
    let mut tail = [0u32; 4];
    rgba8_tail(groups.remainder().iter().map(|t| u32::from_le_bytes(*t)), &mut tail);
    for (slot, word) in out.into_remainder().iter_mut().zip(tail) {
        *slot = word.to_le_bytes();
    }
}

/// The last (fewer than four) destination texels, from up to 15 source words.
fn rgba8_tail(source: impl Iterator<Item = u32>, out: &mut [u32]) {
    let mut words = [0u32; 16];
    for (slot, word) in words.iter_mut().zip(source) {
        *slot = word;
    }
    let averaged = rgba8_groups([words4(&words), words4(&words[4..]), words4(&words[8..]), words4(&words[12..])]);
    for (slot, word) in out.iter_mut().zip(averaged.to_array()) {
        *slot = word;
    }
}

/// R8: `dst[k]` from `src[4k..4k+4]`, sixteen destination texels at a time.
pub(crate) fn r8(src: &[u8], dst: &mut [u8]) {
    let average = |group: &[u8]| -> [u8; 4] {
        // Four groups of four bytes, one group a lane.
        let word = |g: usize| u32::from_le_bytes([group[4 * g], group[4 * g + 1], group[4 * g + 2], group[4 * g + 3]]);
        let v = u32x4::from([word(0), word(1), word(2), word(3)]);
        let even = u32x4::splat(0x00ff_00ff);
        let pairs = (v & even) + ((v >> 8_u32) & even); // two partial sums per lane
        let sums = (pairs & u32x4::splat(0xffff)) + (pairs >> 16_u32);
        let q: u32x4 = (sums + u32x4::ONE + ((sums >> 2_u32) & u32x4::ONE)) >> 2_u32;
        q.to_array().each(|b| b as u8) // each at most 255
    };
    let mut dst_chunks = dst.chunks_exact_mut(4);
    let mut src_chunks = src.chunks_exact(16);
    for (out, group) in (&mut dst_chunks).zip(&mut src_chunks) {
        out.copy_from_slice(&average(group));
    }
    let mut last = [0u8; 16];
    for (slot, byte) in last.iter_mut().zip(src_chunks.remainder()) {
        *slot = *byte;
    }
    for (slot, byte) in dst_chunks.into_remainder().iter_mut().zip(average(&last)) {
        *slot = byte;
    }
}

/// RGBA32F: `((a + b) + (c + d)) / 4` per channel, one texel an `f32x4`.
pub(crate) fn rgba32f(src: &[[f32; 4]], dst: &mut [[f32; 4]]) {
    for (out, group) in dst.iter_mut().zip(src.chunks_exact(4)) {
        let t = |k: usize| f32x4::from(group[k]);
        *out = (((t(0) + t(1)) + (t(2) + t(3))) / f32x4::splat(4.0)).to_array();
    }
}

/// R32F: four destination texels an `f32x4` (after a transpose of 16 sources).
pub(crate) fn r32f(src: &[f32], dst: &mut [f32]) {
    let average = |group: &[f32]| -> [f32; 4] {
        let g = |k: usize| f32x4::from([group[4 * k], group[4 * k + 1], group[4 * k + 2], group[4 * k + 3]]);
        let [a, b, c, d] = f32x4::transpose([g(0), g(1), g(2), g(3)]);
        (((a + b) + (c + d)) / f32x4::splat(4.0)).to_array()
    };
    let mut dst_chunks = dst.chunks_exact_mut(4);
    let mut src_chunks = src.chunks_exact(16);
    for (out, group) in (&mut dst_chunks).zip(&mut src_chunks) {
        out.copy_from_slice(&average(group));
    }
    let mut last = [0.0f32; 16];
    for (slot, value) in last.iter_mut().zip(src_chunks.remainder()) {
        *slot = *value;
    }
    for (slot, value) in dst_chunks.into_remainder().iter_mut().zip(average(&last)) {
        *slot = value;
    }
}

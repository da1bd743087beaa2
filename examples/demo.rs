//! Renders a ground plane from right above it to the horizon, textured with
//! lettered tiles over a fine checker, four ways side by side: nearest,
//! bilinear, trilinear and 16x anisotropic. Near the camera the texture is
//! magnified (nearest shows blocks, bilinear smooths them); towards the
//! horizon it is minified hard (nearest and bilinear alias, trilinear blurs,
//! anisotropic keeps the lines): each panel has a 3x zoomed inset of its
//! horizon. Writes one PNG and prints where.
//!
//! ```text
//! cargo run --release --example demo [-- OUTPUT.png [PANEL_WIDTH]]
//! ```

use mipfilter::Lod;
use mipfilter::{BuildOptions, Rgba8Srgb, Sampler, Texture, Tiled, srgb};

const TEXTURE_SIZE: u32 = 1024;
/// The reference panel size; the picture scales with the panel width asked for.
const PANEL_W: u32 = 640;
const PANEL_H: u32 = 360;
/// Screen row of the horizon inside a panel.
const HORIZON: f32 = 60.0;
/// Camera height and focal length (pixels); the texture repeats every
/// `1 / TEXTURE_REPEAT` world units, so the nearest rows are magnified.
const CAMERA_HEIGHT: f32 = 1.0;
const FOCAL: f32 = 320.0;
const TEXTURE_REPEAT: f32 = 0.06;
/// Letters on the tiles, one per 256-texel tile.
const LETTERS: [char; 8] = ['M', 'I', 'P', 'F', 'I', 'L', 'T', 'E'];

/// The procedural texture: a 4-texel checker under 256-texel tiles, each
/// with a large letter and a red border, so every scale shows something.
fn texel(x: u32, y: u32) -> Rgba8Srgb {
    let (cell_x, cell_y) = (x / 256, y / 256);
    let (in_x, in_y) = (x % 256, y % 256);
    if in_x < 6 || in_y < 6 {
        return Rgba8Srgb([220, 40, 30, 255]);
    }
    // The letter: a 5x7 glyph at 28 texels a glyph pixel, centred.
    let letter = LETTERS[((cell_x + 3 * cell_y) % LETTERS.len() as u32) as usize];
    let (gx, gy) = (in_x.wrapping_sub(58) / 28, in_y.wrapping_sub(30) / 28);
    if gx < 5 && gy < 7 && glyph(letter)[gy as usize] & (0x10 >> gx) != 0 {
        return Rgba8Srgb([25, 70, 160, 255]);
    }
    if (x / 4 + y / 4).is_multiple_of(2) { Rgba8Srgb([245, 240, 225, 255]) } else { Rgba8Srgb([150, 150, 140, 255]) }
}

/// Texture coordinates and their screen derivatives at a panel pixel, from
/// the perspective mapping of a ground plane (analytic derivatives).
fn ground(px: f32, py: f32) -> Option<([f32; 2], [f32; 2], [f32; 2])> {
    let below = py - HORIZON;
    if below <= 0.5 {
        return None;
    }
    let scale = TEXTURE_REPEAT;
    let depth = CAMERA_HEIGHT * FOCAL / below;
    let lateral = (px - PANEL_W as f32 / 2.0) * CAMERA_HEIGHT / below;
    let uv = [lateral * scale, depth * scale];
    let ddx = [CAMERA_HEIGHT / below * scale, 0.0];
    let ddy = [
        -(px - PANEL_W as f32 / 2.0) * CAMERA_HEIGHT / (below * below) * scale,
        -CAMERA_HEIGHT * FOCAL / (below * below) * scale,
    ];
    Some((uv, ddx, ddy))
}

/// 5x7 glyphs for the labels, one row a byte (low 5 bits, MSB left).
fn glyph(c: char) -> [u8; 7] {
    match c {
        'A' => [0x0e, 0x11, 0x11, 0x1f, 0x11, 0x11, 0x11],
        'B' => [0x1e, 0x11, 0x11, 0x1e, 0x11, 0x11, 0x1e],
        'E' => [0x1f, 0x10, 0x10, 0x1e, 0x10, 0x10, 0x1f],
        'F' => [0x1f, 0x10, 0x10, 0x1e, 0x10, 0x10, 0x10],
        'M' => [0x11, 0x1b, 0x15, 0x15, 0x11, 0x11, 0x11],
        'P' => [0x1e, 0x11, 0x11, 0x1e, 0x10, 0x10, 0x10],
        'I' => [0x0e, 0x04, 0x04, 0x04, 0x04, 0x04, 0x0e],
        'L' => [0x10, 0x10, 0x10, 0x10, 0x10, 0x10, 0x1f],
        'N' => [0x11, 0x19, 0x15, 0x13, 0x11, 0x11, 0x11],
        'O' => [0x0e, 0x11, 0x11, 0x11, 0x11, 0x11, 0x0e],
        'R' => [0x1e, 0x11, 0x11, 0x1e, 0x14, 0x12, 0x11],
        'S' => [0x0f, 0x10, 0x10, 0x0e, 0x01, 0x01, 0x1e],
        'T' => [0x1f, 0x04, 0x04, 0x04, 0x04, 0x04, 0x04],
        'X' => [0x11, 0x11, 0x0a, 0x04, 0x0a, 0x11, 0x11],
        '1' => [0x04, 0x0c, 0x04, 0x04, 0x04, 0x04, 0x0e],
        '6' => [0x06, 0x08, 0x10, 0x1e, 0x11, 0x11, 0x0e],
        _ => [0; 7],
    }
}

fn draw_label(image: &mut image::RgbImage, left: u32, top: u32, text: &str) {
    const SCALE: u32 = 3;
    for (i, c) in text.chars().enumerate() {
        let rows = glyph(c);
        for (row, bits) in rows.iter().enumerate() {
            for col in 0..5 {
                if bits & (0x10 >> col) == 0 {
                    continue;
                }
                for dy in 0..SCALE {
                    for dx in 0..SCALE {
                        let x = left + (i as u32 * 6 + col) * SCALE + dx;
                        let y = top + row as u32 * SCALE + dy;
                        if x < image.width() && y < image.height() {
                            image.put_pixel(x, y, image::Rgb([255, 255, 0]));
                        }
                    }
                }
            }
        }
    }
}

fn main() -> Result<(), Box<dyn std::error::Error>> {
    let output = std::env::args().nth(1).unwrap_or_else(|| "mipfilter-demo.png".into());
    let base: Vec<Rgba8Srgb> =
        (0..TEXTURE_SIZE * TEXTURE_SIZE).map(|i| texel(i % TEXTURE_SIZE, i / TEXTURE_SIZE)).collect();
    let mut storage = vec![Rgba8Srgb::default(); Tiled::required_len(TEXTURE_SIZE, TEXTURE_SIZE)];
    let texture = Texture::<Rgba8Srgb>::build(
        &base,
        TEXTURE_SIZE,
        TEXTURE_SIZE,
        TEXTURE_SIZE as usize,
        &mut storage,
        BuildOptions::default(),
    )?;

    type Render = fn(&Texture<'_, Rgba8Srgb>, [f32; 2], [f32; 2], [f32; 2]) -> [f32; 4];
    let panels: [(&str, Render); 4] = [
        ("NEAREST", |t, uv, _, _| Sampler::NEAREST.sample(t, [uv[0], uv[1]], Lod::Base)),
        ("BILINEAR", |t, uv, _, _| Sampler::BILINEAR.sample(t, [uv[0], uv[1]], Lod::Base)),
        ("TRILINEAR", |t, uv, dx, dy| Sampler::TRILINEAR.sample(t, [uv[0], uv[1]], Lod::Grad(dx, dy))),
        ("ANISO 16X", |t, uv, dx, dy| Sampler::anisotropic(16.0).sample(t, [uv[0], uv[1]], Lod::Grad(dx, dy))),
    ];
    // Render at the reference panel size scaled to the width asked for.
    let width: u32 = std::env::args().nth(2).and_then(|w| w.parse().ok()).unwrap_or(PANEL_W).clamp(160, 1920);
    let scale = width as f32 / PANEL_W as f32;
    let (panel_w, panel_h) = (width, (PANEL_H as f32 * scale) as u32);
    let mut image = image::RgbImage::new(panel_w * 2, panel_h * 2);
    for (index, (label, render)) in panels.iter().enumerate() {
        let (left, top) = ((index as u32 % 2) * panel_w, (index as u32 / 2) * panel_h);
        // Panel pixel (x, y) in reference-panel units, at any scale.
        let colour_at = |x: f32, y: f32| {
            let colour = match ground(x / scale, y / scale) {
                None => [0.35, 0.55, 0.85, 1.0], // sky
                Some((uv, ddx, ddy)) => render(&texture, uv, ddx.map(|d| d / scale), ddy.map(|d| d / scale)),
            };
            image::Rgb([srgb::encode(colour[0]), srgb::encode(colour[1]), srgb::encode(colour[2])])
        };
        for py in 0..panel_h {
            for px in 0..panel_w {
                image.put_pixel(left + px, top + py, colour_at(px as f32 + 0.5, py as f32 + 0.5));
            }
        }
        // The inset: the strip just below the horizon, 3x, top right.
        let (inset_w, inset_h) = (panel_w / 3, panel_h / 4);
        let (inset_left, inset_top) = (left + panel_w - inset_w - 8, top + 8);
        let (source_left, source_top) = ((panel_w - inset_w / 3) as f32 / 2.0, HORIZON * scale + 1.0);
        for iy in 0..inset_h {
            for ix in 0..inset_w {
                let border = ix < 2 || iy < 2 || ix + 2 >= inset_w || iy + 2 >= inset_h;
                let pixel = if border {
                    image::Rgb([255, 255, 0])
                } else {
                    colour_at(source_left + (ix / 3) as f32 + 0.5, source_top + (iy / 3) as f32 + 0.5)
                };
                image.put_pixel(inset_left + ix, inset_top + iy, pixel);
            }
        }
        draw_label(&mut image, left + 12, top + 12, label);
    }
    image.save(&output)?;
    println!("wrote {output} ({}x{}: nearest, bilinear / trilinear, 16x anisotropic)", image.width(), image.height());
    Ok(())
}

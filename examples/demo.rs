//! Renders a ground plane receding to the horizon, textured with a pattern
//! that aliases badly (a fine checker crossed by thin lines), four ways side
//! by side: nearest, bilinear, trilinear and 16x anisotropic. Writes one PNG
//! and prints where.
//!
//! ```text
//! cargo run --release --example demo [-- OUTPUT.png]
//! ```

use mipfilter::{BuildOptions, Rgba8Srgb, Sampler, Texture, Tiled, srgb};

const TEXTURE_SIZE: u32 = 1024;
const PANEL_W: u32 = 640;
const PANEL_H: u32 = 360;
/// Screen row of the horizon inside a panel.
const HORIZON: f32 = 60.0;
/// Camera height and focal length (pixels); the texture repeats every world unit.
const CAMERA_HEIGHT: f32 = 1.0;
const FOCAL: f32 = 320.0;
const TEXTURE_REPEAT: f32 = 0.25;

/// The procedural texture: 4-texel checker, plus 1-texel lines every 64 texels.
fn texel(x: u32, y: u32) -> Rgba8Srgb {
    if x.is_multiple_of(64) || y.is_multiple_of(64) {
        return Rgba8Srgb([230, 40, 30, 255]);
    }
    if x % 64 == 32 || y % 64 == 32 {
        return Rgba8Srgb([30, 60, 220, 255]);
    }
    if (x / 4 + y / 4).is_multiple_of(2) { Rgba8Srgb([245, 245, 235, 255]) } else { Rgba8Srgb([20, 20, 25, 255]) }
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
        ("NEAREST", |t, uv, _, _| Sampler::NEAREST.sample(t, uv[0], uv[1])),
        ("BILINEAR", |t, uv, _, _| Sampler::BILINEAR.sample(t, uv[0], uv[1])),
        ("TRILINEAR", |t, uv, dx, dy| Sampler::TRILINEAR.sample_grad(t, uv[0], uv[1], dx, dy)),
        ("ANISO 16X", |t, uv, dx, dy| Sampler::anisotropic(16.0).sample_grad(t, uv[0], uv[1], dx, dy)),
    ];
    let mut image = image::RgbImage::new(PANEL_W * 2, PANEL_H * 2);
    for (index, (label, render)) in panels.iter().enumerate() {
        let (left, top) = ((index as u32 % 2) * PANEL_W, (index as u32 / 2) * PANEL_H);
        for py in 0..PANEL_H {
            for px in 0..PANEL_W {
                let colour = match ground(px as f32 + 0.5, py as f32 + 0.5) {
                    // Sky.
                    None => [0.35, 0.55, 0.85, 1.0],
                    Some((uv, ddx, ddy)) => render(&texture, uv, ddx, ddy),
                };
                let encoded = [srgb::encode(colour[0]), srgb::encode(colour[1]), srgb::encode(colour[2])];
                image.put_pixel(left + px, top + py, image::Rgb(encoded));
            }
        }
        draw_label(&mut image, left + 12, top + 12, label);
    }
    image.save(&output)?;
    println!("wrote {output} ({}x{}: nearest, bilinear / trilinear, 16x anisotropic)", image.width(), image.height());
    Ok(())
}

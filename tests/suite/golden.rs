//! Golden images: small fixed scenes rendered through the public API and
//! compared with the PNGs committed under `tests/suite/golden/` (colour stored
//! sRGB-encoded, alpha linear), at most one code per channel apart. A refactor that changes what users see fails here until
//! the images are regenerated on purpose and the change is reviewed:
//!
//! ```text
//! scripts/bless-golden      # MIPFILTER_BLESS=1 cargo test --test suite golden::
//! ```
//!
//! Scenes: a ground plane to the horizon under each filter (the demo's view,
//! small), the five wrap modes around a 4x4 texture, an sRGB texture
//! minified, and every level of an odd-sized chain.

use mipfilter::*;
use std::path::PathBuf;

/// Linear RGBA results, stored as `Rgba8Srgb` would store them: colour
/// sRGB-encoded (nearest code), alpha linear. Dark detail keeps its steps
/// (a linear 8-bit code would quantise most of it to 0 or 1).
struct Picture {
    width: u32,
    height: u32,
    pixels: Vec<[f32; 4]>,
}

impl Picture {
    fn new(width: u32, height: u32) -> Self {
        Picture { width, height, pixels: vec![[0.0, 0.0, 0.0, 1.0]; (width * height) as usize] }
    }
    fn set(&mut self, x: u32, y: u32, rgba: [f32; 4]) {
        self.pixels[(y * self.width + x) as usize] = rgba;
    }
    fn codes(&self) -> Vec<u8> {
        self.pixels.iter().flat_map(|&p| Rgba8Srgb::from_linear(p).0).collect()
    }
}

fn golden_path(name: &str) -> PathBuf {
    PathBuf::from(env!("CARGO_MANIFEST_DIR")).join("tests/suite/golden").join(format!("{name}.png"))
}

/// Whether this run writes the images (`MIPFILTER_BLESS=1`).
fn blessing() -> bool {
    std::env::var_os("MIPFILTER_BLESS").is_some()
}

/// The end of every golden test: a run that blessed has checked nothing,
/// so it fails all the same (`scripts/bless-golden` runs the check again
/// afterwards).
fn fail_if_blessed() {
    assert!(!blessing(), "images blessed: review them (git diff), then run again without MIPFILTER_BLESS");
}

/// Compare with the committed image, within one stored code per channel;
/// under `MIPFILTER_BLESS=1` write it instead.
fn check(name: &str, picture: &Picture) {
    let path = golden_path(name);
    let codes = picture.codes();
    if blessing() {
        std::fs::create_dir_all(path.parent().unwrap()).unwrap();
        image::RgbaImage::from_raw(picture.width, picture.height, codes).unwrap().save(&path).unwrap();
        return;
    }
    let golden = image::open(&path)
        .unwrap_or_else(|e| panic!("{}: {e} (run scripts/bless-golden to create it)", path.display()))
        .to_rgba8();
    assert_eq!((golden.width(), golden.height()), (picture.width, picture.height), "{name}: size");
    let mut worst = (0u8, 0usize);
    for (index, (&want, &got)) in golden.as_raw().iter().zip(&codes).enumerate() {
        let diff = want.abs_diff(got);
        if diff > worst.0 {
            worst = (diff, index);
        }
    }
    let (diff, index) = worst;
    let (pixel, channel) = (index / 4, index % 4);
    assert!(
        diff <= 1,
        "{name}: pixel ({}, {}) channel {channel} differs by {diff}/255 from {} (regenerate with scripts/bless-golden if intended)",
        pixel as u32 % picture.width,
        pixel as u32 / picture.width,
        path.display()
    );
}

/// A texture with detail at every scale: a 4-texel checker crossed by lines
/// every 32 texels, tinted by position.
fn pattern(x: u32, y: u32) -> Rgba8Srgb {
    if x.is_multiple_of(32) || y.is_multiple_of(32) {
        return Rgba8Srgb([230, 40, 30, 255]);
    }
    let tint = (x * 255 / 128) as u8;
    if (x / 4 + y / 4).is_multiple_of(2) {
        Rgba8Srgb([245, 245 - tint / 2, 200, 255])
    } else {
        Rgba8Srgb([20, tint / 3, 60, 255])
    }
}

fn pattern_texture(storage: &mut Vec<Rgba8Srgb>) -> Texture<'_, Rgba8Srgb, Tiled> {
    let size = 128u32;
    let base: Vec<Rgba8Srgb> = (0..size * size).map(|i| pattern(i % size, i / size)).collect();
    *storage = vec![Rgba8Srgb::default(); Tiled::required_len(size, size)];
    Texture::build(&base, size, size, size as usize, storage, BuildOptions::default()).unwrap()
}

/// The ground plane, through the derivative batch (the renderer's path).
fn ground_plane(sampler: &Sampler, texture: &Texture<'_, Rgba8Srgb, Tiled>) -> Picture {
    let (w, h, horizon, focal) = (96u32, 64u32, 8.0f32, 48.0f32);
    let mut picture = Picture::new(w, h);
    for y in 0..h {
        let below = y as f32 + 0.5 - horizon;
        if below <= 0.5 {
            continue;
        }
        let scale = 0.25;
        let u: Vec<f32> = (0..w).map(|x| (x as f32 + 0.5 - w as f32 / 2.0) / below * scale).collect();
        let uv: Vec<[f32; 2]> = u.iter().map(|&u| [u, focal / below * scale]).collect();
        let ddx = vec![[scale / below, 0.0]; w as usize];
        let ddy: Vec<[f32; 2]> = (0..w)
            .map(|x| [-(x as f32 + 0.5 - w as f32 / 2.0) / (below * below) * scale, -focal / (below * below) * scale])
            .collect();
        let mut out = vec![[0.0; 4]; w as usize];
        sampler.sample_batch(texture, &uv, Lods::Grad(&ddx, &ddy), &mut out).unwrap();
        for (x, rgba) in out.into_iter().enumerate() {
            picture.set(x as u32, y, rgba);
        }
    }
    picture
}

#[test]
fn ground_plane_under_each_filter() {
    let mut storage = vec![];
    let texture = pattern_texture(&mut storage);
    let filters = [
        ("plane-nearest", Sampler::NEAREST),
        ("plane-bilinear", Sampler::BILINEAR),
        ("plane-trilinear", Sampler::TRILINEAR),
        ("plane-aniso16", Sampler::anisotropic(16.0)),
        ("plane-ewa", Sampler::anisotropic(16.0).with_anisotropy(Anisotropy::Ewa)),
    ];
    for (name, sampler) in filters {
        check(name, &ground_plane(&sampler, &texture));
    }
    fail_if_blessed();
}

#[test]
fn wrap_modes_around_a_small_texture() {
    let base: Vec<Rgba8> = (0..16u8).map(|i| Rgba8([i * 16, 255 - i * 16, (i % 4) * 80, 255])).collect();
    let mut storage = vec![Rgba8::default(); Linear::required_len(4, 4)];
    let texture =
        Texture::<Rgba8, Linear>::build_with_layout(&base, 4, 4, 4, &mut storage, BuildOptions::default()).unwrap();
    let modes = [Wrap::Repeat, Wrap::MirroredRepeat, Wrap::ClampToEdge, Wrap::ClampToBorder, Wrap::MirrorClampToEdge];
    // Five panels of u, v in [-1.25, 2.25], bilinear, one per mode.
    let panel = 40u32;
    let mut picture = Picture::new(panel * 5, panel);
    for (k, mode) in modes.into_iter().enumerate() {
        let sampler = Sampler::BILINEAR.with_wrap(mode, mode).with_border([0.1, 0.2, 0.9, 1.0]);
        for y in 0..panel {
            for x in 0..panel {
                let to_uv = |p: u32| -1.25 + 3.5 * (p as f32 + 0.5) / panel as f32;
                picture.set(k as u32 * panel + x, y, sampler.sample(&texture, [to_uv(x), to_uv(y)], Lod::Base));
            }
        }
    }
    check("wrap-modes", &picture);
    fail_if_blessed();
}

#[test]
fn srgb_texture_minified() {
    let mut storage = vec![];
    let texture = pattern_texture(&mut storage);
    // The whole texture on 48x48 pixels at LODs 0.5 to 2.5 across.
    let n = 48u32;
    let mut picture = Picture::new(n, n);
    let sampler = Sampler::TRILINEAR.with_wrap(Wrap::ClampToEdge, Wrap::ClampToEdge);
    for y in 0..n {
        for x in 0..n {
            let (u, v) = ((x as f32 + 0.5) / n as f32, (y as f32 + 0.5) / n as f32);
            picture.set(x, y, sampler.sample(&texture, [u, v], Lod::At(0.5 + 2.0 * u)));
        }
    }
    check("srgb-minified", &picture);
    fail_if_blessed();
}

#[test]
fn every_level_of_an_odd_chain() {
    let (w, h) = (37u32, 23u32);
    let base: Vec<Rgba8> = (0..w * h)
        .map(|i| {
            Rgba8([((i % w) * 7) as u8, ((i / w) * 11) as u8, if (i % w + i / w) % 3 == 0 { 255 } else { 0 }, 255])
        })
        .collect();
    let mut storage = vec![Rgba8::default(); Tiled::required_len(w, h)];
    let texture = Texture::<Rgba8>::build(&base, w, h, w as usize, &mut storage, BuildOptions::default()).unwrap();
    // The levels side by side, each texel a pixel (nearest, one level each).
    let mut picture = Picture::new(w * 2, h);
    let mut left = 0;
    for (k, level) in texture.geometry().levels().iter().enumerate() {
        for y in 0..level.height {
            for x in 0..level.width {
                picture.set(left + x, y, texture.texel(k, x, y).unwrap().to_linear());
            }
        }
        left += level.width + 1;
    }
    check("odd-chain", &picture);
    fail_if_blessed();
}

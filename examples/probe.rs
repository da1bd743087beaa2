//! Sample a PNG from the command line.
//!
//! ```text
//! cargo run --release --example probe -- --texture FILE.png [--filter nearest|bilinear|trilinear|aniso]
//!     [--wrap repeat|clamp|mirror|border|mirror-clamp] [--max-aniso N] [--srgb]
//!     [--precision f32|gpu8] [--mips-from DIR] [--dump-mips DIR]
//! ```
//!
//! Queries come on stdin, one a line: `u v` (LOD 0), `u v lod`, or
//! `u v dudx dvdx dudy dvdy` (LOD and anisotropy from derivatives). Each prints
//! `r g b a` in linear light. A malformed line gets a message on stderr naming
//! its number; the other lines still run.
//!
//! Filters: `nearest` is nearest texel and nearest level; `bilinear` is
//! bilinear on the nearest level; `trilinear` blends two levels; `aniso` is
//! trilinear with up to `--max-aniso` (default 16) taps along the footprint.
//! `--precision gpu8` filters as GPUs do for 8-bit textures (8-bit bilinear
//! weights, integer blends, sRGB through a 12-bit table; spec section 7a);
//! the default `f32` is the reference arithmetic.
//! `--mips-from DIR` reads every level from `DIR/level0.png`, `level1.png`, ...
//! instead of generating them; `--dump-mips DIR` writes the levels used there.

use mipfilter::{
    BuildOptions, Filter, Geometry, Layout, MipMode, Precision, Rgba8, Rgba8Srgb, Sampler, Texel, Texture, Tiled, Wrap,
};
use std::io::{BufRead, Write};
use std::path::{Path, PathBuf};
use std::process::ExitCode;

struct Options {
    texture: PathBuf,
    filter: String,
    wrap: Wrap,
    max_aniso: f32,
    srgb: bool,
    precision: Precision,
    mips_from: Option<PathBuf>,
    dump_mips: Option<PathBuf>,
}

const USAGE: &str = "usage: probe --texture FILE.png [--filter nearest|bilinear|trilinear|aniso] \
[--wrap repeat|clamp|mirror|border|mirror-clamp] [--max-aniso N] [--srgb] [--precision f32|gpu8] \
[--mips-from DIR] [--dump-mips DIR]\n\
  --precision gpu8: GPU precision (8-bit bilinear weights, integer blends, sRGB via a 12-bit table);\n\
  the default f32 is the reference arithmetic.";

fn parse_options() -> Result<Options, String> {
    let mut args = std::env::args().skip(1);
    let mut options = Options {
        texture: PathBuf::new(),
        filter: "trilinear".into(),
        wrap: Wrap::Repeat,
        max_aniso: 16.0,
        srgb: false,
        precision: Precision::F32,
        mips_from: None,
        dump_mips: None,
    };
    let mut texture = None;
    while let Some(arg) = args.next() {
        let mut value = || args.next().ok_or_else(|| format!("{arg} needs a value"));
        match arg.as_str() {
            "--texture" => texture = Some(PathBuf::from(value()?)),
            "--filter" => {
                options.filter = value()?;
                if !["nearest", "bilinear", "trilinear", "aniso"].contains(&options.filter.as_str()) {
                    return Err(format!("unknown filter {:?}", options.filter));
                }
            }
            "--wrap" => {
                options.wrap = match value()?.as_str() {
                    "repeat" => Wrap::Repeat,
                    "clamp" => Wrap::ClampToEdge,
                    "mirror" => Wrap::MirroredRepeat,
                    "border" => Wrap::ClampToBorder,
                    "mirror-clamp" => Wrap::MirrorClampToEdge,
                    other => return Err(format!("unknown wrap mode {other:?}")),
                }
            }
            "--max-aniso" => {
                let text = value()?;
                options.max_aniso = text.parse().map_err(|_| format!("--max-aniso: not a number: {text:?}"))?;
            }
            "--srgb" => options.srgb = true,
            "--precision" => {
                options.precision = match value()?.as_str() {
                    "f32" => Precision::F32,
                    "gpu8" => Precision::Gpu8,
                    other => return Err(format!("unknown precision {other:?} (f32 or gpu8)")),
                }
            }
            "--mips-from" => options.mips_from = Some(PathBuf::from(value()?)),
            "--dump-mips" => options.dump_mips = Some(PathBuf::from(value()?)),
            "--help" | "-h" => return Err(USAGE.into()),
            other => return Err(format!("unknown argument {other:?}\n{USAGE}")),
        }
    }
    options.texture = texture.ok_or_else(|| format!("--texture is required\n{USAGE}"))?;
    Ok(options)
}

fn sampler(options: &Options) -> Sampler {
    let sampler = match options.filter.as_str() {
        "nearest" => Sampler::new(Filter::Nearest, Filter::Nearest, MipMode::Nearest),
        "bilinear" => Sampler::new(Filter::Linear, Filter::Linear, MipMode::Nearest),
        "aniso" => Sampler::anisotropic(options.max_aniso),
        _ => Sampler::TRILINEAR,
    };
    sampler.with_wrap(options.wrap, options.wrap).with_precision(options.precision)
}

fn load_rgba(path: &Path) -> Result<image::RgbaImage, String> {
    Ok(image::open(path).map_err(|e| format!("{}: {e}", path.display()))?.to_rgba8())
}

/// A texel format the probe can read from and write to RGBA8 PNG bytes.
trait PngTexel: Texel + Default {
    fn from_bytes(bytes: [u8; 4]) -> Self;
    fn to_bytes(self) -> [u8; 4];
}
impl PngTexel for Rgba8 {
    fn from_bytes(bytes: [u8; 4]) -> Self {
        Rgba8(bytes)
    }
    fn to_bytes(self) -> [u8; 4] {
        self.0
    }
}
impl PngTexel for Rgba8Srgb {
    fn from_bytes(bytes: [u8; 4]) -> Self {
        Rgba8Srgb(bytes)
    }
    fn to_bytes(self) -> [u8; 4] {
        self.0
    }
}

fn run<T: PngTexel>(options: &Options) -> Result<bool, String> {
    let base = load_rgba(&options.texture)?;
    let (width, height) = base.dimensions();
    let geometry = Geometry::new::<Tiled>(width, height).map_err(|e| e.to_string())?;
    let mut storage = vec![T::default(); geometry.len()];
    let texture = match &options.mips_from {
        None => {
            let texels: Vec<T> = base.pixels().map(|p| T::from_bytes(p.0)).collect();
            Texture::<T>::build(&texels, width, height, width as usize, &mut storage, BuildOptions::default())
                .map_err(|e| e.to_string())?
        }
        Some(dir) => {
            for (k, level) in geometry.levels().iter().enumerate() {
                let path = dir.join(format!("level{k}.png"));
                let image = load_rgba(&path)?;
                if image.dimensions() != (level.width, level.height) {
                    return Err(format!(
                        "{}: is {}x{}, level {k} must be {}x{}",
                        path.display(),
                        image.width(),
                        image.height(),
                        level.width,
                        level.height
                    ));
                }
                for (x, y, pixel) in image.enumerate_pixels() {
                    storage[Tiled::texel_index(level, x, y)] = T::from_bytes(pixel.0);
                }
            }
            Texture::<T>::from_levels(&storage, width, height).map_err(|e| e.to_string())?
        }
    };
    if let Some(dir) = &options.dump_mips {
        std::fs::create_dir_all(dir).map_err(|e| format!("{}: {e}", dir.display()))?;
        for (k, level) in texture.geometry().levels().iter().enumerate() {
            let mut texels = vec![T::default(); level.width as usize * level.height as usize];
            texture.read_level(k, &mut texels).map_err(|e| e.to_string())?;
            let bytes: Vec<u8> = texels.iter().flat_map(|t| t.to_bytes()).collect();
            let path = dir.join(format!("level{k}.png"));
            image::save_buffer(&path, &bytes, level.width, level.height, image::ColorType::Rgba8)
                .map_err(|e| format!("{}: {e}", path.display()))?;
        }
    }
    let sampler = sampler(options);
    let stdin = std::io::stdin();
    let mut out = std::io::BufWriter::new(std::io::stdout().lock());
    let mut all_good = true;
    for (index, line) in stdin.lock().lines().enumerate() {
        let line = line.map_err(|e| e.to_string())?;
        if line.trim().is_empty() || line.trim_start().starts_with('#') {
            continue;
        }
        let numbers: Result<Vec<f32>, _> = line.split_whitespace().map(str::parse::<f32>).collect();
        let result = match numbers.as_deref() {
            Ok(&[u, v]) => sampler.sample(&texture, u, v),
            Ok(&[u, v, lod]) => sampler.sample_lod(&texture, u, v, lod),
            Ok(&[u, v, dudx, dvdx, dudy, dvdy]) => sampler.sample_grad(&texture, u, v, [dudx, dvdx], [dudy, dvdy]),
            Ok(other) => {
                eprintln!("line {}: expected 2, 3 or 6 numbers, got {}", index + 1, other.len());
                all_good = false;
                continue;
            }
            Err(e) => {
                eprintln!("line {}: {e}: {line:?}", index + 1);
                all_good = false;
                continue;
            }
        };
        writeln!(out, "{} {} {} {}", result[0], result[1], result[2], result[3]).map_err(|e| e.to_string())?;
    }
    Ok(all_good)
}

fn main() -> ExitCode {
    let options = match parse_options() {
        Ok(options) => options,
        Err(message) => {
            eprintln!("{message}");
            return ExitCode::from(2);
        }
    };
    let result = if options.srgb { run::<Rgba8Srgb>(&options) } else { run::<Rgba8>(&options) };
    match result {
        // Malformed lines were reported on stderr; the rest ran.
        Ok(_) => ExitCode::SUCCESS,
        Err(message) => {
            eprintln!("probe: {message}");
            ExitCode::FAILURE
        }
    }
}

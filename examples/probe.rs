//! Sample a PNG from the command line.
//!
//! ```text
//! cargo run --release --example probe -- --texture FILE.png [--filter nearest|bilinear|trilinear|aniso]
//!     [--wrap repeat|clamp|mirror|border|mirror-clamp] [--wrap-t MODE] [--max-aniso N] [--srgb] [--format NAME]
//!     [--precision f32|gpu8] [--offset DX DY] [--fetch | --gather C] [--mips-from DIR] [--dump-mips DIR]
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
//! `--format NAME` converts the PNG's RGBA8 pixels to that format first
//! (`rgba8`, the default; `rgba8-srgb`, as `--srgb`; `bgra8` and
//! `bgra8-srgb`, the bytes reordered; `r8`, `rg8`, `r16`, `rgb565`,
//! `rgba4444`, `rgba5551`, `rgb10a2`, `rgba16f`, `r32f`, `rgba32f`: each
//! channel `byte / 255` encoded by the format's `from_linear`, i.e. the
//! nearest code, halves up, or the nearest half float, ties to even).
//! `--wrap-t MODE` sets the wrap on `v` (Vulkan's `t`) when it differs from
//! `--wrap`. `--offset DX DY` is a constant texel offset (-8 to 7, clamped) for
//! sampling, gather and fetch. `--fetch` reads queries `x y level`
//! (integers) and prints the stored texel decoded, `0 0 0 0` outside the
//! level. `--gather C` reads queries `u v` and prints component C (0 to 3)
//! of the four footprint texels on level 0, in Vulkan's order `i0j1 i1j1
//! i1j0 i0j0`.
//! `--compare OP` (`never less lequal equal greater notequal gequal
//! always`) samples a depth map instead: depth is the PNG's red channel
//! `R / 255` (16-bit greyscale PNGs: `v / 65535`), stored as
//! `--depth-format d32f` (the default) or `d16` (`round(d * 65535)`);
//! queries `u v dref [lod | dudx dvdx dudy dvdy]`, each texel compared as
//! `dref OP depth` before filtering, the result printed in all four
//! columns (with `--gather`: the four comparisons).
//! `--mips-from DIR` reads every level from `DIR/level0.png`, `level1.png`, ...
//! instead of generating them; `--dump-mips DIR` writes the levels used there.
//!
//! Other kinds of texture, instead of `--texture` (formats rgba8, rgba8-srgb,
//! r8, r32f, rgba32f):
//! `--array DIR`: layers `DIR/layer0.png`, `layer1.png`, ... (one size);
//! queries `u v layer [lod | dudx dvdx dudy dvdy]`.
//! `--cube DIR`: faces `DIR/px.png nx.png py.png ny.png pz.png nz.png`
//! (square, one size); row 0 of a face is `t = 0`, column 0 `s = 0`, in
//! Vulkan's face coordinates; queries `x y z [lod | dxdx dydx dzdx dxdy dydy
//! dzdy]`; filtering is seamless (wrap modes and offsets do not apply).
//! `--volume DIR`: slices `DIR/slice0.png`, `slice1.png`, ... (slice k at
//! `w = (k + 0.5) / D`); queries `u v w [lod | dudx dvdx dwdx dudy dvdy
//! dwdy]`; `--wrap-r MODE` is the wrap on `w` when it differs from `--wrap`,
//! `--offset DX DY DZ` its offset. Their mip chains for `--mips-from` /
//! `--dump-mips`: `DIR/level<k>/`, each level in the input's layout.

use mipfilter::Lod;
use mipfilter::{
    Bgra8, Bgra8Srgb, BuildOptions, CompareOp, D16, D32F, Filter, Geometry, Layout, MipMode, Precision, R8, R16, R32F,
    Rg8, Rgb10a2, Rgb565, Rgba8, Rgba8Srgb, Rgba16F, Rgba32F, Rgba4444, Rgba5551, Sampler, Texel, Texture, Tiled, Wrap,
};
use std::io::{BufRead, Write};
use std::path::{Path, PathBuf};
use std::process::ExitCode;

#[path = "probe_kinds/mod.rs"]
mod kinds;

struct Options {
    texture: PathBuf,
    filter: String,
    wrap: Wrap,
    /// The wrap on `v` (`t`) when it differs from `--wrap`.
    wrap_t: Option<Wrap>,
    max_aniso: f32,
    srgb: bool,
    precision: Precision,
    mips_from: Option<PathBuf>,
    dump_mips: Option<PathBuf>,
    format: String,
    offset: [i32; 2],
    /// `--offset`'s third component (3D textures).
    offset_w: i32,
    /// The wrap on `w` (`r`) when it differs from `--wrap`.
    wrap_r: Option<Wrap>,
    /// An array, cube map or volume instead of `--texture`.
    kind: Option<kinds::Kind>,
    queries: Queries,
    compare: Option<CompareOp>,
    depth_format: String,
}

/// What a query line asks for.
#[derive(Clone, Copy, PartialEq)]
enum Queries {
    /// `u v [lod | dudx dvdx dudy dvdy]`.
    Sample,
    /// `x y level`.
    Fetch,
    /// `u v`, one component of the footprint's four texels.
    Gather(usize),
}

/// The `--format` names.
const FORMATS: [&str; 14] = [
    "rgba8",
    "rgba8-srgb",
    "bgra8",
    "bgra8-srgb",
    "r8",
    "rg8",
    "r16",
    "rgb565",
    "rgba4444",
    "rgba5551",
    "rgb10a2",
    "rgba16f",
    "r32f",
    "rgba32f",
];

const USAGE: &str = "usage: probe --texture FILE.png [--filter nearest|bilinear|trilinear|aniso] \
[--wrap repeat|clamp|mirror|border|mirror-clamp] [--wrap-t MODE] [--max-aniso N] [--srgb] [--format NAME] [--precision f32|gpu8] \
[--offset DX DY [DZ]] [--fetch | --gather C] [--mips-from DIR] [--dump-mips DIR]\n\
       probe --array DIR | --cube DIR | --volume DIR [the options above] [--wrap-r MODE]\n\
  queries on stdin: u v | u v lod | u v dudx dvdx dudy dvdy; prints r g b a (linear)\n\
  --wrap-t MODE: the wrap on v (t) when it differs from --wrap (which then sets u only).\n\
  --precision gpu8: GPU precision (8-bit bilinear weights, integer blends, sRGB via a 12-bit table);\n\
  the default f32 is the reference arithmetic.\n\
  --format NAME: rgba8 (default), rgba8-srgb (= --srgb), bgra8, bgra8-srgb (bytes reordered), r8, rg8, r16,\n\
  rgb565, rgba4444, rgba5551, rgb10a2, rgba16f, r32f, rgba32f: the PNG's channels (byte / 255) encoded by the\n\
  format (nearest code, halves up; rgba16f: nearest half, ties to even).\n\
  --offset DX DY: constant texel offset for sampling, gather and fetch (-8..7, clamped).\n\
  --fetch: queries x y level (integers); prints the stored texel decoded, 0 0 0 0 outside the level.\n\
  --gather C: queries u v; prints component C of the four footprint texels on level 0, order i0j1 i1j1 i1j0 i0j0.\n\
  --compare never|less|lequal|equal|greater|notequal|gequal|always [--depth-format d32f|d16]: a depth map\n\
  (red / 255; 16-bit grey / 65535); queries u v dref [lod | dudx dvdx dudy dvdy]; the comparison dref OP depth\n\
  per texel, then the filter; printed in all four columns (with --gather: the four comparisons).\n\
  --array DIR: layers DIR/layer0.png, layer1.png, ...; queries u v layer [lod | dudx dvdx dudy dvdy].\n\
  --cube DIR: faces DIR/px.png nx.png py.png ny.png pz.png nz.png (square; row 0 is t = 0, column 0 is s = 0,\n\
  Vulkan's face coordinates); queries x y z [lod | dxdx dydx dzdx dxdy dydy dzdy]; seamless.\n\
  --volume DIR: slices DIR/slice0.png, slice1.png, ... (slice k at w = (k + 0.5) / D);\n\
  queries u v w [lod | dudx dvdx dwdx dudy dvdy dwdy]; --wrap-r MODE: the wrap on w; --offset DX DY DZ.\n\
  --mips-from / --dump-mips with these: DIR/level<k>/ in the input directory's layout.\n\
  formats with these: rgba8 (default), rgba8-srgb, r8, r32f, rgba32f.";

/// A `--wrap` / `--wrap-t` name.
fn wrap_mode(name: &str) -> Result<Wrap, String> {
    Ok(match name {
        "repeat" => Wrap::Repeat,
        "clamp" => Wrap::ClampToEdge,
        "mirror" => Wrap::MirroredRepeat,
        "border" => Wrap::ClampToBorder,
        "mirror-clamp" => Wrap::MirrorClampToEdge,
        other => return Err(format!("unknown wrap mode {other:?}")),
    })
}

fn parse_options() -> Result<Options, String> {
    let mut args = std::env::args().skip(1).peekable();
    let mut options = Options {
        texture: PathBuf::new(),
        filter: "trilinear".into(),
        wrap: Wrap::Repeat,
        wrap_t: None,
        max_aniso: 16.0,
        srgb: false,
        precision: Precision::F32,
        mips_from: None,
        dump_mips: None,
        format: "rgba8".into(),
        offset: [0, 0],
        offset_w: 0,
        wrap_r: None,
        kind: None,
        queries: Queries::Sample,
        compare: None,
        depth_format: "d32f".into(),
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
            "--wrap" => options.wrap = wrap_mode(&value()?)?,
            "--wrap-t" => options.wrap_t = Some(wrap_mode(&value()?)?),
            "--max-aniso" => {
                let text = value()?;
                options.max_aniso = text.parse().map_err(|_| format!("--max-aniso: not a number: {text:?}"))?;
            }
            "--srgb" => options.srgb = true,
            "--format" => {
                options.format = value()?;
                if !FORMATS.contains(&options.format.as_str()) {
                    return Err(format!("unknown format {:?} (one of {})", options.format, FORMATS.join(", ")));
                }
            }
            "--offset" => {
                let mut component = || -> Result<i32, String> {
                    let text = args.next().ok_or("--offset needs DX and DY")?;
                    text.parse().map_err(|_| format!("--offset: not an integer: {text:?}"))
                };
                options.offset = [component()?, component()?];
                // An optional third component: the offset along w (3D).
                if let Some(dz) = args.peek().and_then(|text| text.parse::<i32>().ok()) {
                    options.offset_w = dz;
                    args.next();
                }
            }
            "--wrap-r" => options.wrap_r = Some(wrap_mode(&value()?)?),
            "--array" => options.kind = Some(kinds::Kind::Array(PathBuf::from(value()?))),
            "--cube" => options.kind = Some(kinds::Kind::Cube(PathBuf::from(value()?))),
            "--volume" => options.kind = Some(kinds::Kind::Volume(PathBuf::from(value()?))),
            "--compare" => {
                options.compare = Some(match value()?.as_str() {
                    "never" => CompareOp::Never,
                    "less" => CompareOp::Less,
                    "lequal" => CompareOp::LessOrEqual,
                    "equal" => CompareOp::Equal,
                    "greater" => CompareOp::Greater,
                    "notequal" => CompareOp::NotEqual,
                    "gequal" => CompareOp::GreaterOrEqual,
                    "always" => CompareOp::Always,
                    other => return Err(format!("unknown compare op {other:?}")),
                })
            }
            "--depth-format" => {
                options.depth_format = value()?;
                if !["d32f", "d16"].contains(&options.depth_format.as_str()) {
                    return Err(format!("unknown depth format {:?} (d32f or d16)", options.depth_format));
                }
            }
            "--fetch" => options.queries = Queries::Fetch,
            "--gather" => {
                let text = value()?;
                let c =
                    text.parse().ok().filter(|c| *c < 4).ok_or_else(|| format!("--gather: not 0 to 3: {text:?}"))?;
                options.queries = Queries::Gather(c);
            }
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
    if options.kind.is_none() {
        options.texture =
            texture.ok_or_else(|| format!("--texture (or --array, --cube, --volume) is required\n{USAGE}"))?;
    }
    Ok(options)
}

fn sampler(options: &Options) -> Sampler {
    let sampler = match options.filter.as_str() {
        "nearest" => Sampler::new(Filter::Nearest, Filter::Nearest, MipMode::Nearest),
        "bilinear" => Sampler::new(Filter::Linear, Filter::Linear, MipMode::Nearest),
        "aniso" => Sampler::anisotropic(options.max_aniso),
        _ => Sampler::TRILINEAR,
    };
    let wrap_t = options.wrap_t.unwrap_or(options.wrap);
    sampler
        .with_wrap(options.wrap, wrap_t)
        .with_wrap_w(options.wrap_r.unwrap_or(options.wrap))
        .with_precision(options.precision)
        .with_offset(options.offset)
        .with_offset_w(options.offset_w)
}

fn load_rgba(path: &Path) -> Result<image::RgbaImage, String> {
    Ok(image::open(path).map_err(|e| format!("{}: {e}", path.display()))?.to_rgba8())
}

/// A texel format the probe can read from and write to RGBA8 PNG bytes:
/// by default each channel `byte / 255` through the format's encoding, and
/// back through `Rgba8`'s.
trait PngTexel: Texel + Default {
    fn from_bytes(bytes: [u8; 4]) -> Self {
        Self::from_linear(Rgba8(bytes).to_linear())
    }
    fn to_bytes(self) -> [u8; 4] {
        Rgba8::from_linear(self.to_linear()).0
    }
}
/// Formats stored as the PNG's bytes, or the bytes reordered.
macro_rules! bytes_texel {
    ($name:ident, |$b:ident| $from:expr, |$t:ident| $to:expr) => {
        impl PngTexel for $name {
            fn from_bytes($b: [u8; 4]) -> Self {
                $from
            }
            fn to_bytes(self) -> [u8; 4] {
                let $t = self;
                $to
            }
        }
    };
}
bytes_texel!(Rgba8, |b| Rgba8(b), |t| t.0);
bytes_texel!(Rgba8Srgb, |b| Rgba8Srgb(b), |t| t.0);
bytes_texel!(Bgra8, |b| Bgra8([b[2], b[1], b[0], b[3]]), |t| [t.0[2], t.0[1], t.0[0], t.0[3]]);
bytes_texel!(Bgra8Srgb, |b| Bgra8Srgb([b[2], b[1], b[0], b[3]]), |t| [t.0[2], t.0[1], t.0[0], t.0[3]]);
impl PngTexel for R8 {}
impl PngTexel for Rg8 {}
impl PngTexel for R16 {}
impl PngTexel for Rgb565 {}
impl PngTexel for Rgba4444 {}
impl PngTexel for Rgba5551 {}
impl PngTexel for Rgb10a2 {}
impl PngTexel for Rgba16F {}
impl PngTexel for R32F {}
impl PngTexel for Rgba32F {}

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
        if let Some(result) = direct_read(options, &sampler, &texture, index, &line, &mut all_good) {
            if let Some(result) = result {
                writeln!(out, "{} {} {} {}", result[0], result[1], result[2], result[3]).map_err(|e| e.to_string())?;
            }
            continue;
        }
        let numbers: Result<Vec<f32>, _> = line.split_whitespace().map(str::parse::<f32>).collect();
        let result = match numbers.as_deref() {
            Ok(&[u, v]) => sampler.sample(&texture, [u, v], Lod::Base),
            Ok(&[u, v, lod]) => sampler.sample(&texture, [u, v], Lod::At(lod)),
            Ok(&[u, v, dudx, dvdx, dudy, dvdy]) => {
                sampler.sample(&texture, [u, v], Lod::Grad([dudx, dvdx], [dudy, dvdy]))
            }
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

/// A `--fetch` or `--gather` query line: `None` when the mode is sampling,
/// `Some(None)` for a malformed line (reported on stderr).
fn direct_read<T: PngTexel>(
    options: &Options,
    sampler: &Sampler,
    texture: &Texture<'_, T, Tiled>,
    index: usize,
    line: &str,
    all_good: &mut bool,
) -> Option<Option<[f32; 4]>> {
    let mut malformed = |message: String| {
        eprintln!("line {}: {message}", index + 1);
        *all_good = false;
        Some(None)
    };
    match options.queries {
        Queries::Sample => None,
        Queries::Fetch => match line.split_whitespace().map(str::parse::<i64>).collect::<Result<Vec<_>, _>>() {
            Ok(numbers) => match numbers.as_slice() {
                &[x, y, level] => {
                    let to_i32 = |n: i64| n.clamp(i64::from(i32::MIN), i64::from(i32::MAX)) as i32;
                    let level = u32::try_from(level).unwrap_or(u32::MAX);
                    Some(Some(sampler.fetch(texture, [to_i32(x), to_i32(y)], level)))
                }
                other => malformed(format!("expected x y level, got {} numbers", other.len())),
            },
            Err(e) => malformed(format!("{e}: {line:?}")),
        },
        Queries::Gather(c) => match line.split_whitespace().map(str::parse::<f32>).collect::<Result<Vec<_>, _>>() {
            Ok(numbers) => match numbers.as_slice() {
                &[u, v] => Some(Some(sampler.gather(texture, [u, v], c))),
                other => malformed(format!("expected u v, got {} numbers", other.len())),
            },
            Err(e) => malformed(format!("{e}: {line:?}")),
        },
    }
}

/// A depth format the probe builds from depths in [0, 1].
trait DepthTexel: Texel + Default {
    fn from_depth(depth: f32) -> Self;
}
impl DepthTexel for D32F {
    fn from_depth(depth: f32) -> Self {
        D32F(depth)
    }
}
impl DepthTexel for D16 {
    fn from_depth(depth: f32) -> Self {
        // In [0, 65535] after the clamp: the cast is exact.
        D16((depth.clamp(0.0, 1.0) * 65535.0).round() as u16)
    }
}

/// `--compare`: a depth map, queries `u v dref [lod | derivatives]`.
fn run_depth<T: DepthTexel>(options: &Options, op: CompareOp) -> Result<bool, String> {
    let image = image::open(&options.texture).map_err(|e| format!("{}: {e}", options.texture.display()))?;
    let (width, height) = (image.width(), image.height());
    let depths: Vec<T> = match &image {
        image::DynamicImage::ImageLuma16(grey) => {
            grey.pixels().map(|p| T::from_depth(f32::from(p.0[0]) / 65535.0)).collect()
        }
        _ => image.to_rgba8().pixels().map(|p| T::from_depth(f32::from(p.0[0]) / 255.0)).collect(),
    };
    let mut storage = vec![T::default(); Tiled::required_len(width, height)];
    let texture = Texture::<T>::build(&depths, width, height, width as usize, &mut storage, BuildOptions::default())
        .map_err(|e| e.to_string())?;
    let sampler = sampler(options).with_compare(op);
    let mut out = std::io::BufWriter::new(std::io::stdout().lock());
    let mut all_good = true;
    for (index, line) in std::io::stdin().lock().lines().enumerate() {
        let line = line.map_err(|e| e.to_string())?;
        if line.trim().is_empty() || line.trim_start().starts_with('#') {
            continue;
        }
        let numbers: Result<Vec<f32>, _> = line.split_whitespace().map(str::parse::<f32>).collect();
        let result = match (numbers.as_deref(), options.queries) {
            (Ok(&[u, v, dref]), Queries::Gather(_)) => sampler.gather_compare(&texture, [u, v], dref),
            (Ok(&[u, v, dref]), _) => [sampler.compare(&texture, [u, v], dref, Lod::Base); 4],
            (Ok(&[u, v, dref, lod]), _) => [sampler.compare(&texture, [u, v], dref, Lod::At(lod)); 4],
            (Ok(&[u, v, dref, dudx, dvdx, dudy, dvdy]), _) => {
                [sampler.compare(&texture, [u, v], dref, Lod::Grad([dudx, dvdx], [dudy, dvdy])); 4]
            }
            (Ok(other), _) => {
                eprintln!("line {}: expected 3, 4 or 7 numbers, got {}", index + 1, other.len());
                all_good = false;
                continue;
            }
            (Err(e), _) => {
                eprintln!("line {}: {e}: {line:?}", index + 1);
                all_good = false;
                continue;
            }
        };
        writeln!(out, "{} {} {} {}", result[0], result[1], result[2], result[3]).map_err(|e| e.to_string())?;
    }
    Ok(all_good)
}

/// Run the probe on the PNG converted to `format` (a `--format` name).
fn run_format(options: &Options, format: &str) -> Result<bool, String> {
    if let Some(kind) = &options.kind {
        return match format {
            "rgba8-srgb" => kinds::run::<Rgba8Srgb>(options, kind),
            "r32f" => kinds::run::<R32F>(options, kind),
            "rgba32f" => kinds::run::<Rgba32F>(options, kind),
            "r8" => kinds::run::<R8>(options, kind),
            _ => kinds::run::<Rgba8>(options, kind),
        };
    }
    match format {
        "rgba8-srgb" => run::<Rgba8Srgb>(options),
        "bgra8" => run::<Bgra8>(options),
        "bgra8-srgb" => run::<Bgra8Srgb>(options),
        "r8" => run::<R8>(options),
        "rg8" => run::<Rg8>(options),
        "r16" => run::<R16>(options),
        "rgb565" => run::<Rgb565>(options),
        "rgba4444" => run::<Rgba4444>(options),
        "rgba5551" => run::<Rgba5551>(options),
        "rgb10a2" => run::<Rgb10a2>(options),
        "rgba16f" => run::<Rgba16F>(options),
        "r32f" => run::<R32F>(options),
        "rgba32f" => run::<Rgba32F>(options),
        _ => run::<Rgba8>(options),
    }
}

fn main() -> ExitCode {
    let options = match parse_options() {
        Ok(options) => options,
        Err(message) => {
            eprintln!("{message}");
            return ExitCode::from(2);
        }
    };
    let format = if options.srgb { "rgba8-srgb" } else { options.format.as_str() };
    let result = match (options.compare, format) {
        (Some(op), _) if options.depth_format == "d16" => run_depth::<D16>(&options, op),
        (Some(op), _) => run_depth::<D32F>(&options, op),
        (None, format) => run_format(&options, format),
    };
    match result {
        // Malformed lines were reported on stderr; the rest ran.
        Ok(_) => ExitCode::SUCCESS,
        Err(message) => {
            eprintln!("probe: {message}");
            ExitCode::FAILURE
        }
    }
}

//! The probe's other kinds of texture: `--array`, `--cube`, `--volume`
//! (spec section 9). Each reads its images from a directory, optionally its
//! levels from `--mips-from DIR/level<k>/`, writes them with `--dump-mips`,
//! and answers queries on stdin, one `r g b a` line each.

use super::{Options, PngTexel, load_rgba, sampler};
use mipfilter::Lod;
use mipfilter::{BuildOptions, CubeTexture, Layout, Sampler, TextureArray, Tiled, Volume, VolumeGeometry};
use std::io::{BufRead, Write};
use std::path::{Path, PathBuf};

/// Which kind, and its directory.
pub enum Kind {
    Array(PathBuf),
    Cube(PathBuf),
    Volume(PathBuf),
}

/// The cube faces' file names, in Vulkan's layer order.
const FACES: [&str; 6] = ["px", "nx", "py", "ny", "pz", "nz"];

/// The images of one directory: `prefix0.png`, `prefix1.png`, ... until one
/// is missing (at least one), or the six cube faces; all of one size.
fn images(dir: &Path, kind: &Kind) -> Result<(Vec<image::RgbaImage>, u32, u32), String> {
    let names: Vec<String> = match kind {
        Kind::Cube(_) => FACES.iter().map(|f| format!("{f}.png")).collect(),
        Kind::Array(_) | Kind::Volume(_) => {
            let prefix = if matches!(kind, Kind::Array(_)) { "layer" } else { "slice" };
            (0..).map(|k| format!("{prefix}{k}.png")).take_while(|name| dir.join(name).exists()).collect()
        }
    };
    if names.is_empty() {
        return Err(format!("{}: no images (layer0.png / slice0.png)", dir.display()));
    }
    let images = names.iter().map(|name| load_rgba(&dir.join(name))).collect::<Result<Vec<_>, _>>()?;
    let (width, height) = images[0].dimensions();
    if let Some((k, _)) = images.iter().enumerate().find(|(_, image)| image.dimensions() != (width, height)) {
        return Err(format!("{}: {} is not {width}x{height}", dir.display(), names[k]));
    }
    Ok((images, width, height))
}

/// The images' texels, stacked.
fn stacked<T: PngTexel>(images: &[image::RgbaImage]) -> Vec<T> {
    images.iter().flat_map(|image| image.pixels().map(|p| T::from_bytes(p.0))).collect()
}

/// Write `texel(x, y)` of a `width x height` image to `path`.
fn save(path: &Path, width: u32, height: u32, texel: impl Fn(u32, u32) -> [u8; 4]) -> Result<(), String> {
    let mut bytes = Vec::with_capacity(width as usize * height as usize * 4);
    for y in 0..height {
        for x in 0..width {
            bytes.extend_from_slice(&texel(x, y));
        }
    }
    if let Some(parent) = path.parent() {
        std::fs::create_dir_all(parent).map_err(|e| format!("{}: {e}", parent.display()))?;
    }
    image::save_buffer(path, &bytes, width, height, image::ColorType::Rgba8)
        .map_err(|e| format!("{}: {e}", path.display()))
}

/// Read `DIR/level<k>/<name>` for every level and image name into the
/// storage through `index(level, image, x, y)`.
fn read_levels<T: PngTexel>(
    dir: &Path,
    names: &[String],
    sizes: &[(u32, u32)],
    storage: &mut [T],
    index: impl Fn(usize, usize, u32, u32) -> Option<usize>,
) -> Result<(), String> {
    for (k, &(w, h)) in sizes.iter().enumerate() {
        for (i, name) in names.iter().enumerate() {
            let path = dir.join(format!("level{k}")).join(name);
            let image = load_rgba(&path)?;
            if image.dimensions() != (w, h) {
                return Err(format!(
                    "{}: is {}x{}, level {k} must be {w}x{h}",
                    path.display(),
                    image.width(),
                    image.height()
                ));
            }
            for (x, y, pixel) in image.enumerate_pixels() {
                if let Some(at) = index(k, i, x, y) {
                    storage[at] = T::from_bytes(pixel.0);
                }
            }
        }
    }
    Ok(())
}

/// Answer the query lines: `answer(numbers)` is the result, or `None` for
/// a count it does not take (`counts` names them in the message).
fn queries(answer: impl Fn(&[f32]) -> Option<[f32; 4]>, counts: &str) -> Result<bool, String> {
    let mut out = std::io::BufWriter::new(std::io::stdout().lock());
    let mut all_good = true;
    for (index, line) in std::io::stdin().lock().lines().enumerate() {
        let line = line.map_err(|e| e.to_string())?;
        if line.trim().is_empty() || line.trim_start().starts_with('#') {
            continue;
        }
        let numbers: Result<Vec<f32>, _> = line.split_whitespace().map(str::parse::<f32>).collect();
        match numbers.as_deref().map(&answer) {
            Ok(Some(r)) => writeln!(out, "{} {} {} {}", r[0], r[1], r[2], r[3]).map_err(|e| e.to_string())?,
            Ok(None) => {
                eprintln!("line {}: expected {counts} numbers", index + 1);
                all_good = false;
            }
            Err(e) => {
                eprintln!("line {}: {e}: {line:?}", index + 1);
                all_good = false;
            }
        }
    }
    Ok(all_good)
}

/// Run the probe on an array, cube map or volume of texels `T`.
pub fn run<T: PngTexel>(options: &Options, kind: &Kind) -> Result<bool, String> {
    let dir = match kind {
        Kind::Array(dir) | Kind::Cube(dir) | Kind::Volume(dir) => dir,
    };
    let (images, width, height) = images(dir, kind)?;
    let count = images.len() as u32;
    let names: Vec<String> = match kind {
        Kind::Cube(_) => FACES.iter().map(|f| format!("{f}.png")).collect(),
        Kind::Array(_) => (0..count).map(|k| format!("layer{k}.png")).collect(),
        Kind::Volume(_) => (0..count).map(|k| format!("slice{k}.png")).collect(),
    };
    let base = stacked::<T>(&images);
    let sampler = sampler(options);
    let error = |e: mipfilter::Error| e.to_string();
    match kind {
        Kind::Array(_) | Kind::Cube(_) => {
            let layers = count;
            let mut storage = vec![T::default(); TextureArray::<T>::required_len(width, height, layers)];
            let array = match &options.mips_from {
                None => {
                    if matches!(kind, Kind::Cube(_)) {
                        CubeTexture::<T>::build_faces(
                            &base,
                            width,
                            height,
                            1,
                            width as usize,
                            &mut storage,
                            BuildOptions::default(),
                        )
                        .map_err(error)?;
                    } else {
                        TextureArray::<T>::build(
                            &base,
                            width,
                            height,
                            layers,
                            width as usize,
                            &mut storage,
                            BuildOptions::default(),
                        )
                        .map_err(error)?;
                    }
                    TextureArray::<T>::from_levels(&storage, width, height, layers).map_err(error)?
                }
                Some(from) => {
                    let shape = TextureArray::<T>::from_levels(&storage, width, height, layers).map_err(error)?;
                    let (geometry, layer_len) = (*shape.geometry(), shape.layer_len());
                    let sizes: Vec<(u32, u32)> = geometry.levels().iter().map(|l| (l.width, l.height)).collect();
                    read_levels(from, &names, &sizes, &mut storage, |k, i, x, y| {
                        Some(i * layer_len + Tiled::texel_index(geometry.level(k)?, x, y))
                    })?;
                    TextureArray::<T>::from_levels(&storage, width, height, layers).map_err(error)?
                }
            };
            if let Some(to) = &options.dump_mips {
                for (k, level) in array.geometry().levels().iter().enumerate() {
                    for (i, name) in names.iter().enumerate() {
                        let layer = array.layer(i as u32).ok_or("layer out of range")?;
                        let path = to.join(format!("level{k}")).join(name);
                        save(&path, level.width, level.height, |x, y| {
                            layer.texel(k, x, y).unwrap_or_default().to_bytes()
                        })?;
                    }
                }
            }
            if matches!(kind, Kind::Cube(_)) {
                if width != height {
                    return Err(format!("cube faces must be square, are {width}x{height}"));
                }
                let cube = CubeTexture::<T>::from_levels(array.texels(), width, 1).map_err(error)?;
                run_cube(&sampler, &cube)
            } else {
                run_array(&sampler, &array)
            }
        }
        Kind::Volume(_) => {
            let depth = count;
            let mut storage = vec![T::default(); Volume::<T>::required_len(width, height, depth)];
            match &options.mips_from {
                None => {
                    Volume::<T>::build(
                        &base,
                        width,
                        height,
                        depth,
                        width as usize,
                        &mut storage,
                        BuildOptions::default(),
                    )
                    .map_err(error)?;
                }
                Some(from) => {
                    let geometry = VolumeGeometry::new::<Tiled>(width, height, depth).map_err(error)?;
                    for (k, level) in geometry.levels().iter().enumerate() {
                        let names: Vec<String> = (0..level.depth).map(|z| format!("slice{z}.png")).collect();
                        let level_dir = from.join(format!("level{k}"));
                        for (z, name) in names.iter().enumerate() {
                            let path = level_dir.join(name);
                            let image = load_rgba(&path)?;
                            if image.dimensions() != (level.width, level.height) {
                                return Err(format!(
                                    "{}: level {k} slices must be {}x{}",
                                    path.display(),
                                    level.width,
                                    level.height
                                ));
                            }
                            for (x, y, pixel) in image.enumerate_pixels() {
                                if let Some(at) = geometry.texel_index::<Tiled>(k, x, y, z as u32) {
                                    storage[at] = T::from_bytes(pixel.0);
                                }
                            }
                        }
                    }
                }
            }
            let volume = Volume::<T>::from_levels(&storage, width, height, depth).map_err(error)?;
            if let Some(to) = &options.dump_mips {
                for (k, level) in volume.geometry().levels().iter().enumerate() {
                    for z in 0..level.depth {
                        let path = to.join(format!("level{k}")).join(format!("slice{z}.png"));
                        save(&path, level.width, level.height, |x, y| {
                            volume.texel(k, x, y, z).unwrap_or_default().to_bytes()
                        })?;
                    }
                }
            }
            run_volume(&sampler, &volume)
        }
    }
}

fn run_array<T: PngTexel, L: Layout>(s: &Sampler, array: &TextureArray<'_, T, L>) -> Result<bool, String> {
    queries(
        |n| match *n {
            [u, v, l] => Some(s.sample(&array.layer_at(l), [u, v], Lod::Base)),
            [u, v, l, lod] => Some(s.sample(&array.layer_at(l), [u, v], Lod::At(lod))),
            [u, v, l, a, b, c, d] => Some(s.sample(&array.layer_at(l), [u, v], Lod::Grad([a, b], [c, d]))),
            _ => None,
        },
        "3, 4 or 7",
    )
}

fn run_cube<T: PngTexel, L: Layout>(s: &Sampler, cube: &CubeTexture<'_, T, L>) -> Result<bool, String> {
    queries(
        |n| match *n {
            [x, y, z] => Some(s.sample(cube, [x, y, z], Lod::Base)),
            [x, y, z, lod] => Some(s.sample(cube, [x, y, z], Lod::At(lod))),
            [x, y, z, a, b, c, d, e, f] => Some(s.sample(cube, [x, y, z], Lod::Grad([a, b, c], [d, e, f]))),
            _ => None,
        },
        "3, 4 or 9",
    )
}

fn run_volume<T: PngTexel, L: Layout>(s: &Sampler, volume: &Volume<'_, T, L>) -> Result<bool, String> {
    queries(
        |n| match *n {
            [u, v, w] => Some(s.sample(volume, [u, v, w], Lod::Base)),
            [u, v, w, lod] => Some(s.sample(volume, [u, v, w], Lod::At(lod))),
            [u, v, w, a, b, c, d, e, f] => Some(s.sample(volume, [u, v, w], Lod::Grad([a, b, c], [d, e, f]))),
            _ => None,
        },
        "3, 4 or 9",
    )
}

//! A small software rasteriser on top of mipfilter, the way an engine would
//! use it: triangles are rasterised in 2x2 pixel quads with
//! perspective-correct texture coordinates, each tile of the screen collects
//! its quads and samples them with one `sample_quad_batch` call (GPU-style
//! coarse derivatives, one LOD per quad), and the tiles are spread over all
//! cores with scoped threads. Triangles are drawn in order (no depth buffer:
//! the scene is built back to front). Writes one PNG and prints the time.
//!
//! ```text
//! cargo run --release --example raster [-- OUTPUT.png [SIZE]]
//! ```

use mipfilter::{BuildOptions, OwnedTexture, Rgba8Srgb, Sampler, TextureKind, Wrap, srgb};
use std::num::NonZeroUsize;

/// A vertex after projection: screen position, `1 / w`, and `uv / w`.
#[derive(Clone, Copy)]
struct Vertex {
    x: f32,
    y: f32,
    inv_w: f32,
    u_over_w: f32,
    v_over_w: f32,
}

/// Project a camera-space point (`z` forward) with texture coordinates.
fn project(p: [f32; 3], uv: [f32; 2], size: f32) -> Vertex {
    let focal = size * 0.8;
    let inv_w = 1.0 / p[2];
    Vertex {
        x: size / 2.0 + p[0] * focal * inv_w,
        y: size / 2.0 - p[1] * focal * inv_w,
        inv_w,
        u_over_w: uv[0] * inv_w,
        v_over_w: uv[1] * inv_w,
    }
}

/// A triangle's attribute interpolation: barycentric weights from screen
/// position, then `uv = (uv / w) / (1 / w)`: perspective-correct.
struct Triangle {
    v: [Vertex; 3],
    area: f32,
}

impl Triangle {
    fn new(v: [Vertex; 3]) -> Option<Self> {
        let area = (v[1].x - v[0].x) * (v[2].y - v[0].y) - (v[2].x - v[0].x) * (v[1].y - v[0].y);
        (area.abs() > 1e-6).then_some(Triangle { v, area })
    }

    /// Barycentric weights of `(x, y)`; all >= 0 inside.
    fn weights(&self, x: f32, y: f32) -> [f32; 3] {
        let [a, b, c] = self.v;
        let edge = |p: Vertex, q: Vertex| ((q.x - p.x) * (y - p.y) - (x - p.x) * (q.y - p.y)) / self.area;
        [edge(b, c), edge(c, a), edge(a, b)]
    }

    fn uv(&self, w: [f32; 3]) -> [f32; 2] {
        let mix = |f: fn(&Vertex) -> f32| w[0] * f(&self.v[0]) + w[1] * f(&self.v[1]) + w[2] * f(&self.v[2]);
        let inv_w = mix(|v| v.inv_w);
        [mix(|v| v.u_over_w) / inv_w, mix(|v| v.v_over_w) / inv_w]
    }
}

/// The scene: a textured floor to the horizon and a wall turned 40 degrees.
fn scene(size: f32) -> Vec<Triangle> {
    let mut triangles = vec![];
    let mut quad = |corners: [[f32; 3]; 4], uv: [[f32; 2]; 4]| {
        let v: Vec<Vertex> = corners.iter().zip(uv).map(|(&p, uv)| project(p, uv, size)).collect();
        triangles.extend(Triangle::new([v[0], v[1], v[2]]));
        triangles.extend(Triangle::new([v[0], v[2], v[3]]));
    };
    // Floor: y = -1, z from 1 to 200, 40 texture repeats deep.
    quad(
        [[-60.0, -1.0, 1.0], [60.0, -1.0, 1.0], [60.0, -1.0, 200.0], [-60.0, -1.0, 200.0]],
        [[-12.0, 0.0], [12.0, 0.0], [12.0, 40.0], [-12.0, 40.0]],
    );
    // A wall on the left, turned towards the camera.
    let (s, c) = 40f32.to_radians().sin_cos();
    let wall = |t: f32, y: f32| [-1.2 + 3.0 * t * s, y, 2.5 + 3.0 * t * c];
    quad(
        [wall(0.0, -1.0), wall(1.0, -1.0), wall(1.0, 1.2), wall(0.0, 1.2)],
        [[0.0, 2.0], [2.0, 2.0], [2.0, 0.0], [0.0, 0.0]],
    );
    triangles
}

/// A texture with detail at every scale: a checker crossed by lines.
fn texture() -> OwnedTexture<Rgba8Srgb> {
    let n = 256u32;
    let texels: Vec<Rgba8Srgb> = (0..n * n)
        .map(|i| {
            let (x, y) = (i % n, i / n);
            if x % 64 < 2 || y % 64 < 2 {
                Rgba8Srgb([230, 50, 30, 255])
            } else if (x / 8 + y / 8) % 2 == 0 {
                Rgba8Srgb([240, 235, 220, 255])
            } else {
                Rgba8Srgb([40, 60, 90, 255])
            }
        })
        .collect();
    OwnedTexture::new(&texels, n, n, n as usize, BuildOptions::default()).expect("valid size")
}

const TILE: usize = 32;

/// A band of `TILE` screen rows: its index and its pixels.
type Band<'a> = (usize, &'a mut [[u8; 4]]);

/// Rasterise one tile (`x0..x0 + TILE`, rows `y0..`) into `rows`: collect the
/// quads any triangle covers, sample them in one batch, write covered pixels.
fn render_tile(
    triangles: &[Triangle],
    sampler: &Sampler,
    texture: &impl TextureKind<Coord = [f32; 2]>,
    size: usize,
    (x0, y0): (usize, usize),
    rows: &mut [[u8; 4]],
) {
    let mut quads = Vec::new();
    let mut covered = Vec::new();
    for triangle in triangles {
        for qy in (y0..(y0 + TILE).min(size)).step_by(2) {
            for qx in (x0..(x0 + TILE).min(size)).step_by(2) {
                let corners = [(qx, qy), (qx + 1, qy), (qx, qy + 1), (qx + 1, qy + 1)];
                let weights = corners.map(|(x, y)| triangle.weights(x as f32 + 0.5, y as f32 + 0.5));
                let inside = weights.map(|w| w.iter().all(|&c| c >= 0.0));
                if inside.contains(&true) {
                    // Helper pixels outside the triangle still get coordinates,
                    // as on a GPU, so the quad's derivatives are defined.
                    quads.push(weights.map(|w| triangle.uv(w)));
                    covered.push((qx, qy, inside));
                }
            }
        }
    }
    let mut colours = vec![[[0.0f32; 4]; 4]; quads.len()];
    sampler.quad_batch(texture, &quads, &mut colours).expect("lengths match");
    for ((qx, qy, inside), colour) in covered.into_iter().zip(colours) {
        for (k, (dx, dy)) in [(0, 0), (1, 0), (0, 1), (1, 1)].into_iter().enumerate() {
            let (x, y) = (qx + dx, qy + dy);
            if inside[k] && x < size && y < size && y >= y0 {
                let [r, g, b, _] = colour[k];
                rows[(y - y0) * size + x] = [srgb::encode(r), srgb::encode(g), srgb::encode(b), 255];
            }
        }
    }
}

fn main() {
    let mut args = std::env::args().skip(1);
    let output = args.next().unwrap_or_else(|| "mipfilter-raster.png".into());
    let size: usize = args.next().and_then(|s| s.parse().ok()).unwrap_or(512).clamp(16, 4096) & !1;
    let triangles = scene(size as f32);
    let texture = texture();
    let sampler = Sampler::anisotropic(16.0).with_wrap(Wrap::Repeat, Wrap::Repeat);
    let mut pixels = vec![[20u8, 24, 32, 255]; size * size];
    let threads = std::thread::available_parallelism().map_or(1, NonZeroUsize::get);
    let start = std::time::Instant::now();
    // Bands of TILE rows, handed out round-robin: each thread owns its rows.
    let bands: Vec<Band<'_>> = pixels.chunks_mut(TILE * size).enumerate().collect();
    let mut per_thread: Vec<Vec<Band<'_>>> = (0..threads).map(|_| Vec::new()).collect();
    for (k, band) in bands.into_iter().enumerate() {
        per_thread[k % threads].push(band);
    }
    std::thread::scope(|scope| {
        for bands in per_thread {
            let (triangles, sampler, texture) = (&triangles, &sampler, &texture);
            scope.spawn(move || {
                for (band, rows) in bands {
                    for x0 in (0..size).step_by(TILE) {
                        render_tile(triangles, sampler, texture, size, (x0, band * TILE), rows);
                    }
                }
            });
        }
    });
    let elapsed = start.elapsed();
    let bytes: Vec<u8> = pixels.into_iter().flatten().collect();
    let width = u32::try_from(size).expect("size <= 4096");
    image::RgbaImage::from_raw(width, width, bytes).expect("size matches").save(&output).expect("PNG written");
    println!(
        "{output}: {size}x{size}, {} triangles, {threads} threads, {:.1} ms",
        triangles.len(),
        elapsed.as_secs_f64() * 1e3
    );
}

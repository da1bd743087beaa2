//! llvmpipe, Mesa's JIT-compiled software rasteriser (GL ES 3 through EGL
//! without a window, one rasteriser thread), against mipfilter's batches on
//! the same pixels: the same 1024x1024 RGBA8 texture and mip chain (the
//! crate's own levels, uploaded level by level), the same coordinates and
//! derivatives (read by the shader from float textures), the same wrap
//! modes. For each workload the shader that samples and a shader that only
//! reads the coordinates and writes the pixel are timed in turn; their
//! difference is llvmpipe's sampling time. The ratio is that net time over
//! mipfilter's time for the whole batch (above 1: mipfilter faster).
//!
//! `cargo bench --bench llvmpipe` prints the table and writes it to
//! `$CARGO_TARGET_TMPDIR/llvmpipe.md`, which `scripts/bench-report` puts in
//! BENCHMARKS.md. Under `cargo test --benches` one round runs. Where EGL or
//! llvmpipe cannot be driven (no libEGL, no Mesa), the row says why and the
//! run still succeeds: a peer missing from a machine never fails the suite.
//!
//! EGL and GL are C APIs: every call through `khronos-egl` and `glow` is
//! `unsafe`. This is a benchmark harness, not part of the crate (whose only
//! `unsafe` is its hardware fetch); the calls here pass only objects this
//! file created on the one current context.

mod common;

use common::{Pattern, SCREEN, noise};
use glow::HasContext;
use khronos_egl as egl;
use mipfilter::*;
use std::time::{Duration, Instant};

const SIZE: u32 = 1024;

/// The environment that makes Mesa pick llvmpipe with one rasteriser
/// thread and no window system. It must be set before Mesa loads, so the
/// harness runs itself again with it rather than set it in-process.
const MESA_ENV: [(&str, &str); 4] = [
    ("LP_NUM_THREADS", "1"),
    ("LIBGL_ALWAYS_SOFTWARE", "1"),
    ("GALLIUM_DRIVER", "llvmpipe"),
    ("EGL_PLATFORM", "surfaceless"),
];

/// What the GL pass does with the coordinates it reads.
#[derive(Clone, Copy, PartialEq)]
enum Work {
    Bilinear,
    /// Trilinear at one LOD for every pixel (`textureLod`, `sample_batch_at_lod`).
    TrilinearAtLod,
    /// Trilinear from per-pixel derivatives (`textureGrad`, `sample_grad_batch`).
    TrilinearGrad,
}

const LOD: f32 = 1.5;

impl Work {
    fn name(self) -> &'static str {
        match self {
            Work::Bilinear => "bilinear",
            Work::TrilinearAtLod => "trilinear, one LOD for the batch (1.5)",
            Work::TrilinearGrad => "trilinear from derivatives",
        }
    }

    /// The fragment shader's body: `uv` and (for derivatives) `g` are read
    /// already. The baseline writes what it read, so it reads the same
    /// textures as the sampling pass and writes the same pixel.
    fn body(self, sample: bool) -> &'static str {
        match (self, sample) {
            (Work::Bilinear, true) => "colour = texture(tex, uv);",
            (Work::TrilinearAtLod, true) => "colour = textureLod(tex, uv, lod);",
            (Work::TrilinearGrad, true) => "colour = textureGrad(tex, uv, g.xy, g.zw);",
            (Work::TrilinearGrad, false) => "colour = vec4(uv + g.xy, g.zw);",
            (_, false) => "colour = vec4(uv, lod, 1.0);",
        }
    }

    fn sampler(self, wrap: Wrap) -> Sampler {
        let s = match self {
            Work::Bilinear => Sampler::BILINEAR,
            Work::TrilinearAtLod | Work::TrilinearGrad => Sampler::TRILINEAR,
        };
        s.with_wrap(wrap, wrap)
    }
}

fn fragment_shader(work: Work, sample: bool) -> String {
    let grads = if work == Work::TrilinearGrad { "vec4 g = texelFetch(grads, p, 0);" } else { "" };
    format!(
        "#version 300 es
precision highp float;
precision highp int;
uniform highp sampler2D coords;
uniform highp sampler2D grads;
uniform mediump sampler2D tex;
uniform float lod;
out vec4 colour;
void main() {{
    ivec2 p = ivec2(gl_FragCoord.xy);
    vec2 uv = texelFetch(coords, p, 0).xy;
    {grads}
    {}
}}",
        work.body(sample)
    )
}

/// A triangle that covers the viewport, from the vertex index alone.
const VERTEX_SHADER: &str = "#version 300 es
void main() {
    vec2 p = vec2(float((gl_VertexID & 1) << 2) - 1.0, float((gl_VertexID & 2) << 1) - 1.0);
    gl_Position = vec4(p, 0.0, 1.0);
}";

/// One EGL display and GL ES 3 context, current on this thread, with a
/// 1024x1024 RGBA8 render target.
struct Gl {
    gl: glow::Context,
    renderer: String,
    // Kept alive with the context.
    _egl: egl::DynamicInstance<egl::EGL1_5>,
}

const PLATFORM_SURFACELESS_MESA: egl::Enum = 0x31DD;

impl Gl {
    fn new() -> Result<Self, String> {
        // SAFETY: loads the system's libEGL, which implements the EGL ABI the
        // bindings declare.
        let egl = unsafe { egl::DynamicInstance::<egl::EGL1_5>::load_required() }
            .map_err(|e| format!("no EGL 1.5 library ({e})"))?;
        // SAFETY: the surfaceless platform takes no native display.
        let display =
            unsafe { egl.get_platform_display(PLATFORM_SURFACELESS_MESA, egl::DEFAULT_DISPLAY, &[egl::ATTRIB_NONE]) }
                .map_err(|e| format!("no surfaceless EGL display ({e})"))?;
        egl.initialize(display).map_err(|e| format!("eglInitialize: {e}"))?;
        egl.bind_api(egl::OPENGL_ES_API).map_err(|e| format!("eglBindAPI: {e}"))?;
        let config = egl
            .choose_first_config(
                display,
                &[egl::SURFACE_TYPE, egl::PBUFFER_BIT, egl::RENDERABLE_TYPE, egl::OPENGL_ES3_BIT, egl::NONE],
            )
            .map_err(|e| format!("eglChooseConfig: {e}"))?
            .ok_or("no GL ES 3 config")?;
        let context = egl
            .create_context(display, config, None, &[egl::CONTEXT_CLIENT_VERSION, 3, egl::NONE])
            .map_err(|e| format!("eglCreateContext: {e}"))?;
        egl.make_current(display, None, None, Some(context)).map_err(|e| format!("eglMakeCurrent: {e}"))?;
        // SAFETY: the loader returns GL entry points of the current context.
        let gl = unsafe {
            glow::Context::from_loader_function(|name| {
                egl.get_proc_address(name).map_or(std::ptr::null(), |f| f as *const std::ffi::c_void)
            })
        };
        // SAFETY: a query on the current context.
        let renderer = unsafe { gl.get_parameter_string(glow::RENDERER) };
        if !renderer.contains("llvmpipe") {
            return Err(format!("Mesa gave the renderer {renderer:?}, not llvmpipe"));
        }
        // SAFETY: objects created and bound on the current context.
        unsafe {
            let target = gl.create_texture()?;
            gl.bind_texture(glow::TEXTURE_2D, Some(target));
            gl.tex_storage_2d(glow::TEXTURE_2D, 1, glow::RGBA8, SCREEN as i32, SCREEN as i32);
            let framebuffer = gl.create_framebuffer()?;
            gl.bind_framebuffer(glow::FRAMEBUFFER, Some(framebuffer));
            gl.framebuffer_texture_2d(glow::FRAMEBUFFER, glow::COLOR_ATTACHMENT0, glow::TEXTURE_2D, Some(target), 0);
            if gl.check_framebuffer_status(glow::FRAMEBUFFER) != glow::FRAMEBUFFER_COMPLETE {
                return Err("the RGBA8 render target is incomplete".into());
            }
            gl.viewport(0, 0, SCREEN as i32, SCREEN as i32);
            gl.bind_vertex_array(Some(gl.create_vertex_array()?));
        }
        Ok(Gl { gl, renderer, _egl: egl })
    }

    /// A 2D texture on `unit` holding `levels` (row-major, level 0 first).
    fn texture(&self, unit: u32, internal: u32, format: u32, ty: u32, levels: &[(u32, u32, &[u8])]) -> glow::Texture {
        let gl = &self.gl;
        // SAFETY: each level's bytes are `width * height` texels of `format`/`ty`.
        unsafe {
            let texture = gl.create_texture().expect("a texture name");
            gl.active_texture(glow::TEXTURE0 + unit);
            gl.bind_texture(glow::TEXTURE_2D, Some(texture));
            for (level, &(w, h, bytes)) in levels.iter().enumerate() {
                gl.tex_image_2d(
                    glow::TEXTURE_2D,
                    level as i32,
                    internal as i32,
                    w as i32,
                    h as i32,
                    0,
                    format,
                    ty,
                    glow::PixelUnpackData::Slice(Some(bytes)),
                );
            }
            gl.tex_parameter_i32(glow::TEXTURE_2D, glow::TEXTURE_MAX_LEVEL, levels.len() as i32 - 1);
            let nearest = glow::NEAREST as i32;
            gl.tex_parameter_i32(glow::TEXTURE_2D, glow::TEXTURE_MIN_FILTER, nearest);
            gl.tex_parameter_i32(glow::TEXTURE_2D, glow::TEXTURE_MAG_FILTER, nearest);
            texture
        }
    }

    /// Set the sampled texture's filters and wrap (unit 2).
    fn set_filter(&self, texture: glow::Texture, work: Work, wrap: Wrap) {
        let gl = &self.gl;
        let min = match work {
            Work::Bilinear => glow::LINEAR,
            _ => glow::LINEAR_MIPMAP_LINEAR,
        };
        let wrap = match wrap {
            Wrap::Repeat => glow::REPEAT,
            _ => glow::CLAMP_TO_EDGE,
        };
        // SAFETY: parameters of a texture of the current context.
        unsafe {
            gl.active_texture(glow::TEXTURE2);
            gl.bind_texture(glow::TEXTURE_2D, Some(texture));
            gl.tex_parameter_i32(glow::TEXTURE_2D, glow::TEXTURE_MIN_FILTER, min as i32);
            gl.tex_parameter_i32(glow::TEXTURE_2D, glow::TEXTURE_MAG_FILTER, glow::LINEAR as i32);
            gl.tex_parameter_i32(glow::TEXTURE_2D, glow::TEXTURE_WRAP_S, wrap as i32);
            gl.tex_parameter_i32(glow::TEXTURE_2D, glow::TEXTURE_WRAP_T, wrap as i32);
        }
    }

    fn program(&self, fragment: &str) -> Result<glow::Program, String> {
        let gl = &self.gl;
        // SAFETY: shader and program objects of the current context.
        unsafe {
            let program = gl.create_program()?;
            for (kind, source) in [(glow::VERTEX_SHADER, VERTEX_SHADER), (glow::FRAGMENT_SHADER, fragment)] {
                let shader = gl.create_shader(kind)?;
                gl.shader_source(shader, source);
                gl.compile_shader(shader);
                if !gl.get_shader_compile_status(shader) {
                    return Err(gl.get_shader_info_log(shader));
                }
                gl.attach_shader(program, shader);
            }
            gl.link_program(program);
            if !gl.get_program_link_status(program) {
                return Err(gl.get_program_info_log(program));
            }
            gl.use_program(Some(program));
            for (name, unit) in [("coords", 0), ("grads", 1), ("tex", 2)] {
                gl.uniform_1_i32(gl.get_uniform_location(program, name).as_ref(), unit);
            }
            gl.uniform_1_f32(gl.get_uniform_location(program, "lod").as_ref(), LOD);
            Ok(program)
        }
    }

    /// Draw the screen once with `program` and wait for it: the time taken.
    fn draw(&self, program: glow::Program) -> Duration {
        let gl = &self.gl;
        // SAFETY: a draw of three vertices with a linked program and a
        // complete framebuffer, both of the current context.
        unsafe {
            gl.use_program(Some(program));
            let start = Instant::now();
            gl.draw_arrays(glow::TRIANGLES, 0, 3);
            gl.finish();
            start.elapsed()
        }
    }

    /// The render target's pixels, RGBA8.
    fn pixels(&self) -> Vec<u8> {
        let mut bytes = vec![0u8; SCREEN * SCREEN * 4];
        // SAFETY: the buffer holds the whole RGBA8 target.
        unsafe {
            self.gl.read_pixels(
                0,
                0,
                SCREEN as i32,
                SCREEN as i32,
                glow::RGBA,
                glow::UNSIGNED_BYTE,
                glow::PixelPackData::Slice(Some(&mut bytes)),
            );
        }
        bytes
    }
}

fn floats_as_bytes(values: &[[f32; 4]]) -> Vec<u8> {
    values.iter().flatten().flat_map(|f| f.to_le_bytes()).collect()
}

fn median(mut times: Vec<Duration>) -> Duration {
    times.sort();
    times[times.len() / 2]
}

fn ms(d: Duration) -> String {
    format!("{:.2} ms", d.as_secs_f64() * 1e3)
}

/// One row: a workload on a pattern, timed in both implementations.
struct Row {
    work: Work,
    pattern: &'static str,
    llvmpipe: Duration,
    fixed: Duration,
    mipfilter: Duration,
    /// Pixels within one code of mipfilter's, of all.
    agreement: f64,
    /// For bilinear, the peers a user would otherwise write or pick, timed
    /// in the same rounds: the crate's scalar reference, one sample a call,
    /// and `image::imageops::sample_bilinear` (clamp to edge only, so timed
    /// on the pattern whose coordinates lie in [0, 1]).
    scalar: Option<Duration>,
    image: Option<Duration>,
}

fn main() {
    let args: Vec<String> = std::env::args().collect();
    if MESA_ENV.iter().any(|(k, v)| std::env::var(k).as_deref() != Ok(v)) {
        // Mesa reads its environment when it loads: run again with it set.
        let status = std::process::Command::new(&args[0]).args(&args[1..]).envs(MESA_ENV).status();
        match status {
            Ok(status) => std::process::exit(status.code().unwrap_or(0)),
            Err(e) => {
                println!("llvmpipe: not measured: the harness could not run itself again ({e})");
                return;
            }
        }
    }
    let rounds = if args.iter().any(|a| a == "--bench") { 15 } else { 1 };

    let gl = match Gl::new() {
        Ok(gl) => gl,
        Err(why) => {
            let text = format!("llvmpipe: not measured on this machine: {why}\n");
            print!("{text}");
            if rounds > 1 {
                write_table(&text);
            }
            return;
        }
    };

    // The texture and its chain, as mipfilter builds it.
    let texels: Vec<Rgba8> = noise((SIZE * SIZE) as usize, 1).into_iter().map(Rgba8).collect();
    let mut storage = vec![Rgba8::default(); Tiled::required_len(SIZE, SIZE)];
    let texture = Texture::build(&texels, SIZE, SIZE, SIZE as usize, &mut storage, BuildOptions::default()).unwrap();
    let levels: Vec<(u32, u32, Vec<u8>)> = (0..texture.level_count())
        .map(|k| {
            let (w, h) = ((SIZE >> k).max(1), (SIZE >> k).max(1));
            let mut out = vec![Rgba8::default(); (w * h) as usize];
            texture.read_level(k, &mut out).unwrap();
            (w, h, out.iter().flat_map(|t| t.0).collect())
        })
        .collect();
    let image = image::RgbaImage::from_raw(SIZE, SIZE, texels.iter().flat_map(|t| t.0).collect()).unwrap();
    let level_refs: Vec<(u32, u32, &[u8])> = levels.iter().map(|(w, h, b)| (*w, *h, b.as_slice())).collect();
    let sampled = gl.texture(2, glow::RGBA8, glow::RGBA, glow::UNSIGNED_BYTE, &level_refs);

    let mut rows = Vec::new();
    let mut out = vec![[0.0f32; 4]; SCREEN * SCREEN];
    for (pattern, wrap) in
        [(Pattern::ground_plane(SIZE), Wrap::Repeat), (Pattern::rotated_minified(SIZE), Wrap::ClampToEdge)]
    {
        let uv = pattern.uv();
        let coords: Vec<[f32; 4]> = uv.iter().map(|&[u, v]| [u, v, 0.0, 0.0]).collect();
        let grads: Vec<[f32; 4]> =
            pattern.ddx.iter().zip(&pattern.ddy).map(|(x, y)| [x[0], x[1], y[0], y[1]]).collect();
        let screen = SCREEN as u32;
        gl.texture(0, glow::RGBA32F, glow::RGBA, glow::FLOAT, &[(screen, screen, &floats_as_bytes(&coords))]);
        gl.texture(1, glow::RGBA32F, glow::RGBA, glow::FLOAT, &[(screen, screen, &floats_as_bytes(&grads))]);

        for work in [Work::Bilinear, Work::TrilinearAtLod, Work::TrilinearGrad] {
            gl.set_filter(sampled, work, wrap);
            let (sampling, fixed) =
                match (gl.program(&fragment_shader(work, true)), gl.program(&fragment_shader(work, false))) {
                    (Ok(s), Ok(f)) => (s, f),
                    (Err(e), _) | (_, Err(e)) => {
                        println!("llvmpipe: a shader did not build: {e}");
                        return;
                    }
                };
            let sampler = work.sampler(wrap);
            let run = |out: &mut [[f32; 4]]| {
                // Row by row, as a rasteriser calls it (and as the other benchmarks do).
                for row in 0..SCREEN {
                    let r = row * SCREEN..(row + 1) * SCREEN;
                    let (uv, o) = (&uv[r.clone()], &mut out[r.clone()]);
                    match work {
                        Work::Bilinear => sampler.sample_batch(&texture, uv, Lods::Base, o),
                        Work::TrilinearAtLod => sampler.sample_batch(&texture, uv, Lods::Uniform(LOD), o),
                        Work::TrilinearGrad => {
                            sampler.sample_batch(&texture, uv, Lods::Grad(&pattern.ddx[r.clone()], &pattern.ddy[r]), o)
                        }
                    }
                    .unwrap();
                }
            };
            // Warm up: the first draw compiles the shader.
            gl.draw(sampling);
            gl.draw(fixed);
            run(&mut out);
            let scalar_run = |out: &mut [[f32; 4]]| {
                for (o, &[u, v]) in out.iter_mut().zip(&uv) {
                    *o = reference::sample(&sampler, &texture, u, v);
                }
            };
            let image_run = || {
                let mut sum = 0u32;
                for &[u, v] in &uv {
                    let p = image::imageops::sample_bilinear(&image, u, v);
                    sum = sum.wrapping_add(p.map_or(0, |p| u32::from_le_bytes(p.0)));
                }
                std::hint::black_box(sum);
            };
            let with_peers = work == Work::Bilinear;
            let with_image = with_peers && wrap == Wrap::ClampToEdge;
            let (mut lp, mut lp_fixed, mut mf, mut scalar, mut image_times) = (vec![], vec![], vec![], vec![], vec![]);
            for _ in 0..rounds {
                lp.push(gl.draw(sampling));
                lp_fixed.push(gl.draw(fixed));
                let start = Instant::now();
                run(&mut out);
                mf.push(start.elapsed());
                if with_peers {
                    let start = Instant::now();
                    scalar_run(&mut out);
                    scalar.push(start.elapsed());
                }
                if with_image {
                    let start = Instant::now();
                    image_run();
                    image_times.push(start.elapsed());
                }
            }
            run(&mut out);
            gl.draw(sampling);
            let pixels = gl.pixels();
            let close = out
                .iter()
                .zip(pixels.chunks_exact(4))
                .filter(|(m, p)| m.iter().zip(p.iter()).all(|(m, &p)| (m * 255.0 - p as f32).abs() <= 1.5))
                .count();
            rows.push(Row {
                work,
                pattern: pattern.name,
                llvmpipe: median(lp),
                fixed: median(lp_fixed),
                mipfilter: median(mf),
                agreement: close as f64 / out.len() as f64,
                scalar: with_peers.then(|| median(scalar)),
                image: with_image.then(|| median(image_times)),
            });
        }
    }

    let build = std::env::var("RUSTFLAGS").ok().filter(|f| !f.is_empty()).unwrap_or_else(|| "no RUSTFLAGS".into());
    let mut text = format!(
        "### Against llvmpipe (`cargo bench --bench llvmpipe`), RGBA8 1024x1024, 1024x1024 samples\n\n\
         {} (`LP_NUM_THREADS=1`), GL ES 3 through EGL without a window; mipfilter built with `{build}`; \
         the median of {rounds} rounds, the two sides alternated within each round. \
         llvmpipe's net time is its sampling pass less a pass that reads the same coordinates and writes the pixel. \
         Agreement: pixels whose four channels lie within 1.5 codes of mipfilter's (a check that both did the same work; \
         llvmpipe's LOD and weights are approximations).\n\n\
         | workload | pattern | llvmpipe pass | its fixed pass | llvmpipe net | mipfilter batch | llvmpipe net / mipfilter (above 1: mipfilter faster) | floor | agreement |\n\
         |---|---|---|---|---|---|---|---|---|\n",
        gl.renderer
    );
    for row in &rows {
        let net = row.llvmpipe.saturating_sub(row.fixed);
        let ratio = net.as_secs_f64() / row.mipfilter.as_secs_f64();
        let verdict = if ratio >= 1.0 { "met" } else { "**missed**" };
        text += &format!(
            "| {} | {} | {} | {} | {} | {} | {ratio:.2}x | ≥ 1.0x ({verdict}) | {:.1}% |\n",
            row.work.name(),
            row.pattern,
            ms(row.llvmpipe),
            ms(row.fixed),
            ms(net),
            ms(row.mipfilter),
            row.agreement * 100.0
        );
    }
    text += "\nBilinear in the same rounds, beside the peers a user would otherwise pick \
             (the ratios are each peer's time over mipfilter's batch):\n\n\
             | pattern | mipfilter batch | llvmpipe net | scalar reference | `image` 0.25 `sample_bilinear` |\n\
             |---|---|---|---|---|\n";
    let against = |peer: Option<Duration>, ours: Duration| match peer {
        Some(peer) => format!("{} ({:.2}x)", ms(peer), peer.as_secs_f64() / ours.as_secs_f64()),
        None => "– (coordinates outside [0, 1]: `image` clamps only)".into(),
    };
    for row in rows.iter().filter(|r| r.work == Work::Bilinear) {
        let net = row.llvmpipe.saturating_sub(row.fixed);
        text += &format!(
            "| {} | {} | {} | {} | {} |\n",
            row.pattern,
            ms(row.mipfilter),
            against(Some(net), row.mipfilter),
            against(row.scalar, row.mipfilter),
            against(row.image, row.mipfilter)
        );
    }
    print!("{text}");
    // A one-round smoke run (`cargo test --benches`) leaves the measured table alone.
    if rounds > 1 {
        write_table(&text);
    }
}

/// The table for `scripts/bench-report`, beside the build's other results.
fn write_table(text: &str) {
    let path = std::path::Path::new(env!("CARGO_TARGET_TMPDIR")).join("llvmpipe.md");
    if let Err(e) = std::fs::write(&path, text) {
        println!("(could not write {}: {e})", path.display());
    }
}

//! An independent model of the filters, in `f64`, written from the spec
//! (docs/spec.md) and nothing else: it reads the sampler's settings through
//! its getters and the texels through `Texture::texel` and the format's
//! decode, and calls none of the crate's `lod`, `wrap` or `reference`
//! functions. The reference is held to it; the kernels to the reference.
//!
//! Besides a value, every query reports:
//! * `sensitive`: whether a decision (a level, a tap count, a major axis, a
//!   nearest texel) lies so close to its threshold that `f32` and `f64` may
//!   take different sides, or magnitudes are so large that `f32` positions
//!   lose their fraction; such results are not compared by value;
//! * `hull`: per channel, `[min, max]` of every texel the footprint can touch
//!   at the levels it can read (spec section 8, item 2), computed from a box
//!   around the footprint that does not depend on those decisions.
#![allow(dead_code)]
// Channel loops index several arrays at once; iterators would hide that.
#![allow(clippy::needless_range_loop)]

use mipfilter::{Anisotropy, Filter, Layout, MipMode, Sampler, Texel, Texture, Wrap};

/// Decisions closer than this to a threshold (in LOD units, tap-count units
/// relative, or texels) are "sensitive".
const MARGIN: f64 = 1e-3;
/// Texel coordinates are clamped here before the integer part (spec section 1).
const COORD_LIMIT: f64 = 16_777_216.0;
/// Footprints longer than this (level-0 texels) or coordinates beyond it are
/// not compared by value: `f32` has few fraction bits left there.
const LARGE: f64 = 65_536.0;

pub struct Level64 {
    pub width: i64,
    pub height: i64,
    pub texels: Vec<[f64; 4]>,
}

/// The texture, decoded to `f64`, and the sampler's settings.
pub struct Oracle {
    pub levels: Vec<Level64>,
    pub mag: Filter,
    pub min: Filter,
    pub mip: MipMode,
    pub wrap: (Wrap, Wrap),
    pub border: [f64; 4],
    pub max_aniso: f64,
    pub ewa: bool,
    pub bias: f64,
    pub min_lod: f64,
    pub max_lod: f64,
    /// The constant texel offset, added to every tap's indices.
    pub offset: (i64, i64),
}

/// A value with what the oracle knows about it.
#[derive(Clone, Copy, Debug)]
pub struct Answer {
    pub value: [f64; 4],
    pub sensitive: bool,
    pub hull: ([f64; 4], [f64; 4]),
    /// Half the width of the range the value may take beyond rounding (EWA:
    /// the crate's weight table, `ewa_level`); `value` is its middle.
    pub spread: [f64; 4],
}

/// The footprint of spec sections 5 and 7, in `f64`.
#[derive(Clone, Copy, Debug)]
pub struct Plan {
    pub finite: bool,
    pub taps: u32,
    /// Biased and clamped.
    pub lambda: f64,
    /// In normalised coordinates.
    pub major: [f64; 2],
    pub sensitive: bool,
}

fn cast<const N: usize>(a: [f32; N]) -> [f64; N] {
    a.map(f64::from)
}

/// The array layer a coordinate selects (spec section 14):
/// `clamp(round_ties_even(l), 0, layers - 1)`, NaN to 0, written out here.
pub fn expected_layer(l: f32, layers: u32) -> u32 {
    if l.is_nan() {
        return 0;
    }
    let floor = l.floor();
    let frac = l - floor;
    let rounded = if frac > 0.5 || (frac == 0.5 && floor % 2.0 != 0.0) { floor + 1.0 } else { floor };
    rounded.clamp(0.0, (layers - 1) as f32) as u32
}

/// Vulkan's wrap of an integer texel index; `None` reads the border.
pub fn wrap_index(mode: Wrap, i: i64, n: i64) -> Option<i64> {
    let mirror = |a: i64| if a >= 0 { a } else { -(1 + a) };
    match mode {
        Wrap::Repeat => Some(i.rem_euclid(n)),
        Wrap::MirroredRepeat => {
            // mirror((i mod 2n) - n) ... written as Vulkan does: (n - 1) - mirror((i mod 2n) - n)
            Some((n - 1) - mirror(i.rem_euclid(2 * n) - n))
        }
        Wrap::ClampToEdge => Some(i.clamp(0, n - 1)),
        Wrap::ClampToBorder => (0..n).contains(&i).then_some(i),
        Wrap::MirrorClampToEdge => Some(mirror(i).clamp(0, n - 1)),
    }
}

/// Normalised `u` to texel space on `n` texels, `u n - offset`: a NaN `u`
/// reads as 0, and the result is clamped to `±2^24` (spec section 1).
fn texel_coordinate(u: f64, n: f64, offset: f64) -> f64 {
    let u = if u.is_nan() { 0.0 } else { u };
    (u * n - offset).clamp(-COORD_LIMIT, COORD_LIMIT)
}

#[derive(Clone, Copy)]
struct Hull {
    low: [f64; 4],
    high: [f64; 4],
}

impl Hull {
    fn empty() -> Self {
        Hull { low: [f64::INFINITY; 4], high: [f64::NEG_INFINITY; 4] }
    }
    fn add(&mut self, c: [f64; 4]) {
        for k in 0..4 {
            // NaN texels are data, not bounds: a result they reach is non-finite anyway.
            if !c[k].is_nan() {
                self.low[k] = self.low[k].min(c[k]);
                self.high[k] = self.high[k].max(c[k]);
            }
        }
    }
    fn pair(&self) -> ([f64; 4], [f64; 4]) {
        (self.low, self.high)
    }
}

impl Oracle {
    pub fn new<T: Texel, L: Layout>(texture: &Texture<'_, T, L>, s: &Sampler) -> Self {
        let levels = texture
            .geometry()
            .levels()
            .iter()
            .enumerate()
            .map(|(k, level)| Level64 {
                width: i64::from(level.width),
                height: i64::from(level.height),
                texels: (0..level.height)
                    .flat_map(|y| (0..level.width).map(move |x| (x, y)))
                    .map(|(x, y)| cast(texture.texel(k, x, y).unwrap().to_linear()))
                    .collect(),
            })
            .collect();
        Oracle {
            levels,
            mag: s.mag_filter(),
            min: s.min_filter(),
            mip: s.mip_mode(),
            wrap: s.wrap(),
            border: cast(s.border()),
            max_aniso: f64::from(s.max_anisotropy()),
            ewa: s.anisotropy() == Anisotropy::Ewa,
            bias: f64::from(s.lod_bias()),
            min_lod: f64::from(s.min_lod()),
            max_lod: f64::from(s.max_lod()),
            offset: (i64::from(s.offset()[0]), i64::from(s.offset()[1])),
        }
    }

    fn last(&self) -> usize {
        self.levels.len() - 1
    }

    fn size(&self) -> (f64, f64) {
        (self.levels[0].width as f64, self.levels[0].height as f64)
    }

    /// Texel `(i, j)` of level `k`, moved by the constant offset, after
    /// wrapping, or the border.
    pub fn texel(&self, k: usize, i: i64, j: i64) -> [f64; 4] {
        let level = &self.levels[k];
        let (i, j) = (i + self.offset.0, j + self.offset.1);
        match (wrap_index(self.wrap.0, i, level.width), wrap_index(self.wrap.1, j, level.height)) {
            (Some(x), Some(y)) => level.texels[(y * level.width + x) as usize],
            _ => self.border,
        }
    }

    /// `clamp(lambda + bias, min_lod, max_lod)`, NaN as +infinity (spec section 5).
    pub fn clamp_lambda(&self, lambda: f64) -> f64 {
        let lambda = if lambda.is_nan() { f64::INFINITY } else { lambda };
        (lambda + self.bias).max(self.min_lod).min(self.max_lod)
    }

    /// The levels read at a clamped lambda, with their weights and the filter
    /// within them (spec sections 5 and 6), and whether the choice is sensitive.
    pub fn level_choice(&self, lambda: f64) -> (Filter, Vec<(usize, f64)>, bool) {
        let last = self.last();
        // A lambda clamped to min_lod or max_lod is the same in f32 and f64.
        let clamped = lambda == self.min_lod || lambda == self.max_lod;
        let near_zero = lambda.abs() < MARGIN && !clamped;
        if lambda <= 0.0 {
            return (self.mag, vec![(0, 1.0)], near_zero && self.mag != self.min);
        }
        match self.mip {
            MipMode::None => (self.min, vec![(0, 1.0)], near_zero && self.mag != self.min),
            MipMode::Nearest => {
                let level = ((lambda + 0.5).ceil() - 1.0).max(0.0);
                let tie = ((lambda + 0.5) - (lambda + 0.5).round()).abs() < MARGIN && !clamped;
                ((self.min), vec![((level as usize).min(last), 1.0)], tie || (near_zero && self.mag != self.min))
            }
            MipMode::Linear => {
                let d = lambda.min(last as f64);
                let base = d.floor();
                let level = base as usize;
                let sensitive = near_zero && self.mag != self.min;
                if level >= last || d == base {
                    (self.min, vec![(level.min(last), 1.0)], sensitive)
                } else {
                    (self.min, vec![(level, 1.0 - (d - base)), (level + 1, d - base)], sensitive)
                }
            }
        }
    }

    /// Nearest on level `k` (spec section 1).
    fn nearest(&self, k: usize, u: f64, v: f64) -> ([f64; 4], bool) {
        let level = &self.levels[k];
        let x = texel_coordinate(u, level.width as f64, 0.0);
        let y = texel_coordinate(v, level.height as f64, 0.0);
        let on_edge = |t: f64| (t - t.round()).abs() < MARGIN;
        (self.texel(k, x.floor() as i64, y.floor() as i64), on_edge(x) || on_edge(y))
    }

    /// Bilinear on level `k` (spec section 3): all four taps weighted, so a
    /// non-finite texel reaches the result whatever its weight; and whether
    /// the point is within `MARGIN` of a texel centre, where rounding decides
    /// which pair of texels it lies between (the value is continuous there,
    /// but a non-finite texel at weight ~0 is read or not).
    fn bilinear(&self, k: usize, u: f64, v: f64) -> ([f64; 4], bool) {
        let level = &self.levels[k];
        let x = texel_coordinate(u, level.width as f64, 0.5);
        let y = texel_coordinate(v, level.height as f64, 0.5);
        let (x0, y0) = (x.floor(), y.floor());
        let (a, b) = (x - x0, y - y0);
        let (i, j) = (x0 as i64, y0 as i64);
        let taps = [
            ((1.0 - a) * (1.0 - b), self.texel(k, i, j)),
            (a * (1.0 - b), self.texel(k, i + 1, j)),
            ((1.0 - a) * b, self.texel(k, i, j + 1)),
            (a * b, self.texel(k, i + 1, j + 1)),
        ];
        let mut out = [0.0; 4];
        for (w, t) in taps {
            for c in 0..4 {
                out[c] += w * t[c];
            }
        }
        let on_centre = |t: f64| (t - t.round()).abs() < MARGIN;
        (out, on_centre(x) || on_centre(y))
    }

    fn filter_level(&self, filter: Filter, k: usize, u: f64, v: f64) -> ([f64; 4], bool) {
        match filter {
            Filter::Nearest => self.nearest(k, u, v),
            Filter::Linear => self.bilinear(k, u, v),
        }
    }

    /// Filter at a clamped lambda (spec section 6).
    fn at_lambda(&self, u: f64, v: f64, lambda: f64) -> ([f64; 4], bool) {
        let (filter, levels, mut sensitive) = self.level_choice(lambda);
        let mut out = [0.0; 4];
        for (k, weight) in levels {
            let (value, edge) = self.filter_level(filter, k, u, v);
            sensitive |= edge;
            for c in 0..4 {
                out[c] += weight * value[c];
            }
        }
        (out, sensitive)
    }

    /// The footprint and anisotropic plan of spec sections 5 and 7.
    pub fn plan(&self, ddx: [f32; 2], ddy: [f32; 2], max_aniso: f64) -> Plan {
        let (w, h) = self.size();
        let (ddx, ddy) = (cast(ddx), cast(ddy));
        let rho_x = ((ddx[0] * w).powi(2) + (ddx[1] * h).powi(2)).sqrt();
        let rho_y = ((ddy[0] * w).powi(2) + (ddy[1] * h).powi(2)).sqrt();
        // The crate computes in f32, whose squares overflow past ~1.8e19:
        // such a footprint counts as infinite (spec section 5).
        let f32_limit = f64::from(f32::MAX).sqrt();
        let finite = rho_x.is_finite() && rho_y.is_finite();
        if !finite {
            return Plan {
                finite,
                taps: 1,
                lambda: self.clamp_lambda(f64::INFINITY),
                major: [0.0; 2],
                sensitive: false,
            };
        }
        let huge = rho_x.max(rho_y) > LARGE;
        let overflow_edge = (rho_x.max(rho_y) / f32_limit - 1.0).abs() < 0.01;
        let (p_max, p_min, major) = if rho_x >= rho_y { (rho_x, rho_y, ddx) } else { (rho_y, rho_x, ddy) };
        let axis_tie = p_max > 0.0 && (rho_x - rho_y).abs() <= MARGIN * p_max;
        let eta = if p_max == 0.0 {
            1.0
        } else if p_min == 0.0 {
            max_aniso
        } else {
            (p_max / p_min).min(max_aniso)
        };
        let mut taps = eta.ceil() as u32;
        let near_integer = (eta - eta.round()).abs() < MARGIN * eta && (p_max / p_min.max(1e-300)) < max_aniso + MARGIN;
        let eta = if taps <= 1 { 1.0 } else { eta };
        let raw_lambda = (p_max / eta).log2();
        let lambda = self.clamp_lambda(raw_lambda);
        let last = self.last() as f64;
        let mut sensitive = huge || overflow_edge || (near_integer && max_aniso > 1.0) || (axis_tie && taps > 1);
        if lambda >= last && self.mip != MipMode::None {
            taps = 1;
        }
        if self.mip != MipMode::None && (lambda - last).abs() < MARGIN && eta > 1.0 {
            sensitive = true;
        }
        Plan { finite, taps: taps.clamp(1, 16), lambda, major, sensitive }
    }

    /// `sample_lod` (spec sections 5 and 6).
    pub fn sample_lod(&self, u: f32, v: f32, lod: f32) -> Answer {
        let (u, v) = (f64::from(u), f64::from(v));
        let lambda = self.clamp_lambda(f64::from(lod));
        let (value, sensitive) = self.at_lambda(u, v, lambda);
        let large = !(u.abs() < LARGE && v.abs() < LARGE) && u.is_finite() && v.is_finite();
        Answer {
            value,
            sensitive: sensitive || large,
            hull: self.hull_at(u, v, [0.0; 2], lambda, 0.0).pair(),
            spread: [0.0; 4],
        }
    }

    /// `sample_grad` (spec sections 5, 7, and EWA).
    pub fn sample_grad(&self, u: f32, v: f32, ddx: [f32; 2], ddy: [f32; 2]) -> Answer {
        if self.ewa {
            return self.ewa(u, v, ddx, ddy);
        }
        let plan = self.plan(ddx, ddy, self.max_aniso);
        let (u, v) = (f64::from(u), f64::from(v));
        let n = f64::from(plan.taps);
        let mut value = [0.0; 4];
        let mut sensitive = plan.sensitive;
        for k in 0..plan.taps {
            let t = if plan.taps == 1 { 0.0 } else { (f64::from(k) + 0.5) / n - 0.5 };
            let (tap, edge) = self.at_lambda(u + t * plan.major[0], v + t * plan.major[1], plan.lambda);
            sensitive |= edge;
            for c in 0..4 {
                value[c] += tap[c] / n;
            }
        }
        let large = !(u.abs() < LARGE && v.abs() < LARGE) && u.is_finite() && v.is_finite();
        Answer {
            value,
            sensitive: sensitive || large,
            hull: self.grad_hull(u, v, ddx, ddy, &plan).pair(),
            spread: [0.0; 4],
        }
    }

    /// The levels a clamped lambda can read, decisions taken either way.
    fn levels_near(&self, lambda: f64) -> Vec<usize> {
        let mut levels = vec![];
        for probe in [lambda - MARGIN, lambda, lambda + MARGIN] {
            let (_, chosen, _) = self.level_choice(probe);
            levels.extend(chosen.into_iter().map(|(k, _)| k));
        }
        // Nearest-mip rounding near a tie reads either neighbour.
        levels.sort_unstable();
        levels.dedup();
        levels
    }

    /// The texels within a box around the segment `p ± extent` (normalised
    /// coordinates) widened by `pad` texels, at every level a clamped lambda
    /// can read, plus the border if the box leaves a `ClampToBorder` axis.
    fn hull_at(&self, u: f64, v: f64, extent: [f64; 2], lambda: f64, pad: f64) -> Hull {
        let mut hull = Hull::empty();
        for k in self.levels_near(lambda) {
            let level = &self.levels[k];
            let (w, h) = (level.width as f64, level.height as f64);
            // Around the clamped centre: one texel for the bilinear neighbour,
            // one for the rounding of far taps (f32 has 1 fraction bit at 2^23).
            let span = |p: f64, e: f64, n: f64| {
                let centre = texel_coordinate(p, n, 0.5);
                let reach = (e.abs() * n + pad + 2.0).min(4.0 * COORD_LIMIT);
                ((centre - reach).floor() as i64, (centre + reach).ceil() as i64)
            };
            let ((x0, x1), (y0, y1)) = (span(u, extent[0], w), span(v, extent[1], h));
            let (x0, x1, y0, y1) = (x0 + self.offset.0, x1 + self.offset.0, y0 + self.offset.1, y1 + self.offset.1);
            let (xs, ys) =
                (wrapped_range(self.wrap.0, x0, x1, level.width), wrapped_range(self.wrap.1, y0, y1, level.height));
            for &(y, y_inside) in &ys {
                for &(x, x_inside) in &xs {
                    if x_inside && y_inside {
                        hull.add(level.texels[(y * level.width + x) as usize]);
                    } else {
                        hull.add(self.border);
                    }
                }
            }
        }
        hull
    }

    fn grad_hull(&self, u: f64, v: f64, ddx: [f32; 2], ddy: [f32; 2], plan: &Plan) -> Hull {
        if !plan.finite {
            return self.hull_at(u, v, [0.0; 2], plan.lambda, 0.0);
        }
        // Either major axis (a tie may pick the other), half of it each way.
        let half = |d: [f32; 2]| [f64::from(d[0]).abs() / 2.0, f64::from(d[1]).abs() / 2.0];
        let (hx, hy) = (half(ddx), half(ddy));
        let extent = [hx[0].max(hy[0]), hx[1].max(hy[1])];
        let mut hull = Hull::empty();
        for lambda in [plan.lambda] {
            let h = self.hull_at(u, v, extent, lambda, 0.0);
            for k in 0..4 {
                hull.low[k] = hull.low[k].min(h.low[k]);
                hull.high[k] = hull.high[k].max(h.high[k]);
            }
        }
        hull
    }

    /// EWA (Heckbert 1989; as pbrt): the ellipse of the derivative vectors
    /// plus a unit circle, its minor axis lengthened so that it is at most
    /// `max_aniso` times shorter than the major, LOD `log2(minor)`, the mip
    /// mode's levels, on each the Gaussian-weighted mean of the texels
    /// inside (`ewa_level`: the model's own Gaussian, with the bounds the
    /// crate's table can reach).
    pub fn ewa(&self, u: f32, v: f32, ddx: [f32; 2], ddy: [f32; 2]) -> Answer {
        let (w, h) = self.size();
        let footprint = match self.ewa_footprint(ddx, ddy) {
            EwaFootprint::Degenerate { minor_len } => {
                // The isotropic rule of spec section 5 (one tap).
                let plan = self.plan(ddx, ddy, 1.0);
                let (u, v) = (f64::from(u), f64::from(v));
                let (value, sensitive) = self.at_lambda(u, v, plan.lambda);
                let hull = self.grad_hull(u, v, ddx, ddy, &plan);
                let sensitive = sensitive || plan.sensitive || minor_len < 1e-3;
                return Answer { value, sensitive, hull: hull.pair(), spread: [0.0; 4] };
            }
            EwaFootprint::Ellipse(footprint) => footprint,
        };
        let (u, v) = (f64::from(u), f64::from(v));
        let huge = footprint.major_len > LARGE || !(u.abs() < LARGE && v.abs() < LARGE);
        let hull = {
            // The ellipse's bounding box at level 0 holds the one at every level.
            let (major, minor) = (footprint.major, footprint.minor);
            let extent = [(major[0].abs() + minor[0].abs()) / w, (major[1].abs() + minor[1].abs()) / h];
            self.hull_at(u, v, extent, footprint.lambda, 2.0)
        };
        if footprint.lambda <= 0.0 {
            let (value, sensitive) = self.at_lambda(u, v, footprint.lambda);
            let sensitive = sensitive || footprint.lambda > -MARGIN || huge;
            return Answer { value, sensitive, hull: hull.pair(), spread: [0.0; 4] };
        }
        let (low, high) = self.ewa_blend(&footprint, u, v, &|k, i, j| self.texel(k, i, j));
        let value = core::array::from_fn(|c| 0.5 * (low[c] + high[c]));
        let spread = core::array::from_fn(|c| 0.5 * (high[c] - low[c]));
        Answer { value, sensitive: footprint.sensitive || huge, hull: hull.pair(), spread }
    }

    /// The EWA ellipse of spec section 7b in level-0 texels, its clamped LOD
    /// and the levels the mip mode reads at it (in `f64`).
    pub fn ewa_footprint(&self, ddx: [f32; 2], ddy: [f32; 2]) -> EwaFootprint {
        let (w, h) = self.size();
        let (d0, d1) = (cast(ddx), cast(ddy));
        let (mut major, mut minor) = ([d0[0] * w, d0[1] * h], [d1[0] * w, d1[1] * h]);
        let len = |a: [f64; 2]| (a[0] * a[0] + a[1] * a[1]).sqrt();
        if len(major) < len(minor) {
            core::mem::swap(&mut major, &mut minor);
        }
        let (major_len, mut minor_len) = (len(major), len(minor));
        let f32_limit = f64::from(f32::MAX);
        if !(major_len.is_finite() && minor_len.is_finite() && major_len < f32_limit) || minor_len == 0.0 {
            return EwaFootprint::Degenerate { minor_len };
        }
        if minor_len * self.max_aniso < major_len {
            let scale = major_len / (minor_len * self.max_aniso);
            minor = [minor[0] * scale, minor[1] * scale];
            minor_len *= scale;
        }
        let lambda = self.clamp_lambda(minor_len.log2());
        let (_, levels, sensitive) = self.level_choice(lambda);
        EwaFootprint::Ellipse(Ellipse {
            major,
            minor,
            major_len,
            lambda,
            levels,
            sensitive: sensitive || lambda.abs() < MARGIN,
        })
    }

    /// The range of an EWA value over the levels of its footprint (blended
    /// by their weights), texels read through `read(level, i, j)`.
    pub fn ewa_blend(
        &self,
        footprint: &Ellipse,
        u: f64,
        v: f64,
        read: &dyn Fn(usize, i64, i64) -> [f64; 4],
    ) -> ([f64; 4], [f64; 4]) {
        let (mut low, mut high) = ([0.0; 4], [0.0; 4]);
        let ranges: Vec<_> = footprint
            .levels
            .iter()
            .map(|&(k, weight)| (weight, self.ewa_level(k, u, v, footprint.major, footprint.minor, read)))
            .collect();
        for &(weight, (l, h)) in &ranges {
            for c in 0..4 {
                low[c] += weight * l[c];
                high[c] += weight * h[c];
            }
        }
        if let [(_, (l0, h0)), (_, (l1, h1))] = ranges[..] {
            // The crate's log2 is within 2.32e-5 of the true one (spec
            // section 5): the blend weight may move that far.
            for c in 0..4 {
                let step = 2.4e-5 * (h1[c] - l0[c]).abs().max((h0[c] - l1[c]).abs());
                low[c] -= step;
                high[c] += step;
            }
        }
        (low, high)
    }

    /// EWA on level `k` after Heckbert's definition: the Gaussian
    /// `exp(-2 r^2) - exp(-2)` (pbrt's alpha 2, zero on the ellipse's edge)
    /// over the texel centres with `r^2 < 1`, their weighted mean. The crate
    /// weighs with a 128-entry table instead (spec section 7b); this returns
    /// the range the mean can take with any weights the table may give:
    ///
    /// * Tolerance derived from the table's resolution: the entry used at
    ///   `r^2` is the Gaussian at `i / 127` with `i = floor(128 r^2)`, and
    ///   `i / 127 - r^2` lies in `((i - 127) / (127 * 128), i / (127 * 128)]`,
    ///   so within `1/128` of `r^2`; with `1e-4` more for the crate's `f32`
    ///   `r^2`, each texel's weight lies in `[g(r^2 + d), g(r^2 - d)]`,
    ///   `d = 1/128 + 1e-4` (clamped to `[0, 1]`; a texel within `1e-4`
    ///   outside the edge may be counted, at weight 0 either way).
    /// * The range of `sum(w x) / sum(w)` over those intervals is exact (the
    ///   extremes take the high weight for every value above the result and
    ///   the low one below), per channel.
    /// * Plus the `f32` sums: `2 n 2^-24` of the largest magnitude read.
    pub fn ewa_level(
        &self,
        k: usize,
        u: f64,
        v: f64,
        major: [f64; 2],
        minor: [f64; 2],
        read: &dyn Fn(usize, i64, i64) -> [f64; 4],
    ) -> ([f64; 4], [f64; 4]) {
        let level = &self.levels[k];
        let (w0, h0) = self.size();
        let (sx, sy) = (level.width as f64 / w0, level.height as f64 / h0);
        let mut a0 = [major[0] * sx, major[1] * sy];
        let mut a1 = [minor[0] * sx, minor[1] * sy];
        let len = |a: [f64; 2]| (a[0] * a[0] + a[1] * a[1]).sqrt();
        let longest = len(a0).max(len(a1));
        if longest > 64.0 {
            let shrink = 64.0 / longest;
            a0 = a0.map(|c| c * shrink);
            a1 = a1.map(|c| c * shrink);
        }
        let s = texel_coordinate(u, level.width as f64, 0.5);
        let t = texel_coordinate(v, level.height as f64, 0.5);
        // The ellipse r^2 = 1 of the two axes plus the unit circle: a point
        // p lies on it where |M^-1 p| = 1, M = [a0 a1] widened by the
        // circle; written as the implicit form A s^2 + B s t + C t^2 = F.
        let a = a0[1] * a0[1] + a1[1] * a1[1] + 1.0;
        let b = -2.0 * (a0[0] * a0[1] + a1[0] * a1[1]);
        let c = a0[0] * a0[0] + a1[0] * a1[0] + 1.0;
        let f = a * c - b * b / 4.0;
        let (a, b, c) = (a / f, b / f, c / f);
        let det = 4.0 * a * c - b * b;
        let (du, dv) = (2.0 * (c / det).sqrt() + 1e-3, 2.0 * (a / det).sqrt() + 1e-3);
        let edge = (-2.0f64).exp();
        let gaussian = |r2: f64| (-2.0 * r2.clamp(0.0, 1.0)).exp() - edge;
        let d = 1.0 / 128.0 + 1e-4;
        let mut texels = Vec::new();
        for it in (t - dv).ceil() as i64..=(t + dv).floor() as i64 {
            for is in (s - du).ceil() as i64..=(s + du).floor() as i64 {
                let (ss, tt) = (is as f64 - s, it as f64 - t);
                let r2 = a * ss * ss + b * ss * tt + c * tt * tt;
                if r2 < 1.0 + 1e-4 {
                    texels.push((read(k, is, it), gaussian(r2 + d), gaussian(r2 - d)));
                }
            }
        }
        let mut low = [0.0; 4];
        let mut high = [0.0; 4];
        for ch in 0..4 {
            let mut items: Vec<(f64, f64, f64)> = texels.iter().map(|&(x, lo, hi)| (x[ch], lo, hi)).collect();
            let largest = items.iter().fold(0.0f64, |m, it| m.max(it.0.abs()));
            let rounding = 2.0 * items.len() as f64 * f64::powi(2.0, -24) * largest;
            high[ch] = weighted_mean_max(&mut items) + rounding;
            for it in &mut items {
                it.0 = -it.0;
            }
            low[ch] = -weighted_mean_max(&mut items) - rounding;
        }
        (low, high)
    }
}

/// An EWA footprint (spec section 7b): a proper ellipse, or a degenerate one
/// that takes the isotropic rule.
pub enum EwaFootprint {
    Degenerate { minor_len: f64 },
    Ellipse(Ellipse),
}

/// A proper EWA ellipse in level-0 texels, its clamped LOD, and the levels
/// read at it with their weights.
pub struct Ellipse {
    pub major: [f64; 2],
    pub minor: [f64; 2],
    pub major_len: f64,
    pub lambda: f64,
    pub levels: Vec<(usize, f64)>,
    pub sensitive: bool,
}

/// The largest `sum(w x) / sum(w)` over weights `w_i` in `[lo_i, hi_i]`: at
/// the maximum `m`, every `x_i > m` takes `hi_i` and every `x_i < m` takes
/// `lo_i`, so it is one of the `n + 1` splits of the values sorted high to
/// low (the first `j` high, the rest low).
fn weighted_mean_max(items: &mut [(f64, f64, f64)]) -> f64 {
    items.sort_by(|p, q| q.0.total_cmp(&p.0));
    let mut num: f64 = items.iter().map(|&(x, lo, _)| lo * x).sum();
    let mut den: f64 = items.iter().map(|&(_, lo, _)| lo).sum();
    let mut best = if den > 0.0 { num / den } else { f64::NEG_INFINITY };
    for &(x, lo, hi) in items.iter() {
        num += (hi - lo) * x;
        den += hi - lo;
        if den > 0.0 {
            best = best.max(num / den);
        }
    }
    best
}

/// The indices `lo..=hi` wrapped on an axis of `n` texels: `(index, inside)`,
/// `inside` false where the border is read; each index at most once.
fn wrapped_range(mode: Wrap, lo: i64, hi: i64, n: i64) -> Vec<(i64, bool)> {
    let (lo, hi) = match mode {
        // A range of two periods covers every index.
        Wrap::Repeat | Wrap::MirroredRepeat if hi - lo >= 2 * n => (0, 2 * n - 1),
        Wrap::Repeat | Wrap::MirroredRepeat => (lo, hi),
        // Beyond one texel past either edge every index reads what that one reads.
        _ => (lo.clamp(-n - 2, n + 2), hi.clamp(-n - 2, n + 2)),
    };
    let mut seen = vec![false; n as usize];
    let mut border = false;
    for i in lo..=hi {
        match wrap_index(mode, i, n) {
            Some(x) => seen[x as usize] = true,
            None => border = true,
        }
    }
    let mut out: Vec<(i64, bool)> = (0..n).filter(|&x| seen[x as usize]).map(|x| (x, true)).collect();
    if border {
        out.push((0, false));
    }
    out
}

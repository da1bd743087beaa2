//! The query model: one [`Sampler`] method per operation (sample, compare,
//! gather, fetch, quads), each in a single and a batch form, generic over
//! the texture kinds through [`TextureKind`] (and the operations Vulkan
//! allows a kind: [`CompareKind`], [`GatherKind`], [`FetchKind`]) and over
//! the level-of-detail control ([`Lod`] for one sample, [`Lods`] for a
//! batch). Each kind's file (`texture.rs`, `array.rs`, `cube.rs`,
//! `volume.rs`) implements the traits by calling the kernels or the
//! reference; this file checks the arguments and turns the public LOD
//! controls into the few forms the kinds implement ([`One`], [`Many`]).

use crate::arrays::Each;
use crate::error::Error;
use crate::kernel::Gathered;
use crate::sampler::Sampler;
use core::ops::Range;

/// The level-of-detail control of one sample: GLSL's `texture`,
/// `textureLod` and `textureGrad`.
///
/// ```
/// use mipfilter::{BuildOptions, Lod, R32F, Sampler, Texture, Tiled};
/// let base = [R32F(0.0), R32F(2.0), R32F(4.0), R32F(6.0)];
/// let mut storage = [R32F(0.0); Tiled::required_len(2, 2)];
/// let texture = Texture::<R32F>::build(&base, 2, 2, 2, &mut storage, BuildOptions::default())?;
/// let s = Sampler::TRILINEAR;
/// assert_eq!(s.sample(&texture, [0.25, 0.25], Lod::Base)[0], 0.0); // level 0
/// assert_eq!(s.sample(&texture, [0.25, 0.25], Lod::At(1.0))[0], 3.0); // the 1x1 mean
/// // A two-texel footprint is LOD 1 too.
/// assert_eq!(s.sample(&texture, [0.25, 0.25], Lod::Grad([1.0, 0.0], [0.0, 1.0]))[0], 3.0);
/// # Ok::<(), mipfilter::Error>(())
/// ```
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum Lod<D> {
    /// LOD 0 (GLSL's `texture` outside a fragment shader): the sampler's
    /// bias and LOD range still apply.
    Base,
    /// An explicit LOD (`textureLod`); bias and range apply; a NaN LOD reads
    /// the coarsest allowed level.
    At(f32),
    /// The LOD, and anisotropy, from the coordinate's screen derivatives
    /// `d/dx` and `d/dy` (`textureGrad`).
    Grad(D, D),
}

/// The level-of-detail control of a batch. Slices are as long as the
/// batch's coordinates (else [`Error::LengthMismatch`]).
///
/// ```
/// use mipfilter::{BuildOptions, Lods, R32F, Sampler, Texture, Tiled};
/// let base = [R32F(0.0), R32F(10.0)];
/// let mut storage = [R32F(0.0); Tiled::required_len(2, 1)];
/// let texture = Texture::<R32F>::build(&base, 2, 1, 2, &mut storage, BuildOptions::default())?;
/// let (s, uv) = (Sampler::TRILINEAR, [[0.25, 0.5], [0.25, 0.5]]);
/// let mut out = [[0.0; 4]; 2];
/// s.sample_batch(&texture, &uv, Lods::PerSample(&[0.0, 1.0]), &mut out)?;
/// assert_eq!((out[0][0], out[1][0]), (0.0, 5.0));
/// s.sample_batch(&texture, &uv, Lods::SharedGrad([1.0, 0.0], [0.0, 1.0]), &mut out)?;
/// assert_eq!((out[0][0], out[1][0]), (5.0, 5.0)); // a two-texel footprint: LOD 1
/// # Ok::<(), mipfilter::Error>(())
/// ```
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum Lods<'a, D> {
    /// LOD 0 for every sample ([`Lod::Base`]).
    Base,
    /// One LOD for every sample: the level choice is made once (the fastest form).
    Uniform(f32),
    /// A LOD per sample.
    PerSample(&'a [f32]),
    /// Derivatives per sample: `ddx[k]`, `ddy[k]` for sample `k`.
    Grad(&'a [D], &'a [D]),
    /// One pair of derivatives for every sample of the batch.
    SharedGrad(D, D),
}

mod sealed {
    /// Implemented for the crate's texture kinds only.
    pub trait Sealed {}
}
pub(crate) use sealed::Sealed;

/// A texture kind the [`Sampler`] can filter: the 2D [`Texture`](crate::Texture),
/// [`TextureArray`](crate::TextureArray), [`CubeTexture`](crate::CubeTexture)
/// (its first cube), [`CubeArray`](crate::CubeArray) and [`Volume`](crate::Volume),
/// borrowed or owned. It names where a sample is and what a derivative of
/// that place is. Sealed: the fast paths trust what it hands them.
///
/// | kind | `Coord` | `Deriv` |
/// |---|---|---|
/// | 2D | `[u, v]` | `[du, dv]` |
/// | array | `[u, v, layer]` | `[du, dv]` (the layer has none) |
/// | cube map | a direction `[x, y, z]` | `[dx, dy, dz]` |
/// | cube array | `[x, y, z, cube]` | `[dx, dy, dz]` |
/// | 3D | `[u, v, w]` | `[du, dv, dw]` |
///
/// ```
/// use mipfilter::{BuildOptions, Lod, R8, Sampler, TextureArray, TextureKind};
/// fn centre<K: TextureKind<Coord = [f32; 3]>>(k: &K, c: [f32; 3]) -> [f32; 4] {
///     Sampler::NEAREST.sample(k, c, Lod::Base)
/// }
/// let mut storage = vec![R8(0); TextureArray::<R8>::required_len(1, 1, 2)];
/// let array = TextureArray::<R8>::build(&[R8(0), R8(255)], 1, 1, 2, 1, &mut storage, BuildOptions::default())?;
/// assert_eq!(centre(&array, [0.5, 0.5, 1.0])[0], 1.0); // layer 1
/// # Ok::<(), mipfilter::Error>(())
/// ```
pub trait TextureKind: Sealed {
    /// Where a sample is (see the table above).
    type Coord: Copy;
    /// A screen derivative of the coordinate's filtered part.
    type Deriv: Copy;

    #[doc(hidden)]
    fn sample_one(&self, sampler: &Sampler, coord: Self::Coord, lod: One<Self::Deriv>) -> [f32; 4];

    #[doc(hidden)]
    fn sample_many(&self, sampler: &Sampler, coords: &[Self::Coord], lods: Many<'_, Self::Deriv>, out: &mut [[f32; 4]]);

    /// A quad's coarse derivatives: `quad[1] - quad[0]`, `quad[2] - quad[0]`.
    #[doc(hidden)]
    fn quad_derivatives(quad: &[Self::Coord; 4]) -> (Self::Deriv, Self::Deriv);

    #[doc(hidden)]
    fn quad_one(&self, sampler: &Sampler, quad: [Self::Coord; 4]) -> [[f32; 4]; 4] {
        let (ddx, ddy) = Self::quad_derivatives(&quad);
        quad.each(|coord| self.sample_one(sampler, coord, One::Grad(ddx, ddy)))
    }

    #[doc(hidden)]
    fn quad_many(&self, sampler: &Sampler, quads: &[[Self::Coord; 4]], out: &mut [[[f32; 4]; 4]]) {
        for (&quad, pixels) in quads.iter().zip(out.iter_mut()) {
            *pixels = self.quad_one(sampler, quad);
        }
    }
}

/// A kind Vulkan allows depth comparison on: 2D, arrays, cube maps, cube
/// arrays (not 3D: `sampler3DShadow` does not exist).
///
/// ```compile_fail
/// # use mipfilter::{D32F, Lod, Sampler, Volume};
/// # let storage = [D32F(0.0)];
/// let volume = Volume::<D32F>::from_levels(&storage, 1, 1, 1).unwrap();
/// Sampler::BILINEAR.compare(&volume, [0.5; 3], 0.5, Lod::Base); // no shadow 3D samplers
/// ```
pub trait CompareKind: TextureKind {
    #[doc(hidden)]
    fn compare_one(&self, sampler: &Sampler, coord: Self::Coord, reference: f32, lod: One<Self::Deriv>) -> f32;

    #[doc(hidden)]
    fn compare_many(
        &self,
        sampler: &Sampler,
        coords: &[Self::Coord],
        references: &[f32],
        lods: Many<'_, Self::Deriv>,
        out: &mut [f32],
    );
}

/// A kind Vulkan allows gathers on: 2D, arrays, cube maps, cube arrays
/// (not 3D).
///
/// ```compile_fail
/// # use mipfilter::{R32F, Sampler, Volume};
/// # let storage = [R32F(0.0)];
/// let volume = Volume::<R32F>::from_levels(&storage, 1, 1, 1).unwrap();
/// Sampler::BILINEAR.gather(&volume, [0.5; 3], 0); // no 3D gathers
/// ```
pub trait GatherKind: TextureKind {
    #[doc(hidden)]
    fn gather_one(&self, sampler: &Sampler, coord: Self::Coord, what: GatherOne) -> [f32; 4];

    #[doc(hidden)]
    fn gather_many(&self, sampler: &Sampler, coords: &[Self::Coord], what: Gathered<'_>, out: &mut [[f32; 4]]);
}

/// A kind Vulkan allows texel fetches on: 2D (`[x, y]`), arrays
/// (`[x, y, layer]`) and 3D (`[x, y, z]`); not cube maps.
///
/// ```compile_fail
/// # use mipfilter::{CubeTexture, R32F, Sampler};
/// # let storage = [R32F(0.0); 6];
/// let cube = CubeTexture::<R32F>::from_levels(&storage, 1, 1).unwrap();
/// Sampler::NEAREST.fetch(&cube, [0, 0, 0], 0); // texelFetch takes no cube maps
/// ```
pub trait FetchKind: TextureKind {
    /// Integer texel coordinates.
    type Texel: Copy;

    #[doc(hidden)]
    fn fetch_one(&self, sampler: &Sampler, texel: Self::Texel, level: u32) -> [f32; 4];

    #[doc(hidden)]
    fn fetch_many(&self, sampler: &Sampler, texels: &[Self::Texel], level: u32, out: &mut [[f32; 4]]);
}

/// The LOD control a kind's single sample implements ([`Lod::Base`] is LOD 0).
#[doc(hidden)]
#[derive(Clone, Copy, Debug)]
pub enum One<D> {
    /// An explicit LOD.
    Lod(f32),
    /// Derivatives.
    Grad(D, D),
}

/// The LOD control a kind's batch implements (lengths checked; shared
/// derivatives arrive as per-sample ones, in runs).
#[doc(hidden)]
#[derive(Clone, Copy, Debug)]
pub enum Many<'a, D> {
    /// One LOD for the batch.
    Lod(f32),
    /// A LOD per sample.
    PerSample(&'a [f32]),
    /// Derivatives per sample.
    Grad(&'a [D], &'a [D]),
}

impl<'a, D> Many<'a, D> {
    /// The control of samples `range` (in range: lengths are checked).
    #[inline]
    pub(crate) fn slice(&self, range: Range<usize>) -> Many<'a, D> {
        match *self {
            Many::Lod(lod) => Many::Lod(lod),
            Many::PerSample(lods) => Many::PerSample(&lods[range]),
            Many::Grad(ddx, ddy) => Many::Grad(&ddx[range.clone()], &ddy[range]),
        }
    }

    /// Sample `k`'s control (in range).
    #[inline]
    pub(crate) fn at(&self, k: usize) -> One<D>
    where
        D: Copy,
    {
        match *self {
            Many::Lod(lod) => One::Lod(lod),
            Many::PerSample(lods) => One::Lod(lods[k]),
            Many::Grad(ddx, ddy) => One::Grad(ddx[k], ddy[k]),
        }
    }
}

/// What a gather returns for one sample.
#[doc(hidden)]
#[derive(Clone, Copy, Debug)]
pub enum GatherOne {
    /// A component (0 red ... 3 alpha; larger reads alpha).
    Component(usize),
    /// Depth comparisons against a reference.
    Compared(f32),
}

/// Sample `k`'s form of a gather batch (in range).
#[inline]
pub(crate) fn gathered_at(what: Gathered<'_>, k: usize) -> GatherOne {
    match what {
        Gathered::Component(c) => GatherOne::Component(c),
        Gathered::Compared(references) => GatherOne::Compared(references[k]),
    }
}

/// Batch lengths: every input as long as the coordinates, the output at
/// least as long.
pub(crate) fn check_batch(expected: usize, others: &[usize], out: usize) -> Result<(), Error> {
    if let Some(&got) = others.iter().find(|&&len| len != expected) {
        return Err(Error::LengthMismatch { expected, got });
    }
    if out < expected {
        return Err(Error::OutputTooShort { needed: expected, got: out });
    }
    Ok(())
}

/// Samples a shared-derivative batch hands the kinds at a time.
const SHARED_RUN: usize = 64;

impl<D: Copy> Lods<'_, D> {
    /// The slices' lengths, for [`check_batch`].
    fn check(&self, expected: usize, out: usize) -> Result<(), Error> {
        match *self {
            Lods::Base | Lods::Uniform(_) | Lods::SharedGrad(..) => check_batch(expected, &[], out),
            Lods::PerSample(lods) => check_batch(expected, &[lods.len()], out),
            Lods::Grad(ddx, ddy) => check_batch(expected, &[ddx.len(), ddy.len()], out),
        }
    }

    /// `run(range, control)` over samples `0..len` (lengths checked): one
    /// call, except for shared derivatives, which go as per-sample ones in
    /// runs of [`SHARED_RUN`] (one definition of them for every kind).
    fn for_runs(&self, len: usize, mut run: impl FnMut(Range<usize>, Many<'_, D>)) {
        match *self {
            Lods::Base => run(0..len, Many::Lod(0.0)),
            Lods::Uniform(lod) => run(0..len, Many::Lod(lod)),
            Lods::PerSample(lods) => run(0..len, Many::PerSample(lods)),
            Lods::Grad(ddx, ddy) => run(0..len, Many::Grad(ddx, ddy)),
            Lods::SharedGrad(ddx, ddy) => {
                let (xs, ys) = ([ddx; SHARED_RUN], [ddy; SHARED_RUN]);
                let mut start = 0;
                while start < len {
                    let end = len.min(start + SHARED_RUN);
                    let n = end - start;
                    run(start..end, Many::Grad(&xs[..n], &ys[..n]));
                    start = end;
                }
            }
        }
    }
}

impl<D> Lod<D> {
    #[inline]
    fn one(self) -> One<D> {
        match self {
            Lod::Base => One::Lod(0.0),
            Lod::At(lod) => One::Lod(lod),
            Lod::Grad(ddx, ddy) => One::Grad(ddx, ddy),
        }
    }
}

/// The sampling operations. Every batch form takes one slice per
/// quantity, all as long as the coordinates, and writes `out[k]` for
/// sample `k` (`out` may be longer; its tail is left alone); mismatched
/// lengths are an [`Error`], never a panic. No allocation.
impl Sampler {
    /// Filter `texture` at `coord` (GLSL `texture`, `textureLod`,
    /// `textureGrad` by `lod`). Returns linear RGBA.
    ///
    /// ```
    /// use mipfilter::{BuildOptions, Lod, Rgba8, Sampler, Texture, Tiled};
    /// let base = [Rgba8([0, 0, 0, 255]), Rgba8([255, 255, 255, 255])];
    /// let mut storage = [Rgba8::default(); Tiled::required_len(2, 1)];
    /// let texture = Texture::<Rgba8>::build(&base, 2, 1, 2, &mut storage, BuildOptions::default())?;
    /// assert_eq!(Sampler::BILINEAR.sample(&texture, [0.5, 0.5], Lod::Base), [0.5, 0.5, 0.5, 1.0]);
    /// # Ok::<(), mipfilter::Error>(())
    /// ```
    #[inline]
    #[must_use]
    pub fn sample<K: TextureKind>(&self, texture: &K, coord: K::Coord, lod: Lod<K::Deriv>) -> [f32; 4] {
        texture.sample_one(self, coord, lod.one())
    }

    /// [`Sampler::sample`] for many samples: `out[k]` from `coords[k]`,
    /// four at a time.
    ///
    /// ```
    /// use mipfilter::{BuildOptions, Lods, R32F, Sampler, Texture, Tiled};
    /// let base = [R32F(0.0), R32F(10.0)];
    /// let mut storage = [R32F(0.0); Tiled::required_len(2, 1)];
    /// let texture = Texture::<R32F>::build(&base, 2, 1, 2, &mut storage, BuildOptions::default())?;
    /// let mut out = [[0.0; 4]; 3];
    /// Sampler::BILINEAR.sample_batch(&texture, &[[0.25, 0.5], [0.5, 0.5], [0.75, 0.5]], Lods::Base, &mut out)?;
    /// assert_eq!(out.map(|c| c[0]), [0.0, 5.0, 10.0]); // repeat wrap blends the edges
    /// # Ok::<(), mipfilter::Error>(())
    /// ```
    pub fn sample_batch<K: TextureKind>(
        &self,
        texture: &K,
        coords: &[K::Coord],
        lods: Lods<'_, K::Deriv>,
        out: &mut [[f32; 4]],
    ) -> Result<(), Error> {
        lods.check(coords.len(), out.len())?;
        lods.for_runs(coords.len(), |run, lods| {
            texture.sample_many(self, &coords[run.clone()], lods, &mut out[run]);
        });
        Ok(())
    }

    /// Depth comparison, then filtering (GLSL's shadow samplers; Vulkan's
    /// "Depth Compare Operation"): each texel's depth (its first channel) is
    /// compared with `reference` by [`Sampler::compare_op`] (1 where
    /// `reference OP depth` holds, else 0) before the sampler filters the
    /// results, so bilinear is percentage-closer filtering. The reference is
    /// clamped to `[0, 1]` for unorm formats such as [`D16`](crate::D16); a
    /// NaN reference passes only `NotEqual` and `Always`. Under
    /// `ClampToBorder` the border colour's red is the depth.
    ///
    /// ```
    /// use mipfilter::{BuildOptions, CompareOp, D32F, Lod, Sampler, Texture, Tiled, Wrap};
    /// let mut storage = [D32F(0.0); Tiled::required_len(2, 1)];
    /// let shadow_map = Texture::<D32F>::build(&[D32F(0.2), D32F(0.6)], 2, 1, 2, &mut storage, BuildOptions::default())?;
    /// let s = Sampler::BILINEAR.with_wrap(Wrap::ClampToEdge, Wrap::ClampToEdge).with_compare(CompareOp::LessOrEqual);
    /// assert_eq!(s.compare(&shadow_map, [0.5, 0.5], 0.5, Lod::Base), 0.5); // one texel of two lit
    /// assert_eq!(s.compare(&shadow_map, [0.5, 0.5], 0.1, Lod::Base), 1.0);
    /// # Ok::<(), mipfilter::Error>(())
    /// ```
    #[inline]
    #[must_use]
    pub fn compare<K: CompareKind>(&self, texture: &K, coord: K::Coord, reference: f32, lod: Lod<K::Deriv>) -> f32 {
        texture.compare_one(self, coord, reference, lod.one())
    }

    /// [`Sampler::compare`] for many samples: `out[k]` from `coords[k]` and
    /// `references[k]`.
    ///
    /// ```
    /// use mipfilter::{BuildOptions, D32F, Lods, Sampler, Texture, Tiled, Wrap};
    /// let mut storage = [D32F(0.0); Tiled::required_len(2, 1)];
    /// let shadow_map = Texture::<D32F>::build(&[D32F(0.2), D32F(0.6)], 2, 1, 2, &mut storage, BuildOptions::default())?;
    /// let s = Sampler::BILINEAR.with_wrap(Wrap::ClampToEdge, Wrap::ClampToEdge);
    /// let mut lit = [0.0; 2];
    /// s.compare_batch(&shadow_map, &[[0.5, 0.5]; 2], &[0.5, 0.1], Lods::Base, &mut lit)?;
    /// assert_eq!(lit, [0.5, 1.0]);
    /// # Ok::<(), mipfilter::Error>(())
    /// ```
    pub fn compare_batch<K: CompareKind>(
        &self,
        texture: &K,
        coords: &[K::Coord],
        references: &[f32],
        lods: Lods<'_, K::Deriv>,
        out: &mut [f32],
    ) -> Result<(), Error> {
        check_batch(coords.len(), &[references.len()], out.len())?;
        lods.check(coords.len(), out.len())?;
        lods.for_runs(coords.len(), |run, lods| {
            texture.compare_many(self, &coords[run.clone()], &references[run.clone()], lods, &mut out[run]);
        });
        Ok(())
    }

    /// Gather (GLSL `textureGather`): component `component` (0 red, 1
    /// green, 2 blue, 3 alpha; larger reads alpha) of the four texels the
    /// bilinear footprint at `coord` reads on level 0, in Vulkan's order
    /// `(i0, j1), (i1, j1), (i1, j0), (i0, j0)`. The sampler's wraps, border
    /// colour and constant offset apply (on cube maps the footprint reads
    /// across the face's edges instead); its filters and LOD settings do not.
    ///
    /// ```
    /// use mipfilter::{BuildOptions, R32F, Sampler, Texture, Tiled};
    /// let base = [R32F(0.0), R32F(10.0), R32F(20.0), R32F(30.0)];
    /// let mut storage = [R32F(0.0); Tiled::required_len(2, 2)];
    /// let texture = Texture::<R32F>::build(&base, 2, 2, 2, &mut storage, BuildOptions::default())?;
    /// assert_eq!(Sampler::BILINEAR.gather(&texture, [0.5, 0.5], 0), [20.0, 30.0, 10.0, 0.0]);
    /// assert_eq!(Sampler::BILINEAR.gather(&texture, [0.5, 0.5], 3), [1.0; 4]); // R32F's alpha
    /// # Ok::<(), mipfilter::Error>(())
    /// ```
    #[inline]
    #[must_use]
    pub fn gather<K: GatherKind>(&self, texture: &K, coord: K::Coord, component: usize) -> [f32; 4] {
        texture.gather_one(self, coord, GatherOne::Component(component))
    }

    /// [`Sampler::gather`] for many samples.
    ///
    /// ```
    /// # use mipfilter::{BuildOptions, R32F, Sampler, Texture, Tiled};
    /// # let base = [R32F(0.0), R32F(10.0), R32F(20.0), R32F(30.0)];
    /// # let mut storage = [R32F(0.0); Tiled::required_len(2, 2)];
    /// # let texture = Texture::<R32F>::build(&base, 2, 2, 2, &mut storage, BuildOptions::default())?;
    /// let mut out = [[0.0; 4]; 2];
    /// Sampler::BILINEAR.gather_batch(&texture, &[[0.5, 0.5], [0.0, 0.0]], 0, &mut out)?;
    /// assert_eq!(out[0], Sampler::BILINEAR.gather(&texture, [0.5, 0.5], 0));
    /// # Ok::<(), mipfilter::Error>(())
    /// ```
    pub fn gather_batch<K: GatherKind>(
        &self,
        texture: &K,
        coords: &[K::Coord],
        component: usize,
        out: &mut [[f32; 4]],
    ) -> Result<(), Error> {
        check_batch(coords.len(), &[], out.len())?;
        texture.gather_many(self, coords, Gathered::Component(component), &mut out[..coords.len()]);
        Ok(())
    }

    /// Gather of depth comparisons (GLSL `textureGather` on a shadow
    /// sampler): the comparisons (1 or 0) of the four texels
    /// [`Sampler::gather`] returns, in its order.
    ///
    /// ```
    /// use mipfilter::{BuildOptions, D32F, Sampler, Texture, Tiled, Wrap};
    /// let mut storage = [D32F(0.0); Tiled::required_len(2, 1)];
    /// let shadow_map = Texture::<D32F>::build(&[D32F(0.2), D32F(0.6)], 2, 1, 2, &mut storage, BuildOptions::default())?;
    /// let s = Sampler::BILINEAR.with_wrap(Wrap::ClampToEdge, Wrap::ClampToEdge);
    /// assert_eq!(s.gather_compare(&shadow_map, [0.5, 0.5], 0.5), [0.0, 1.0, 1.0, 0.0]);
    /// # Ok::<(), mipfilter::Error>(())
    /// ```
    #[inline]
    #[must_use]
    pub fn gather_compare<K: GatherKind>(&self, texture: &K, coord: K::Coord, reference: f32) -> [f32; 4] {
        texture.gather_one(self, coord, GatherOne::Compared(reference))
    }

    /// [`Sampler::gather_compare`] for many samples, a reference each.
    ///
    /// ```
    /// # use mipfilter::{BuildOptions, D32F, Sampler, Texture, Tiled, Wrap};
    /// # let mut storage = [D32F(0.0); Tiled::required_len(2, 1)];
    /// # let shadow_map = Texture::<D32F>::build(&[D32F(0.2), D32F(0.6)], 2, 1, 2, &mut storage, BuildOptions::default())?;
    /// let s = Sampler::BILINEAR.with_wrap(Wrap::ClampToEdge, Wrap::ClampToEdge);
    /// let mut out = [[0.0; 4]; 2];
    /// s.gather_compare_batch(&shadow_map, &[[0.5, 0.5]; 2], &[0.5, 0.1], &mut out)?;
    /// assert_eq!(out, [[0.0, 1.0, 1.0, 0.0], [1.0; 4]]);
    /// # Ok::<(), mipfilter::Error>(())
    /// ```
    pub fn gather_compare_batch<K: GatherKind>(
        &self,
        texture: &K,
        coords: &[K::Coord],
        references: &[f32],
        out: &mut [[f32; 4]],
    ) -> Result<(), Error> {
        check_batch(coords.len(), &[references.len()], out.len())?;
        texture.gather_many(self, coords, Gathered::Compared(references), &mut out[..coords.len()]);
        Ok(())
    }

    /// Texel fetch (GLSL `texelFetch`): texel `texel` of `level`, decoded;
    /// no filter, no wrap, no border. Only the sampler's constant offset
    /// ([`Sampler::with_offset`], [`Sampler::with_offset_w`]) applies, added
    /// first (not to an array's layer). Outside the level, on a layer the
    /// array does not have, or at a level the texture does not have, the
    /// result is `[0, 0, 0, 0]` (never a panic).
    ///
    /// ```
    /// use mipfilter::{BuildOptions, R32F, Sampler, Texture, Tiled};
    /// let base = [R32F(0.0), R32F(10.0), R32F(20.0), R32F(30.0)];
    /// let mut storage = [R32F(0.0); Tiled::required_len(2, 2)];
    /// let texture = Texture::<R32F>::build(&base, 2, 2, 2, &mut storage, BuildOptions::default())?;
    /// assert_eq!(Sampler::NEAREST.fetch(&texture, [1, 1], 0), [30.0, 0.0, 0.0, 1.0]);
    /// assert_eq!(Sampler::NEAREST.fetch(&texture, [0, 0], 1), [15.0, 0.0, 0.0, 1.0]); // the 1x1 level
    /// assert_eq!(Sampler::NEAREST.fetch(&texture, [-1, 0], 0), [0.0; 4]);
    /// assert_eq!(Sampler::NEAREST.with_offset([1, 1]).fetch(&texture, [0, 0], 0)[0], 30.0);
    /// # Ok::<(), mipfilter::Error>(())
    /// ```
    #[inline]
    #[must_use]
    pub fn fetch<K: FetchKind>(&self, texture: &K, texel: K::Texel, level: u32) -> [f32; 4] {
        texture.fetch_one(self, texel, level)
    }

    /// [`Sampler::fetch`] for many texels of one level.
    ///
    /// ```
    /// # use mipfilter::{BuildOptions, R32F, Sampler, Texture, Tiled};
    /// # let base = [R32F(0.0), R32F(10.0), R32F(20.0), R32F(30.0)];
    /// # let mut storage = [R32F(0.0); Tiled::required_len(2, 2)];
    /// # let texture = Texture::<R32F>::build(&base, 2, 2, 2, &mut storage, BuildOptions::default())?;
    /// let mut out = [[0.0; 4]; 3];
    /// Sampler::NEAREST.fetch_batch(&texture, &[[0, 0], [1, 0], [5, 5]], 0, &mut out)?;
    /// assert_eq!(out.map(|t| t[0]), [0.0, 10.0, 0.0]);
    /// # Ok::<(), mipfilter::Error>(())
    /// ```
    pub fn fetch_batch<K: FetchKind>(
        &self,
        texture: &K,
        texels: &[K::Texel],
        level: u32,
        out: &mut [[f32; 4]],
    ) -> Result<(), Error> {
        check_batch(texels.len(), &[], out.len())?;
        texture.fetch_many(self, texels, level, &mut out[..texels.len()]);
        Ok(())
    }

    /// A 2x2 pixel quad, `quad` in the order top-left, top-right,
    /// bottom-left, bottom-right: the derivatives come from the quad as a
    /// GPU derives them (`ddx = quad[1] - quad[0]`, `ddy = quad[2] -
    /// quad[0]`, of the filtered part of the coordinate, one pair for the
    /// quad), for rasterisers without analytic derivatives: GLSL `texture`
    /// in a fragment shader.
    ///
    /// ```
    /// use mipfilter::{BuildOptions, Lod, R32F, Sampler, Texture, Tiled};
    /// let mut storage = [R32F(0.0); Tiled::required_len(2, 1)];
    /// let texture = Texture::<R32F>::build(&[R32F(0.0), R32F(10.0)], 2, 1, 2, &mut storage, BuildOptions::default())?;
    /// let s = Sampler::TRILINEAR;
    /// let quad = s.quad(&texture, [[0.1, 0.5], [0.6, 0.5], [0.1, 1.0], [0.6, 1.0]]);
    /// assert_eq!(quad[1], s.sample(&texture, [0.6, 0.5], Lod::Grad([0.5, 0.0], [0.0, 0.5])));
    /// # Ok::<(), mipfilter::Error>(())
    /// ```
    #[must_use]
    pub fn quad<K: TextureKind>(&self, texture: &K, quad: [K::Coord; 4]) -> [[f32; 4]; 4] {
        texture.quad_one(self, quad)
    }

    /// [`Sampler::quad`] for many quads: `out[k]` gets the four pixels of
    /// `quads[k]`.
    ///
    /// ```
    /// # use mipfilter::{BuildOptions, R32F, Sampler, Texture, Tiled};
    /// # let mut storage = [R32F(0.0); Tiled::required_len(2, 1)];
    /// # let texture = Texture::<R32F>::build(&[R32F(0.0), R32F(10.0)], 2, 1, 2, &mut storage, BuildOptions::default())?;
    /// let s = Sampler::TRILINEAR;
    /// let quads = [[[0.1, 0.5], [0.6, 0.5], [0.1, 1.0], [0.6, 1.0]]; 3];
    /// let mut out = [[[0.0; 4]; 4]; 3];
    /// s.quad_batch(&texture, &quads, &mut out)?;
    /// assert_eq!(out[2], s.quad(&texture, quads[2]));
    /// # Ok::<(), mipfilter::Error>(())
    /// ```
    pub fn quad_batch<K: TextureKind>(
        &self,
        texture: &K,
        quads: &[[K::Coord; 4]],
        out: &mut [[[f32; 4]; 4]],
    ) -> Result<(), Error> {
        check_batch(quads.len(), &[], out.len())?;
        texture.quad_many(self, quads, &mut out[..quads.len()]);
        Ok(())
    }
}

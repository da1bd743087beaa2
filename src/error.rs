//! Every way constructing a texture (or reading one back) can fail.

use core::fmt;

/// Why a texture could not be built, wrapped or read back.
///
/// Each variant carries the numbers involved, so a caller can report them
/// without re-deriving anything. Sampling never fails: it has defined results
/// for every input (see the crate docs, "Bad input").
///
/// ```
/// use mipfilter::{Error, Rgba8, Texture, BuildOptions};
/// let base = [Rgba8([0; 4]); 4];
/// let mut storage = [Rgba8([0; 4]); 2]; // far too short for 2x2 and its 1x1 level
/// let err = Texture::<Rgba8>::build(&base, 2, 2, 2, &mut storage, BuildOptions::default());
/// assert!(matches!(err, Err(Error::StorageTooShort { got: 2, .. })));
/// ```
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
#[non_exhaustive]
pub enum Error {
    /// Width or height is zero.
    ZeroDimension {
        /// The width asked for.
        width: u32,
        /// The height asked for.
        height: u32,
    },
    /// Width or height exceeds [`MAX_DIMENSION`](crate::MAX_DIMENSION).
    TooLarge {
        /// The width asked for.
        width: u32,
        /// The height asked for.
        height: u32,
        /// The largest dimension supported.
        max: u32,
    },
    /// The chain's texel count does not fit in `usize` on this target
    /// (only reachable where `usize` is 32 bits wide).
    SizeOverflow {
        /// The width asked for.
        width: u32,
        /// The height asked for.
        height: u32,
    },
    /// The storage buffer holds fewer texels than the chain needs
    /// (`required_len` of the layout).
    StorageTooShort {
        /// Texels needed.
        needed: usize,
        /// Texels given.
        got: usize,
    },
    /// The base image's row stride (in texels) is smaller than its width.
    StrideTooSmall {
        /// The stride given, in texels.
        stride: usize,
        /// The width of the image.
        width: u32,
    },
    /// The base image slice is shorter than `stride * (height - 1) + width`.
    BaseTooShort {
        /// Texels needed.
        needed: usize,
        /// Texels given.
        got: usize,
    },
    /// A level index at or past the level count.
    LevelOutOfRange {
        /// The level asked for.
        level: usize,
        /// How many levels the texture has.
        levels: usize,
    },
    /// A texture asked to hold `levels` mip levels where its size allows
    /// from 1 to `max`: the full chain ([`level_count`](crate::level_count) in
    /// 2D, `floor(log2(max(w, h, d))) + 1` for a volume).
    LevelCount {
        /// The level count asked for.
        levels: usize,
        /// The full chain's level count for the size.
        max: usize,
    },
    /// The input slices of a batch call have different lengths.
    LengthMismatch {
        /// Length of the `uv` slice, which the others must match.
        expected: usize,
        /// The length of the first slice that differs.
        got: usize,
    },
    /// An output slice is shorter than the data to be written into it.
    OutputTooShort {
        /// Elements needed.
        needed: usize,
        /// Elements given.
        got: usize,
    },
    /// A texture array (or cube-map array) with no layers, or more than
    /// [`MAX_LAYERS`](crate::MAX_LAYERS).
    LayerCount {
        /// The layers asked for (six per cube for a cube-map array).
        layers: u32,
        /// The most an array holds.
        max: u32,
    },
    /// Cube-map faces that are not square.
    NotSquare {
        /// The face width given.
        width: u32,
        /// The face height given.
        height: u32,
    },
    /// A 3D texture larger than [`MAX_VOLUME_DIMENSION`](crate::MAX_VOLUME_DIMENSION) on an axis,
    /// or with a zero one.
    VolumeSize {
        /// Width asked for.
        width: u32,
        /// Height asked for.
        height: u32,
        /// Depth asked for.
        depth: u32,
        /// The largest size an axis may have.
        max: u32,
    },
    /// The allocator could not provide an owning texture's storage; nothing
    /// was allocated.
    AllocationFailed {
        /// Texels asked for.
        texels: usize,
    },
}

impl fmt::Display for Error {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match *self {
            Error::ZeroDimension { width, height } => {
                write!(f, "texture size {width}x{height} has a zero dimension")
            }
            Error::TooLarge { width, height, max } => {
                write!(f, "texture size {width}x{height} exceeds the maximum {max}")
            }
            Error::SizeOverflow { width, height } => {
                write!(f, "the mip chain of {width}x{height} does not fit in usize")
            }
            Error::StorageTooShort { needed, got } => {
                write!(f, "storage holds {got} texels, the chain needs {needed}")
            }
            Error::StrideTooSmall { stride, width } => {
                write!(f, "row stride {stride} is smaller than the width {width}")
            }
            Error::BaseTooShort { needed, got } => {
                write!(f, "base image holds {got} texels, {needed} are needed")
            }
            Error::LevelOutOfRange { level, levels } => {
                write!(f, "level {level} asked for, the texture has {levels}")
            }
            Error::LevelCount { levels, max } => {
                write!(f, "{levels} mip levels asked for, this size has 1 to {max}")
            }
            Error::LengthMismatch { expected, got } => {
                write!(f, "batch inputs differ in length: {got} where {expected} was expected")
            }
            Error::OutputTooShort { needed, got } => {
                write!(f, "output holds {got} elements, {needed} are needed")
            }
            Error::LayerCount { layers, max } => {
                write!(f, "{layers} layers asked for, an array holds 1 to {max}")
            }
            Error::NotSquare { width, height } => {
                write!(f, "cube-map faces must be square, got {width}x{height}")
            }
            Error::VolumeSize { width, height, depth, max } => {
                write!(f, "3D texture size {width}x{height}x{depth} is not within 1 to {max} on every axis")
            }
            Error::AllocationFailed { texels } => {
                write!(f, "could not allocate storage for {texels} texels")
            }
        }
    }
}

// `core::error::Error` (stable since 1.81) needs no `std` feature.
impl core::error::Error for Error {}

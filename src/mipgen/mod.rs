//! Mip generation's arithmetic (spec section 4), the bottom stage: exact area
//! weights per axis (`area.rs`), the level averages in each format's own
//! precision and the alpha modes (`average.rs`), and the fast 2x2 boxes
//! (`box_filter.rs`). Nothing here knows a format or a layout: the formats'
//! [`Texel`](crate::Texel) hooks call these, and `storage/build.rs` walks the
//! levels of a chain through those hooks.

pub mod area;
pub(crate) mod average;
pub(crate) mod box_filter;

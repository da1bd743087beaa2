//! The integration tests, one binary (one build of the shared fixtures in
//! `common/` and of the crate's generic code they instantiate): each module
//! one subject; `no_alloc` also holds the binary's global allocator (it
//! counts per thread). What must stay separate is beside this folder:
//! `tests/image_interop.rs` (behind the `image` feature, so that the
//! default build does not compile the suite twice) and
//! `tests/fuzz_corpus.rs` (the fuzz checks, behind a feature).
//!
//! Run one subject with `cargo test --test suite <module>::`.

mod common;

mod bad_input;
mod code_stages;
mod custom_format;
mod depth_compare;
mod direct_reads;
mod formats;
mod golden;
mod gpu8;
mod hw_gather;
mod kernels;
mod log2;
mod mip_generation;
mod no_alloc;
mod nonfinite_texels;
mod oracles;
mod owned;
mod partial_chains;
mod properties;
mod query_model;
mod texture_kinds;
mod worked_examples;

#![no_main]
//! Every constructor with arbitrary sizes, strides and buffer lengths.

#[path = "../checks/mod.rs"]
mod checks;

libfuzzer_sys::fuzz_target!(|data: &[u8]| {
    checks::check_construction(data);
});

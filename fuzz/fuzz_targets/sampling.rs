#![no_main]
//! Every sampling entry point with an arbitrary sampler, texture and queries.

#[path = "../checks/mod.rs"]
mod checks;

libfuzzer_sys::fuzz_target!(|data: &[u8]| {
    checks::check_sampling(data);
});

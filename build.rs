//! One definition of where the crate's only `unsafe` is compiled: the
//! hardware texel fetch (`src/kernel/hw_gather.rs`) exists on x86-64 when the
//! CPU can be asked at run time (the `std` feature) or AVX2 is enabled at
//! compile time. Everywhere else (`--no-default-features` without AVX2, every
//! embedded target) the module is absent and the crate forbids `unsafe`.
fn main() {
    println!("cargo::rustc-check-cfg=cfg(hw_gather)");
    let arch = std::env::var("CARGO_CFG_TARGET_ARCH").unwrap_or_default();
    let features = std::env::var("CARGO_CFG_TARGET_FEATURE").unwrap_or_default();
    let std = std::env::var_os("CARGO_FEATURE_STD").is_some();
    let avx2 = features.split(',').any(|f| f == "avx2");
    if arch == "x86_64" && (std || avx2) {
        println!("cargo::rustc-cfg=hw_gather");
    }
}

//! The crate's `log2` (spec section 5) against `f64::log2`: exact at every
//! power of two, monotone, within 2^-12 everywhere else.

use mipfilter::__testing::lod::log2;

const BOUND: f64 = 1.0 / 4096.0;

#[test]
fn exact_at_every_power_of_two() {
    for e in -149i32..=127 {
        let x = 2f64.powi(e) as f32;
        assert_eq!(x as f64, 2f64.powi(e), "2^{e} is a float");
        assert_eq!(log2(x), e as f32, "log2(2^{e})");
    }
}

/// A dense stride through every positive finite float (subnormals
/// included): within the bound of the true value, never decreasing.
#[test]
fn within_the_bound_and_monotone_over_a_dense_stride() {
    let mut previous = f32::NEG_INFINITY;
    let mut worst = 0.0f64;
    let mut bits = 1u32;
    let mut checked = 0u32;
    while bits < f32::INFINITY.to_bits() {
        let x = f32::from_bits(bits);
        let got = log2(x);
        let error = (f64::from(got) - f64::from(x).log2()).abs();
        assert!(error <= BOUND, "log2({x:e}) = {got}, off by {error:e}");
        assert!(got >= previous, "log2 decreases at {x:e}");
        worst = worst.max(error);
        previous = got;
        checked += 1;
        bits += 61;
    }
    assert!(checked > 30_000_000);
    // The figure quoted in the docs: `cargo test --test suite log2:: -- --nocapture`.
    eprintln!("log2: worst error {worst:e} (2^{:.2}) over {checked} floats", worst.log2());
    // Far below the bound (measured: about 2^-15.4).
    assert!(worst < BOUND / 8.0, "worst error {worst:e}");
}

/// Around every binade boundary (where the exponent steps and the
/// polynomial starts again), and across the subnormal/normal boundary, the
/// values never decrease.
#[test]
fn monotone_across_every_binade_boundary() {
    for exponent_bits in 1u32..255 {
        let first = exponent_bits << 23;
        let mut previous = log2(f32::from_bits(first - 64));
        for bits in first - 63..first + 64 {
            let got = log2(f32::from_bits(bits));
            assert!(got >= previous, "log2 decreases at {:e}", f32::from_bits(bits));
            previous = got;
        }
    }
}

#[test]
fn special_values() {
    assert_eq!(log2(0.0), f32::NEG_INFINITY);
    assert_eq!(log2(-0.0), f32::NEG_INFINITY);
    assert_eq!(log2(f32::INFINITY), f32::INFINITY);
    assert!(log2(f32::NAN).is_nan());
    assert!(log2(-1.0).is_nan());
    assert!(log2(f32::NEG_INFINITY).is_nan());
    assert_eq!(log2(f32::from_bits(1)), -149.0);
    assert!((f64::from(log2(f32::MAX)) - 128.0).abs() <= BOUND);
}

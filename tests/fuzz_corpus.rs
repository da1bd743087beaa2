//! The fuzz targets' checks, run over the committed corpus on every
//! `cargo test --features fuzz-corpus-replay` (no libFuzzer needed):
//! `fuzz/corpus/<target>/*`. Not built by plain `cargo test` (its build is
//! the suite's longest); CI replays the corpus through `cargo fuzz` instead.

#[path = "../fuzz/checks/mod.rs"]
mod checks;

use std::path::Path;

fn replay(target: &str, check: fn(&[u8])) -> usize {
    let dir = Path::new(env!("CARGO_MANIFEST_DIR")).join("fuzz/corpus").join(target);
    let mut count = 0;
    let mut entries: Vec<_> =
        std::fs::read_dir(&dir).expect("corpus directory").map(|e| e.expect("entry").path()).collect();
    entries.sort();
    for path in entries {
        let data = std::fs::read(&path).expect("corpus file");
        let outcome = std::panic::catch_unwind(|| check(&data));
        assert!(outcome.is_ok(), "{target}: {} fails", path.display());
        count += 1;
    }
    count
}

#[test]
fn construction_corpus_passes_its_checks() {
    let count = replay("construction", checks::check_construction);
    assert!(count >= 10, "only {count} construction inputs");
}

#[test]
fn sampling_corpus_passes_its_checks() {
    let count = replay("sampling", checks::check_sampling);
    assert!(count >= 10, "only {count} sampling inputs");
}

/// Degenerate inputs (all zero bytes: format 0, zero sizes; all 0xff bytes:
/// NaN floats, sizes past the limit) go through the checks without a panic:
/// the checks handle the edges of their own input space.
#[test]
fn checks_handle_all_zero_and_all_ones_inputs() {
    checks::check_construction(&[0; 64]);
    checks::check_construction(&[0xff; 64]);
    checks::check_sampling(&[0; 256]);
    checks::check_sampling(&[0xff; 256]);
}

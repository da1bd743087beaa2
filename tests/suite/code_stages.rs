//! The shape of `src/` (README, "How the code is laid out"): the folders are
//! stages, and a module outside the tests reads only its own stage and the
//! stages below it, so data flows one way and no import circle can form.

use std::path::Path;

/// The stages, top to bottom.
const STAGES: [&str; 7] = ["sample", "kernel", "reference", "sampler", "storage", "format", "mipgen"];

/// Every `crate::<stage>` path in the code (not comments, not the unit tests
/// at a file's end) of `source`, with its line number.
fn stage_paths(source: &str) -> Vec<(usize, &'static str)> {
    let mut found = Vec::new();
    for (n, line) in source.lines().enumerate() {
        let code = line.trim_start();
        if code.starts_with("#[cfg(test)]") {
            break;
        }
        if code.starts_with("//") {
            continue;
        }
        for (at, _) in code.match_indices("crate::") {
            let rest = &code[at + "crate::".len()..];
            let name: String = rest.chars().take_while(|c| c.is_ascii_lowercase() || *c == '_').collect();
            if let Some(stage) = STAGES.iter().find(|s| **s == name) {
                found.push((n + 1, *stage));
            }
        }
    }
    found
}

fn stage_index(stage: &str) -> usize {
    STAGES.iter().position(|s| *s == stage).unwrap_or(usize::MAX)
}

#[test]
fn every_module_reads_only_its_stage_and_those_below() {
    let src = Path::new(env!("CARGO_MANIFEST_DIR")).join("src");
    let mut modules = 0;
    let mut upward = Vec::new();
    for stage in STAGES {
        let folder = src.join(stage);
        let entries = std::fs::read_dir(&folder).unwrap_or_else(|e| panic!("{}: {e}", folder.display()));
        for entry in entries {
            let path = entry.unwrap().path();
            if path.extension().is_none_or(|e| e != "rs") {
                continue;
            }
            modules += 1;
            let source = std::fs::read_to_string(&path).unwrap();
            for (line, target) in stage_paths(&source) {
                if stage_index(target) < stage_index(stage) {
                    upward.push(format!("{}:{line}: {stage} reads {target}", path.display()));
                }
            }
        }
    }
    assert!(modules > 30, "only {modules} modules found under src/");
    assert!(upward.is_empty(), "imports up the stages:\n{}", upward.join("\n"));
}

#[test]
fn the_check_sees_an_upward_import() {
    // The rule's own test: a storage line reading the kernels is found, a
    // comment or a unit test is not.
    let source = "use crate::storage::layout::Level;\n// crate::kernel in a comment\nfn f() { crate::kernel::x(); }\n#[cfg(test)]\nmod tests { use crate::sample::y; }\n";
    assert_eq!(stage_paths(source), [(1, "storage"), (3, "kernel")]);
}

//! Replays the fuzz corpus (`fuzz/corpus/TARGET/*`) through the same checks the fuzz targets run
//! (`bumpsim::fuzzing`), so that every input the fuzzers found interesting, and every input that
//! once crashed a reader, is tried on every `cargo test` without a nightly compiler.

use std::panic::{AssertUnwindSafe, catch_unwind};
use std::path::{Path, PathBuf};

use bumpsim::fuzzing::{Check, TARGETS};

fn corpus_dir(target: &str) -> PathBuf {
    Path::new(env!("CARGO_MANIFEST_DIR"))
        .join("fuzz/corpus")
        .join(target)
}

/// Runs `check` on every file of `dir` and returns the names of the files it panicked on.
fn failing_inputs(dir: &Path, check: Check) -> (usize, Vec<String>) {
    let mut paths: Vec<PathBuf> = std::fs::read_dir(dir)
        .unwrap_or_else(|e| panic!("cannot read {}: {e}", dir.display()))
        .map(|entry| entry.unwrap().path())
        .filter(|path| path.is_file())
        .collect();
    paths.sort();
    let failures = paths
        .iter()
        .filter(|path| {
            let data = std::fs::read(path).unwrap();
            catch_unwind(AssertUnwindSafe(|| check(&data))).is_err()
        })
        .map(|path| path.display().to_string())
        .collect();
    (paths.len(), failures)
}

fn replay(target: &str) {
    let (_, check) = TARGETS
        .iter()
        .find(|(name, _)| *name == target)
        .unwrap_or_else(|| panic!("no fuzz target `{target}`"));
    let (count, failures) = failing_inputs(&corpus_dir(target), *check);
    assert!(count >= 5, "the corpus of {target} has only {count} files");
    assert!(
        failures.is_empty(),
        "{} of {count} inputs of {target} fail (panic message above): {failures:#?}",
        failures.len()
    );
}

#[test]
fn unit_parser_corpus_replays_cleanly() {
    replay("units");
}

#[test]
fn vehicle_file_corpus_replays_cleanly() {
    replay("vehicle_toml");
}

#[test]
fn bump_file_corpus_replays_cleanly() {
    replay("bump_toml");
}

#[test]
fn profile_csv_corpus_replays_cleanly() {
    replay("profile_csv");
}

#[test]
fn validation_file_corpus_replays_cleanly() {
    replay("validation_toml");
}

#[test]
fn every_corpus_has_a_target_and_every_target_a_fuzz_binary() {
    let mut corpora: Vec<String> = std::fs::read_dir(corpus_dir(""))
        .unwrap()
        .map(|entry| entry.unwrap().file_name().to_string_lossy().into_owned())
        .collect();
    corpora.sort();
    let mut targets: Vec<String> = TARGETS.iter().map(|(name, _)| name.to_string()).collect();
    targets.sort();
    assert_eq!(corpora, targets);
    let manifest = std::fs::read_to_string(corpus_dir("").join("../Cargo.toml")).unwrap();
    for target in &targets {
        let source = corpus_dir("").join(format!("../fuzz_targets/{target}.rs"));
        let text = std::fs::read_to_string(&source).unwrap();
        assert!(
            text.contains(&format!("bumpsim::fuzzing::check_{target}(data)")),
            "{} does not run check_{target}",
            source.display()
        );
        assert!(
            manifest.contains(&format!("name = \"{target}\"")),
            "{target}"
        );
    }
}

#[test]
fn a_check_that_panics_is_reported_with_the_input() {
    let dir = tempfile::tempdir().unwrap();
    std::fs::write(dir.path().join("fine"), "4m").unwrap();
    std::fs::write(dir.path().join("bad"), "boom").unwrap();
    let check: Check = |data| assert!(data != b"boom", "boom");
    let (count, failures) = failing_inputs(dir.path(), check);
    assert_eq!(count, 2);
    assert_eq!(failures.len(), 1);
    assert!(failures[0].ends_with("bad"), "{failures:?}");
}

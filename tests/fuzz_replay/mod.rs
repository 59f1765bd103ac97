//! Shared by the corpus replay tests: the replay of the committed inputs of one fuzz target. The
//! windshield and vehicle crates both export the FMI C functions, so no test binary links both:
//! `fuzz_corpus` replays every target of `fuzz/harness.rs`, `fuzz_corpus_vehicle` the one of
//! `fuzz/harness_vehicle.rs`.

use std::path::Path;

/// A fuzz target's body.
pub type Target = fn(&[u8]);

/// Runs every file of `fuzz/corpus/<name>/` and `fuzz/regressions/<name>/` through `target`, panicking
/// with the file's name if one panics; returns (corpus files, regression files).
pub fn replay(name: &str, target: Target) -> (usize, usize) {
    let root = Path::new(env!("CARGO_MANIFEST_DIR")).join("fuzz");
    let mut counts = [0; 2];
    for (count, kind) in counts.iter_mut().zip(["corpus", "regressions"]) {
        let Ok(entries) = std::fs::read_dir(root.join(kind).join(name)) else {
            continue;
        };
        let mut files: Vec<_> = entries
            .map(|e| e.unwrap().path())
            .filter(|p| p.is_file())
            .collect();
        files.sort();
        for file in &files {
            let data = std::fs::read(file).unwrap();
            if std::panic::catch_unwind(|| target(&data)).is_err() {
                panic!("{name}: {} panics", file.display());
            }
        }
        *count = files.len();
    }
    eprintln!(
        "{name}: {} corpus files, {} regressions replayed",
        counts[0], counts[1]
    );
    assert!(counts[0] > 0, "{name}: no corpus in fuzz/corpus/{name}");
    (counts[0], counts[1])
}

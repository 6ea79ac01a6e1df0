//! Replays the contact-law fuzz corpus through the same invariant checker the fuzz target uses
//! (`granshear_tests::contact_invariants`), so `cargo test` on stable holds every case the fuzzer
//! ever kept.
//!
//! `fuzz/corpus/contact_law/` holds the hand-made seeds (`seed-<name>`, generated from
//! `seed_cases()`) and the inputs a fuzz run found worth keeping (`fuzz/run.sh` minimises them).
//! `fuzz/known_bugs/contact_law/` holds one input per known limitation of the contact law
//! (`known_bug_cases()`): they pass the lenient checker and fail the strict one. When the kernel
//! is fixed, `known_bugs_are_still_present` fails for that file: move it into the corpus.
//! Regenerate the generated files with `GRANSHEAR_WRITE_SEEDS=1 cargo test --test fuzz_corpus`.

use granshear_tests::contact_invariants::{
    check_case, check_contact_case, check_contact_case_strict, decode, known_bug_cases, seed_cases,
    Case,
};
use std::fs;
use std::path::{Path, PathBuf};

fn dir(sub: &str) -> PathBuf {
    Path::new(env!("CARGO_MANIFEST_DIR"))
        .join("fuzz")
        .join(sub)
        .join("contact_law")
}

fn files(sub: &str) -> Vec<(PathBuf, Vec<u8>)> {
    let mut out: Vec<_> = fs::read_dir(dir(sub))
        .unwrap_or_else(|e| panic!("cannot read {}: {e}", dir(sub).display()))
        .map(|entry| {
            let path = entry.unwrap().path();
            let bytes = fs::read(&path).unwrap();
            (path, bytes)
        })
        .collect();
    out.sort();
    out
}

/// Checks that each generated case is on disk as `<prefix><name>` with exactly its bytes (or
/// writes it, when asked to).
fn generated_files_are_current(sub: &str, prefix: &str, cases: &[(&str, Case)]) {
    let write = std::env::var_os("GRANSHEAR_WRITE_SEEDS").is_some();
    if write {
        fs::create_dir_all(dir(sub)).unwrap();
    }
    for (name, case) in cases {
        let path = dir(sub).join(format!("{prefix}{name}"));
        // The empty input is the thesis case; keep it as the empty file.
        let bytes = if *name == "thesis" {
            Vec::new()
        } else {
            case.encode()
        };
        assert!(
            decode(&bytes).same_bits(case),
            "{name}: encoding does not round-trip"
        );
        if write {
            fs::write(&path, &bytes).unwrap();
        }
        let on_disk = fs::read(&path).unwrap_or_default();
        assert!(
            on_disk == bytes,
            "{} is missing or stale: regenerate with GRANSHEAR_WRITE_SEEDS=1 cargo test --test \
             fuzz_corpus",
            path.display()
        );
    }
}

#[test]
fn seed_files_are_current() {
    generated_files_are_current("corpus", "seed-", &seed_cases());
}

#[test]
fn known_bug_files_are_current() {
    generated_files_are_current("known_bugs", "", &known_bug_cases());
}

#[test]
fn every_corpus_file_satisfies_the_invariants() {
    let corpus = files("corpus");
    assert!(corpus.len() >= 40, "corpus has only {} files", corpus.len());
    let failures: Vec<String> = corpus
        .iter()
        .filter_map(|(path, bytes)| {
            check_contact_case(bytes)
                .err()
                .map(|e| format!("{}: {e}", path.display()))
        })
        .collect();
    assert!(failures.is_empty(), "{}", failures.join("\n"));
}

#[test]
fn seeds_pass_the_strict_checker() {
    for (name, case) in seed_cases() {
        if let Err(e) = check_case(&case, true) {
            panic!("{name}: {e}");
        }
    }
}

#[test]
fn known_bugs_are_still_present() {
    for (path, bytes) in files("known_bugs") {
        let name = path.display();
        if let Err(e) = check_contact_case(&bytes) {
            panic!("{name} fails even the lenient checker: {e}");
        }
        assert!(
            check_contact_case_strict(&bytes).is_err(),
            "{name} now passes the strict checker: the kernel was fixed, move it into \
             fuzz/corpus/contact_law/ and drop it from known_bug_cases()"
        );
    }
}

/// The known limitations as the failing cases they are: `cargo test -- --ignored` shows them.
#[test]
#[ignore = "known contact-law limitations, see tests/support/contact_invariants.rs"]
fn known_bugs_pass_the_strict_checker() {
    let failures: Vec<String> = files("known_bugs")
        .iter()
        .filter_map(|(path, bytes)| {
            check_contact_case_strict(bytes)
                .err()
                .map(|e| format!("{}: {e}", path.display()))
        })
        .collect();
    assert!(failures.is_empty(), "{}", failures.join("\n\n"));
}

#[test]
fn decoding_is_total() {
    // Every short byte string decodes and checks without a panic (a cheap exhaustive sweep of
    // the tag space the fuzzer explores at random).
    for flags in 0..8u8 {
        for tag in 0..=255u8 {
            for field in 0..13 {
                let mut bytes = vec![flags];
                bytes.extend(std::iter::repeat_n(0u8, field));
                bytes.extend([tag, 0x5a, 0xa5, 0x3c, 0xc3, 0x01, 0x80, 0x7f, 0xff]);
                if let Err(e) = check_contact_case(&bytes) {
                    panic!("{bytes:?}: {e}");
                }
            }
        }
    }
}

/// `GRANSHEAR_REPLAY=<file> cargo test --test fuzz_corpus replay -- --nocapture` prints the case
/// a fuzz artifact decodes to and both checkers' verdicts (does nothing without the variable).
#[test]
fn replay() {
    let Some(path) = std::env::var_os("GRANSHEAR_REPLAY") else {
        return;
    };
    let bytes = fs::read(&path).unwrap();
    println!("{:#?}", decode(&bytes));
    println!("lenient: {:?}", check_contact_case(&bytes));
    println!("strict: {:?}", check_contact_case_strict(&bytes));
}

/// The safe bound of the Overflow invariant is honest on both sides: every input at 1e60
/// (worst signs of the seed `all-at-safe-bound`) stays finite, while at 1e100 the torque is
/// genuinely beyond f64 (1e400) and the law reports Overflow.
#[test]
fn overflow_needs_genuinely_huge_input() {
    use granshear_kernel::dem::contact::{contact_checked, ContactError};
    use granshear_kernel::dem::Frictional;
    let run = |name: &str| {
        let (_, case) = seed_cases().into_iter().find(|(n, _)| *n == name).unwrap();
        let law = case.params.validate().unwrap();
        contact_checked::<f64, Frictional>(&law, &case.kin, case.u_t, case.dt)
    };
    assert!(matches!(run("all-at-safe-bound"), Ok(Some(_))));
    assert_eq!(run("all-1e100-overflows"), Err(ContactError::Overflow));
}

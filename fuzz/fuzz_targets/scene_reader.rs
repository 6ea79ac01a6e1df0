//! Fuzzes the host's scene reader (`granshear_io::scene`, the TOML text of a scene file to a
//! resolved scene): arbitrary text must never panic, every refusal must name the file, and
//! every accepted scene must be valid for the kernel and read back from its written form
//! (`granshear_tests::host_invariants::check_scene_text`). The same checker replays the
//! committed corpus in the stable `cargo test` (tests/fuzz_host_corpus.rs).
#![no_main]

use libfuzzer_sys::fuzz_target;

fuzz_target!(|data: &[u8]| {
    if let Err(violation) = granshear_tests::host_invariants::check_scene_text(data) {
        panic!("scene-reader invariant violated: {violation}");
    }
});

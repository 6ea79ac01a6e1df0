//! Fuzzes the checkpoint decoder (`granshear_io::output::checkpoint`) and `Sim::resume` behind
//! it: whole files (header, checksum) and, given a correct header, arbitrary payloads; no input
//! may panic, every refusal must name the file, and no accepted state may break an invariant
//! (discs inside the box; steps from it finite or an error)
//! (`granshear_tests::host_invariants::check_checkpoint_bytes`). The same checker replays the
//! committed corpus in the stable `cargo test` (tests/fuzz_host_corpus.rs).
#![no_main]

use libfuzzer_sys::fuzz_target;

fuzz_target!(|data: &[u8]| {
    if let Err(violation) = granshear_tests::host_invariants::check_checkpoint_bytes(data) {
        panic!("checkpoint invariant violated: {violation}");
    }
});

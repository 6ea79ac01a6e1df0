//! Fuzzes sequences of C API calls (`granshear_capi`): arbitrary bytes decode to a scene (good,
//! bad and missing fields) and calls on its handle (steps, copies into buffers of every length,
//! NULL arguments, messages); every return code must be documented, every failure must leave a
//! message, and no copy may write past its buffer
//! (`granshear_tests::capi_invariants::check_capi_calls`). The same checker replays the
//! committed corpus in the stable `cargo test` (tests/fuzz_host_corpus.rs).
#![no_main]

use libfuzzer_sys::fuzz_target;

fuzz_target!(|data: &[u8]| {
    if let Err(violation) = granshear_tests::capi_invariants::check_capi_calls(data) {
        panic!("C API invariant violated: {violation}");
    }
});

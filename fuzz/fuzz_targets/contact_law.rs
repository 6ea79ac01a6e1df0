//! Fuzzes the contact laws (`granshear_kernel::dem::contact`): arbitrary bytes decode to contact
//! parameters, pair kinematics, history and dt (both models, both normal laws, f64 and f32,
//! NaN, infinities, subnormals, coincident centres, huge overlaps), and every invariant in
//! `granshear_tests::contact_invariants` must hold, for the linear spring-dashpot and for
//! Hertz-Mindlin on the same input. The same checkers replay the committed corpus in the stable
//! `cargo test` (tests/fuzz_corpus.rs).
#![no_main]

use libfuzzer_sys::fuzz_target;

fuzz_target!(|data: &[u8]| {
    if let Err(violation) = granshear_tests::contact_invariants::check_contact_case(data) {
        panic!("contact-law invariant violated: {violation}");
    }
    if let Err(violation) = granshear_tests::contact_invariants::check_hertz_case(data) {
        panic!("contact-law invariant violated: {violation}");
    }
});

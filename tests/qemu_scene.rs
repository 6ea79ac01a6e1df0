//! The desktop half of the emulated-Cortex-M check (docs/embedded.md): the scenes of
//! `embedded/src/scene.rs`, the very file the firmware runs under QEMU, run here natively and
//! must give the hashes pinned there. `embedded/run.sh` then checks that the firmware prints
//! the same hashes, so the kernel is bit-identical on x86-64 and on a Cortex-M4F (f64 in
//! software floating point there, f32 on its FPU).
//!
//! Built with `--features micromath` (which adds the kernel's `F32Fast`, f32 through micromath),
//! the same scenes also run in `F32Fast` and are checked against the micromath column; the f32
//! runs are checked against the libm column in both builds, since the feature only adds a type.

#[allow(dead_code)]
#[path = "../embedded/src/scene.rs"]
mod scene;

use scene::{pinned, run, Case};

fn hash_of<R: granshear_kernel::Real>(case: Case, what: &str) -> u64 {
    let out = run::<R>(case).unwrap_or_else(|e| panic!("{} {what}: {e:?}", case.name()));
    println!(
        "{} {what}: {:#018x} (energy {:e} -> {:e})",
        case.name(),
        out.hash,
        out.energy_start,
        out.energy_end
    );
    out.hash
}

/// Asserts that every case run in `R` gives the hash of column `column` of [`scene::PINNED`]
/// (as [`pinned`] returns it: 0 f64, 1 f32, 2 F32Fast).
fn assert_pinned<R: granshear_kernel::Real>(column: usize, what: &str) {
    for case in Case::ALL {
        let (a, b, c) = pinned(case);
        assert_eq!(
            hash_of::<R>(case, what),
            [a, b, c][column],
            "{} {what}",
            case.name()
        );
    }
}

#[test]
fn f64_hashes_are_pinned() {
    assert_pinned::<f64>(0, "f64");
}

#[test]
fn f32_hashes_are_pinned() {
    assert_pinned::<f32>(1, "f32 libm");
}

#[cfg(feature = "micromath")]
#[test]
fn f32_micromath_hashes_are_pinned() {
    assert_pinned::<granshear_kernel::F32Fast>(2, "f32 micromath");
}

/// Checks the contact-law hashes of f64 and of `R` against their pins, and `R`'s values within
/// `tolerance` of f64's.
fn check_law<R: granshear_kernel::Real>(pin: u64, tolerance: f64, math: &str) {
    let wide = scene::contact_law::<f64>();
    let narrow = scene::contact_law::<R>();
    let dev = scene::deviation(&narrow.values, &wide.values);
    println!(
        "contact-law f64: {:#018x}, f32 {math}: {:#018x}, deviation {dev:e}",
        wide.hash, narrow.hash
    );
    assert_eq!(wide.hash, scene::PINNED_LAW.0, "contact-law f64");
    assert_eq!(narrow.hash, pin, "contact-law f32 {math}");
    assert!(
        dev <= tolerance,
        "contact-law f32 {math} deviates from f64 by {dev:e} > {tolerance:e}"
    );
}

#[test]
fn contact_law_hashes_are_pinned_and_f32_is_close_to_f64() {
    check_law::<f32>(scene::PINNED_LAW.1, scene::LAW_TOLERANCE.0, "libm");
}

#[cfg(feature = "micromath")]
#[test]
fn contact_law_micromath_hashes_are_pinned_and_close_to_f64() {
    check_law::<granshear_kernel::F32Fast>(
        scene::PINNED_LAW.2,
        scene::LAW_TOLERANCE.1,
        "micromath",
    );
}

//! The embedded scenes (`embedded/src/scene.rs`, which the Cortex-M4F firmware under QEMU and
//! `tests/qemu_scene.rs` both run) in wasm32: each DEM case in f64 and in f32 (libm), and the
//! contact-law values through exp, sin, cos and atan2, checked against the desktop's pinned
//! hashes in that file, as the firmware checks them.

#[allow(dead_code)] // the F32Fast column and the tolerances: for the firmware and the tests
#[path = "../../embedded/src/scene.rs"]
mod scene;

use scene::Case;

/// Runs every check and returns how many failed: per DEM case the f64 and the f32 hash, then
/// the contact law's f64 and f32 hashes (6 checks with the two cases).
pub fn mismatches() -> u32 {
    let mut failed = 0;
    for case in Case::ALL {
        let (f64_pin, f32_pin, _) = scene::pinned(case);
        failed += u32::from(scene::run::<f64>(case).map(|o| o.hash) != Ok(f64_pin));
        failed += u32::from(scene::run::<f32>(case).map(|o| o.hash) != Ok(f32_pin));
    }
    let (f64_pin, f32_pin, _) = scene::PINNED_LAW;
    failed += u32::from(scene::contact_law::<f64>().hash != f64_pin);
    failed += u32::from(scene::contact_law::<f32>().hash != f32_pin);
    failed
}

/// The number of checks [`mismatches`] runs.
pub const CHECKS: u32 = 2 * Case::ALL.len() as u32 + 2;

/// Runs the embedded scenes' checks; returns how many of [`embedded_checks`] failed.
#[no_mangle]
pub extern "C" fn embedded_mismatches() -> u32 {
    mismatches()
}

/// How many checks [`embedded_mismatches`] runs.
#[no_mangle]
pub extern "C" fn embedded_checks() -> u32 {
    CHECKS
}

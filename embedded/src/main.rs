//! granshear's kernel on a Cortex-M4F (QEMU's mps2-an386): runs the scenes of `scene.rs` in
//! f64 (software floating point on this core) and f32 (the FPU), prints each state hash next to
//! the desktop's pinned one with `MATCH` or `MISMATCH` over semihosting, and exits QEMU with
//! success only if all match. Built with the feature `micromath` (the kernel's, which adds the
//! scalar type `F32Fast`, f32 through micromath), it also runs every check in `F32Fast` against
//! the desktop's micromath hashes; the f32 (libm) checks are the same in both builds, since the
//! feature only adds a type.
//!
//! No heap: the simulation's buffers are stack arrays (see `scene.rs`).

#![no_std]
#![no_main]

use cortex_m_rt::entry;
use cortex_m_semihosting::{debug, hprintln};
use granshear_kernel::Real;
use panic_semihosting as _;

#[path = "scene.rs"]
mod scene;

use scene::{Case, STEPS};

/// Runs `case` in `R`, prints one line, and returns whether the hash is the pinned one.
fn check<R: Real>(case: Case, real: &str, math: &str, pinned: u64) -> bool {
    match scene::run::<R>(case) {
        Ok(out) => {
            let ok = out.hash == pinned;
            hprintln!(
                "HASH case={} real={} math={} steps={} hash={:#018x} pinned={:#018x} energy={:e}->{:e} {}",
                case.name(),
                real,
                math,
                STEPS,
                out.hash,
                pinned,
                out.energy_start,
                out.energy_end,
                if ok { "MATCH" } else { "MISMATCH" }
            );
            ok
        }
        Err(e) => {
            hprintln!(
                "HASH case={} real={} math={} FAILED {:?}",
                case.name(),
                real,
                math,
                e
            );
            false
        }
    }
}

/// Prints and checks the contact-law values in `R`: the hash against the desktop's `pin`, and
/// the values against `wide` (this run's f64 ones) within `tolerance`.
fn check_law<R: Real>(
    wide: &scene::LawOutcome,
    real: &str,
    math: &str,
    pin: u64,
    tolerance: f64,
) -> bool {
    let narrow = scene::contact_law::<R>();
    let ok = narrow.hash == pin;
    print_law(real, math, narrow.hash, pin);
    let dev = scene::deviation(&narrow.values, &wide.values);
    let within = dev <= tolerance;
    hprintln!(
        "DEVIATION case=contact-law {} math={} vs f64: {:e} (tolerance {:e}) {}",
        real,
        math,
        dev,
        tolerance,
        if within { "WITHIN" } else { "EXCEEDED" }
    );
    ok && within
}

/// Prints one contact-law hash line.
fn print_law(real: &str, math: &str, hash: u64, pin: u64) {
    hprintln!(
        "HASH case=contact-law real={} math={} values={} hash={:#018x} pinned={:#018x} {}",
        real,
        math,
        scene::LAW_VALUES,
        hash,
        pin,
        if hash == pin { "MATCH" } else { "MISMATCH" }
    );
}

/// The `F32Fast` checks of the micromath build: each DEM case and the contact law.
#[cfg(feature = "micromath")]
fn check_fast(wide: &scene::LawOutcome) -> bool {
    use granshear_kernel::F32Fast;
    let mut all = true;
    for case in Case::ALL {
        all &= check::<F32Fast>(case, "F32Fast", "micromath", scene::pinned(case).2);
    }
    let (_, _, pin) = scene::PINNED_LAW;
    all & check_law::<F32Fast>(wide, "F32Fast", "micromath", pin, scene::LAW_TOLERANCE.1)
}

#[entry]
fn main() -> ! {
    hprintln!(
        "granshear-embedded: {} discs, {} steps per run, F32Fast (micromath) {}, stack buffers {} reals + {} u32",
        scene::PARTICLES,
        STEPS,
        if cfg!(feature = "micromath") { "checked" } else { "not built" },
        scene::REALS,
        scene::INDICES
    );
    let mut all = true;
    for case in Case::ALL {
        let (f64_pin, f32_pin, _) = scene::pinned(case);
        all &= check::<f64>(case, "f64", "libm", f64_pin);
        all &= check::<f32>(case, "f32", "libm", f32_pin);
    }
    let (f64_pin, f32_pin, _) = scene::PINNED_LAW;
    let wide = scene::contact_law::<f64>();
    print_law("f64", "libm", wide.hash, f64_pin);
    all &= wide.hash == f64_pin;
    all &= check_law::<f32>(&wide, "f32", "libm", f32_pin, scene::LAW_TOLERANCE.0);
    #[cfg(feature = "micromath")]
    {
        all &= check_fast(&wide);
    }
    if all {
        hprintln!("RESULT all hashes MATCH the desktop's");
        debug::exit(debug::EXIT_SUCCESS);
    } else {
        hprintln!("RESULT MISMATCH: a hash differs from the desktop's");
        debug::exit(debug::EXIT_FAILURE);
    }
    loop {
        cortex_m::asm::wfi();
    }
}

//! granshear's kernel on a Cortex-M4F (QEMU's mps2-an386): runs the scenes of `scene.rs` in
//! f64 (software floating point on this core) and f32 (the FPU), prints each state hash next to
//! the desktop's pinned one with `MATCH` or `MISMATCH` over semihosting, and exits QEMU with
//! success only if all match. Built with the feature `micromath`, the f32 runs use the kernel's
//! micromath math and are compared with the desktop's micromath hashes.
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

/// The math the f32 runs use in this build.
const F32_MATH: &str = if cfg!(feature = "micromath") {
    "micromath"
} else {
    "libm"
};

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

/// Prints and checks the contact-law values: both hashes against the desktop's, and the f32
/// values against this run's f64 ones within the tolerance of this build's f32 math.
fn check_law() -> bool {
    let (f64_pin, f32_pin, f32_micromath_pin) = scene::PINNED_LAW;
    let (f32_pin, tolerance) = if cfg!(feature = "micromath") {
        (f32_micromath_pin, scene::LAW_TOLERANCE.1)
    } else {
        (f32_pin, scene::LAW_TOLERANCE.0)
    };
    let wide = scene::contact_law::<f64>();
    let narrow = scene::contact_law::<f32>();
    let mut ok = true;
    for (real, math, hash, pin) in [
        ("f64", "libm", wide.hash, f64_pin),
        ("f32", F32_MATH, narrow.hash, f32_pin),
    ] {
        let m = hash == pin;
        ok &= m;
        hprintln!(
            "HASH case=contact-law real={} math={} values={} hash={:#018x} pinned={:#018x} {}",
            real,
            math,
            scene::LAW_VALUES,
            hash,
            pin,
            if m { "MATCH" } else { "MISMATCH" }
        );
    }
    let dev = scene::deviation(&narrow.values, &wide.values);
    let within = dev <= tolerance;
    hprintln!(
        "DEVIATION case=contact-law f32 math={} vs f64: {:e} (tolerance {:e}) {}",
        F32_MATH,
        dev,
        tolerance,
        if within { "WITHIN" } else { "EXCEEDED" }
    );
    ok && within
}

#[entry]
fn main() -> ! {
    hprintln!(
        "granshear-embedded: {} discs, {} steps per run, f32 math {}, stack buffers {} reals + {} u32",
        scene::PARTICLES,
        STEPS,
        F32_MATH,
        scene::REALS,
        scene::INDICES
    );
    let mut all = true;
    for case in Case::ALL {
        let (f64_pin, f32_pin, f32_micromath_pin) = scene::pinned(case);
        let f32_pin = if cfg!(feature = "micromath") {
            f32_micromath_pin
        } else {
            f32_pin
        };
        // f64 never goes through micromath: its hash must be the same in both builds.
        all &= check::<f64>(case, "f64", "libm", f64_pin);
        all &= check::<f32>(case, "f32", F32_MATH, f32_pin);
    }
    all &= check_law();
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

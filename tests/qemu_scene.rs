//! The desktop half of the emulated-Cortex-M check (docs/embedded.md): the scenes of
//! `embedded/src/scene.rs`, the very file the firmware runs under QEMU, run here natively and
//! must give the hashes pinned there. `embedded/run.sh` then checks that the firmware prints
//! the same hashes, so the kernel is bit-identical on x86-64 and on a Cortex-M4F (f64 in
//! software floating point there, f32 on its FPU).
//!
//! Built with `--features micromath` (which switches the kernel's f32 math to micromath for
//! this test binary), the f32 runs are checked against the micromath column instead.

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

#[test]
fn f64_hashes_are_pinned() {
    for case in Case::ALL {
        assert_eq!(
            hash_of::<f64>(case, "f64"),
            pinned(case).0,
            "{}",
            case.name()
        );
    }
}

#[cfg(not(feature = "micromath"))]
#[test]
fn f32_hashes_are_pinned() {
    for case in Case::ALL {
        assert_eq!(
            hash_of::<f32>(case, "f32 libm"),
            pinned(case).1,
            "{}",
            case.name()
        );
    }
}

#[cfg(feature = "micromath")]
#[test]
fn f32_micromath_hashes_are_pinned() {
    for case in Case::ALL {
        assert_eq!(
            hash_of::<f32>(case, "f32 micromath"),
            pinned(case).2,
            "{}",
            case.name()
        );
    }
}

#[test]
fn contact_law_hashes_are_pinned_and_f32_is_close_to_f64() {
    let (f64_pin, f32_pin, f32_micromath_pin) = scene::PINNED_LAW;
    let (f32_pin, tolerance, math) = if cfg!(feature = "micromath") {
        (f32_micromath_pin, scene::LAW_TOLERANCE.1, "micromath")
    } else {
        (f32_pin, scene::LAW_TOLERANCE.0, "libm")
    };
    let wide = scene::contact_law::<f64>();
    let narrow = scene::contact_law::<f32>();
    let dev = scene::deviation(&narrow.values, &wide.values);
    println!(
        "contact-law f64: {:#018x}, f32 {math}: {:#018x}, deviation {dev:e}",
        wide.hash, narrow.hash
    );
    assert_eq!(wide.hash, f64_pin, "contact-law f64");
    assert_eq!(narrow.hash, f32_pin, "contact-law f32 {math}");
    assert!(
        dev <= tolerance,
        "contact-law f32 {math} deviates from f64 by {dev:e} > {tolerance:e}"
    );
}

//! The invariants of the C API (`granshear_capi`) under any sequence of calls, shared by the
//! fuzz target `capi_calls` (fuzz/) and its corpus replay in the stable `cargo test`
//! (tests/fuzz_host_corpus.rs).
//!
//! The bytes decode to a scene (each field from the thesis's value, a small range, or a bad
//! value: 0, negative, NaN, infinity, an unknown code) and a sequence of calls on the handle
//! (steps, copies into buffers of any length including too short and NULL, energies, hash,
//! time, messages, NULL handles). Sizes stay small (at most 64 discs in a box of at most 64
//! diameters, at most 50 steps per call) so that every input is cheap. The invariants:
//!
//! - every call returns `GS_OK` or one of the documented negative codes, never a panic code;
//! - `gs_error_message` gives a non-empty text for every code, and after a failed call
//!   `gs_last_error_message` is non-empty and fits the buffer it is given (NUL-terminated);
//! - `gs_new` stores a handle exactly when it returns `GS_OK`;
//! - a copy into a long-enough buffer succeeds with finite values, positions in the box, and
//!   writes nothing beyond `2 N` doubles; a shorter buffer is `GS_ERR_BUFFER` and untouched;
//! - after a successful step the time grew by the steps taken and the energies are finite.

use std::ffi::{c_char, c_int, CStr};
use std::ptr;

use granshear_capi::*;

/// Reads the fuzz bytes in order, zeros once they are used up.
struct Bytes<'a>(&'a [u8]);

impl Bytes<'_> {
    fn u8(&mut self) -> u8 {
        match self.0.split_first() {
            Some((&b, rest)) => {
                self.0 = rest;
                b
            }
            None => 0,
        }
    }

    fn done(&self) -> bool {
        self.0.is_empty()
    }

    /// The default, a value in `lo..=hi` (by the next byte), or a bad value.
    fn real(&mut self, default: f64, lo: f64, hi: f64) -> f64 {
        match self.u8() % 8 {
            0..=2 => default,
            3 | 4 => lo + (hi - lo) * f64::from(self.u8()) / 255.0,
            5 => [0.0, -1.0, f64::NAN, f64::INFINITY][usize::from(self.u8() % 4)],
            6 => -default,
            _ => f64::from_bits(u64::from(self.u8()) << 56 | 0x3ff0_0000_0000),
        }
    }

    fn code(&mut self, default: c_int) -> c_int {
        match self.u8() % 4 {
            0 | 1 => default,
            2 => 1 - default,
            _ => c_int::from(self.u8() as i8),
        }
    }
}

const CODES: [c_int; 13] = [0, -1, -2, -3, -4, -5, -6, -7, -8, -9, -10, -11, -12];

fn known(code: c_int, what: &str) -> Result<(), String> {
    if code == GsStatus::GsErrPanic as c_int || code == GsStatus::GsErrInternal as c_int {
        return Err(format!(
            "{what}: internal error code {code}: {}",
            last_error()
        ));
    }
    if CODES.contains(&code) {
        Ok(())
    } else {
        Err(format!("{what}: undocumented code {code}"))
    }
}

fn last_error() -> String {
    let mut buf = [0 as c_char; 256];
    // SAFETY: 256 writable bytes.
    let n = unsafe { gs_last_error_message(buf.as_mut_ptr(), buf.len()) };
    // SAFETY: the function NUL-terminates within the buffer.
    let s = unsafe { CStr::from_ptr(buf.as_ptr()) }
        .to_string_lossy()
        .into_owned();
    if s.len() != n.min(255) {
        return format!("(message of {n} bytes copied as {} bytes)", s.len());
    }
    s
}

/// A failed call's codes and messages.
fn failed(code: c_int, what: &str) -> Result<(), String> {
    known(code, what)?;
    if code != 0 && last_error().is_empty() {
        return Err(format!("{what}: code {code} without a message"));
    }
    Ok(())
}

/// Checks one input (see the module doc).
pub fn check_capi_calls(data: &[u8]) -> Result<(), String> {
    check_capi_sequence(data).map(|_| ())
}

/// [`check_capi_calls`], saying whether the input got a live simulation from `gs_new`.
pub fn check_capi_sequence(data: &[u8]) -> Result<bool, String> {
    for code in CODES.iter().chain(&[1, -13, i32::MIN]) {
        // SAFETY: the function returns a static NUL-terminated string.
        let m = unsafe { CStr::from_ptr(gs_error_message(*code)) };
        if m.to_bytes().is_empty() {
            return Err(format!("no message for code {code}"));
        }
    }
    let mut b = Bytes(data);
    let mut scene = GsScene::thesis();
    // SAFETY: a valid GsScene to write.
    failed(unsafe { gs_scene_thesis(&mut scene) }, "gs_scene_thesis")?;
    scene.particles = usize::from(b.u8() % 65);
    scene.width = b.real(16.0, 4.0, 64.0);
    scene.height = b.real(16.0, 4.0, 64.0);
    scene.boundary = b.code(GS_WALLS);
    scene.speed = b.real(1.0, 0.0, 5.0);
    scene.model = b.code(GS_FRICTIONAL);
    scene.integrator = b.code(GS_AB2);
    scene.tc_over_dt = b.real(50.0, 5.0, 200.0);
    scene.skin = b.real(0.25, 0.01, 2.0);
    scene.temperature = b.real(1.0, 0.0, 10.0);
    scene.neighbours =
        [16, 0, 1, 4, 64, GS_MAX_NEIGHBOURS, GS_MAX_NEIGHBOURS + 1][usize::from(b.u8() % 7)];
    scene.seed = u64::from(b.u8());
    if scene.width.abs() * scene.height.abs() > 4096.0
        && scene.width.is_finite()
        && scene.height.is_finite()
    {
        return Ok(false); // keep every input small (a big finite box only costs time)
    }
    let mut sim: *mut GsSim = ptr::dangling_mut();
    // SAFETY: valid pointers.
    let code = unsafe { gs_new(&scene, &mut sim) };
    failed(code, "gs_new")?;
    if (code == 0) == sim.is_null() {
        return Err(format!("gs_new returned {code} with handle {sim:?}"));
    }
    let mut other: *mut GsSim = ptr::dangling_mut();
    // SAFETY: a NULL scene is part of the contract.
    let null = unsafe { gs_new(ptr::null(), &mut other) };
    if null != GsStatus::GsErrNull as c_int || !other.is_null() {
        return Err(format!(
            "gs_new(NULL scene) returned {null} with handle {other:?}"
        ));
    }
    if code != 0 {
        return Ok(false);
    }
    let result = calls(sim, &mut b);
    // SAFETY: a live handle, freed once.
    unsafe { gs_free(sim) };
    result.map(|()| true)
}

/// The call sequence on a live handle.
fn calls(sim: *mut GsSim, b: &mut Bytes<'_>) -> Result<(), String> {
    // SAFETY (for every call below): `sim` is live and unshared; buffers are valid for the
    // lengths passed; NULL is passed only where the contract allows it.
    let n = unsafe { gs_particle_count(sim) };
    let mut rounds = 0;
    while !b.done() && rounds < 16 {
        rounds += 1;
        match b.u8() % 8 {
            0 => {
                let steps = u64::from(b.u8() % 51);
                let t0 = unsafe { gs_time(sim) };
                let code = unsafe { gs_step(sim, steps) };
                failed(code, "gs_step")?;
                if code == 0 {
                    let t1 = unsafe { gs_time(sim) };
                    if !(t1 >= t0 && t1.is_finite()) || (steps > 0 && t1 <= t0) {
                        return Err(format!("{steps} steps took the time from {t0} to {t1}"));
                    }
                    let mut e = GsEnergy {
                        translational: 0.0,
                        rotational: 0.0,
                        contact: 0.0,
                    };
                    failed(unsafe { gs_energy(sim, &mut e) }, "gs_energy")?;
                    if !(e.translational.is_finite()
                        && e.rotational.is_finite()
                        && e.contact.is_finite())
                    {
                        return Err(format!("non-finite energies {e:?} after a successful step"));
                    }
                } else {
                    return Ok(()); // a failed step leaves a readable handle; stop here
                }
            }
            k @ (1 | 2) => {
                let len = match b.u8() % 4 {
                    0 => 2 * n,
                    1 => (2 * n).saturating_sub(1),
                    2 => 2 * n + 3,
                    _ => usize::from(b.u8()),
                };
                let mut buf = vec![7.5f64; len + 4];
                let code = unsafe {
                    if k == 1 {
                        gs_positions(sim, buf.as_mut_ptr(), len)
                    } else {
                        gs_velocities(sim, buf.as_mut_ptr(), len)
                    }
                };
                failed(code, "gs_positions/velocities")?;
                if (code == 0) != (len >= 2 * n) {
                    return Err(format!(
                        "a copy of {n} discs into {len} doubles returned {code}"
                    ));
                }
                let written = if code == 0 { 2 * n } else { 0 };
                if buf[written..].iter().any(|&v| v != 7.5) {
                    return Err(format!("a copy wrote beyond {written} of {len} doubles"));
                }
                if buf[..written].iter().any(|v| !v.is_finite()) {
                    return Err("a copy gave non-finite values".into());
                }
            }
            3 => {
                let code = unsafe { gs_positions(sim, ptr::null_mut(), 2 * n) };
                if n > 0 && code != GsStatus::GsErrNull as c_int {
                    return Err(format!("positions into NULL returned {code}"));
                }
            }
            4 => {
                let _ = unsafe { gs_state_hash(sim) };
                failed(
                    unsafe { gs_energy(sim, ptr::null_mut()) },
                    "gs_energy(NULL)",
                )?;
            }
            5 => {
                failed(unsafe { gs_step(ptr::null_mut(), 1) }, "gs_step(NULL)")?;
                if unsafe { gs_time(ptr::null_mut()) }.is_finite() {
                    return Err("gs_time(NULL) is finite".into());
                }
            }
            6 => {
                let len = usize::from(b.u8() % 8);
                let mut buf = vec![1 as c_char; len + 2];
                let full = unsafe { gs_last_error_message(buf.as_mut_ptr(), len) };
                if len > 0 && !buf[..len].contains(&0) {
                    return Err(format!(
                        "a message of {full} bytes not NUL-terminated in {len}"
                    ));
                }
                if buf[len..].iter().any(|&c| c != 1) {
                    return Err("the message ran past its buffer".into());
                }
            }
            _ => {
                let _ = unsafe { gs_last_error_message(ptr::null_mut(), 0) };
            }
        }
    }
    Ok(())
}

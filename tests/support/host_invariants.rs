//! The invariants the host's file readers must keep for any input: shared by the fuzz targets
//! `scene_reader` and `checkpoint_resume` (fuzz/) and their corpus replay in the stable
//! `cargo test` (tests/fuzz_host_corpus.rs).
//!
//! Scene reader (TOML text to a resolved scene):
//! - no panic; an error always has a message that names the file;
//! - an accepted scene passes the kernel's validation, writes back (`to_toml`) to text that
//!   reads back to the same scene, capacity, model, seed, temperature, outputs and length, and
//!   names no differing field against itself.
//!
//! Checkpoint decoder plus `Sim::resume`:
//! - no panic; a refusal always has a message;
//! - an accepted checkpoint's stored scene resolves to its stored kernel scene; a state that
//!   `Sim::resume` accepts has every free disc finite and inside the box (the kernel's
//!   checks), and three steps from it either succeed with finite energies or return a
//!   `StepError`, never a panic.
//!
//! The fuzz targets use a state bound of [`FUZZ_STATE_BYTES`] so that no input makes them
//! allocate much.

use granshear_io::output::checkpoint::Checkpoint;
use granshear_io::scene::{self, Resolved};
use granshear_kernel::dem::observe::energies;
use granshear_kernel::dem::{Boundary, Frictional, Model, Sim, Smooth};

/// The bound on a fuzzed scene's simulation state (64 MiB).
pub const FUZZ_STATE_BYTES: u64 = 64 << 20;

/// The name fuzzed scene text is given in messages.
const FILE: &str = "fuzz.toml";

/// Checks the scene reader on `bytes` (taken as UTF-8 text, invalid sequences replaced).
pub fn check_scene_text(bytes: &[u8]) -> Result<(), String> {
    let text = String::from_utf8_lossy(bytes);
    match scene::from_text_within(FILE, &text, "fuzz", FUZZ_STATE_BYTES) {
        Err(e) => {
            let msg = format!("{e:#}");
            if msg.contains(FILE) && msg.len() > FILE.len() + 2 {
                Ok(())
            } else {
                Err(format!("an error without the file or a message: {msg:?}"))
            }
        }
        Ok(r) => round_trip(&r),
    }
}

/// An accepted scene: valid for the kernel, and its written form reads back to it.
fn round_trip(r: &Resolved) -> Result<(), String> {
    r.scene
        .validate()
        .map_err(|e| format!("accepted but invalid for the kernel: {e}"))?;
    let text = r.to_toml();
    let back = scene::from_text_within("written.toml", &text, "fuzz", FUZZ_STATE_BYTES)
        .map_err(|e| format!("the written scene does not read back: {e:#}\n{text}"))?;
    let same = back.scene == r.scene
        && back.capacity == r.capacity
        && back.model == r.model
        && back.seed == r.seed
        && back.temperature.to_bits() == r.temperature.to_bits()
        && back.outputs == r.outputs
        && back.length.steps(r.scene.dt) == r.length.steps(r.scene.dt);
    if !same {
        return Err(format!("the written scene reads back differently:\n{text}"));
    }
    let diffs = scene::differences(r, &back);
    if !diffs.is_empty() {
        return Err(format!("a scene differs from itself in {diffs:?}"));
    }
    Ok(())
}

/// Checks the checkpoint decoder and `Sim::resume` on `bytes`: with the first byte odd, the
/// rest is a whole file (header checks); otherwise the rest is a payload given a correct
/// header, so that the fuzzer reaches the decoding and the state checks behind the checksum.
pub fn check_checkpoint_bytes(bytes: &[u8]) -> Result<(), String> {
    let Some((&mode, rest)) = bytes.split_first() else {
        return Ok(());
    };
    let file = if mode & 1 == 1 {
        rest.to_vec()
    } else {
        with_header(rest)
    };
    match Checkpoint::decode(&file, "fuzz.ckpt") {
        Err(e) => {
            let msg = format!("{e:#}");
            if msg.starts_with("fuzz.ckpt") {
                Ok(())
            } else {
                Err(format!("a refusal without the file's name: {msg:?}"))
            }
        }
        Ok(ck) => check_decoded(ck),
    }
}

/// The header the format puts before `payload` (magic, version, length, CRC-32).
pub fn with_header(payload: &[u8]) -> Vec<u8> {
    let mut out = b"GRSHCKPT".to_vec();
    out.extend(granshear_io::output::checkpoint::VERSION.to_le_bytes());
    out.extend((payload.len() as u64).to_le_bytes());
    out.extend(crc32fast::hash(payload).to_le_bytes());
    out.extend(payload);
    out
}

/// A decoded checkpoint, taken as `granshear run --resume` takes it.
fn check_decoded(mut ck: Checkpoint) -> Result<(), String> {
    // The stored scene must resolve to the stored state's scene, or the resume refuses.
    let r = match scene::from_text_within("stored", &ck.scene_toml, "fuzz", FUZZ_STATE_BYTES) {
        Ok(r) if r.scene == ck.scene && r.capacity == ck.capacity => r,
        _ => return Ok(()),
    };
    match ck.model.as_str() {
        Frictional::NAME => resume_and_step::<Frictional>(&r, &mut ck),
        Smooth::NAME => resume_and_step::<Smooth>(&r, &mut ck),
        _ => Ok(()),
    }
}

fn resume_and_step<M: Model>(r: &Resolved, ck: &mut Checkpoint) -> Result<(), String> {
    let Ok(size) = r.storage_within::<M>(FUZZ_STATE_BYTES) else {
        return Ok(());
    };
    if ck.reals.len() != size.reals || ck.indices.len() != size.indices {
        return Ok(());
    }
    let s = r.scene;
    let Ok(mut sim) =
        Sim::<f64, M>::resume(&s, &r.capacity, &mut ck.reals, &mut ck.indices, ck.clock)
    else {
        return Ok(());
    };
    let half = 0.5 * s.height;
    let walls = matches!(s.boundary, Boundary::Walls(_));
    for (k, p) in sim.particles().pos.iter().enumerate() {
        let inside =
            p[0] >= 0.0 && p[0] <= s.width && p[1].abs() <= half && (!walls || p[1].abs() < half);
        if !inside {
            return Err(format!("resume accepted disc {k} at {p:?} outside the box"));
        }
    }
    for _ in 0..3 {
        if sim.step().is_err() {
            return Ok(());
        }
        let e = energies(&sim);
        if !(e.translational.is_finite() && e.rotational.is_finite()) {
            return Err(
                "a step from an accepted state gave a non-finite energy without an error".into(),
            );
        }
    }
    Ok(())
}

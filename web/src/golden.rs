//! The golden scenes (`tests/golden/scenes.rs`, the file `tests/golden.rs` runs) exported to
//! JavaScript: their names and their state hashes.

#[path = "../../tests/golden/scenes.rs"]
mod scenes;

pub use scenes::{capacity, scene, start, start_random, Case, Failure};

/// The case with index `index` in [`Case::ALL`].
pub fn case(index: u32) -> Option<Case> {
    Case::ALL.get(index as usize).copied()
}

/// Runs `case` in buffers of the size it needs and returns its state hash.
pub fn hash(case: Case) -> Result<u64, Failure> {
    let size = scenes::storage(case);
    let mut reals = vec![0.0; size.reals];
    let mut indices = vec![0; size.indices];
    scenes::run(case, &mut reals, &mut indices)
}

/// Free discs times steps of `case`: the work [`hash`] does, in particle-steps.
pub fn particle_steps(case: Case) -> f64 {
    scene(case).particles as f64 * case.steps() as f64
}

/// The number of golden cases.
#[no_mangle]
pub extern "C" fn golden_cases() -> u32 {
    Case::ALL.len() as u32
}

/// The name of case `index` (its test in `tests/golden.rs`) as UTF-8 at this address
/// ([`golden_name_len`] bytes), or null for no such case.
#[no_mangle]
pub extern "C" fn golden_name(index: u32) -> *const u8 {
    case(index).map_or(core::ptr::null(), |c| c.name().as_ptr())
}

/// The length in bytes of [`golden_name`] (0 for no such case).
#[no_mangle]
pub extern "C" fn golden_name_len(index: u32) -> u32 {
    case(index).map_or(0, |c| c.name().len() as u32)
}

/// Free discs times steps of case `index` (0 for no such case).
#[no_mangle]
pub extern "C" fn golden_particle_steps(index: u32) -> f64 {
    case(index).map_or(0.0, particle_steps)
}

/// Runs case `index` and returns its state hash; 0 (which FNV-1a of a state does not give in
/// practice) for no such case or a failed run.
#[no_mangle]
pub extern "C" fn golden_hash(index: u32) -> u64 {
    case(index).and_then(|c| hash(c).ok()).unwrap_or(0)
}

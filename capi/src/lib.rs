//! The C API of the granshear kernel: an opaque simulation handle for C, C++ and Fortran (via
//! C's `bind(c)`), generated into `include/granshear.h` by cbindgen (see `docs/capi.md`).
//!
//! Design: the handle [`GsSim`] owns the kernel's two storage buffers and the `Sim` that borrows
//! them. The buffers are boxed slices turned into raw pointers with `Box::into_raw`; the `Sim`
//! gets `'static` borrows of them, and `Drop for GsSim` drops the `Sim` first and only then
//! frees the buffers with `Box::from_raw`. The borrows never outlive the handle because the `Sim`
//! is private to it.
//!
//! Every entry point catches panics (`catch_unwind`) and returns an error code instead, checks
//! its pointers for null and its buffers for length, and records a message for
//! [`gs_last_error_message`] on failure. Enumerated parameters are plain `int`s checked against
//! the `GS_*` constants, so no value from C can be an invalid Rust enum.

#![deny(unsafe_op_in_unsafe_fn)]
#![warn(missing_docs)]

// cbindgen writes the functions in the order it meets these modules: this order keeps
// include/granshear.h as it is (tests/header.rs checks it).
mod scene;
mod sim;

mod error;

pub use error::{gs_error_message, gs_last_error_message, GsStatus};
pub use scene::{
    gs_scene_thesis, GsScene, GS_AB2, GS_FRICTIONAL, GS_LEES_EDWARDS, GS_MAX_NEIGHBOURS, GS_SMOOTH,
    GS_VV, GS_WALLS,
};
pub use sim::{
    gs_energy, gs_free, gs_new, gs_particle_count, gs_positions, gs_state_hash, gs_step, gs_time,
    gs_velocities, GsEnergy, GsSim,
};

//! granshear's kernel as a wasm32 module: a thin `extern "C"` layer of numbers and pointers
//! into the module's memory, no generated glue (docs/platforms.md says why). The page
//! (`web/www`) and the Node check (`web/golden.js`) load it through `web/www/kernel.js`.
//!
//! - [`golden`]: the pinned scenes of `tests/golden.rs`, run to their state hashes.
//! - [`embedded`]: the scenes the Cortex-M4F firmware runs (`embedded/src/scene.rs`), in f64 and
//!   f32, checked against the desktop's hashes pinned there.
//! - [`live`]: one interactive shear cell the page draws: built from the golden scene or from
//!   the page's controls (wall speed, restitution, friction), stepped frame by frame, read back
//!   as disc positions, energy, an area-fraction profile and its state hash.
//!
//! The kernel itself is `no_std`; this layer uses the standard library that Rust ships for
//! wasm32-unknown-unknown for its heap buffers. Every export returns a status or a plain value
//! and never panics on the page's input.

pub mod embedded;
pub mod golden;
pub mod live;

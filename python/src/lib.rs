//! granshear from Python: the extension module `granshear._granshear`, re-exported by the
//! package `granshear` (python/granshear/, with the type stubs).
//!
//! - [`scene`]: `Scene`, read by the host's scene reader (`granshear_io::scene`), with keyword
//!   overrides of its keys.
//! - [`sim`]: `Sim`, the kernel's simulation owning its storage; stepping releases the GIL;
//!   checkpoints in the host's format.
//! - [`observe`]: the state and its observables as numpy arrays.
//! - [`theory`]: the kinetic theory (thesis ch. 5-8): transport coefficients, uniform shear, the
//!   steady Couette solution, the dispersion relation and the relaxation PDE.
//! - [`relax`]: the relaxation PDE of ch. 8.
//! - [`errors`]: the exception classes; every kernel and reader error becomes one, with its
//!   message.

mod errors;
mod observe;
mod relax;
mod scene;
mod sim;
mod theory;

use pyo3::prelude::*;

/// The module `granshear._granshear`.
#[pymodule]
fn _granshear(m: &Bound<'_, PyModule>) -> PyResult<()> {
    m.add_class::<scene::Scene>()?;
    m.add_class::<sim::Sim>()?;
    errors::register(m)?;
    theory::register(m)?;
    Ok(())
}

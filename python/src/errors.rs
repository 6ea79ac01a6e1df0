//! The Python exceptions: one base class, [`GranshearError`], and one subclass per kind of
//! failure. Each carries the message of the kernel's or the scene reader's error (the full
//! context chain of the host's `anyhow` errors, `{:#}`), never a panic.

use pyo3::create_exception;
use pyo3::exceptions::PyException;
use pyo3::prelude::*;

create_exception!(
    granshear,
    GranshearError,
    PyException,
    "Base class of every error granshear raises (besides TypeError and ValueError for arguments of the wrong kind)."
);
create_exception!(
    granshear,
    SceneError,
    GranshearError,
    "A scene (file, text or keyword override) was rejected: the message names the key, its line and what would be valid."
);
create_exception!(
    granshear,
    CapacityError,
    GranshearError,
    "The storage is too small: a disc has more neighbours than the scene's capacity.neighbours, or the state would not fit in memory."
);
create_exception!(
    granshear,
    StepError,
    GranshearError,
    "A step failed: a disc left the box or became non-finite (the state is that of the failed step)."
);
create_exception!(
    granshear,
    CheckpointError,
    GranshearError,
    "Bytes that are not a valid granshear checkpoint (header, version, checksum, or a state the kernel refuses)."
);
create_exception!(
    granshear,
    TheoryError,
    GranshearError,
    "A kinetic-theory computation was refused or found no solution (the message says why)."
);

/// An `anyhow` error (the host's scene reader, checkpoints) as exception `E`.
pub fn chain<E: pyo3::type_object::PyTypeInfo>(e: anyhow::Error) -> PyErr {
    PyErr::new::<E, _>(format!("{e:#}"))
}

/// Any displayable error as exception `E`.
pub fn shown<E: pyo3::type_object::PyTypeInfo>(e: impl std::fmt::Display) -> PyErr {
    PyErr::new::<E, _>(e.to_string())
}

/// Adds the exception classes to the module.
pub fn register(m: &Bound<'_, PyModule>) -> PyResult<()> {
    let py = m.py();
    m.add("GranshearError", py.get_type::<GranshearError>())?;
    m.add("SceneError", py.get_type::<SceneError>())?;
    m.add("CapacityError", py.get_type::<CapacityError>())?;
    m.add("StepError", py.get_type::<StepError>())?;
    m.add("CheckpointError", py.get_type::<CheckpointError>())?;
    m.add("TheoryError", py.get_type::<TheoryError>())?;
    Ok(())
}

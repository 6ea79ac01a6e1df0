//! The observables of a `Sim` as numpy arrays: per-disc arrays in identity order, energies,
//! one-snapshot profiles and stresses (the kernel's `ProfileSums` and `StressSums` fed once,
//! the conventions of `profiles.csv` and `stress.csv`), and the touching pairs.

use granshear_kernel::dem::observe::{energies, ProfileSums};
use granshear_kernel::dem::sim::ParticleView;
use granshear_kernel::dem::stress::StressSums;
use granshear_kernel::dem::{Model, Sim};
use numpy::ndarray::Array2;
use numpy::{IntoPyArray, PyArray1};
use pyo3::exceptions::PyValueError;
use pyo3::prelude::*;
use pyo3::types::PyDict;

/// Most slabs a profile may have.
const MAX_SLABS: usize = 1 << 20;

/// An (n, 2) array of `rows`.
fn pairs<'py>(py: Python<'py>, rows: &[[f64; 2]]) -> Bound<'py, PyAny> {
    let flat: Vec<f64> = rows.iter().flatten().copied().collect();
    // The shape matches the data by construction.
    match Array2::from_shape_vec((rows.len(), 2), flat) {
        Ok(a) => a.into_pyarray(py).into_any(),
        Err(_) => PyArray1::<f64>::zeros(py, 0, false).into_any(),
    }
}

/// The row of each storage slot: its identity (a permutation of 0..N, the kernel's
/// invariant; out-of-range identities would be skipped, never indexed).
fn scatter<T: Copy + Default>(view: &ParticleView<'_, f64>, values: &[T]) -> Vec<T> {
    let mut out = vec![T::default(); view.id.len()];
    for (&id, &v) in view.id.iter().zip(values) {
        if let Some(slot) = out.get_mut(id as usize) {
            *slot = v;
        }
    }
    out
}

/// The (N, 2) array of a per-disc vector field, ordered by identity.
pub fn by_identity<'py, M: Model>(
    py: Python<'py>,
    sim: &Sim<'_, f64, M>,
    field: impl Fn(ParticleView<'_, f64>) -> &[[f64; 2]],
) -> PyResult<Bound<'py, PyAny>> {
    let p = sim.particles();
    Ok(pairs(py, &scatter(&p, field(p))))
}

/// The spins ordered by identity (zeros without rotation).
pub fn spins<'py, M: Model>(py: Python<'py>, sim: &Sim<'_, f64, M>) -> PyResult<Bound<'py, PyAny>> {
    let p = sim.particles();
    let w = if p.spin.is_empty() {
        vec![0.0; p.id.len()]
    } else {
        scatter(&p, p.spin)
    };
    Ok(w.into_pyarray(py).into_any())
}

/// 0..N as an array.
pub fn ids<'py, M: Model>(py: Python<'py>, sim: &Sim<'_, f64, M>) -> PyResult<Bound<'py, PyAny>> {
    let n = sim.particles().id.len() as u32;
    Ok((0..n).collect::<Vec<u32>>().into_pyarray(py).into_any())
}

/// The wall discs' positions.
pub fn walls<'py, M: Model>(py: Python<'py>, sim: &Sim<'_, f64, M>) -> PyResult<Bound<'py, PyAny>> {
    Ok(pairs(py, sim.wall_discs().0))
}

/// Kinetic and contact energies.
pub fn energy<'py, M: Model>(
    py: Python<'py>,
    sim: &Sim<'_, f64, M>,
) -> PyResult<Bound<'py, PyDict>> {
    let e = energies(sim);
    let d = PyDict::new(py);
    d.set_item("translational", e.translational)?;
    d.set_item("rotational", e.rotational)?;
    d.set_item("kinetic", e.total())?;
    d.set_item("contact", sim.contact_energy())?;
    Ok(d)
}

fn check_slabs(slabs: usize) -> PyResult<()> {
    if slabs == 0 || slabs > MAX_SLABS {
        return Err(PyValueError::new_err(format!(
            "slabs must be 1 to {MAX_SLABS}, got {slabs}"
        )));
    }
    Ok(())
}

/// Sets `names[c]` of `d` to the column `c` of `rows`.
fn columns<const C: usize>(
    d: &Bound<'_, PyDict>,
    names: [&str; C],
    rows: &[[f64; C]],
) -> PyResult<()> {
    for (c, name) in names.iter().enumerate() {
        let col: Vec<f64> = rows.iter().map(|r| r[c]).collect();
        d.set_item(*name, col.into_pyarray(d.py()))?;
    }
    Ok(())
}

/// One snapshot's profiles over `slabs` slabs.
pub fn profiles<'py, M: Model>(
    py: Python<'py>,
    sim: &Sim<'_, f64, M>,
    slabs: usize,
) -> PyResult<Bound<'py, PyDict>> {
    check_slabs(slabs)?;
    let mut buf = vec![0.0; ProfileSums::<f64>::buffer_len(slabs)];
    let mut sums = ProfileSums::from_buffer(&mut buf, slabs)
        .ok_or_else(|| PyValueError::new_err("profile buffer too short"))?;
    sums.accumulate(sim);
    let s = sim.scene();
    let rows: Vec<[f64; 7]> = (0..slabs)
        .map(|k| {
            let v = sums.slab(k, s.width, s.height, s.contact.diameter, s.inertia / s.mass);
            [v.y, v.nu, v.ux, v.uy, v.theta, v.omega, v.theta_rot]
        })
        .collect();
    let d = PyDict::new(py);
    columns(
        &d,
        ["y", "nu", "ux", "uy", "theta", "omega", "theta_rot"],
        &rows,
    )?;
    Ok(d)
}

/// One snapshot's pressure tensor over `slabs` slabs.
pub fn stress<'py, M: Model>(
    py: Python<'py>,
    sim: &Sim<'_, f64, M>,
    slabs: usize,
) -> PyResult<Bound<'py, PyDict>> {
    check_slabs(slabs)?;
    let mut buf = vec![0.0; StressSums::<f64>::buffer_len(slabs)];
    let mut sums = StressSums::from_buffer(&mut buf, slabs)
        .ok_or_else(|| PyValueError::new_err("stress buffer too short"))?;
    sums.accumulate(sim);
    let s = sim.scene();
    let slab: Vec<_> = (0..slabs)
        .map(|k| sums.slab(k, s.width, s.height, s.mass))
        .collect();
    let rows: Vec<[f64; 5]> = slab.iter().map(|v| [v.y, v.xx, v.xy, v.yx, v.yy]).collect();
    let kinetic: Vec<[f64; 3]> = slab.iter().map(|v| v.kinetic).collect();
    let d = PyDict::new(py);
    columns(&d, ["y", "xx", "xy", "yx", "yy"], &rows)?;
    let flat: Vec<f64> = kinetic.iter().flatten().copied().collect();
    let k = Array2::from_shape_vec((slabs, 3), flat)
        .map_err(|e| PyValueError::new_err(e.to_string()))?;
    d.set_item("kinetic", k.into_pyarray(py))?;
    Ok(d)
}

/// The touching pairs, by identity.
pub fn contacts<'py, M: Model>(
    py: Python<'py>,
    sim: &Sim<'_, f64, M>,
) -> PyResult<Bound<'py, PyDict>> {
    let p = sim.particles();
    let free = p.id.len();
    let identity = |slot: usize| if slot < free { p.id[slot] } else { slot as u32 };
    let (mut i, mut j) = (Vec::new(), Vec::new());
    let (mut branch, mut force) = (Vec::new(), Vec::new());
    let mut scalars: Vec<[f64; 4]> = Vec::new();
    sim.for_each_contact(|c| {
        i.push(identity(c.i));
        j.push(identity(c.j));
        branch.push(c.branch);
        force.push([c.force.fx, c.force.fy]);
        scalars.push([c.force.f_n, c.force.f_t, c.force.overlap, c.history]);
    });
    let d = PyDict::new(py);
    d.set_item("i", i.into_pyarray(py))?;
    d.set_item("j", j.into_pyarray(py))?;
    d.set_item("branch", pairs(py, &branch))?;
    d.set_item("force", pairs(py, &force))?;
    columns(&d, ["f_n", "f_t", "overlap", "u_t"], &scalars)?;
    Ok(d)
}

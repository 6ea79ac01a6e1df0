//! The relaxation PDE of thesis ch. 8 from Python: the x-averaged hydrodynamics (nu, u_x, u_y,
//! theta)(y, t) of the shear cell on a finite-volume grid with Johnson-Jackson walls, integrated
//! by the kernel's `theory::relax` (its module doc has the equations, the wall conditions and
//! the integrators), as `granshear relax` does from a uniform or measured start.

use granshear_kernel::theory::relax::{
    Channel, Full, Integrator, Model, Relax, RelaxError, Simplified, Walls,
};
use numpy::ndarray::Array2;
use numpy::{AllowTypeChange, IntoPyArray, PyArrayLike1};
use pyo3::exceptions::PyValueError;
use pyo3::prelude::*;
use pyo3::types::PyDict;

use crate::errors::{shown, TheoryError};
use crate::theory::{choice, coefficients_for, default_e};

/// Most output times a call records.
const MAX_OUTPUTS: f64 = 1e6;

/// What a relaxation run recorded.
struct Outcome {
    t: Vec<f64>,
    y: Vec<f64>,
    /// (nu, u_x, u_y, theta) of every cell at every output time, time-major.
    fields: [Vec<f64>; 4],
    steps: u64,
    evaluations: u64,
    mass_drift: f64,
}

/// The initial profiles and the run's parameters.
struct Run<'a> {
    start: [&'a [f64]; 4],
    channel: Channel<f64>,
    time: f64,
    every: f64,
    dt: Option<f64>,
    integrator: Integrator,
}

fn integrate<M: Model>(
    run: &Run<'_>,
    coeffs: granshear_kernel::theory::coeffs::Coefficients<f64>,
) -> Result<Outcome, String> {
    let n = run.channel.cells;
    let mut state = vec![0.0; 4 * n];
    let mut work = vec![0.0; Relax::<f64, M>::WORK_PER_CELL * n];
    let mut r = Relax::<f64, M>::new(run.channel, coeffs, &mut state, &mut work)
        .map_err(|e: RelaxError<f64>| e.to_string())?;
    let [nu, ux, uy, theta] = run.start;
    for k in 0..n {
        r.set_cell(k, nu[k], ux[k], uy[k], theta[k]);
    }
    r.check().map_err(|e| format!("initial state: {e}"))?;
    let mut out = Outcome {
        t: Vec::new(),
        y: (0..n).map(|k| r.y(k)).collect(),
        fields: Default::default(),
        steps: 0,
        evaluations: 0,
        mass_drift: 0.0,
    };
    let record = |r: &Relax<'_, f64, M>, out: &mut Outcome| {
        out.t.push(r.time());
        for k in 0..n {
            for (f, v) in out.fields.iter_mut().zip(r.cell(k)) {
                f.push(v);
            }
        }
    };
    record(&r, &mut out);
    let m0 = r.totals()[0];
    let outputs = (run.time / run.every).round().max(1.0) as u64;
    for j in 1..=outputs {
        let t_next = (j as f64 * run.every).min(run.time);
        while r.time() < t_next - 1e-12 * t_next.max(1.0) {
            let want = match (run.dt, run.integrator) {
                (Some(dt), _) => dt,
                (None, Integrator::Rk4) => 0.01,
                (None, _) => 0.9 * r.rkc_limit(),
            };
            let dt = want.min(t_next - r.time());
            out.evaluations += u64::from(r.step(dt, run.integrator).map_err(|e| e.to_string())?);
            out.steps += 1;
        }
        record(&r, &mut out);
    }
    out.mass_drift = (r.totals()[0] - m0) / m0;
    Ok(out)
}

/// Integrates the relaxation PDE (thesis ch. 8) from the cell profiles `nu`, `ux`, `theta`
/// (and `uy`, default zero; one value per cell, cells spanning the channel of height `height`
/// wall to wall) until `time`, recording every `every` (default: only the start and the end).
/// `dt` defaults to 0.01 for `"rk4"` and 0.9 of the stability limit for `"rkc"`. `walls`:
/// `"johnson-jackson"` (specularity `phi`, wall dissipation `big_phi`) or `"no-slip"`; `model`:
/// `"full"` or `"simplified"` (sec. 8.5). Returns a dict: `t` (T,), `y` (cells,), `nu`, `ux`,
/// `uy`, `theta` (T, cells), `steps`, `evaluations`, `mass_drift` (relative change of the
/// channel's mass, conserved to rounding). Raises `TheoryError` when a field leaves its
/// physical range or dt exceeds the stability limit.
#[pyfunction]
#[pyo3(signature = (nu, ux, theta, *, time, uy = None, every = None, dt = None, height = 180.0, e = None, set = "corrected", walls = "johnson-jackson", phi = 0.20, big_phi = 0.24, wall_speed = 1.0, model = "full", integrator = "rkc"))]
#[allow(clippy::too_many_arguments)]
fn relax<'py>(
    py: Python<'py>,
    nu: PyArrayLike1<'py, f64, AllowTypeChange>,
    ux: PyArrayLike1<'py, f64, AllowTypeChange>,
    theta: PyArrayLike1<'py, f64, AllowTypeChange>,
    time: f64,
    uy: Option<PyArrayLike1<'py, f64, AllowTypeChange>>,
    every: Option<f64>,
    dt: Option<f64>,
    height: f64,
    e: Option<f64>,
    set: &str,
    walls: &str,
    phi: f64,
    big_phi: f64,
    wall_speed: f64,
    model: &str,
    integrator: &str,
) -> PyResult<Bound<'py, PyDict>> {
    let (nu, ux, theta) = (
        nu.as_array().to_vec(),
        ux.as_array().to_vec(),
        theta.as_array().to_vec(),
    );
    let n = nu.len();
    let uy = match uy {
        Some(v) => v.as_array().to_vec(),
        None => vec![0.0; n],
    };
    if ux.len() != n || theta.len() != n || uy.len() != n {
        return Err(PyValueError::new_err(format!(
            "nu, ux, uy and theta must have one value per cell: lengths {}, {}, {}, {}",
            n,
            ux.len(),
            uy.len(),
            theta.len()
        )));
    }
    if !(time.is_finite() && time > 0.0) {
        return Err(PyValueError::new_err(format!(
            "time must be positive and finite, got {time}"
        )));
    }
    let every = every.unwrap_or(time);
    if !(every.is_finite() && every > 0.0 && time / every <= MAX_OUTPUTS) {
        return Err(PyValueError::new_err(format!(
            "every must be positive with at most {MAX_OUTPUTS:e} outputs, got {every}"
        )));
    }
    let walls = choice(
        "walls",
        walls,
        &[
            ("johnson-jackson", Walls::JohnsonJackson { phi, big_phi }),
            ("no-slip", Walls::NoSlipAdiabatic),
        ],
    )?;
    let integrator = choice(
        "integrator",
        integrator,
        &[("rkc", Integrator::Rkc), ("rk4", Integrator::Rk4)],
    )?;
    let full = choice("model", model, &[("full", true), ("simplified", false)])?;
    let coeffs = coefficients_for(default_e(e), set)?;
    let run = Run {
        start: [&nu, &ux, &uy, &theta],
        channel: Channel {
            height,
            cells: n,
            wall_speed,
            walls,
        },
        time,
        every,
        dt,
        integrator,
    };
    let out = if full {
        py.detach(|| integrate::<Full>(&run, coeffs))
    } else {
        py.detach(|| integrate::<Simplified>(&run, coeffs))
    }
    .map_err(shown::<TheoryError>)?;
    let d = PyDict::new(py);
    let times = out.t.len();
    d.set_item("t", out.t.into_pyarray(py))?;
    d.set_item("y", out.y.into_pyarray(py))?;
    for (name, f) in ["nu", "ux", "uy", "theta"].iter().zip(out.fields) {
        let a = Array2::from_shape_vec((times, n), f)
            .map_err(|err| PyValueError::new_err(err.to_string()))?;
        d.set_item(*name, a.into_pyarray(py))?;
    }
    d.set_item("steps", out.steps)?;
    d.set_item("evaluations", out.evaluations)?;
    d.set_item("mass_drift", out.mass_drift)?;
    Ok(d)
}

/// Adds `relax` to the module.
pub fn register(m: &Bound<'_, PyModule>) -> PyResult<()> {
    m.add_function(wrap_pyfunction!(relax, m)?)
}

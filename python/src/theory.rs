//! The kinetic theory of the sheared granular gas (thesis ch. 5-7) from Python: the
//! Jenkins-Richman transport coefficients in both sets (`"printed"`: table 5.1 and (5.50) as
//! the thesis prints them; `"corrected"`: derived from the 2D collision integrals,
//! docs/theory.md), the uniform shear state (7.1), the steady Couette solution of ch. 6 on a
//! grid (as `granshear steady` computes it), and the dispersion relation of sec. 7.3.2. The
//! relaxation PDE of ch. 8 is in [`crate::relax`].

use granshear_kernel::theory::coeffs::{
    check_density, e_eff as kernel_e_eff, CoefficientSet, Coefficients,
};
use granshear_kernel::theory::stability::dispersion::{
    most_unstable, spectrum, unstable_bands, Scan,
};
use granshear_kernel::theory::stability::{BaseState, Coefficients as Operator, Variant};
use granshear_kernel::theory::steady::{Couette, Method};
use granshear_kernel::theory::uniform::{critical_eps, UniformShear};
use numpy::ndarray::Array2;
use numpy::{AllowTypeChange, Complex64, IntoPyArray, PyArrayLike1};
use pyo3::exceptions::PyValueError;
use pyo3::prelude::*;
use pyo3::types::{PyDict, PyFloat, PyList};

use crate::errors::{shown, TheoryError};

/// Most grid points a theory function fills.
const MAX_POINTS: usize = 10_000_000;

/// The option named `value` among `options`, or a `ValueError` naming `what` and the valid
/// names.
pub fn choice<T: Copy>(what: &str, value: &str, options: &[(&str, T)]) -> PyResult<T> {
    options
        .iter()
        .find(|(name, _)| *name == value)
        .map(|&(_, v)| v)
        .ok_or_else(|| {
            let valid: Vec<String> = options.iter().map(|(n, _)| format!("{n:?}")).collect();
            PyValueError::new_err(format!(
                "unknown {what} {value:?}; valid: {}",
                valid.join(", ")
            ))
        })
}

/// The coefficient set named `set`.
pub fn coefficient_set(set: &str) -> PyResult<CoefficientSet> {
    choice(
        "coefficient set",
        set,
        &[
            ("corrected", CoefficientSet::Corrected),
            ("printed", CoefficientSet::Printed),
        ],
    )
}

/// The coefficients of `set` for restitution `e`.
pub fn coefficients_for(e: f64, set: &str) -> PyResult<Coefficients<f64>> {
    Coefficients::new(e, coefficient_set(set)?)
        .map_err(|err| shown::<TheoryError>(format!("e = {e}: {err}")))
}

/// The thesis's restitution with rotation folded in: e_eff(0.85, 0.2) = 0.798 (5.35).
pub fn default_e(e: Option<f64>) -> f64 {
    e.unwrap_or_else(|| kernel_e_eff(0.85, 0.2))
}

/// Effective normal restitution with rotation folded in to O(mu^2), Jenkins-Zhang 2D (5.35):
/// e_eff = e - mu + 2 (1 + e) mu^2.
#[pyfunction]
fn e_eff(e: f64, mu: f64) -> f64 {
    kernel_e_eff(e, mu)
}

/// The names of [`coefficients`]'s functions, in order.
const FUNCTIONS: [&str; 9] = [
    "g", "p", "dp", "eta", "mu", "kappa", "lambda", "chi0", "chi1",
];

/// The transport functions of table 5.1 at area fraction `nu` (a float, or an array of them)
/// for restitution `e`: a dict of `g`, `p`, `dp` (= dp/dnu), `eta`, `mu`, `kappa`, `lambda`,
/// `chi0`, `chi1`, floats for a float `nu`, arrays for an array.
#[pyfunction]
#[pyo3(signature = (nu, e, set = "corrected"))]
fn coefficients<'py>(
    py: Python<'py>,
    nu: &Bound<'py, PyAny>,
    e: f64,
    set: &str,
) -> PyResult<Bound<'py, PyDict>> {
    let c = coefficients_for(e, set)?;
    let row = |nu: f64| -> PyResult<[f64; 9]> {
        let nu =
            check_density(nu).map_err(|err| shown::<TheoryError>(format!("nu = {nu}: {err}")))?;
        let v = c.values(nu);
        Ok([
            v.g, v.p, v.dp, v.eta, v.mu, v.kappa, v.lambda, v.chi0, v.chi1,
        ])
    };
    let d = PyDict::new(py);
    if nu.is_instance_of::<PyFloat>() || nu.extract::<i64>().is_ok() {
        let values = row(nu.extract()?)?;
        for (name, v) in FUNCTIONS.iter().zip(values) {
            d.set_item(*name, v)?;
        }
        return Ok(d);
    }
    let nu: PyArrayLike1<'py, f64, AllowTypeChange> = nu.extract()?;
    let rows = nu
        .as_array()
        .iter()
        .map(|&x| row(x))
        .collect::<PyResult<Vec<_>>>()?;
    for (k, name) in FUNCTIONS.iter().enumerate() {
        let col: Vec<f64> = rows.iter().map(|r| r[k]).collect();
        d.set_item(*name, col.into_pyarray(py))?;
    }
    Ok(d)
}

/// The uniform shear state (7.1) at area fraction `nu` for restitution `e`, given either its
/// `shear_rate` or its temperature `theta`: a dict of `nu`, `shear_rate`, `theta`, `p_yy`,
/// `tau` (= P_xy) and `eps` = (tau / P_yy)^2, the critical eps of the steady problem.
#[pyfunction]
#[pyo3(signature = (nu, e, *, shear_rate = None, theta = None, set = "corrected"))]
fn uniform_shear<'py>(
    py: Python<'py>,
    nu: f64,
    e: f64,
    shear_rate: Option<f64>,
    theta: Option<f64>,
    set: &str,
) -> PyResult<Bound<'py, PyDict>> {
    let c = coefficients_for(e, set)?;
    let nu = check_density(nu).map_err(|err| shown::<TheoryError>(format!("nu = {nu}: {err}")))?;
    let u = match (shear_rate, theta) {
        (Some(a), None) => UniformShear::from_shear_rate(&c, nu, a),
        (None, Some(t)) => UniformShear::from_temperature(&c, nu, t),
        _ => {
            return Err(PyValueError::new_err(
                "give exactly one of shear_rate and theta",
            ))
        }
    };
    let d = PyDict::new(py);
    d.set_item("nu", u.nu)?;
    d.set_item("shear_rate", u.shear_rate)?;
    d.set_item("theta", u.theta)?;
    d.set_item("p_yy", u.p_yy)?;
    d.set_item("tau", u.tau)?;
    d.set_item("eps", critical_eps(&c, nu))?;
    Ok(d)
}

/// The steady Couette solution of thesis ch. 6 (as `granshear steady`): the channel of height
/// `height` with normal stress `p`, shear stress `tau` and mean area fraction `nu_bar`, for
/// restitution `e` (default e_eff(0.85, 0.2) = 0.798). The profile is returned on `y` (an
/// array in [-height/2, height/2]; default `points` equally spaced points wall to wall): a
/// dict of arrays `y`, `nu`, `theta`, `ux` and the floats `nu_centre`, `nu_wall`, `u_wall`,
/// `mean_residual` and `iterations`.
#[pyfunction]
#[pyo3(signature = (*, e = None, p = 0.10, tau = -0.0017, nu_bar = 0.12, height = 180.0, points = 181, y = None, set = "corrected", method = "quadrature"))]
#[pyo3(
    text_signature = "(*, e=None, p=0.1, tau=-0.0017, nu_bar=0.12, height=180.0, points=181, y=None, set='corrected', method='quadrature')"
)]
#[allow(clippy::too_many_arguments)]
fn steady<'py>(
    py: Python<'py>,
    e: Option<f64>,
    p: f64,
    tau: f64,
    nu_bar: f64,
    height: f64,
    points: usize,
    y: Option<PyArrayLike1<'py, f64, AllowTypeChange>>,
    set: &str,
    method: &str,
) -> PyResult<Bound<'py, PyDict>> {
    let e = default_e(e);
    let method = choice(
        "method",
        method,
        &[
            ("quadrature", Method::Quadrature),
            ("shooting", Method::Shooting),
        ],
    )?;
    let grid: Vec<f64> = match y {
        Some(y) => y.as_array().to_vec(),
        None => {
            if !(2..=MAX_POINTS).contains(&points) {
                return Err(PyValueError::new_err(format!(
                    "points must be 2 to {MAX_POINTS}, got {points}"
                )));
            }
            (0..points)
                .map(|k| -height / 2.0 + height * k as f64 / (points - 1) as f64)
                .collect()
        }
    };
    let prob =
        Couette::new(coefficients_for(e, set)?, p, tau, height).map_err(shown::<TheoryError>)?;
    let sol = py
        .detach(|| prob.solve(nu_bar, method, 1e-12))
        .map_err(|err| {
            shown::<TheoryError>(format!(
                "steady solution for e = {e}, p = {p}, tau = {tau}, nu_bar = {nu_bar}, height = {height}: {err}"
            ))
        })?;
    let n = grid.len();
    let (mut nu, mut theta, mut ux) = (vec![0.0; n], vec![0.0; n], vec![0.0; n]);
    prob.fill(&sol, &grid, &mut nu, &mut theta, &mut ux)
        .map_err(|err| shown::<TheoryError>(format!("the output grid y: {err}")))?;
    let d = PyDict::new(py);
    d.set_item("y", grid.into_pyarray(py))?;
    d.set_item("nu", nu.into_pyarray(py))?;
    d.set_item("theta", theta.into_pyarray(py))?;
    d.set_item("ux", ux.into_pyarray(py))?;
    d.set_item("nu_centre", sol.profile.nu0)?;
    d.set_item("nu_wall", sol.profile.nu_wall)?;
    d.set_item("u_wall", sol.profile.u_wall)?;
    d.set_item("mean_residual", sol.mean_residual)?;
    d.set_item("iterations", sol.iterations)?;
    Ok(d)
}

/// The normal modes of the uniform shear state (nu0, theta0) over k_y at fixed k_x (thesis
/// sec. 7.3.2; `granshear stability dispersion`): the eigenvalues sigma of L(k_x, k_y) at
/// `points` values of k_y from `ky_min` to `ky_max`. For k_x = 0 Re sigma is a growth rate;
/// otherwise these are the frozen eigenvalues. Returns a dict: `ky` (points,), `sigma`
/// (points, 4) complex, largest real part first, `residual` (the largest characteristic-
/// polynomial residual), `peak_ky`, `peak_growth` (the most unstable k_y, refined), `bands`
/// (a list of unstable (lo, hi) intervals) and the base state's `shear_rate`.
#[pyfunction]
#[pyo3(signature = (nu0, e, *, theta0 = 1.0, kx = 0.0, ky_min = 1e-3, ky_max = 2.0, points = 400, set = "corrected", variant = "derived"))]
#[allow(clippy::too_many_arguments)]
fn dispersion<'py>(
    py: Python<'py>,
    nu0: f64,
    e: f64,
    theta0: f64,
    kx: f64,
    ky_min: f64,
    ky_max: f64,
    points: u32,
    set: &str,
    variant: &str,
) -> PyResult<Bound<'py, PyDict>> {
    let variant = choice(
        "variant",
        variant,
        &[("derived", Variant::Derived), ("printed", Variant::Printed)],
    )?;
    if points as usize > MAX_POINTS {
        return Err(PyValueError::new_err(format!(
            "points must be at most {MAX_POINTS}"
        )));
    }
    let b = BaseState::new(nu0, e, theta0, coefficient_set(set)?).map_err(|err| {
        shown::<TheoryError>(format!(
            "uniform state nu0 = {nu0}, e = {e}, theta0 = {theta0}: {err}"
        ))
    })?;
    let c = Operator::new(&b, variant);
    let scan = Scan::new(ky_min, ky_max, points)
        .map_err(|err| shown::<PyValueError>(format!("ky_min/ky_max/points: {err}")))?;
    let computed = py.detach(|| -> Result<_, String> {
        let mut ky = Vec::with_capacity(points as usize);
        let mut sigma = Vec::with_capacity(4 * points as usize);
        let mut worst = 0.0f64;
        for i in 0..scan.points() {
            let k = scan.k(i);
            let s =
                spectrum(&c, kx, k).map_err(|err| format!("eigenvalues at k_y = {k}: {err}"))?;
            worst = worst.max(s.residual);
            ky.push(k);
            sigma.extend(s.values.iter().map(|v| Complex64::new(v.re, v.im)));
        }
        let bands = unstable_bands(&c, kx, &scan).map_err(|err| format!("band scan: {err}"))?;
        let peak = most_unstable(&c, kx, &scan).map_err(|err| format!("peak search: {err}"))?;
        let bands: Vec<(f64, f64)> = bands.bands.iter().map(|b| (b.lo, b.hi)).collect();
        Ok((ky, sigma, worst, bands, peak))
    });
    let (ky, sigma, worst, bands, peak) = computed.map_err(shown::<TheoryError>)?;
    let d = PyDict::new(py);
    let n = ky.len();
    d.set_item("ky", ky.into_pyarray(py))?;
    let sigma = Array2::from_shape_vec((n, 4), sigma)
        .map_err(|err| PyValueError::new_err(err.to_string()))?;
    d.set_item("sigma", sigma.into_pyarray(py))?;
    d.set_item("residual", worst)?;
    d.set_item("peak_ky", peak.ky)?;
    d.set_item("peak_growth", peak.growth)?;
    d.set_item("bands", PyList::new(py, bands)?)?;
    d.set_item("shear_rate", b.a)?;
    Ok(d)
}

/// Adds the theory functions to the module.
pub fn register(m: &Bound<'_, PyModule>) -> PyResult<()> {
    m.add_function(wrap_pyfunction!(e_eff, m)?)?;
    m.add_function(wrap_pyfunction!(coefficients, m)?)?;
    m.add_function(wrap_pyfunction!(uniform_shear, m)?)?;
    m.add_function(wrap_pyfunction!(steady, m)?)?;
    m.add_function(wrap_pyfunction!(dispersion, m)?)?;
    crate::relax::register(m)
}

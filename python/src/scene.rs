//! `granshear.Scene`: a checked scene, read by the host's scene reader (`granshear_io::scene`,
//! the same code as `granshear run`), so that a file gives the same state in Python and on the
//! command line.
//!
//! Keyword overrides are applied to the TOML text before it is read: each keyword names a key
//! of the scene file (`particles=300` sets `[particles] count`, `width=50` sets `[box] width`;
//! a dotted name such as `**{"contact.k_n": 2000.0}` sets any key), and the reader then checks
//! the result as it checks a file. Three pairs of keys exclude each other (`e` / `eta_n`,
//! `dt` / `dt_over_tc`, `duration` / `steps`): overriding one removes the other from the text;
//! switching `boundary` to `"lees-edwards"` removes the walls' `gamma` and `mass_ratio`.

use std::path::PathBuf;

use granshear_io::scene::{self, ModelKind, Resolved, THESIS_SHEAR};
use granshear_kernel::dem::{Boundary, Integrator};
use pyo3::exceptions::PyTypeError;
use pyo3::prelude::*;
use pyo3::types::{PyBool, PyDict, PyFloat, PyInt, PyString};

use crate::errors::{chain, SceneError};

/// The keyword names and the scene-file key each sets.
const KEYS: [(&str, &str, &str); 27] = [
    ("name", "", "name"),
    ("model", "", "model"),
    ("integrator", "", "integrator"),
    ("seed", "", "seed"),
    ("particles", "particles", "count"),
    ("diameter", "particles", "diameter"),
    ("mass", "particles", "mass"),
    ("inertia", "particles", "inertia"),
    ("temperature", "particles", "temperature"),
    ("width", "box", "width"),
    ("height", "box", "height"),
    ("boundary", "boundary", "kind"),
    ("speed", "boundary", "speed"),
    ("gamma", "boundary", "gamma"),
    ("mass_ratio", "boundary", "mass_ratio"),
    ("k_n", "contact", "k_n"),
    ("eta_n", "contact", "eta_n"),
    ("e", "contact", "e"),
    ("k_t", "contact", "k_t"),
    ("eta_t", "contact", "eta_t"),
    ("mu", "contact", "mu"),
    ("normal_force", "contact", "normal_force"),
    ("dt", "time", "dt"),
    ("dt_over_tc", "time", "dt_over_tc"),
    ("duration", "time", "duration"),
    ("steps", "time", "steps"),
    ("slabs", "output", "slabs"),
];

/// Keys with integer values (every other number is a float).
const INTEGER_KEYS: [&str; 6] = ["seed", "count", "steps", "slabs", "neighbours", "cells"];

/// Keys that exclude each other in a scene file.
const EXCLUSIVE: [(&str, &str); 3] = [("e", "eta_n"), ("dt", "dt_over_tc"), ("duration", "steps")];

/// Boundary keys that only walls have.
const WALL_ONLY: [&str; 2] = ["gamma", "mass_ratio"];

/// The (section, key) a keyword sets: an alias of [`KEYS`], a capacity key, or a dotted name.
fn key_of(word: &str) -> PyResult<(String, String)> {
    if let Some((section, key)) = word.split_once('.') {
        return Ok((section.to_owned(), key.to_owned()));
    }
    if let Some(&(_, s, k)) = KEYS.iter().find(|(w, _, _)| *w == word) {
        return Ok((s.to_owned(), k.to_owned()));
    }
    if matches!(word, "neighbours" | "cells") {
        return Ok(("capacity".to_owned(), word.to_owned()));
    }
    if let Some(rest) = [
        "energy_interval",
        "profile_interval",
        "profile_sample_interval",
        "dump_interval",
    ]
    .iter()
    .find(|k| **k == word)
    {
        return Ok(("output".to_owned(), (*rest).to_owned()));
    }
    let known: Vec<&str> = KEYS.iter().map(|(w, _, _)| *w).collect();
    Err(PyTypeError::new_err(format!(
        "unknown scene keyword {word:?}; valid: {}, neighbours, cells, energy_interval, \
         profile_interval, profile_sample_interval, dump_interval, or a dotted \"section.key\"",
        known.join(", ")
    )))
}

/// A Python value as the TOML value of `key`.
fn toml_value(key: &str, v: &Bound<'_, PyAny>) -> PyResult<toml::Value> {
    if v.is_instance_of::<PyBool>() {
        return Ok(toml::Value::Boolean(v.extract()?));
    }
    if v.is_instance_of::<PyInt>() {
        let i: i64 = v.extract()?;
        return Ok(if INTEGER_KEYS.contains(&key) {
            toml::Value::Integer(i)
        } else {
            toml::Value::Float(i as f64)
        });
    }
    if v.is_instance_of::<PyFloat>() {
        return Ok(toml::Value::Float(v.extract()?));
    }
    if v.is_instance_of::<PyString>() {
        return Ok(toml::Value::String(v.extract()?));
    }
    Err(PyTypeError::new_err(format!(
        "scene key {key}: expected a number or a string, got {}",
        v.get_type().name()?
    )))
}

/// `text` with the keyword overrides applied (the text itself when there are none).
fn apply(file: &str, text: &str, overrides: Option<&Bound<'_, PyDict>>) -> PyResult<String> {
    let Some(overrides) = overrides.filter(|d| !d.is_empty()) else {
        return Ok(text.to_owned());
    };
    let mut table: toml::Table = text.parse().map_err(|e: toml::de::Error| {
        SceneError::new_err(format!("{file}: {}", e.to_string().trim_end()))
    })?;
    let mut given: Vec<String> = Vec::new();
    for (word, value) in overrides.iter() {
        let word: String = word.extract()?;
        let (section, key) = key_of(&word)?;
        let value = toml_value(&key, &value)?;
        let target = if section.is_empty() {
            &mut table
        } else {
            let entry = table
                .entry(section.clone())
                .or_insert_with(|| toml::Value::Table(toml::Table::new()));
            match entry {
                toml::Value::Table(t) => t,
                _ => {
                    return Err(SceneError::new_err(format!(
                        "{file}: {section} is not a table, cannot set {section}.{key}"
                    )))
                }
            }
        };
        for (a, b) in EXCLUSIVE {
            let other = if key == a {
                b
            } else if key == b {
                a
            } else {
                continue;
            };
            if !given.iter().any(|g| g == other) {
                target.remove(other);
            }
        }
        target.insert(key.clone(), value);
        given.push(key);
    }
    // Keys only walls have go with a switch to Lees-Edwards, unless given with it.
    let to_lees_edwards = overrides.iter().any(|(k, v)| {
        k.extract::<String>()
            .is_ok_and(|k| k == "boundary" || k == "boundary.kind")
            && v.extract::<String>().is_ok_and(|v| v == "lees-edwards")
    });
    if let (true, Some(toml::Value::Table(b))) = (to_lees_edwards, table.get_mut("boundary")) {
        for key in WALL_ONLY {
            if !given.iter().any(|g| g == key) {
                b.remove(key);
            }
        }
    }
    Ok(table.to_string())
}

/// A checked scene: the scene file's every key with its default filled in, validated by the
/// scene reader and the kernel. Build it with `Scene.from_toml` or `Scene.thesis`.
#[pyclass(module = "granshear", frozen)]
#[derive(Clone)]
pub struct Scene {
    pub(crate) resolved: Resolved,
    /// The TOML text it was read from (after the overrides).
    text: String,
}

impl Scene {
    fn read(
        file: &str,
        text: &str,
        default_name: &str,
        overrides: Option<&Bound<'_, PyDict>>,
    ) -> PyResult<Self> {
        let text = apply(file, text, overrides)?;
        let resolved = scene::from_text(file, &text, default_name).map_err(chain::<SceneError>)?;
        Ok(Self { resolved, text })
    }

    /// The scene of a resolved scene (a checkpoint's).
    pub(crate) fn of(resolved: Resolved, text: String) -> Self {
        Self { resolved, text }
    }
}

#[pymethods]
impl Scene {
    /// Reads a scene file (a path, as `str` or `os.PathLike`) or TOML text (a `str` that holds
    /// `=` or a line break), with keyword overrides of its keys. Raises `SceneError` with the
    /// key, its line and the valid range for anything the reader refuses.
    #[staticmethod]
    #[pyo3(signature = (path_or_text, **overrides))]
    fn from_toml(
        path_or_text: &Bound<'_, PyAny>,
        overrides: Option<&Bound<'_, PyDict>>,
    ) -> PyResult<Self> {
        let text_given = match path_or_text.extract::<String>() {
            Ok(s) if s.contains('=') || s.contains('\n') => Some(s),
            _ => None,
        };
        if let Some(text) = text_given {
            return Self::read("<scene text>", &text, "scene", overrides);
        }
        let path: PathBuf = path_or_text.extract()?;
        let text = std::fs::read_to_string(&path).map_err(|e| {
            SceneError::new_err(format!("cannot read scene file {}: {e}", path.display()))
        })?;
        let stem = path
            .file_stem()
            .map(|s| s.to_string_lossy().into_owned())
            .unwrap_or_else(|| "scene".into());
        Self::read(&path.display().to_string(), &text, &stem, overrides)
    }

    /// The thesis's shear cell (`scenes/thesis-shear.toml`: 5,000 frictional discs in a
    /// 180 x 180 box between bumpy walls), with keyword overrides.
    #[staticmethod]
    #[pyo3(signature = (**overrides))]
    fn thesis(overrides: Option<&Bound<'_, PyDict>>) -> PyResult<Self> {
        Self::read("thesis-shear.toml", THESIS_SHEAR, "thesis-shear", overrides)
    }

    /// This scene with keyword overrides (the same keywords as `from_toml`).
    #[pyo3(signature = (**overrides))]
    fn replace(&self, overrides: Option<&Bound<'_, PyDict>>) -> PyResult<Self> {
        Self::read(
            &format!("scene {}", self.resolved.name),
            &self.text,
            &self.resolved.name,
            overrides,
        )
    }

    /// The resolved scene as TOML (every default filled in, plus a `[derived]` table), as
    /// `granshear run` writes it into a run's `scene.toml`.
    fn to_toml(&self) -> String {
        self.resolved.to_toml()
    }

    /// The scene's name.
    #[getter]
    fn name(&self) -> String {
        self.resolved.name.clone()
    }

    /// `"frictional"` or `"smooth"`.
    #[getter]
    fn model(&self) -> &'static str {
        model_name(self.resolved.model)
    }

    /// `"adams-bashforth-2"` or `"velocity-verlet"`.
    #[getter]
    fn integrator(&self) -> &'static str {
        match self.resolved.scene.integrator {
            Integrator::AdamsBashforth2 => "adams-bashforth-2",
            _ => "velocity-verlet",
        }
    }

    /// `"walls"` or `"lees-edwards"`.
    #[getter]
    fn boundary(&self) -> &'static str {
        match self.resolved.scene.boundary {
            Boundary::Walls(_) => "walls",
            Boundary::LeesEdwards { .. } => "lees-edwards",
        }
    }

    /// Wall speed U/2 (walls) or the Lees-Edwards image speed.
    #[getter]
    fn speed(&self) -> f64 {
        match self.resolved.scene.boundary {
            Boundary::Walls(w) => w.speed,
            Boundary::LeesEdwards { speed } => speed,
        }
    }

    /// Free discs N.
    #[getter]
    fn particles(&self) -> usize {
        self.resolved.scene.particles
    }

    /// Box width W (periodic in x).
    #[getter]
    fn width(&self) -> f64 {
        self.resolved.scene.width
    }

    /// Box height Delta (wall to wall, or the Lees-Edwards period).
    #[getter]
    fn height(&self) -> f64 {
        self.resolved.scene.height
    }

    /// Time step dt.
    #[getter]
    fn dt(&self) -> f64 {
        self.resolved.scene.dt
    }

    /// The particle-particle contact time t_c (thesis (3.25)), if the contact law has one.
    #[getter]
    fn contact_time(&self) -> Option<f64> {
        self.resolved.pair_contact().map(|c| c.t_c)
    }

    /// The particle-particle normal restitution e (thesis (3.26)), if the contact law has one.
    #[getter]
    fn restitution(&self) -> Option<f64> {
        self.resolved.pair_contact().map(|c| c.e)
    }

    /// Coulomb friction mu.
    #[getter]
    fn mu(&self) -> f64 {
        self.resolved.scene.contact.mu
    }

    /// Seed of the random initial state.
    #[getter]
    fn seed(&self) -> u64 {
        self.resolved.seed
    }

    /// Initial temperature theta = <|c|^2>.
    #[getter]
    fn temperature(&self) -> f64 {
        self.resolved.temperature
    }

    /// The run length of the file, in steps (`granshear run` runs this many).
    #[getter]
    fn steps(&self) -> u64 {
        self.resolved.length.steps(self.resolved.scene.dt)
    }

    /// Slabs of the file's profiles.
    #[getter]
    fn slabs(&self) -> usize {
        self.resolved.outputs.slabs
    }

    /// Area fraction N pi sigma^2 / 4 / (W Delta).
    #[getter]
    fn area_fraction(&self) -> f64 {
        self.resolved.area_fraction()
    }

    /// Neighbour-list entries per disc the storage holds.
    #[getter]
    fn neighbours(&self) -> usize {
        self.resolved.capacity.neighbours
    }

    /// Cells the storage holds.
    #[getter]
    fn cells(&self) -> usize {
        self.resolved.capacity.cells
    }

    fn __repr__(&self) -> String {
        let r = &self.resolved;
        format!(
            "Scene(name={:?}, model={:?}, particles={}, box={} x {}, boundary={:?}, dt={:e}, seed={})",
            r.name,
            model_name(r.model),
            r.scene.particles,
            r.scene.width,
            r.scene.height,
            self.boundary(),
            r.scene.dt,
            r.seed
        )
    }

    fn __eq__(&self, other: &Self) -> bool {
        self.resolved == other.resolved
    }
}

/// The model's name as scene files spell it.
pub fn model_name(m: ModelKind) -> &'static str {
    match m {
        ModelKind::Frictional => "frictional",
        ModelKind::Smooth => "smooth",
    }
}

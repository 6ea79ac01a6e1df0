//! Scene files: TOML in, a checked [`Resolved`] scene out, and the resolved scene written back
//! as TOML with every default filled in and the derived restitution and contact times.
//!
//! Reading has two stages. [`parse`] deserialises the file into [`SceneFile`] (every key
//! optional, unknown keys refused; each value keeps its position in the file, so later errors
//! can name the line). [`SceneFile::resolve`] fills in the defaults (the thesis's values, SPEC
//! sec. 1-3), derives eta_n from a target restitution `e` and dt from a fraction of the contact
//! time, and checks everything that can be checked before a run starts: signs and ranges,
//! whether the discs can be placed, whether dt resolves the contact, whether the capacity holds
//! the densest packing, and finally the kernel's own [`Scene::validate`] and [`Sim::new`]. Every
//! error names the file, the key, its line (or "default") and what would be valid.
//!
//! The format (every key, its default and range) is documented in the README, section "Scene
//! files".
//!
//! The files: `schema` (the tables as written), `resolve` (one function per table, in the
//! order above), `validation` (the checks across tables), `resolved` (the checked scene: its
//! memory, its meaning, written back as TOML), `errors` (a key's place, kernel errors told as
//! keys), `diff` (which keys differ between two scenes).

use std::ops::Range;
use std::path::Path;

use anyhow::{anyhow, bail, Context, Result};
use granshear_kernel::collision::normal::{eta_n_for, EndOfContact, NormalContact};
use granshear_kernel::dem::error::{InitError, SetupError};
use granshear_kernel::dem::params::ParamError;
use granshear_kernel::dem::{
    Boundary, Capacity, CapacityError, ContactParams, Frictional, Integrator, Model, NormalForce,
    Scene, Sim, Smooth, WallParams,
};
use serde::Serialize;
use toml::Spanned;

/// The default scene (thesis-shear), embedded so that `granshear` with no arguments runs from
/// any directory.
pub const THESIS_SHEAR: &str = include_str!("../../../scenes/thesis-shear.toml");

/// Random sequential addition of discs jams at an area fraction of about 0.547 (Feder 1980);
/// above this the kernel's placement would give up or take very long.
pub const MAX_PLACEABLE_AREA_FRACTION: f64 = 0.5;

/// The particle model, chosen once at the top of a run (the kernel's models are types).
#[derive(Clone, Copy, Debug, PartialEq, Eq, Serialize)]
#[serde(rename_all = "kebab-case")]
pub enum ModelKind {
    /// [`Frictional`]: rotation, tangential spring, Coulomb friction.
    Frictional,
    /// [`Smooth`]: no rotation, no tangential force.
    Smooth,
}

/// How long a run is.
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum Length {
    /// Simulated time units.
    Time(f64),
    /// Steps.
    Steps(u64),
}

impl Length {
    /// The number of steps at time step `dt`.
    pub fn steps(&self, dt: f64) -> u64 {
        match *self {
            Length::Steps(n) => n,
            Length::Time(t) => (t / dt).round().max(0.0) as u64,
        }
    }
}

/// Output intervals (simulated time).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Outputs {
    /// energy.csv row every this long.
    pub energy_interval: f64,
    /// profiles.csv block (averaged over the interval) every this long.
    pub profile_interval: f64,
    /// A snapshot enters the profile average every this long.
    pub profile_sample_interval: f64,
    /// Slabs of the profiles.
    pub slabs: usize,
    /// A dump frame every this long.
    pub dump_interval: f64,
}

/// A checked scene: the kernel's [`Scene`] plus everything a run needs.
#[derive(Clone, Debug, PartialEq)]
pub struct Resolved {
    /// Name (for folders and titles).
    pub name: String,
    /// The model.
    pub model: ModelKind,
    /// The kernel scene.
    pub scene: Scene<f64>,
    /// Seed of the kernel's generator.
    pub seed: u64,
    /// Initial temperature theta = <|c|^2>.
    pub temperature: f64,
    /// Run length.
    pub length: Length,
    /// Output intervals.
    pub outputs: Outputs,
    /// Storage capacity.
    pub capacity: Capacity,
}

/// Parses scene text (`file` names it in messages). Unknown keys and wrong types fail here,
/// with toml's line, column and the keys that would be valid.
pub fn parse(file: &str, text: &str) -> Result<SceneFile> {
    toml::from_str(text).map_err(|e| anyhow!("{file}: {}", e.to_string().trim_end()))
}

/// Reads, parses and resolves the scene file at `path`.
pub fn load(path: &Path) -> Result<Resolved> {
    let text = std::fs::read_to_string(path)
        .with_context(|| format!("cannot read scene file {}", path.display()))?;
    let name = path.display().to_string();
    let stem = path
        .file_stem()
        .map(|s| s.to_string_lossy().into_owned())
        .unwrap_or_else(|| "scene".into());
    parse(&name, &text)?.resolve(&name, &text, &stem)
}

/// Parses and resolves scene text.
pub fn from_text(file: &str, text: &str, default_name: &str) -> Result<Resolved> {
    parse(file, text)?.resolve(file, text, default_name)
}

/// [`from_text`] with the state's memory bounded by `max_state_bytes` instead of
/// [`MAX_STATE_BYTES`].
pub fn from_text_within(
    file: &str,
    text: &str,
    default_name: &str,
    max_state_bytes: u64,
) -> Result<Resolved> {
    parse(file, text)?.resolve_within(file, text, default_name, max_state_bytes)
}

/// The largest number of non-overlapping discs of diameter `sigma` whose centres can lie
/// within `cutoff` of a disc's centre: the discs then fit in a circle of radius
/// cutoff + sigma/2 at most at the hexagonal packing fraction pi / sqrt(12), minus the disc
/// itself. A bound, not exact (10 for the default cutoff 1.25).
pub fn max_neighbours(cutoff: f64, sigma: f64) -> usize {
    let r = cutoff + 0.5 * sigma;
    let hex = std::f64::consts::PI / 12f64.sqrt();
    ((r * r / (0.25 * sigma * sigma)) * hex).floor() as usize - 1
}

mod diff;
mod errors;
mod resolve;
mod resolved;
mod schema;
#[cfg(test)]
mod tests;
mod validation;

pub use diff::differences;
pub use errors::init_error;
use errors::{kernel_setup_error, Place};
pub use resolved::MAX_STATE_BYTES;
pub use schema::SceneFile;
use schema::*;

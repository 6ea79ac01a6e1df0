//! The scene file as written: the TOML tables and keys, every key optional and keeping its
//! place in the file ([`Spanned`]) so that later errors can name the line; unknown keys are
//! refused. The defaults and checks are in [`SceneFile::resolve`](super::SceneFile::resolve).

use serde::Deserialize;
use toml::Spanned;

pub(super) type S<T> = Option<Spanned<T>>;

/// A scene file as written: every key optional (defaults in [`SceneFile::resolve`]).
#[derive(Debug, Default, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct SceneFile {
    pub(super) name: S<String>,
    pub(super) model: S<String>,
    pub(super) integrator: S<String>,
    pub(super) seed: S<u64>,
    #[serde(default)]
    pub(super) particles: ParticlesFile,
    #[serde(default, rename = "box")]
    pub(super) box_: BoxFile,
    #[serde(default)]
    pub(super) boundary: BoundaryFile,
    #[serde(default)]
    pub(super) contact: ContactFile,
    #[serde(default)]
    pub(super) time: TimeFile,
    #[serde(default)]
    pub(super) output: OutputFile,
    #[serde(default)]
    pub(super) capacity: CapacityFile,
    /// Written by granshear into a run's scene.toml for the reader; ignored on input.
    #[serde(default)]
    #[allow(dead_code)]
    pub(super) derived: Option<toml::Table>,
}

#[derive(Debug, Default, Deserialize)]
#[serde(deny_unknown_fields)]
pub(super) struct ParticlesFile {
    pub(super) count: S<usize>,
    pub(super) diameter: S<f64>,
    pub(super) mass: S<f64>,
    pub(super) inertia: S<f64>,
    pub(super) temperature: S<f64>,
}

#[derive(Debug, Default, Deserialize)]
#[serde(deny_unknown_fields)]
pub(super) struct BoxFile {
    pub(super) width: S<f64>,
    pub(super) height: S<f64>,
}

#[derive(Debug, Default, Deserialize)]
#[serde(deny_unknown_fields)]
pub(super) struct BoundaryFile {
    pub(super) kind: S<String>,
    pub(super) speed: S<f64>,
    pub(super) gamma: S<f64>,
    pub(super) mass_ratio: S<f64>,
}

#[derive(Debug, Default, Deserialize)]
#[serde(deny_unknown_fields)]
pub(super) struct ContactFile {
    pub(super) k_n: S<f64>,
    pub(super) eta_n: S<f64>,
    pub(super) e: S<f64>,
    pub(super) k_t: S<f64>,
    pub(super) eta_t: S<f64>,
    pub(super) mu: S<f64>,
    pub(super) normal_force: S<String>,
}

#[derive(Debug, Default, Deserialize)]
#[serde(deny_unknown_fields)]
pub(super) struct TimeFile {
    pub(super) dt: S<f64>,
    pub(super) dt_over_tc: S<f64>,
    pub(super) duration: S<f64>,
    pub(super) steps: S<u64>,
}

#[derive(Debug, Default, Deserialize)]
#[serde(deny_unknown_fields)]
pub(super) struct OutputFile {
    pub(super) energy_interval: S<f64>,
    pub(super) profile_interval: S<f64>,
    pub(super) profile_sample_interval: S<f64>,
    pub(super) slabs: S<usize>,
    pub(super) dump_interval: S<f64>,
}

#[derive(Debug, Default, Deserialize)]
#[serde(deny_unknown_fields)]
pub(super) struct CapacityFile {
    pub(super) neighbours: S<usize>,
    pub(super) cells: S<usize>,
}

/// The value of an optional key, without its place.
pub(super) fn val<T: Clone>(v: &Option<Spanned<T>>) -> Option<T> {
    v.as_ref().map(|s| s.get_ref().clone())
}

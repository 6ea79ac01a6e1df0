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
use serde::{Deserialize, Serialize};
use toml::Spanned;

/// The default scene (thesis-shear), embedded so that `granshear` with no arguments runs from
/// any directory.
pub const THESIS_SHEAR: &str = include_str!("../../../scenes/thesis-shear.toml");

/// Random sequential addition of discs jams at an area fraction of about 0.547 (Feder 1980);
/// above this the kernel's placement would give up or take very long.
pub const MAX_PLACEABLE_AREA_FRACTION: f64 = 0.5;

type S<T> = Option<Spanned<T>>;

/// A scene file as written: every key optional (defaults in [`SceneFile::resolve`]).
#[derive(Debug, Default, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct SceneFile {
    name: S<String>,
    model: S<String>,
    integrator: S<String>,
    seed: S<u64>,
    #[serde(default)]
    particles: ParticlesFile,
    #[serde(default, rename = "box")]
    box_: BoxFile,
    #[serde(default)]
    boundary: BoundaryFile,
    #[serde(default)]
    contact: ContactFile,
    #[serde(default)]
    time: TimeFile,
    #[serde(default)]
    output: OutputFile,
    #[serde(default)]
    capacity: CapacityFile,
    /// Written by granshear into a run's scene.toml for the reader; ignored on input.
    #[serde(default)]
    #[allow(dead_code)]
    derived: Option<toml::Table>,
}

#[derive(Debug, Default, Deserialize)]
#[serde(deny_unknown_fields)]
struct ParticlesFile {
    count: S<usize>,
    diameter: S<f64>,
    mass: S<f64>,
    inertia: S<f64>,
    temperature: S<f64>,
}

#[derive(Debug, Default, Deserialize)]
#[serde(deny_unknown_fields)]
struct BoxFile {
    width: S<f64>,
    height: S<f64>,
}

#[derive(Debug, Default, Deserialize)]
#[serde(deny_unknown_fields)]
struct BoundaryFile {
    kind: S<String>,
    speed: S<f64>,
    gamma: S<f64>,
    mass_ratio: S<f64>,
}

#[derive(Debug, Default, Deserialize)]
#[serde(deny_unknown_fields)]
struct ContactFile {
    k_n: S<f64>,
    eta_n: S<f64>,
    e: S<f64>,
    k_t: S<f64>,
    eta_t: S<f64>,
    mu: S<f64>,
    normal_force: S<String>,
}

#[derive(Debug, Default, Deserialize)]
#[serde(deny_unknown_fields)]
struct TimeFile {
    dt: S<f64>,
    dt_over_tc: S<f64>,
    duration: S<f64>,
    steps: S<u64>,
}

#[derive(Debug, Default, Deserialize)]
#[serde(deny_unknown_fields)]
struct OutputFile {
    energy_interval: S<f64>,
    profile_interval: S<f64>,
    profile_sample_interval: S<f64>,
    slabs: S<usize>,
    dump_interval: S<f64>,
}

#[derive(Debug, Default, Deserialize)]
#[serde(deny_unknown_fields)]
struct CapacityFile {
    neighbours: S<usize>,
    cells: S<usize>,
}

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

fn val<T: Clone>(v: &Option<Spanned<T>>) -> Option<T> {
    v.as_ref().map(|s| s.get_ref().clone())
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

impl SceneFile {
    /// Fills in the defaults, derives eta_n and dt, and checks the scene (see the module docs).
    pub fn resolve(&self, file: &str, text: &str, default_name: &str) -> Result<Resolved> {
        self.resolve_within(file, text, default_name, MAX_STATE_BYTES)
    }

    /// [`resolve`](Self::resolve) with another bound on the state's memory than
    /// [`MAX_STATE_BYTES`] (the fuzz targets use a small one).
    pub fn resolve_within(
        &self,
        file: &str,
        text: &str,
        default_name: &str,
        max_state_bytes: u64,
    ) -> Result<Resolved> {
        let at = Place { file, text };
        let thesis = Scene::<f64>::thesis();
        let tc = ContactParams::<f64>::thesis();

        let name = val(&self.name).unwrap_or_else(|| default_name.to_string());
        if name.is_empty() || name.contains(['/', '\\']) {
            bail!(at.err(
                "name",
                &self.name,
                "",
                "must be a non-empty name without slashes"
            ));
        }
        let model = match val(&self.model).as_deref() {
            None | Some("frictional") => ModelKind::Frictional,
            Some("smooth") => ModelKind::Smooth,
            Some(_) => bail!(at.err(
                "model",
                &self.model,
                "frictional",
                "unknown model; valid: \"frictional\" (rotation and friction), \"smooth\" (no rotation, no tangential force)"
            )),
        };
        let integrator = match val(&self.integrator).as_deref() {
            None | Some("adams-bashforth-2") => Integrator::AdamsBashforth2,
            Some("velocity-verlet") => Integrator::VelocityVerlet,
            Some(_) => bail!(at.err(
                "integrator",
                &self.integrator,
                "adams-bashforth-2",
                "unknown integrator; valid: \"adams-bashforth-2\" (the thesis's), \"velocity-verlet\""
            )),
        };
        let seed = val(&self.seed).unwrap_or(1);

        // Numbers: finite, with a sign condition.
        let positive = |key: &str, v: &S<f64>, default: f64| -> Result<f64> {
            let x = val(v).unwrap_or(default);
            if !(x.is_finite() && x > 0.0) {
                bail!(at.err(key, v, &default.to_string(), "must be a finite number > 0"));
            }
            Ok(x)
        };
        let non_negative = |key: &str, v: &S<f64>, default: f64| -> Result<f64> {
            let x = val(v).unwrap_or(default);
            if !(x.is_finite() && x >= 0.0) {
                bail!(at.err(key, v, &default.to_string(), "must be a finite number >= 0"));
            }
            Ok(x)
        };

        let p = &self.particles;
        let count = val(&p.count).unwrap_or(thesis.particles);
        if count == 0 || count > 10_000_000 {
            bail!(at.err(
                "particles.count",
                &p.count,
                "5000",
                "must be between 1 and 10^7"
            ));
        }
        let diameter = positive("particles.diameter", &p.diameter, 1.0)?;
        let mass = positive("particles.mass", &p.mass, 1.0)?;
        let inertia_default = mass * diameter * diameter / 8.0;
        let inertia = positive("particles.inertia", &p.inertia, inertia_default)?;
        let temperature = non_negative("particles.temperature", &p.temperature, 1.0)?;

        let width = positive("box.width", &self.box_.width, thesis.width)?;
        let height = positive("box.height", &self.box_.height, thesis.height)?;

        let b = &self.boundary;
        let speed = non_negative("boundary.speed", &b.speed, 1.0)?;
        let boundary = match val(&b.kind).as_deref() {
            None | Some("walls") => {
                let w = WallParams::<f64>::thesis();
                Boundary::Walls(WallParams {
                    speed,
                    gamma: non_negative("boundary.gamma", &b.gamma, w.gamma)?,
                    mass_ratio: positive("boundary.mass_ratio", &b.mass_ratio, w.mass_ratio)?,
                })
            }
            Some("lees-edwards") => {
                for (key, v) in [("boundary.gamma", &b.gamma), ("boundary.mass_ratio", &b.mass_ratio)] {
                    if v.is_some() {
                        bail!(at.err(key, v, "", "only walls have this; remove it or use kind = \"walls\""));
                    }
                }
                Boundary::LeesEdwards { speed }
            }
            Some(_) => bail!(at.err(
                "boundary.kind",
                &b.kind,
                "walls",
                "unknown boundary; valid: \"walls\" (bumpy walls, thesis sec. 4.2), \"lees-edwards\" (sliding periodic images, sec. 9.2)"
            )),
        };

        let c = &self.contact;
        let k_n = positive("contact.k_n", &c.k_n, tc.k_n)?;
        let m_red = 0.5 * mass;
        let normal_force = match val(&c.normal_force).as_deref() {
            None | Some("linear") => NormalForce::Linear,
            Some("repulsive") => NormalForce::Repulsive,
            Some(_) => bail!(at.err(
                "contact.normal_force",
                &c.normal_force,
                "linear",
                "valid: \"linear\" (k_n delta - eta_n v_n, may pull at the end of a contact: the thesis's law), \"repulsive\" (clamped at zero)"
            )),
        };
        let eta_n = match (&c.eta_n, &c.e) {
            (Some(_), Some(_)) => bail!(at.err(
                "contact.e",
                &c.e,
                "",
                "give either contact.eta_n or contact.e (which derives eta_n), not both"
            )),
            (_, Some(_)) => {
                let e = val(&c.e).unwrap_or(1.0);
                if !(e > 0.0 && e <= 1.0) {
                    bail!(at.err(
                        "contact.e",
                        &c.e,
                        "",
                        "the target restitution must be in (0, 1]"
                    ));
                }
                // The kernel's inverse of (3.26), with the end of contact the normal-force law
                // implies (overlap zero for the linear law, force zero for the repulsive one).
                let end = match normal_force {
                    NormalForce::Linear => EndOfContact::OverlapZero,
                    NormalForce::Repulsive => EndOfContact::ForceZero,
                };
                eta_n_for(e, k_n, m_red, end).map_err(|err| {
                    anyhow!(at.err("contact.e", &c.e, "", &format!("no eta_n gives it: {err}")))
                })?
            }
            _ => non_negative("contact.eta_n", &c.eta_n, tc.eta_n)?,
        };
        let k_t = non_negative("contact.k_t", &c.k_t, k_n / 4.0)?;
        let eta_t = non_negative("contact.eta_t", &c.eta_t, eta_n / 2.0)?;
        let mu = non_negative("contact.mu", &c.mu, tc.mu)?;
        let contact = ContactParams {
            k_n,
            eta_n,
            k_t,
            eta_t,
            mu,
            diameter,
            normal_force,
        };
        if NormalContact::new(k_n, eta_n, m_red).is_err() {
            bail!(at.err(
                "contact.eta_n",
                &c.eta_n,
                &eta_n.to_string(),
                &format!(
                    "the contact is critically damped or overdamped (eta_n >= 2 sqrt(k_n M) = {:.4} with M = m/2): discs would not bounce",
                    2.0 * (k_n * m_red).sqrt()
                )
            ));
        }

        let mut scene = Scene {
            contact,
            mass,
            inertia,
            particles: count,
            width,
            height,
            boundary,
            integrator,
            dt: 1.0,
            skin: thesis.skin,
        };
        let t_c = scene.contact_time();
        let t = &self.time;
        scene.dt = match (&t.dt, &t.dt_over_tc) {
            (Some(_), Some(_)) => bail!(at.err(
                "time.dt_over_tc",
                &t.dt_over_tc,
                "",
                "give either time.dt or time.dt_over_tc, not both"
            )),
            (Some(_), None) => positive("time.dt", &t.dt, 0.0)?,
            (None, _) => positive("time.dt_over_tc", &t.dt_over_tc, 0.02)? * t_c,
        };
        if scene.dt > t_c / 10.0 {
            let (key, v) = if t.dt.is_some() {
                ("time.dt", &t.dt)
            } else {
                ("time.dt_over_tc", &t.dt_over_tc)
            };
            bail!(at.err(
                key,
                v,
                "0.02",
                &format!(
                    "dt = {:.4e} does not resolve the contact (t_c = {t_c:.4e}): it must be at most t_c / 10 = {:.4e} (time.dt_over_tc <= 0.1; 0.02 is usual)",
                    scene.dt,
                    t_c / 10.0
                )
            ));
        }
        let length = match (&t.duration, &t.steps) {
            (Some(_), Some(_)) => bail!(at.err(
                "time.steps",
                &t.steps,
                "",
                "give either time.duration or time.steps, not both"
            )),
            (_, Some(s)) => Length::Steps(*s.get_ref()),
            _ => Length::Time(positive("time.duration", &t.duration, 5000.0)?),
        };

        let o = &self.output;
        let outputs = Outputs {
            energy_interval: positive("output.energy_interval", &o.energy_interval, 1.0)?,
            profile_interval: positive("output.profile_interval", &o.profile_interval, 10.0)?,
            profile_sample_interval: positive(
                "output.profile_sample_interval",
                &o.profile_sample_interval,
                0.1,
            )?,
            slabs: val(&o.slabs).unwrap_or(180),
            dump_interval: positive("output.dump_interval", &o.dump_interval, 100.0)?,
        };
        if outputs.slabs == 0 || outputs.slabs > 100_000 {
            bail!(at.err(
                "output.slabs",
                &o.slabs,
                "180",
                "must be between 1 and 100000"
            ));
        }
        for (key, v, x) in [
            (
                "output.energy_interval",
                &o.energy_interval,
                outputs.energy_interval,
            ),
            (
                "output.profile_sample_interval",
                &o.profile_sample_interval,
                outputs.profile_sample_interval,
            ),
            (
                "output.dump_interval",
                &o.dump_interval,
                outputs.dump_interval,
            ),
        ] {
            if x < scene.dt {
                bail!(at.err(
                    key,
                    v,
                    "",
                    &format!("must be at least one time step dt = {:.4e}", scene.dt)
                ));
            }
        }
        if outputs.profile_interval < outputs.profile_sample_interval {
            bail!(at.err(
                "output.profile_interval",
                &o.profile_interval,
                "10",
                &format!(
                    "must be at least output.profile_sample_interval = {}",
                    outputs.profile_sample_interval
                )
            ));
        }

        // Can the discs be placed?
        let free_height = match boundary {
            Boundary::Walls(_) => height - 2.0 * diameter,
            Boundary::LeesEdwards { .. } => height,
        };
        let disc_area = count as f64 * std::f64::consts::PI * diameter * diameter / 4.0;
        let nu = disc_area / (width * free_height.max(0.0));
        if !(free_height > 0.0 && nu <= MAX_PLACEABLE_AREA_FRACTION) {
            bail!(at.err(
                "particles.count",
                &p.count,
                &count.to_string(),
                &format!(
                    "{count} discs of diameter {diameter} in the free region {width} x {free_height} (box minus the walls' reach) is an area fraction of {nu:.3}: random placement cannot reach it (keep it at most {MAX_PLACEABLE_AREA_FRACTION}; the jamming limit of random addition is about 0.547)"
                )
            ));
        }

        // Capacity.
        let cutoff = diameter + scene.skin;
        let bound = max_neighbours(cutoff, diameter);
        let neighbours = val(&self.capacity.neighbours).unwrap_or(24.max(2 * bound));
        if neighbours < bound {
            bail!(at.err(
                "capacity.neighbours",
                &self.capacity.neighbours,
                "24",
                &format!(
                    "too small: a disc can have up to {bound} neighbours within the cutoff {cutoff} (diameter + skin) in the densest packing, more when discs overlap; use at least {bound} (default 24)"
                )
            ));
        }
        let cells_needed =
            ((width / cutoff).floor().max(1.0) * (height / cutoff).floor().max(1.0)) as usize;
        let cells = val(&self.capacity.cells).unwrap_or(cells_needed);
        let capacity = Capacity::new(scene.discs(), neighbours, cells);

        let resolved = Resolved {
            name,
            model,
            scene,
            seed,
            temperature,
            length,
            outputs,
            capacity,
        };
        // The memory the state needs, before the kernel's checks allocate it.
        match resolved.model {
            ModelKind::Frictional => resolved.storage_within::<Frictional>(max_state_bytes),
            ModelKind::Smooth => resolved.storage_within::<Smooth>(max_state_bytes),
        }
        .with_context(|| format!("{file}: the scene is too large"))?;
        match resolved.wall_speed() {
            Err(why) => bail!(at.err("boundary.speed", &b.speed, "1", &why)),
            Ok(Some(warning)) => eprintln!(
                "warning: {}",
                at.err("boundary.speed", &b.speed, "1", &warning)
            ),
            Ok(None) => {}
        }
        if let Err(why) = resolved.hot_start() {
            bail!(at.err("particles.temperature", &p.temperature, "1", &why));
        }
        // The kernel's checks, mapped to keys.
        resolved
            .check_with_kernel()
            .map_err(|e| kernel_setup_error(&at, self, e, &resolved))?;
        Ok(resolved)
    }
}

mod diff;
mod errors;
mod resolved;
#[cfg(test)]
mod tests;

pub use diff::differences;
pub use errors::init_error;
use errors::{kernel_setup_error, Place};
pub use resolved::MAX_STATE_BYTES;

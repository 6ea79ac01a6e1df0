//! A resolved scene: the check against the kernel, what the contact law means (restitution,
//! contact times), and the scene written back as TOML.

use super::*;
use granshear_kernel::dem::storage::StorageSize;

/// The most memory the simulation state of one run may take (its two kernel buffers), in
/// bytes: 4 GiB, more than a million-disc shear cell needs and within the memory of the
/// machines this is meant for; a scene beyond it is refused before anything is allocated.
pub const MAX_STATE_BYTES: u64 = 4 << 30;

impl Resolved {
    /// The kernel's buffer sizes for model `M`, checked: no overflow, and at most
    /// [`MAX_STATE_BYTES`] in all (the message names the keys that set the size).
    pub fn storage<M: Model>(&self) -> anyhow::Result<StorageSize> {
        self.storage_within::<M>(MAX_STATE_BYTES)
    }

    /// [`storage`](Self::storage) with the bound `max_bytes` instead of [`MAX_STATE_BYTES`].
    pub fn storage_within<M: Model>(&self, max_bytes: u64) -> anyhow::Result<StorageSize> {
        let c = &self.capacity;
        let keys = format!(
            "particles.count = {} (+ wall discs: {} in all), capacity.neighbours = {}, capacity.cells = {}",
            self.scene.particles, c.particles, c.neighbours, c.cells
        );
        let size = c
            .try_storage::<M>()
            .map_err(|e| anyhow::anyhow!("{}: {keys}: {e}", self.name))?;
        let bytes = size.reals as u128 * 8 + size.indices as u128 * 4;
        if bytes > u128::from(max_bytes) {
            anyhow::bail!(
                "{}: {keys}: the simulation state would take {:.3} GiB, more than the limit of {} GiB",
                self.name,
                bytes as f64 / f64::from(1u32 << 30),
                max_bytes as f64 / f64::from(1u32 << 30)
            );
        }
        Ok(size)
    }

    /// `Err` naming `what` if the scene's contact law is not the linear one (whose restitution
    /// the kinetic theory takes).
    pub fn require_linear(&self, what: &str) -> anyhow::Result<()> {
        if self.law != Law::Linear {
            anyhow::bail!(
                "{}: {what} needs the linear contact law (its restitution is the kinetic theory's e); this scene has law = \"hertz\", whose e depends on the impact speed",
                self.name
            );
        }
        Ok(())
    }

    /// The kernel scene with the Hertz-Mindlin law, if that is the scene's law.
    pub fn hertz_scene(&self) -> Option<Scene<f64, HertzMindlin<f64>>> {
        match self.law {
            Law::Linear => None,
            Law::Hertz(h) => Some(self.scene.with_law(h)),
        }
    }

    pub(super) fn check_with_kernel(&self) -> Result<(), SetupError> {
        fn try_new<M: Model, L: ContactLaw<f64>>(
            r: &Resolved,
            scene: &Scene<f64, L>,
        ) -> Result<(), SetupError> {
            // Sim::new checks the scene against the capacity; the buffers it needs are sized
            // from the capacity, so this allocates what a run would.
            scene.validate()?;
            let size = r.capacity.try_storage::<M>()?;
            let mut reals = vec![0.0f64; size.reals];
            let mut idx = vec![0u32; size.indices];
            Sim::<f64, M, L>::new(scene, &r.capacity, &mut reals, &mut idx).map(|_| ())
        }
        match (self.model, self.hertz_scene()) {
            (ModelKind::Frictional, None) => try_new::<Frictional, _>(self, &self.scene),
            (ModelKind::Smooth, None) => try_new::<Smooth, _>(self, &self.scene),
            (ModelKind::Frictional, Some(h)) => try_new::<Frictional, _>(self, &h),
            (ModelKind::Smooth, Some(h)) => try_new::<Smooth, _>(self, &h),
        }
    }

    /// Whether the wall speed U can be resolved: `Err` (refused) if the wall moves more than
    /// half a diameter per step (|U| dt > sigma / 2), or if its bumps pass a disc in less
    /// than a contact time (sigma / U < t_c of a wall contact: the bumps no longer grip the
    /// gas, so the walls stop heating it); a warning if an impact at U compresses a contact by
    /// more than a tenth of a diameter (the undamped peak overlap U / omega_0 = U t_c / pi
    /// with omega_0 = pi / t_c, an upper estimate for the damped contact).
    pub fn wall_speed(&self) -> Result<Option<String>, String> {
        let s = &self.scene;
        let sigma = s.contact.diameter;
        let u = match s.boundary {
            Boundary::Walls(w) => w.speed,
            Boundary::LeesEdwards { speed } => speed,
        }
        .abs();
        if u.is_nan() || u * s.dt > 0.5 * sigma {
            return Err(format!(
                "the wall moves {:.3e} diameters per step (U dt / sigma, dt = {:.3e}); at most 0.5 can be resolved",
                u * s.dt / sigma,
                s.dt
            ));
        }
        let Some(t_c) = self.wall_contact().map(|c| c.t_c) else {
            return Ok(None);
        };
        if u > 0.0 && sigma / u < t_c {
            return Err(format!(
                "the wall bumps pass a disc in sigma / U = {:.4} time units, less than the contact time t_c = {t_c:.4} of a wall contact: the contacts cannot follow (keep U below sigma / t_c = {:.4})",
                sigma / u,
                sigma / t_c
            ));
        }
        let overlap = u * t_c / std::f64::consts::PI / sigma;
        Ok((overlap > 0.1).then(|| {
            format!(
                "impacts at the wall speed compress a contact by up to U t_c / pi = {overlap:.3} diameters (more than 0.1): the linear contact law is stretched; lower boundary.speed or raise contact.k_n"
            )
        }))
    }

    /// Whether the initial temperature can be resolved: the kernel refuses a start in which a
    /// disc moves more than half a diameter per step (`InitError::TooHot`), and this refuses
    /// the temperatures that make it possible at all: each velocity component is Gaussian with
    /// standard deviation s = sqrt(theta / 2m), and 8 s beyond the bound sigma / (2 dt) leaves
    /// a chance below 1e-7 (P(|z| > 8) = 1.2e-15 per component, 2 10^7 components at most) that
    /// an accepted scene fails at its start.
    pub fn hot_start(&self) -> Result<(), String> {
        let s = &self.scene;
        let sd = (self.temperature / (2.0 * s.mass)).sqrt();
        let v_max = 0.5 * s.contact.diameter / s.dt;
        if 8.0 * sd > v_max {
            return Err(format!(
                "the thermal speeds (standard deviation {sd:.3e} per component) reach half a diameter per step (sigma / (2 dt) = {v_max:.3e}) within 8 standard deviations: lower the temperature below {:.3e} or time.dt",
                2.0 * s.mass * (v_max / 8.0).powi(2)
            ));
        }
        Ok(())
    }

    /// Restitution and contact time of a particle pair (reduced mass m/2), for the linear law.
    pub fn pair_contact(&self) -> Option<NormalContact<f64>> {
        if self.law != Law::Linear {
            return None;
        }
        let c = &self.scene.contact;
        NormalContact::new(c.k_n, c.eta_n, 0.5 * self.scene.mass).ok()
    }

    /// Restitution and contact time against a wall disc (reduced mass ~m: the wall is heavy),
    /// for the linear law.
    pub fn wall_contact(&self) -> Option<NormalContact<f64>> {
        if self.law != Law::Linear {
            return None;
        }
        let c = &self.scene.contact;
        match self.scene.boundary {
            Boundary::Walls(w) => {
                let mw = w.mass_ratio * self.scene.mass * self.scene.wall_discs() as f64;
                let m_red = self.scene.mass * mw / (self.scene.mass + mw);
                NormalContact::new(c.k_n, c.eta_n, m_red).ok()
            }
            Boundary::LeesEdwards { .. } => None,
        }
    }

    /// Mean area fraction N (pi sigma^2/4) / (W Delta).
    pub fn area_fraction(&self) -> f64 {
        let s = &self.scene;
        s.particles as f64 * std::f64::consts::PI * s.contact.diameter.powi(2)
            / 4.0
            / (s.width * s.height)
    }

    /// The resolved scene as TOML: every key with its value (defaults filled in), which reads
    /// back to the same scene, plus a `[derived]` table (restitution, contact times, dt / t_c,
    /// area fraction, wall discs, steps) for the reader.
    pub fn to_toml(&self) -> String {
        let s = &self.scene;
        let c = &s.contact;
        let mut out = String::new();
        let mut line = |l: String| {
            out.push_str(&l);
            out.push('\n');
        };
        let model = match self.model {
            ModelKind::Frictional => "frictional",
            ModelKind::Smooth => "smooth",
        };
        let integrator = match s.integrator {
            Integrator::AdamsBashforth2 => "adams-bashforth-2",
            Integrator::VelocityVerlet => "velocity-verlet",
        };
        line("# The resolved scene: every default filled in, written by granshear.".into());
        line(format!("name = {:?}", self.name));
        line(format!("model = {model:?}"));
        line(format!("integrator = {integrator:?}"));
        line(format!("seed = {}", self.seed));
        line(String::new());
        line("[particles]".into());
        line(format!("count = {}", s.particles));
        line(format!("diameter = {:?}", c.diameter));
        line(format!("mass = {:?}", s.mass));
        line(format!("inertia = {:?}", s.inertia));
        line(format!("temperature = {:?}", self.temperature));
        line(String::new());
        line("[box]".into());
        line(format!("width = {:?}", s.width));
        line(format!("height = {:?}", s.height));
        line(String::new());
        line("[boundary]".into());
        match s.boundary {
            Boundary::Walls(w) => {
                line("kind = \"walls\"".into());
                line(format!("speed = {:?}", w.speed));
                line(format!("gamma = {:?}", w.gamma));
                line(format!("mass_ratio = {:?}", w.mass_ratio));
            }
            Boundary::LeesEdwards { speed } => {
                line("kind = \"lees-edwards\"".into());
                line(format!("speed = {speed:?}"));
            }
        }
        line(String::new());
        line("[contact]".into());
        match self.law {
            Law::Linear => {
                line(format!("k_n = {:?}", c.k_n));
                line(format!("eta_n = {:?}", c.eta_n));
                line(format!("k_t = {:?}", c.k_t));
                line(format!("eta_t = {:?}", c.eta_t));
                line(format!("mu = {:?}", c.mu));
                line(format!(
                    "normal_force = {:?}",
                    match c.normal_force {
                        NormalForce::Repulsive => "repulsive",
                        _ => "linear",
                    }
                ));
            }
            Law::Hertz(h) => {
                line("law = \"hertz\"".into());
                line(format!("k_n = {:?}", h.k_n));
                line(format!("eta_n = {:?}", h.eta_n));
                line(format!("k_t = {:?}", h.k_t));
                line(format!("eta_t = {:?}", h.eta_t));
                line(format!("mu = {:?}", h.mu));
                line(format!("impact_speed = {:?}", h.impact_speed));
            }
        }
        line(String::new());
        line("[time]".into());
        line(format!("dt = {:?}", s.dt));
        match self.length {
            Length::Time(t) => line(format!("duration = {t:?}")),
            Length::Steps(n) => line(format!("steps = {n}")),
        }
        line(String::new());
        let o = &self.outputs;
        line("[output]".into());
        line(format!("energy_interval = {:?}", o.energy_interval));
        line(format!("profile_interval = {:?}", o.profile_interval));
        line(format!(
            "profile_sample_interval = {:?}",
            o.profile_sample_interval
        ));
        line(format!("slabs = {}", o.slabs));
        line(format!("dump_interval = {:?}", o.dump_interval));
        line(String::new());
        line("[capacity]".into());
        line(format!("neighbours = {}", self.capacity.neighbours));
        line(format!("cells = {}", self.capacity.cells));
        line(String::new());
        line("# Derived, for the reader (ignored when read back).".into());
        line("[derived]".into());
        if let Some(p) = self.pair_contact() {
            line(format!(
                "e = {:?}  # particle-particle restitution exp(-pi a/b), (3.26)",
                p.e
            ));
            line(format!(
                "t_c = {:?}  # particle-particle contact time pi/b, (3.25)",
                p.t_c
            ));
            line(format!("dt_over_tc = {:?}", s.dt / p.t_c));
        }
        if let Some(h) = self.hertz_scene() {
            let t_c = h.contact_time();
            line(format!(
                "t_c = {t_c:?}  # undamped Hertz contact time of a particle pair at impact_speed"
            ));
            line(format!("dt_over_tc = {:?}", s.dt / t_c));
        }
        if let Some(w) = self.wall_contact() {
            line(format!(
                "e_wall = {:?}  # against a wall disc (reduced mass ~m)",
                w.e
            ));
            line(format!("t_c_wall = {:?}", w.t_c));
        }
        line(format!(
            "area_fraction = {:?}  # N pi sigma^2 / 4 / (W Delta)",
            self.area_fraction()
        ));
        line(format!("wall_discs = {}  # per wall", s.wall_discs()));
        line(format!("steps = {}", self.length.steps(s.dt)));
        out
    }
}

//! From the file to the checked scene, one table at a time: the top-level keys, `[particles]`
//! and `[box]` here, then [`boundary`], [`contact`] (eta_n from a target restitution, the
//! tangential spring), [`time`] (dt from a fraction of the contact time, and `[output]`'s
//! intervals) and [`capacity`]; the checks that need several tables are in
//! [`super::validation`]. The defaults are the thesis's values (SPEC sec. 1-3). The tables are
//! resolved in this order, so the first error a file has is the one reported.

use super::*;

mod boundary;
mod capacity;
mod contact;
mod time;

/// `[particles]`, resolved.
struct Particles {
    count: usize,
    diameter: f64,
    mass: f64,
    inertia: f64,
    temperature: f64,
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
        let (name, model, integrator, seed) = self.top_level(&at, default_name)?;
        let p = particles(&self.particles, &at, &thesis)?;
        let width = at.positive("box.width", &self.box_.width, thesis.width)?;
        let height = at.positive("box.height", &self.box_.height, thesis.height)?;
        let boundary = boundary::resolve(&self.boundary, &at)?;
        let contact = contact::resolve(&self.contact, &at, p.mass, p.diameter)?;
        let mut scene = Scene {
            contact,
            mass: p.mass,
            inertia: p.inertia,
            particles: p.count,
            width,
            height,
            boundary,
            integrator,
            dt: 1.0,
            skin: thesis.skin,
        };
        let length = time::resolve(&self.time, &at, &mut scene)?;
        let outputs = time::outputs(&self.output, &at, scene.dt)?;
        validation::placeable(&self.particles, &at, &scene)?;
        let capacity = capacity::resolve(&self.capacity, &at, &scene)?;
        let resolved = Resolved {
            name,
            model,
            scene,
            seed,
            temperature: p.temperature,
            length,
            outputs,
            capacity,
        };
        validation::check(self, &at, &resolved, max_state_bytes)?;
        Ok(resolved)
    }

    /// The top-level keys: `name`, `model`, `integrator`, `seed`.
    fn top_level(
        &self,
        at: &Place<'_>,
        default_name: &str,
    ) -> Result<(String, ModelKind, Integrator, u64)> {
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
        Ok((name, model, integrator, seed))
    }
}

/// `[particles]`: count, diameter, mass, moment of inertia (default m sigma^2 / 8, a uniform
/// disc), initial temperature.
fn particles(p: &ParticlesFile, at: &Place<'_>, thesis: &Scene<f64>) -> Result<Particles> {
    let count = val(&p.count).unwrap_or(thesis.particles);
    if count == 0 || count > 10_000_000 {
        bail!(at.err(
            "particles.count",
            &p.count,
            "5000",
            "must be between 1 and 10^7"
        ));
    }
    let diameter = at.positive("particles.diameter", &p.diameter, 1.0)?;
    let mass = at.positive("particles.mass", &p.mass, 1.0)?;
    let inertia_default = mass * diameter * diameter / 8.0;
    let inertia = at.positive("particles.inertia", &p.inertia, inertia_default)?;
    let temperature = at.non_negative("particles.temperature", &p.temperature, 1.0)?;
    Ok(Particles {
        count,
        diameter,
        mass,
        inertia,
        temperature,
    })
}

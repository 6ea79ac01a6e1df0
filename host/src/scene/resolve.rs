//! From the file to the checked scene: the defaults of every table (the thesis's values, SPEC
//! sec. 1-3), the derived eta_n and dt, and the checks in the order the module
//! [`crate::scene`] lists them.

use super::*;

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

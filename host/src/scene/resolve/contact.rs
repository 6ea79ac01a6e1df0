//! `[contact]`: the contact law (`law = "linear"`, the default, or `"hertz"`) and its
//! parameters; for the linear law eta_n derived from a target restitution by the kernel's
//! inverse of (3.26), and the check that the contact bounces.

use super::*;

/// `[contact]`: the law and its parameters for discs of `mass` and `diameter`. The linear
/// law's parameters (the thesis's for a Hertz-Mindlin scene) and the law.
pub(super) fn resolve(
    c: &ContactFile,
    at: &Place<'_>,
    mass: f64,
    diameter: f64,
) -> Result<(ContactParams<f64>, Law)> {
    match val(&c.law).as_deref() {
        None | Some("linear") => {
            if c.impact_speed.is_some() {
                bail!(at.err(
                    "contact.impact_speed",
                    &c.impact_speed,
                    "",
                    "only law = \"hertz\" has it (the linear law's contact time does not depend on the speed)"
                ));
            }
            Ok((linear(c, at, mass, diameter)?, Law::Linear))
        }
        Some("hertz") => {
            let linear = ContactParams {
                diameter,
                ..ContactParams::thesis()
            };
            Ok((linear, Law::Hertz(hertz(c, at, diameter)?)))
        }
        Some(_) => bail!(at.err(
            "contact.law",
            &c.law,
            "linear",
            "unknown contact law; valid: \"linear\" (the thesis's spring-dashpot), \"hertz\" (Hertz-Mindlin, as LAMMPS gran/hertz/history)"
        )),
    }
}

/// `law = "hertz"`: k_n, eta_n, k_t (LAMMPS's default 2 k_n / 7), eta_t (eta_n / 2), mu and the
/// impact speed the contact time refers to (defaults: `HertzParams::reference`). A target
/// restitution cannot be given: this law's e depends on the impact speed.
fn hertz(c: &ContactFile, at: &Place<'_>, diameter: f64) -> Result<HertzParams<f64>> {
    for (key, v) in [("contact.e", &c.e)] {
        if v.is_some() {
            bail!(at.err(key, v, "", "the Hertz-Mindlin law's restitution depends on the impact speed (docs/restitution.md); give contact.eta_n"));
        }
    }
    if c.normal_force.is_some() {
        bail!(at.err(
            "contact.normal_force",
            &c.normal_force,
            "",
            "only the linear law has it (Hertz-Mindlin's normal force is clamped at zero)"
        ));
    }
    let d = HertzParams::<f64>::reference();
    let k_n = at.positive("contact.k_n", &c.k_n, d.k_n)?;
    let eta_n = at.non_negative("contact.eta_n", &c.eta_n, d.eta_n)?;
    let p = HertzParams {
        k_n,
        eta_n,
        k_t: at.positive("contact.k_t", &c.k_t, k_n * 2.0 / 7.0)?,
        eta_t: at.non_negative("contact.eta_t", &c.eta_t, eta_n / 2.0)?,
        mu: at.non_negative("contact.mu", &c.mu, d.mu)?,
        diameter,
        impact_speed: at.positive("contact.impact_speed", &c.impact_speed, d.impact_speed)?,
    };
    HertzMindlin::new(&p).map_err(|e| anyhow!("{}: contact: {e}", at.file))?;
    Ok(p)
}

/// `law = "linear"`: the linear spring-dashpot (k_n, eta_n or a target restitution e, k_t,
/// eta_t, mu; SPEC sec. 2) and its normal-force law.
fn linear(c: &ContactFile, at: &Place<'_>, mass: f64, diameter: f64) -> Result<ContactParams<f64>> {
    let tc = ContactParams::<f64>::thesis();
    let k_n = at.positive("contact.k_n", &c.k_n, tc.k_n)?;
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
        _ => at.non_negative("contact.eta_n", &c.eta_n, tc.eta_n)?,
    };
    let k_t = at.non_negative("contact.k_t", &c.k_t, k_n / 4.0)?;
    let eta_t = at.non_negative("contact.eta_t", &c.eta_t, eta_n / 2.0)?;
    let mu = at.non_negative("contact.mu", &c.mu, tc.mu)?;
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
    Ok(contact)
}

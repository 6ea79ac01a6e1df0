//! `[contact]`: the contact law's parameters, eta_n derived from a target restitution by the
//! kernel's inverse of (3.26), and the check that the contact bounces.

use super::*;

/// `[contact]`: the linear spring-dashpot (k_n, eta_n or a target restitution e, k_t, eta_t,
/// mu; SPEC sec. 2) and its normal-force law, for discs of `mass` and `diameter`.
pub(super) fn resolve(
    c: &ContactFile,
    at: &Place<'_>,
    mass: f64,
    diameter: f64,
) -> Result<ContactParams<f64>> {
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

//! Contact statistics of a state (thesis sec. 6.2, table 6.1): how many discs touch, and whether
//! the contacts are binary collisions or part of many-body clusters.
//!
//! A contact is a touching pair of the current neighbour list ([`Sim::for_each_contact`]). Each
//! disc's coordination number z counts its contacts, with other particles and with wall discs.
//! A particle-particle contact is *binary* when neither disc has another contact (z_i = z_j = 1),
//! i.e. when the two discs form a connected component of the contact graph on their own; every
//! other contact belongs to a many-body cluster. The thesis reports, in the steady cluster, about
//! 1.0% of the particles in contact and 97.6% binary contacts (SPEC 3).

use super::contact::ContactLaw;
use super::model::Model;
use super::sim::Sim;
use super::storage::CapacityError;
use crate::Real;

/// The contact statistics of one state.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq)]
pub struct ContactStats {
    /// Touching particle-particle pairs.
    pub pairs: u32,
    /// Touching particle-wall pairs.
    pub wall_pairs: u32,
    /// Particles with at least one contact (with a particle or a wall disc).
    pub in_contact: u32,
    /// Particle-particle contacts whose discs have no other contact.
    pub binary: u32,
    /// Contacts (of either kind) at the Coulomb limit (always 0 for non-rotating models).
    pub sliding: u32,
}

/// The contact statistics of `sim`'s current state. `coordination` is scratch of at least one
/// entry per disc (particles and wall discs, [`Scene::discs`](super::Scene::discs)); shorter is a
/// [`CapacityError::Storage`].
pub fn contact_stats<R: Real, M: Model>(
    sim: &Sim<'_, R, M, impl ContactLaw<R>>,
    coordination: &mut [u32],
) -> Result<ContactStats, CapacityError> {
    let n = sim.scene().discs();
    let free = sim.scene().particles;
    let Some(z) = coordination.get_mut(..n) else {
        return Err(CapacityError::Storage {
            buffer: "coordination",
            needed: n,
            given: coordination.len(),
        });
    };
    z.fill(0);
    let mut stats = ContactStats::default();
    sim.for_each_contact(|c| {
        for k in [c.i, c.j] {
            if let Some(zk) = z.get_mut(k) {
                *zk += 1;
            }
        }
        if c.j < free {
            stats.pairs += 1;
        } else {
            stats.wall_pairs += 1;
        }
        if c.force.sliding {
            stats.sliding += 1;
        }
    });
    let z = &*z;
    sim.for_each_contact(|c| {
        if c.j < free && z.get(c.i) == Some(&1) && z.get(c.j) == Some(&1) {
            stats.binary += 1;
        }
    });
    stats.in_contact = z[..free.min(n)].iter().filter(|&&k| k > 0).count() as u32;
    Ok(stats)
}

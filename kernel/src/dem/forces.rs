//! The pair loop: the contact law over the neighbour list, accumulating forces and torques and
//! updating each entry's tangential history, followed by the integrator's pass over the free
//! discs (module [`integrate`](super::integrate), "Passes"). One monomorphic loop per
//! (boundary, model, contact law, scheme).
//!
//! The loop runs over the list's entries in order, flat (each entry knows its row, `owner`), so
//! that the rows' varying lengths cost no branches. Summation order (pinned by the golden hashes):
//! every disc's force and torque are accumulated from zero in list order, each entry (i, j)
//! adding its force to i and subtracting it from j; since j > i, disc i first receives the
//! entries of rows k < i (as partner) and then those of its own row.

use super::boundary::Images;
use super::contact::{ContactForce, ContactLaw, PairKinematics};
use super::integrate::{Discs, Update};
use super::model::Model;
use crate::Real;

/// The neighbour list the loop walks: entry p is the pair (owner[p], partner[p]).
pub(crate) struct Rows<'s, R> {
    pub owner: &'s [u32],
    pub partner: &'s [u32],
    /// One tangential history per entry (empty for non-rotating models).
    pub history: &'s mut [R],
}

/// Read access to the discs' kinematics (spin empty for non-rotating models).
#[derive(Clone, Copy, Debug)]
pub(crate) struct Kinematics<'s, R> {
    pub pos: &'s [[R; 2]],
    pub vel: &'s [[R; 2]],
    pub spin: &'s [R],
}

impl<R: Real> Kinematics<'_, R> {
    /// The velocity and spin of disc i (spin zero for non-rotating models).
    #[inline(always)]
    fn motion<M: Model>(&self, i: usize) -> ([R; 2], R) {
        let spin = if M::ROTATION { self.spin[i] } else { R::ZERO };
        (self.vel[i], spin)
    }
}

/// The contact of a listed pair (i, j) with its history entry (`None` for non-rotating models)
/// and its branch vector x_i - x_j: `None` if they do not touch, and then the history is reset.
/// Only the positions are read unless the pair touches (most listed pairs do not).
#[inline(always)]
#[allow(clippy::too_many_arguments)]
pub(crate) fn pair_contact<R: Real, I: Images<R>, M: Model, L: ContactLaw<R>>(
    law: &L,
    images: &I,
    dt: R,
    i: usize,
    j: usize,
    discs: &Kinematics<'_, R>,
    history: Option<&mut R>,
) -> Option<(ContactForce<R>, [R; 2])> {
    let sigma = L::diameter(law.params());
    let d2 = sigma * sigma;
    let ([xi, yi], [xj, yj]) = (discs.pos[i], discs.pos[j]);
    let (dx, dy, dvx_image) = images.image(xi - xj, yi - yj, R::ZERO);
    if !(dx * dx + dy * dy < d2) {
        if let Some(h) = history {
            *h = R::ZERO;
        }
        return None;
    }
    let (([vxi, vyi], spin_i), ([vxj, vyj], spin_j)) = (discs.motion::<M>(i), discs.motion::<M>(j));
    let k = PairKinematics {
        dx,
        dy,
        dvx: vxi - vxj + dvx_image,
        dvy: vyi - vyj,
        spin_sum: spin_i + spin_j,
    };
    let u_t = history.as_deref().copied().unwrap_or(R::ZERO);
    let c = law.force::<M>(&k, u_t, dt)?;
    if let Some(h) = history {
        *h = c.u_t;
    }
    Some((c, [dx, dy]))
}

/// What the loop reports.
#[derive(Clone, Copy, Debug, Default)]
pub(crate) struct Sweep<R> {
    /// Touching pairs.
    pub touching: u32,
    /// Largest squared displacement of a free disc.
    pub max_d2: R,
    /// Largest displacement of a wall (module [`walls`](super::walls)).
    pub walls_moved: R,
}

/// Runs the pair loop over the list's entries and then finishes the free discs with `update`;
/// wall discs (index >= free) keep their accumulated force for the walls. `images` gives the
/// minimum image at the current time, `wrap` puts moved discs back into the box (at the new
/// time). Invariant (from the list build): owners and partners are < n = pos.len(), and
/// `owner`, `partner` (and for rotating models `history`) have the same length.
#[allow(clippy::too_many_arguments)]
pub(crate) fn sweep<R: Real, I: Images<R>, M: Model, L: ContactLaw<R>, U: Update<R>>(
    law: &L,
    images: &I,
    wrap: &I,
    dt: R,
    free: usize,
    rows: Rows<'_, R>,
    d: &mut Discs<'_, R>,
    update: U,
) -> Sweep<R> {
    let mut out = Sweep::<R>::default();
    let n = d.pos.len();
    let d = &mut d.cut(n, M::ROTATION);
    let discs = Kinematics {
        pos: &*d.pos,
        vel: &*d.vel,
        spin: &*d.spin,
    };
    let (force, torque) = (&mut *d.force, &mut *d.torque);
    let mut entry = |i: u32, j: u32, history: Option<&mut R>| {
        let (i, j) = (i as usize, j as usize);
        if let Some((c, _)) = pair_contact::<R, I, M, L>(law, images, dt, i, j, &discs, history) {
            out.touching += 1;
            let [fxi, fyi] = force[i];
            force[i] = [fxi + c.fx, fyi + c.fy];
            let [fxj, fyj] = force[j];
            force[j] = [fxj - c.fx, fyj - c.fy];
            if M::ROTATION {
                torque[i] += c.torque;
                torque[j] += c.torque;
            }
        }
    };
    let pairs = rows.owner.iter().zip(rows.partner);
    if M::ROTATION {
        for ((&i, &j), h) in pairs.zip(rows.history.iter_mut()) {
            entry(i, j, Some(h));
        }
    } else {
        for (&i, &j) in pairs {
            entry(i, j, None);
        }
    }
    out.max_d2 = update.finish_all::<I, M>(d, free, wrap);
    out
}

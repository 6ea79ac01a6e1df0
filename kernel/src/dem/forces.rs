//! The pair loop: the contact law over the neighbour list, accumulating forces and torques and
//! updating each entry's tangential history. One monomorphic loop per (boundary, model).

use super::boundary::Images;
use super::contact::{contact, PairKinematics};
use super::model::Model;
use super::params::ContactLaw;
use crate::Real;

/// The arrays the pair loop reads and writes (all of length n, spin/torque/history empty for
/// non-rotating models).
pub(crate) struct PairArrays<'s, R> {
    pub x: &'s [R],
    pub y: &'s [R],
    pub vx: &'s [R],
    pub vy: &'s [R],
    pub spin: &'s [R],
    pub fx: &'s mut [R],
    pub fy: &'s mut [R],
    pub torque: &'s mut [R],
    pub start: &'s [u32],
    pub partner: &'s [u32],
    pub history: &'s mut [R],
}

/// Adds the contact forces of every listed pair to `fx`, `fy` (and `torque`), which the caller
/// zeroed; returns the number of touching pairs. Invariant (from the list build): every partner
/// index is below n and every row lies inside `partner`.
pub(crate) fn accumulate<R: Real, I: Images<R>, M: Model>(
    law: &ContactLaw<R>,
    images: &I,
    dt: R,
    a: PairArrays<'_, R>,
) -> u32 {
    let mut touching = 0u32;
    let n = a.x.len();
    for i in 0..n {
        let (xi, yi, vxi, vyi) = (a.x[i], a.y[i], a.vx[i], a.vy[i]);
        let wi = if M::ROTATION { a.spin[i] } else { R::ZERO };
        let (mut fxi, mut fyi, mut ti) = (R::ZERO, R::ZERO, R::ZERO);
        let row = a.start[i] as usize..a.start[i + 1] as usize;
        for p in row {
            let j = a.partner[p] as usize;
            let (dx, dy, dvx) = images.image(xi - a.x[j], yi - a.y[j], vxi - a.vx[j]);
            let k = PairKinematics {
                dx,
                dy,
                dvx,
                dvy: vyi - a.vy[j],
                spin_sum: if M::ROTATION { wi + a.spin[j] } else { R::ZERO },
            };
            let u_t = if M::ROTATION { a.history[p] } else { R::ZERO };
            match contact::<R, M>(law, &k, u_t, dt) {
                Some(c) => {
                    touching += 1;
                    fxi += c.fx;
                    fyi += c.fy;
                    a.fx[j] -= c.fx;
                    a.fy[j] -= c.fy;
                    if M::ROTATION {
                        ti += c.torque;
                        a.torque[j] += c.torque;
                        a.history[p] = c.u_t;
                    }
                }
                None => {
                    if M::ROTATION {
                        a.history[p] = R::ZERO;
                    }
                }
            }
        }
        a.fx[i] += fxi;
        a.fy[i] += fyi;
        if M::ROTATION {
            a.torque[i] += ti;
        }
    }
    touching
}

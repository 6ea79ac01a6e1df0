//! The two phases of the parallel step (module doc of [`super`]): the crossing pairs of a
//! strip, and a strip's own pair loop and integration.

use core::marker::PhantomData;

use super::Job;
use crate::dem::boundary::Images;
use crate::dem::contact::ContactLaw;
use crate::dem::forces::{pair_contact, Kinematics, Sweep};
use crate::dem::integrate::{Discs, Update};
use crate::dem::model::Model;
use crate::dem::walls::{drift_with_walls, WallPass};
use crate::Real;

/// Phase 1: a run of crossing pairs, whose entries are `entries` (in list order); `history`
/// holds the histories of the list entries from `first_entry` on, which include them.
///
/// Jobs sit side by side in an array and run on different cores: each is aligned to its own
/// cache lines (128 bytes: a line and its prefetched pair), so one job's writes to itself do not
/// evict the next job's fields from another core's cache.
#[repr(align(128))]
pub(crate) struct CrossJob<'s, R, I, M, L> {
    pub law: &'s L,
    pub images: I,
    pub dt: R,
    pub discs: Kinematics<'s, R>,
    pub owner: &'s [u32],
    pub partner: &'s [u32],
    pub entries: &'s [u32],
    pub first_entry: usize,
    pub history: &'s mut [R],
    pub force: &'s mut [[R; 3]],
    pub touch: &'s mut [u32],
    pub touching: u32,
    pub model: PhantomData<M>,
}

impl<R: Real, I: Images<R> + Send, M: Model, L: ContactLaw<R>> Job for CrossJob<'_, R, I, M, L> {
    fn run(&mut self) {
        let slots = self.force.iter_mut().zip(self.touch.iter_mut());
        for (&p, (force, touch)) in self.entries.iter().zip(slots) {
            let p = p as usize;
            let (Some(&i), Some(&j)) = (self.owner.get(p), self.partner.get(p)) else {
                continue;
            };
            let history = if M::ROTATION {
                self.history.get_mut(p.wrapping_sub(self.first_entry))
            } else {
                None
            };
            let contact = pair_contact::<R, I, M, L>(
                self.law,
                &self.images,
                self.dt,
                i as usize,
                j as usize,
                &self.discs,
                history,
            );
            *touch = u32::from(contact.is_some());
            if let Some((c, _)) = contact {
                self.touching += 1;
                *force = [c.fx, c.fy, c.torque];
            }
        }
    }
}

/// The forces that reach a strip from phase 1: all crossing slots (`force`, `touch`), the
/// [disc, slot] pairs the strip's discs receive (sorted), and the strip's own outgoing slots
/// (in list order).
#[derive(Clone, Copy)]
pub(crate) struct Crossing<'s, R> {
    pub force: &'s [[R; 3]],
    pub touch: &'s [u32],
    pub incoming: &'s [[u32; 2]],
    /// The strip's first outgoing slot.
    pub outgoing: usize,
}

/// Phase 2: strip discs `first..first + discs.len()` (the first `free` of them particles), the
/// list entries of their rows (`owner`, `partner`, `history`), and the crossing forces. Aligned
/// like [`CrossJob`].
#[repr(align(128))]
pub(crate) struct StripJob<'s, R, I, M, L, U> {
    pub law: &'s L,
    pub images: I,
    pub wrap: I,
    pub dt: R,
    pub first: u32,
    pub free: usize,
    pub discs: Discs<'s, R>,
    pub owner: &'s [u32],
    pub partner: &'s [u32],
    pub history: &'s mut [R],
    pub crossing: Crossing<'s, R>,
    pub update: U,
    /// The walls' pass (the last strip, which holds the wall discs after its `free` particles).
    pub walls: Option<WallPass<R>>,
    pub out: Sweep<R>,
    pub model: PhantomData<M>,
}

impl<R: Real, I: Images<R> + Send, M: Model, L: ContactLaw<R>, U: Update<R> + Send> Job
    for StripJob<'_, R, I, M, L, U>
{
    fn run(&mut self) {
        let n = self.discs.pos.len();
        let d = &mut self.discs.cut(n, M::ROTATION);
        let x = self.crossing;
        // The crossing forces received, first (they come first in the serial order).
        for &[j, c] in x.incoming {
            let (k, c) = (j.wrapping_sub(self.first) as usize, c as usize);
            if x.touch.get(c) != Some(&1) {
                continue;
            }
            let (Some(&[fx, fy, t]), Some(f)) = (x.force.get(c), d.force.get_mut(k)) else {
                continue;
            };
            *f = [f[0] - fx, f[1] - fy];
            if M::ROTATION {
                if let Some(torque) = d.torque.get_mut(k) {
                    *torque += t;
                }
            }
        }
        let discs = Kinematics {
            pos: &*d.pos,
            vel: &*d.vel,
            spin: &*d.spin,
        };
        let (force, torque) = (&mut *d.force, &mut *d.torque);
        let (first, len) = (self.first, n as u32);
        let (law, images, dt) = (self.law, self.images, self.dt);
        let images = &images;
        let mut out = Sweep::<R>::default();
        let mut slot = x.outgoing;
        let mut entry = |i: u32, j: u32, history: Option<&mut R>| {
            let il = i.wrapping_sub(first) as usize;
            let jl = j.wrapping_sub(first);
            if jl < len {
                let jl = jl as usize;
                let Some((c, _)) =
                    pair_contact::<R, I, M, L>(law, images, dt, il, jl, &discs, history)
                else {
                    return;
                };
                out.touching += 1;
                let [fxi, fyi] = force[il];
                force[il] = [fxi + c.fx, fyi + c.fy];
                let [fxj, fyj] = force[jl];
                force[jl] = [fxj - c.fx, fyj - c.fy];
                if M::ROTATION {
                    torque[il] += c.torque;
                    torque[jl] += c.torque;
                }
            } else {
                let c = slot;
                slot += 1;
                if x.touch.get(c) != Some(&1) {
                    return;
                }
                let Some(&[fx, fy, t]) = x.force.get(c) else {
                    return;
                };
                let [fxi, fyi] = force[il];
                force[il] = [fxi + fx, fyi + fy];
                if M::ROTATION {
                    torque[il] += t;
                }
            }
        };
        let pairs = self.owner.iter().zip(self.partner);
        if M::ROTATION {
            for ((&i, &j), h) in pairs.zip(self.history.iter_mut()) {
                entry(i, j, Some(h));
            }
        } else {
            for (&i, &j) in pairs {
                entry(i, j, None);
            }
        }
        out.max_d2 = self.update.finish_all::<I, M>(d, self.free, &self.wrap);
        if let Some(walls) = &mut self.walls {
            walls.run(d, self.free, M::ROTATION);
        }
        self.out = out;
    }
}

/// Velocity Verlet's drift (`walls::drift_with_walls`) of one strip's `free` particles, and in the
/// last strip's job the walls' drift (its wall discs follow its particles).
pub(crate) struct DriftJob<'s, R, W, M> {
    pub discs: Discs<'s, R>,
    pub free: usize,
    /// (dt, dt/m, dt/I).
    pub coefficients: (R, R, R),
    pub wrap: W,
    pub walls: Option<WallPass<R>>,
    pub max_d2: R,
    pub model: PhantomData<M>,
}

impl<R: Real, W: Images<R> + Send, M: Model> Job for DriftJob<'_, R, W, M> {
    fn run(&mut self) {
        self.max_d2 = drift_with_walls::<R, W, M>(
            &mut self.discs,
            self.free,
            self.coefficients,
            &self.wrap,
            self.walls.as_mut(),
        );
    }
}

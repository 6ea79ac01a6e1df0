//! Thread-parallel steps whose results are bit-identical to the serial step, for any number of
//! threads.
//!
//! The kernel has no threads; it splits a step into independent jobs and the caller's
//! [`Executor`] runs them (the host uses a thread pool). A step is then two phases:
//!
//! 1. pair jobs (rows of the neighbour list, split by pair count): each listed pair's contact
//!    force, torque and new tangential history, into a per-pair array;
//! 2. disc jobs (the free discs, split by count): each disc's total force, summed in exactly the
//!    serial pair loop's order (the contributions of rows k < i as partner, in increasing k,
//!    subtracted from zero, plus the sum of its own row), then the integrator's finish.
//!
//! Every pair and every disc is computed by the same code in the same order whatever the split,
//! so the state after a step does not depend on the number of jobs or threads, and equals the
//! serial [`Sim::step`](super::sim::Sim::step) bit for bit (pinned by the tests). Phase 2 needs,
//! per disc, the list of pairs it is a partner in: an incoming list, rebuilt (a counting sort,
//! O(pairs)) whenever the neighbour list is.

use super::boundary::Images;
use super::contact::ContactLaw;
use super::forces::{pair_contact, Kinematics};
use super::integrate::{Discs, Update};
use super::model::Model;
use super::storage::{Capacity, CapacityError, StorageSize};
use crate::Real;

/// The most jobs a phase is split into.
pub const MAX_JOBS: usize = 64;

/// A piece of work that may run on any thread.
pub trait Job: Send {
    /// Does the work.
    fn run(&mut self);
}

/// Runs jobs, in any order and possibly concurrently, and returns when all are done.
pub trait Executor {
    /// Runs every job of `jobs`.
    fn run<J: Job>(&self, jobs: &mut [J]);
}

/// The executor that runs jobs one after another on the calling thread.
#[derive(Clone, Copy, Debug, Default)]
pub struct InOrder;

impl Executor for InOrder {
    fn run<J: Job>(&self, jobs: &mut [J]) {
        for job in jobs {
            job.run();
        }
    }
}

/// Storage of the parallel step, carved from two caller buffers like the simulation's.
#[derive(Debug)]
pub struct Parallel<'a, R> {
    pub(crate) pair_force: &'a mut [[R; 3]],
    pub(crate) in_start: &'a mut [u32],
    pub(crate) in_pair: &'a mut [u32],
    /// The neighbour-list rebuild the incoming list was made for.
    pub(crate) built_for: Option<u64>,
    pub(crate) jobs: usize,
}

impl<'a, R: Real> Parallel<'a, R> {
    /// The buffer sizes for a capacity: 3 reals per list entry; n + 1 + entries indices.
    pub fn storage(cap: &Capacity) -> StorageSize {
        StorageSize {
            reals: 3 * cap.pairs(),
            indices: cap.particles + 1 + cap.pairs(),
        }
    }

    /// Carves the buffers; each phase is split into `jobs` jobs (clamped to 1..=[`MAX_JOBS`]).
    /// The split does not change the results.
    pub fn new(
        cap: &Capacity,
        reals: &'a mut [R],
        indices: &'a mut [u32],
        jobs: usize,
    ) -> Result<Self, CapacityError> {
        let size = Self::storage(cap);
        if reals.len() < size.reals {
            return Err(CapacityError::Storage {
                buffer: "parallel reals",
                needed: size.reals,
                given: reals.len(),
            });
        }
        if indices.len() < size.indices {
            return Err(CapacityError::Storage {
                buffer: "parallel indices",
                needed: size.indices,
                given: indices.len(),
            });
        }
        let (in_start, in_pair) = indices.split_at_mut(cap.particles + 1);
        Ok(Self {
            pair_force: reals[..size.reals].as_chunks_mut::<3>().0,
            in_start,
            in_pair,
            built_for: None,
            jobs: jobs.clamp(1, MAX_JOBS),
        })
    }
}

/// Builds the incoming list: for each disc, the entries p (in increasing order) whose partner it
/// is. `start`, `partner` are the neighbour list's rows (n + 1 starts).
pub(crate) fn build_incoming(
    start: &[u32],
    partner: &[u32],
    in_start: &mut [u32],
    in_pair: &mut [u32],
) {
    let n = start.len() - 1;
    let pairs = start[n] as usize;
    let in_start = &mut in_start[..=n];
    in_start.fill(0);
    for &j in &partner[..pairs] {
        in_start[j as usize] += 1;
    }
    let mut begin = 0;
    for s in in_start[..n].iter_mut() {
        let count = *s;
        *s = begin;
        begin += count;
    }
    for (p, &j) in partner[..pairs].iter().enumerate() {
        let slot = &mut in_start[j as usize];
        in_pair[*slot as usize] = p as u32;
        *slot += 1;
    }
    for k in (1..=n).rev() {
        in_start[k] = in_start[k - 1];
    }
    in_start[0] = 0;
}

/// Phase 1: the contacts of rows `rows` (entries `first..` of the list).
pub(crate) struct PairJob<'s, R, I, M, L> {
    pub law: &'s L,
    pub images: I,
    pub dt: R,
    pub pos: &'s [[R; 2]],
    pub vel: &'s [[R; 2]],
    pub spin: &'s [R],
    pub start: &'s [u32],
    pub partner: &'s [u32],
    pub rows: core::ops::Range<usize>,
    pub first: usize,
    pub history: &'s mut [R],
    pub out: &'s mut [[R; 3]],
    pub touching: u32,
    pub model: core::marker::PhantomData<M>,
}

impl<R: Real, I: Images<R> + Send, M: Model, L: ContactLaw<R>> Job for PairJob<'_, R, I, M, L> {
    fn run(&mut self) {
        for i in self.rows.clone() {
            let discs = Kinematics {
                pos: self.pos,
                vel: self.vel,
                spin: self.spin,
            };
            for p in self.start[i] as usize..self.start[i + 1] as usize {
                let j = self.partner[p] as usize;
                let local = p - self.first;
                let history = self.history.get_mut(local);
                let force = match pair_contact::<R, I, M, L>(
                    self.law,
                    &self.images,
                    self.dt,
                    i,
                    j,
                    &discs,
                    history,
                ) {
                    Some((c, _)) => {
                        self.touching += 1;
                        [c.fx, c.fy, c.torque]
                    }
                    None => [R::ZERO; 3],
                };
                if let Some(slot) = self.out.get_mut(local) {
                    *slot = force;
                }
            }
        }
    }
}

/// Phase 2: the free discs `first..first + discs.len()`.
pub(crate) struct DiscJob<'s, R, U, W, M> {
    pub discs: Discs<'s, R>,
    pub first: usize,
    pub update: U,
    pub wrap: W,
    pub start: &'s [u32],
    pub in_start: &'s [u32],
    pub in_pair: &'s [u32],
    pub pair_force: &'s [[R; 3]],
    pub max_d2: R,
    pub model: core::marker::PhantomData<M>,
}

/// A disc's total force and torque from the per-pair forces, in the serial loop's order: from
/// zero, the entries of rows k < i (as partner, subtracted) and then those of its own row
/// (added), in list order.
#[inline(always)]
pub(crate) fn gathered<R: Real>(
    i: usize,
    start: &[u32],
    in_start: &[u32],
    in_pair: &[u32],
    pair_force: &[[R; 3]],
) -> ([R; 2], R) {
    let (mut fx, mut fy, mut t) = (R::ZERO, R::ZERO, R::ZERO);
    for &p in &in_pair[in_start[i] as usize..in_start[i + 1] as usize] {
        let [px, py, pt] = pair_force[p as usize];
        fx -= px;
        fy -= py;
        t += pt;
    }
    for &[px, py, pt] in &pair_force[start[i] as usize..start[i + 1] as usize] {
        fx += px;
        fy += py;
        t += pt;
    }
    ([fx, fy], t)
}

impl<R: Real, U: Update<R> + Send, W: Images<R> + Send, M: Model> Job for DiscJob<'_, R, U, W, M> {
    fn run(&mut self) {
        let n = self.discs.pos.len();
        let d = &mut self.discs.cut(n, M::ROTATION);
        for k in 0..n {
            let (f, t) = gathered(
                self.first + k,
                self.start,
                self.in_start,
                self.in_pair,
                self.pair_force,
            );
            let t = if M::ROTATION { t } else { R::ZERO };
            let moved = self.update.finish::<W, M>(k, f, t, d, &self.wrap);
            self.max_d2 = self.max_d2.max(moved);
        }
    }
}

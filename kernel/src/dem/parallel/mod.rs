//! Thread-parallel steps whose results are bit-identical to the serial step, for any number of
//! threads.
//!
//! The kernel has no threads; it splits a step into independent jobs and the caller's
//! [`Executor`] runs them (the host uses a pool of spinning workers). The free discs are in cell
//! order (rows of cells, bottom to top), so a contiguous range of disc indices is a horizontal
//! band of the cell: a *strip*. Each job owns one strip, the rows of the neighbour list that
//! start in it, their tangential histories and its discs' accumulators. A pair (i, j), j > i,
//! is *internal* if j lies in i's strip and *crossing* if j lies in a later strip (the wall
//! discs, stored last, belong to the last strip). A step is then two phases:
//!
//! 1. crossing jobs (module `jobs`): the crossing pairs, shared evenly among the jobs, their
//!    forces into a small array (few pairs: those within a cutoff of a strip boundary, and the
//!    lower wall's; more where a boundary runs through a dense cluster);
//! 2. strip jobs: each strip's discs start from zero with the crossing forces they receive (in
//!    list order), then the serial pair loop runs over the strip's rows (internal pairs computed,
//!    crossing ones taken from phase 1), then the integrator finishes the strip's discs; the
//!    last strip's job, which holds the wall discs, then runs the walls' pass (module
//!    `walls`: their F_ex, their motion, their discs placed), so that it is no serial tail.
//!
//! Why the result is the serial step's, bit for bit, for every strip count: the serial loop
//! accumulates each disc's force from zero in list order (module `forces`). The entries that
//! reach disc j as partner from earlier strips are crossing and come before every entry of j's
//! own strip in that order (rows are in index order), so phase 2's order (crossing first, in list
//! order, then the strip's own entries in list order) *is* the serial order; every pair force is
//! computed by the same function from the same state. No sum depends on the split, so the split
//! may be chosen freely: it is balanced by work (list entries plus discs) at every rebuild, and
//! if the crossing pairs exceed the capacity given for them, fewer strips are used (down to one,
//! which has none).
//!
//! Velocity Verlet's drift before the pair loop is split by the same strips (the walls' drift in
//! the last one). The neighbour-list
//! rebuild is split the same way (module `build`): each job searches the
//! neighbours of a range of discs into that range's own part of the partner array (a row never
//! exceeds its capacity, so ranges cannot collide), the parts are then moved together in order,
//! and the tangential histories are carried over row range by row range; the cell of each disc
//! and the reorder's gathers are split into chunks of discs (module `chunks`).

pub(crate) mod build;
mod chunks;
mod jobs;
mod plan;

pub(crate) use chunks::for_chunks;
pub(crate) use jobs::{CrossJob, Crossing, DriftJob, StripJob};

use super::contact::ContactLaw;
use super::scene::Scene;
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
    /// Force and torque of each crossing pair (slots in list order).
    pub(crate) cross_force: &'a mut [[R; 3]],
    /// Whether each crossing pair touches (1) or not (0).
    pub(crate) cross_touch: &'a mut [u32],
    /// The list entry of each crossing slot.
    pub(crate) cross_entry: &'a mut [u32],
    /// The crossing slots as received: [disc, slot] sorted (by disc, then slot).
    pub(crate) incoming: &'a mut [[u32; 2]],
    /// The current split: strip t is discs `bound[t]..bound[t + 1]`, its crossing slots
    /// `slot_bound[t]..slot_bound[t + 1]`, the slots it receives `in_bound[t]..in_bound[t + 1]`
    /// of `incoming`.
    pub(crate) bound: [u32; MAX_JOBS + 1],
    pub(crate) slot_bound: [u32; MAX_JOBS + 1],
    pub(crate) in_bound: [u32; MAX_JOBS + 1],
    /// Strips of the current split (<= jobs).
    pub(crate) strips: usize,
    /// The neighbour-list rebuild the split was made for.
    pub(crate) built_for: Option<u64>,
    /// Jobs asked for.
    pub(crate) jobs: usize,
}

impl<'a, R: Real> Parallel<'a, R> {
    /// The buffer sizes for a capacity and room for `cross` crossing pairs: 3 reals per
    /// crossing slot; 4 indices. The crossing pairs of a split into k strips
    /// number about (k - 1) x 3 x (box width / sigma) x (list entries per disc) plus the lower
    /// wall's contacts; with too little room the step uses fewer strips (same results, less
    /// parallel); [`room_for`](Self::room_for) gives twice that estimate for a scene.
    pub fn storage(cap: &Capacity, cross: usize) -> StorageSize {
        let cross = cross.min(cap.pairs());
        StorageSize {
            reals: 3 * cross,
            indices: 4 * cross,
        }
    }

    /// Room for the crossing pairs of a split of `scene` into `jobs` strips: twice the estimate
    /// of [`storage`](Self::storage) at the densest packing (1.16 discs per sigma^2, 4 entries per
    /// row, within 2 cutoffs of each boundary; 4 entries per wall disc), plus 64.
    pub fn room_for<L: ContactLaw<R>>(scene: &Scene<R, L>, jobs: usize) -> usize {
        let width = (scene.width / scene.diameter()).to_f64();
        let width = if width.is_finite() && width > 0.0 {
            width.min(1e9) as usize + 1
        } else {
            0
        };
        let boundaries = jobs.clamp(1, MAX_JOBS) - 1;
        let per_boundary = width.saturating_mul(24);
        boundaries
            .saturating_mul(per_boundary)
            .saturating_add(scene.wall_discs().saturating_mul(8))
            .saturating_add(64)
    }

    /// Carves the buffers (sized by [`storage`](Self::storage) with the same `cross`); each
    /// phase is split into `jobs` jobs (clamped to 1..=[`MAX_JOBS`]). The split does not change
    /// the results.
    pub fn new(
        cap: &Capacity,
        cross: usize,
        reals: &'a mut [R],
        indices: &'a mut [u32],
        jobs: usize,
    ) -> Result<Self, CapacityError> {
        let size = Self::storage(cap, cross);
        let cross = cross.min(cap.pairs());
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
        let (cross_touch, rest) = indices.split_at_mut(cross);
        let (cross_entry, rest) = rest.split_at_mut(cross);
        Ok(Self {
            cross_force: reals[..size.reals].as_chunks_mut::<3>().0,
            cross_touch,
            cross_entry,
            incoming: rest[..2 * cross].as_chunks_mut::<2>().0,
            bound: [0; MAX_JOBS + 1],
            slot_bound: [0; MAX_JOBS + 1],
            in_bound: [0; MAX_JOBS + 1],
            strips: 1,
            built_for: None,
            jobs: jobs.clamp(1, MAX_JOBS),
        })
    }

    /// The number of jobs each phase is split into.
    pub fn jobs(&self) -> usize {
        self.jobs
    }

    /// The strips of the current split (fewer than [`jobs`](Self::jobs) when the crossing
    /// pairs of more strips would not fit, or the scene is small); 0 before the first step.
    pub fn strips(&self) -> usize {
        if self.built_for.is_some() {
            self.strips
        } else {
            0
        }
    }
}

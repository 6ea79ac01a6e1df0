//! The simulation pipeline: one [`Sim::step`] runs, in a fixed order, the neighbour-list check
//! (and rebuild), the pair loop, the integrator, the walls and the seams.
//!
//! Files: `step` (the step of each integrator), `phases` (the force computation split into
//! jobs for [`Sim::step_parallel`]), `rebuild` (the neighbour list's rebuild and the reorder of
//! the discs into cell order), `contacts` (the touching pairs at the current state), `init`
//! (placing discs, [`Sim::randomize`]) and `resume` ([`Sim::resume`] and its validation).
//!
//! Storage order: indices 0..N are the free discs, then the lower wall's discs, then the upper
//! wall's (walls only). Wall discs are integrated with their wall, never as particles.
//!
//! Invariants the hot loops rely on (established by [`Sim::new`] and the rebuild, and checked by
//! [`Sim::resume`] for buffers from outside): every neighbour-list row lies inside the partner
//! array; every entry is a pair (i, j) of disc indices with i < j, i a free disc, and knows its
//! row (`owner`); all per-disc arrays have the same length n (spin arrays empty for
//! non-rotating models).

use core::marker::PhantomData;

use super::boundary::{wrap, Boundary, Images, LeesEdwards, PeriodicX, WallParams, WallState};
use super::cells::Grid;
use super::contact::ContactForce;
use super::contact::{ContactLaw, LinearSpringDashpot};
use super::error::{InitError, SetupError, StepError};
use super::forces::{pair_contact, sweep, Kinematics, Rows, Sweep};
use super::integrate::{AdamsBashforth2, Discs, StoreForce, Update, VerletCorrect};
use super::model::Model;
use super::neighbours::{CellLists, ListRef, Search};
use super::parallel::build::{build_list, carry_all, BinJob};
use super::parallel::{
    for_chunks, CrossJob, Crossing, DriftJob, Executor, InOrder, Parallel, StripJob, MAX_JOBS,
};
use super::scene::{Integrator, Scene};
use super::storage::{Buffers, Capacity, CapacityError};
use super::walls::{self, WallMove, WallPass};
use crate::rng::Rng;
use crate::Real;

/// The scalar part of the state: clocks, walls, the seam and the neighbour-list bookkeeping.
/// With the buffers it is the complete state (a checkpoint stores both).
#[derive(Clone, Copy, Debug, Default, PartialEq)]
#[cfg_attr(feature = "serde", derive(serde::Serialize, serde::Deserialize))]
pub struct Clock<R> {
    /// Simulated time.
    pub time: R,
    /// Steps taken.
    pub steps: u64,
    /// The lower (index 0) and upper (index 1) walls.
    pub walls: [WallState<R>; 2],
    /// x offset of the upper Lees-Edwards image, in [0, W).
    pub seam_offset: R,
    /// Whether the previous-force arrays hold the forces of the last pair loop (F(t - dt) for
    /// Adams-Bashforth-2, F(t) for velocity Verlet).
    pub forces_valid: bool,
    /// Bound on the displacement of any disc since the last rebuild.
    pub displacement: R,
    /// |seam drift| since the last rebuild.
    pub seam_drift: R,
    /// Whether a neighbour list is built.
    pub list_valid: bool,
    /// Which of the two list buffers is current.
    pub list: u8,
    /// Neighbour-list rebuilds so far.
    pub rebuilds: u64,
}

/// A touching pair at the current state ([`Sim::for_each_contact`]).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct PairContact<R> {
    /// Storage index of the first disc (a free particle).
    pub i: usize,
    /// Storage index of the second disc, > i (a wall disc if >= the particle count).
    pub j: usize,
    /// The branch vector x_i - x_j (minimum image).
    pub branch: [R; 2],
    /// The contact law's result at the current state (force on i; j feels the opposite).
    pub force: ContactForce<R>,
    /// The stored tangential displacement u_t (zero for non-rotating models).
    pub history: R,
}

/// What a step did.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq)]
pub struct StepReport {
    /// Touching pairs in the step's force computation.
    pub contacts: u32,
    /// Whether the neighbour list was rebuilt.
    pub rebuilt: bool,
}

/// A simulation of a [`Scene`] with model `M` and contact law `L` (the thesis's linear
/// spring-dashpot unless named) in borrowed storage.
#[derive(Debug)]
pub struct Sim<'a, R: Real, M: Model, L: ContactLaw<R> = LinearSpringDashpot<R>> {
    scene: Scene<R, L>,
    law: L,
    b: Buffers<'a, R>,
    grid: Grid<R>,
    per_row: usize,
    free: usize,
    n: usize,
    wall_discs: usize,
    clock: Clock<R>,
    model: PhantomData<M>,
}

/// Read access to the discs (all slices of length N: free particles only), in storage order.
/// The storage order changes at every neighbour-list rebuild (the discs are kept in cell
/// order); `id` is each disc's permanent identity (its index at creation).
#[derive(Clone, Copy, Debug)]
pub struct ParticleView<'s, R> {
    /// Identity of the disc in each storage slot.
    pub id: &'s [u32],
    /// Positions [x, y], x in [0, W).
    pub pos: &'s [[R; 2]],
    /// Velocities [vx, vy].
    pub vel: &'s [[R; 2]],
    /// Spin (empty for non-rotating models).
    pub spin: &'s [R],
}

impl<'a, R: Real, M: Model, L: ContactLaw<R>> Sim<'a, R, M, L> {
    /// Checks the scene against the capacity and carves the caller's buffers (sized by
    /// [`Capacity::storage`]). The discs start at rest at the origin: place them with
    /// [`randomize`](Self::randomize) or [`set_particle`](Self::set_particle).
    pub fn new(
        scene: &Scene<R, L>,
        cap: &Capacity,
        reals: &'a mut [R],
        indices: &'a mut [u32],
    ) -> Result<Self, SetupError> {
        let (law, grid) = Self::check(scene, cap)?;
        let mut b = Buffers::carve::<M>(cap, reals, indices)?;
        for s in b.row_start.iter_mut() {
            s.fill(0);
        }
        let mut sim = Self::assemble(scene, law, b, grid, cap, Clock::default());
        sim.reset_state();
        Ok(sim)
    }

    /// Validates the scene against the capacity; returns the law and the cell grid.
    fn check(scene: &Scene<R, L>, cap: &Capacity) -> Result<(L, Grid<R>), SetupError> {
        let law = scene.validate()?;
        let n = scene.discs();
        if n > cap.particles || n > u32::MAX as usize {
            return Err(CapacityError::Particles {
                needed: n,
                capacity: cap.particles,
            }
            .into());
        }
        let cutoff = scene.diameter() + scene.skin;
        let half = scene.height * R::HALF;
        let grid = match scene.boundary {
            Boundary::Walls(_) => Grid::new(scene.width, -half, half, cutoff, false, cap.cells)?,
            Boundary::LeesEdwards { .. } => {
                if !(cutoff < half) {
                    return Err(SetupError::BoxTooSmall);
                }
                Grid::new(scene.width, -half, half, cutoff, true, cap.cells)?
            }
        };
        Ok((law, grid))
    }

    fn assemble(
        scene: &Scene<R, L>,
        law: L,
        b: Buffers<'a, R>,
        grid: Grid<R>,
        cap: &Capacity,
        clock: Clock<R>,
    ) -> Self {
        Self {
            scene: *scene,
            law,
            b,
            grid,
            per_row: cap.neighbours,
            free: scene.particles,
            n: scene.discs(),
            wall_discs: scene.wall_discs(),
            clock,
            model: PhantomData,
        }
    }

    fn reset_state(&mut self) {
        let n = self.n;
        for a in [
            &mut self.b.discs.pos,
            &mut self.b.discs.vel,
            &mut self.b.discs.force,
            &mut self.b.discs.force_prev,
        ] {
            a[..n].fill([R::ZERO; 2]);
        }
        if M::ROTATION {
            for a in [
                &mut self.b.discs.spin,
                &mut self.b.discs.torque,
                &mut self.b.discs.torque_prev,
            ] {
                a[..n].fill(R::ZERO);
            }
        }
        for (k, id) in self.b.id[..n].iter_mut().enumerate() {
            *id = k as u32;
        }
        self.clock = Clock::default();
        self.place_walls();
    }

    /// The scene.
    pub fn scene(&self) -> &Scene<R, L> {
        &self.scene
    }

    /// The scalar state.
    pub fn clock(&self) -> &Clock<R> {
        &self.clock
    }

    /// The free discs.
    pub fn particles(&self) -> ParticleView<'_, R> {
        let f = self.free;
        ParticleView {
            id: &self.b.id[..f],
            pos: &self.b.discs.pos[..f],
            vel: &self.b.discs.vel[..f],
            spin: if M::ROTATION {
                &self.b.discs.spin[..f]
            } else {
                &[]
            },
        }
    }

    /// The wall discs (empty for Lees-Edwards): positions and velocities of the lower wall's
    /// discs, then the upper wall's, in their fixed order; their identities follow the
    /// particles' (N + k). They move rigidly with their walls and do not spin.
    pub fn wall_discs(&self) -> (&[[R; 2]], &[[R; 2]]) {
        let (f, n) = (self.free, self.n);
        (&self.b.discs.pos[f..n], &self.b.discs.vel[f..n])
    }

    fn le_images(&self) -> LeesEdwards<R> {
        let speed = match self.scene.boundary {
            Boundary::LeesEdwards { speed } => speed,
            Boundary::Walls(_) => R::ZERO,
        };
        let (lx, ly) = (self.scene.width, self.scene.height);
        LeesEdwards {
            lx,
            half_lx: lx * R::HALF,
            inv_lx: R::ONE / lx,
            ly,
            half_ly: ly * R::HALF,
            offset: self.clock.seam_offset,
            du: R::TWO * speed,
        }
    }

    fn periodic_x(&self) -> PeriodicX<R> {
        PeriodicX {
            lx: self.scene.width,
            half_lx: self.scene.width * R::HALF,
        }
    }

    fn wall_params(&self) -> Option<WallParams<R>> {
        match self.scene.boundary {
            Boundary::Walls(w) => Some(w),
            Boundary::LeesEdwards { .. } => None,
        }
    }

    /// Puts the wall discs where their walls are, with their walls' velocity.
    fn place_walls(&mut self) {
        let (f, n) = (self.free, self.n);
        let d = &mut self.b.discs;
        if let (Some(pos), Some(vel)) = (d.pos.get_mut(f..n), d.vel.get_mut(f..n)) {
            let (width, height) = (self.scene.width, self.scene.height);
            walls::place(&self.clock.walls, self.wall_discs, width, height, pos, vel);
        }
    }

    /// The walls' pass after a pair loop with `motion` (module [`walls`]); `None` without
    /// walls.
    fn wall_pass(&self, motion: WallMove<R>) -> Option<WallPass<R>> {
        let params = self.wall_params()?;
        if self.wall_discs == 0 {
            return None;
        }
        Some(WallPass {
            walls: self.clock.walls,
            params,
            particle_mass: self.scene.mass,
            per_wall: self.wall_discs,
            width: self.scene.width,
            height: self.scene.height,
            motion,
            moved: R::ZERO,
            a_old: [R::ZERO; 2],
        })
    }
}

mod contacts;
mod init;
mod phases;
mod rebuild;
mod resume;
mod step;

use rebuild::fill_owners;

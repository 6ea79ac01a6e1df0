//! The simulation pipeline: one [`Sim::step`] runs, in a fixed order, the neighbour-list check
//! (and rebuild), the pair loop, the integrator, the walls and the seams.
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
use super::error::{InitError, SetupError, StepError};
use super::forces::{pair_contact, sweep, Kinematics, Rows, Sweep};
use super::integrate::{self, AdamsBashforth2, Discs, StoreForce, Update, VerletCorrect};
use super::model::Model;
use super::neighbours::{carry_history, gather, CellLists, ListRef, Search};
use super::parallel::{build_incoming, gathered, DiscJob, Executor, PairJob, Parallel, MAX_JOBS};
use super::params::ContactLaw;
use super::scene::{Integrator, Scene};
use super::storage::{Buffers, Capacity, CapacityError};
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

/// A simulation of scene `Scene` with model `M` in borrowed storage.
#[derive(Debug)]
pub struct Sim<'a, R: Real, M: Model> {
    scene: Scene<R>,
    law: ContactLaw<R>,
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

impl<'a, R: Real, M: Model> Sim<'a, R, M> {
    /// Checks the scene against the capacity and carves the caller's buffers (sized by
    /// [`Capacity::storage`]). The discs start at rest at the origin: place them with
    /// [`randomize`](Self::randomize) or [`set_particle`](Self::set_particle).
    pub fn new(
        scene: &Scene<R>,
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

    /// Continues a simulation from a checkpoint: `reals` and `indices` hold the buffers of a
    /// `Sim` of the same scene, capacity and model (saved between steps) and `clock` its
    /// [`Clock`]. The run then continues bit-identically: the buffers hold every disc, the
    /// neighbour lists with their tangential histories and the previous forces the integrator
    /// needs.
    pub fn resume(
        scene: &Scene<R>,
        cap: &Capacity,
        reals: &'a mut [R],
        indices: &'a mut [u32],
        clock: Clock<R>,
    ) -> Result<Self, SetupError> {
        let (law, grid) = Self::check(scene, cap)?;
        let b = Buffers::carve::<M>(cap, reals, indices)?;
        let mut sim = Self::assemble(scene, law, b, grid, cap, clock);
        sim.check_resumed()?;
        Ok(sim)
    }

    /// The checks of [`resume`](Self::resume): everything the hot loops index with must be in
    /// range (the identities a permutation, the current neighbour list well formed: rows
    /// increasing and within the capacity, every entry (i, j) with i < j < n, no two wall
    /// discs, at most the capacity per row). The rows' entry owners are derived data and are
    /// rebuilt here rather than trusted.
    fn check_resumed(&mut self) -> Result<(), SetupError> {
        let bad = |what| Err(SetupError::BadCheckpoint { what });
        let (n, free) = (self.n, self.free);
        if self.clock.list > 1 {
            return bad("the clock's current list is neither 0 nor 1");
        }
        // Identities: a permutation of 0..free (cell_of is scratch here, marked per identity).
        let seen = &mut self.b.cell_of[..free];
        seen.fill(0);
        for &id in &self.b.id[..free] {
            match seen.get_mut(id as usize) {
                Some(s) if *s == 0 => *s = 1,
                _ => return bad("the disc identities are not a permutation of the particles"),
            }
        }
        if !self.clock.list_valid {
            return Ok(());
        }
        let l = self.clock.list as usize;
        let (start, partner) = (&self.b.row_start[l][..=n], &self.b.partner[l]);
        if start[0] != 0 || start[n] as usize > partner.len() {
            return bad("the neighbour list's rows lie outside its storage");
        }
        for (i, row) in start.windows(2).enumerate() {
            let (a, z) = (row[0] as usize, row[1] as usize);
            if z < a || z - a > self.per_row {
                return bad("a neighbour-list row is decreasing or longer than the capacity");
            }
            for &j in &partner[a..z] {
                let j = j as usize;
                if j <= i || j >= n || (i >= free && j >= free) {
                    return bad("a neighbour-list entry is not a pair (i, j) with i < j < n");
                }
            }
        }
        fill_owners(start, self.b.owner);
        Ok(())
    }

    /// Validates the scene against the capacity; returns the law and the cell grid.
    fn check(scene: &Scene<R>, cap: &Capacity) -> Result<(ContactLaw<R>, Grid<R>), SetupError> {
        let law = scene.validate()?;
        let n = scene.discs();
        if n > cap.particles || n > u32::MAX as usize {
            return Err(CapacityError::Particles {
                needed: n,
                capacity: cap.particles,
            }
            .into());
        }
        let cutoff = scene.contact.diameter + scene.skin;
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
        scene: &Scene<R>,
        law: ContactLaw<R>,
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
    pub fn scene(&self) -> &Scene<R> {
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

    /// Sets the free disc with identity `id` (ignored if there is none; the spin is ignored by
    /// non-rotating models). x is wrapped into [0, W). Invalidates the neighbour list and the
    /// stored forces.
    pub fn set_particle(&mut self, id: usize, pos: (R, R), vel: (R, R), spin: R) {
        let f = self.free;
        let Some(i) = self.b.id[..f].iter().position(|&k| k as usize == id) else {
            return;
        };
        let lx = self.scene.width;
        self.b.discs.pos[i] = [pos.0 - lx * (pos.0 / lx).floor(), pos.1];
        self.b.discs.vel[i] = [vel.0, vel.1];
        if M::ROTATION {
            self.b.discs.spin[i] = spin;
        }
        self.clock.list_valid = false;
        self.clock.forces_valid = false;
    }

    /// The y range a free disc's centre may occupy: inside the walls' reach, or the whole
    /// Lees-Edwards period.
    fn free_region(&self) -> (R, R) {
        let half = self.scene.height * R::HALF;
        match self.scene.boundary {
            Boundary::Walls(_) => (
                -half + self.scene.contact.diameter,
                half - self.scene.contact.diameter,
            ),
            Boundary::LeesEdwards { .. } => (-half, half),
        }
    }

    /// Random non-overlapping positions (random sequential addition, up to 10,000 tries per
    /// disc) and Maxwellian velocities of temperature `theta` = <|c|^2> (each component has
    /// variance theta / 2 for m = 1; in general theta / (2m)), with the mean velocity removed;
    /// spins zero; walls at rest; time zero.
    pub fn randomize(&mut self, rng: &mut Rng, theta: R) -> Result<(), InitError> {
        if !(theta >= R::ZERO) || !theta.is_finite() {
            return Err(InitError::BadTemperature);
        }
        self.reset_state();
        let (y_lo, y_hi) = self.free_region();
        let lx = self.scene.width;
        let d2 = self.scene.contact.diameter.sq();
        let images = PeriodicX {
            lx,
            half_lx: lx * R::HALF,
        };
        let le = self.le_images();
        const TRIES: u32 = 10_000;
        for i in 0..self.free {
            let mut placed = false;
            for _ in 0..TRIES {
                let x = rng.uniform::<R>() * lx;
                let y = y_lo + rng.uniform::<R>() * (y_hi - y_lo);
                let clear = (0..i).all(|j| {
                    let [xj, yj] = self.b.discs.pos[j];
                    let (dx, dy) = (x - xj, y - yj);
                    let (dx, dy, _) = match self.scene.boundary {
                        Boundary::Walls(_) => images.image(dx, dy, R::ZERO),
                        Boundary::LeesEdwards { .. } => le.image(dx, dy, R::ZERO),
                    };
                    dx * dx + dy * dy >= d2
                });
                if clear {
                    self.b.discs.pos[i] = [x, y];
                    placed = true;
                    break;
                }
            }
            if !placed {
                return Err(InitError::CannotPlace {
                    placed: i,
                    requested: self.free,
                });
            }
        }
        let scale = (theta / (R::TWO * self.scene.mass)).sqrt();
        let f = self.free;
        for i in 0..f {
            let vx = scale * rng.normal::<R>();
            self.b.discs.vel[i] = [vx, scale * rng.normal::<R>()];
        }
        if f > 0 {
            let inv = R::ONE / R::from_u32(f as u32);
            let [mx, my] = self.b.discs.vel[..f]
                .iter()
                .fold([R::ZERO; 2], |[sx, sy], &[vx, vy]| [sx + vx, sy + vy]);
            let (mx, my) = (mx * inv, my * inv);
            for v in self.b.discs.vel[..f].iter_mut() {
                *v = [v[0] - mx, v[1] - my];
            }
        }
        Ok(())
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
        let nw = self.wall_discs;
        if nw == 0 {
            return;
        }
        let lx = self.scene.width;
        let spacing = lx / R::from_u32(nw as u32);
        let half = self.scene.height * R::HALF;
        for (w, wall) in self.clock.walls.iter().enumerate() {
            let shift = wall.x - lx * (wall.x / lx).floor();
            let y = if w == 0 { -half } else { half };
            let first = self.free + w * nw;
            for k in 0..nw {
                let i = first + k;
                self.b.discs.pos[i] = [wrap(R::from_u32(k as u32) * spacing + shift, lx), y];
                self.b.discs.vel[i] = [wall.u, R::ZERO];
            }
        }
    }

    /// The acceleration of wall w (4.1) at its velocity `u` with the force of the last pair loop.
    fn wall_acceleration(&self, w: usize, u: R) -> R {
        let Some(p) = self.wall_params() else {
            return R::ZERO;
        };
        let target = if w == 0 { -p.speed } else { p.speed };
        let mass = p.mass_ratio * self.scene.mass * R::from_u32(self.wall_discs as u32);
        -p.gamma * (u - target) + self.clock.walls[w].f_ex / mass
    }

    /// Rebuilds the neighbour list if the skin may have been crossed (or none exists), after
    /// putting the free discs in cell order (neighbours then sit close in memory). On error the
    /// discs are put back in their old order and the old list stays in force: the state is
    /// unchanged.
    fn ensure_list(&mut self) -> Result<bool, StepError> {
        let c = &self.clock;
        // Written so that a NaN displacement forces a rebuild (which then reports it).
        if c.list_valid && R::TWO * c.displacement + c.seam_drift <= self.scene.skin {
            return Ok(false);
        }
        self.check_discs()?;
        let (n, free) = (self.n, self.free);
        let cutoff = self.scene.contact.diameter + self.scene.skin;
        let (periodic, le) = (self.periodic_x(), self.le_images());
        let had_list = self.clock.list_valid;
        let new = 1 - self.clock.list as usize;
        let b = &mut self.b;
        // The free discs cell by cell (`cell_items[..free]` lists them in the new order), and
        // the wall discs' own cell list (they are not reordered) in `cell_items[free..]`.
        let (free_items, wall_items) = b.cell_items[..n].split_at_mut(free);
        let (free_cells, wall_cells) = b.cell_of[..n].split_at_mut(free);
        let pos = &b.discs.pos[..n];
        self.grid
            .bin(&pos[..free], 0, free_cells, free_items, b.cell_start);
        self.grid.bin(
            &pos[free..],
            free as u32,
            wall_cells,
            wall_items,
            b.wall_start,
        );
        // The new order (new index k was old index order[k]), kept in `cell_of` for the
        // history hand-over: free discs in cell order, wall discs where they are.
        let order = &mut b.cell_of[..n];
        order[..free].copy_from_slice(&b.cell_items[..free]);
        for (w, o) in order.iter_mut().enumerate().skip(free) {
            *o = w as u32;
        }
        reorder::<R, M>(b, false, new, n, free);
        let (new_start, old_start) = split_pair(&mut b.row_start, new);
        let (new_partner, old_partner) = split_pair(&mut b.partner, new);
        let pos = &b.discs.pos[..n];
        let cells = CellLists {
            free_start: b.cell_start,
            wall_start: b.wall_start,
            wall_items: &b.cell_items[free..n],
        };
        let (grid, per_row) = (&self.grid, self.per_row);
        let built = match self.scene.boundary {
            Boundary::Walls(_) => Search {
                grid,
                images: periodic,
                seam_offset: R::ZERO,
                cutoff,
                free,
                per_row,
            }
            .build(pos, &cells, new_start, new_partner),
            Boundary::LeesEdwards { .. } => Search {
                grid,
                images: le,
                seam_offset: le.offset,
                cutoff,
                free,
                per_row,
            }
            .build(pos, &cells, new_start, new_partner),
        };
        if let Err(e) = built {
            // Undo the reordering: gather with the inverse order.
            invert_order(b, new, n);
            reorder::<R, M>(b, true, new, n, free);
            return Err(StepError::Capacity(match e {
                CapacityError::Neighbours { particle, capacity } => CapacityError::Neighbours {
                    particle: b.id.get(particle).map_or(particle, |&id| id as usize),
                    capacity,
                },
                other => other,
            }));
        }
        if M::ROTATION {
            let (new_hist, old_hist) = split_pair(&mut b.history, new);
            if had_list {
                let old = ListRef {
                    start: old_start,
                    partner: old_partner,
                    history: old_hist,
                };
                carry_history(&old, &b.cell_of[..n], new_start, new_partner, new_hist);
            } else {
                let pairs = new_start[n] as usize;
                new_hist[..pairs].fill(R::ZERO);
            }
        }
        fill_owners(&new_start[..=n], b.owner);
        self.clock.list = new as u8;
        self.clock.list_valid = true;
        self.clock.displacement = R::ZERO;
        self.clock.seam_drift = R::ZERO;
        self.clock.rebuilds += 1;
        Ok(true)
    }

    /// Calls `visit` for every touching pair of the current neighbour list (nothing before the
    /// first step), with the contact law evaluated at the current state: the current overlap and
    /// relative velocity, the stored tangential displacement and no time step, i.e. the
    /// instantaneous forces F_n = k_n delta - eta_n v_n and F_t = -k_t u_t - eta_t v_t, Coulomb
    /// limited (module [`contact`](super::contact)). Pairs come in list order; j is a wall disc
    /// when `j >= ` the particle count.
    pub fn for_each_contact(&self, mut visit: impl FnMut(&PairContact<R>)) {
        if !self.clock.list_valid {
            return;
        }
        let (n, l) = (self.n, self.clock.list as usize);
        let pairs = self.b.row_start[l][n] as usize;
        let discs = Kinematics {
            pos: &self.b.discs.pos[..n],
            vel: &self.b.discs.vel[..n],
            spin: if M::ROTATION {
                &self.b.discs.spin[..n]
            } else {
                &[]
            },
        };
        let entries = self.b.owner[..pairs]
            .iter()
            .zip(&self.b.partner[l][..pairs])
            .enumerate();
        let (periodic, le) = (self.periodic_x(), self.le_images());
        for (p, (&i, &j)) in entries {
            let (i, j) = (i as usize, j as usize);
            let mut history = if M::ROTATION {
                self.b.history[l].get(p).copied().unwrap_or(R::ZERO)
            } else {
                R::ZERO
            };
            let stored = history;
            let h = if M::ROTATION {
                Some(&mut history)
            } else {
                None
            };
            let touch = match self.scene.boundary {
                Boundary::Walls(_) => {
                    pair_contact::<R, _, M>(&self.law, &periodic, R::ZERO, i, j, &discs, h)
                }
                Boundary::LeesEdwards { .. } => {
                    pair_contact::<R, _, M>(&self.law, &le, R::ZERO, i, j, &discs, h)
                }
            };
            if let Some((force, branch)) = touch {
                visit(&PairContact {
                    i,
                    j,
                    branch,
                    force,
                    history: stored,
                });
            }
        }
    }

    /// The elastic energy stored in the contacts: sum over touching pairs of k_n delta^2 / 2
    /// plus, for rotating models, k_t u_t^2 / 2 (the tangential springs' stored histories). With
    /// the kinetic energies it is the conserved total of an elastic (eta = 0), frictionless gas.
    pub fn contact_energy(&self) -> R {
        let p = self.scene.contact;
        let mut energy = R::ZERO;
        self.for_each_contact(|c| {
            energy += R::HALF * p.k_n * c.force.overlap * c.force.overlap;
            if M::ROTATION {
                energy += R::HALF * p.k_t * c.history * c.history;
            }
        });
        energy
    }

    /// Every free disc finite and (with walls) between the walls.
    fn check_discs(&self) -> Result<(), StepError> {
        let half = self.scene.height * R::HALF;
        let walls = matches!(self.scene.boundary, Boundary::Walls(_));
        let f = self.free;
        let b = &self.b;
        for (i, (&[x, y], &[vx, vy])) in b.discs.pos[..f].iter().zip(&b.discs.vel[..f]).enumerate()
        {
            let particle = b.id[i] as usize;
            if !(x.is_finite() && y.is_finite() && vx.is_finite() && vy.is_finite()) {
                return Err(StepError::NonFinite { particle });
            }
            if walls && !(y > -half && y < half) {
                return Err(StepError::Escaped { particle });
            }
        }
        Ok(())
    }

    /// Runs the pair loop and then `update` (module [`integrate`]); the walls' F_ex are then
    /// summed from their discs, whose accumulators are cleared. Discs that move are wrapped with
    /// the seam offset `wrap_offset` (that of the new time).
    fn run_sweep<U: Update<R>>(&mut self, update: U, wrap_offset: R) -> Sweep<R> {
        let n = self.n;
        let l = self.clock.list as usize;
        let pairs = self.b.row_start[l][n] as usize;
        let (periodic, le) = (self.periodic_x(), self.le_images());
        let b = &mut self.b;
        let rows = Rows {
            owner: &b.owner[..pairs],
            partner: &b.partner[l][..pairs],
            history: if M::ROTATION {
                &mut b.history[l][..pairs]
            } else {
                &mut []
            },
        };
        let mut d = b.discs.cut(n, M::ROTATION);
        let (law, dt, free) = (&self.law, self.scene.dt, self.free);
        let out = match self.scene.boundary {
            Boundary::Walls(_) => {
                sweep::<R, _, M, U>(law, &periodic, &periodic, dt, free, rows, &mut d, update)
            }
            Boundary::LeesEdwards { .. } => {
                let wrap = LeesEdwards {
                    offset: wrap_offset,
                    ..le
                };
                sweep::<R, _, M, U>(law, &le, &wrap, dt, free, rows, &mut d, update)
            }
        };
        let nw = self.wall_discs;
        for w in 0..2 {
            let discs = self.free + w * nw..self.free + (w + 1) * nw;
            self.clock.walls[w].f_ex = self.b.discs.force[discs.clone()]
                .iter()
                .fold(R::ZERO, |s, f| s + f[0]);
            self.b.discs.force[discs.clone()].fill([R::ZERO; 2]);
            if M::ROTATION {
                self.b.discs.torque[discs].fill(R::ZERO);
            }
        }
        out
    }

    /// The parallel counterpart of `run_sweep` (module [`parallel`](super::parallel)).
    fn run_parallel_sweep<U: Update<R> + Send, E: Executor>(
        &mut self,
        par: &mut Parallel<'_, R>,
        exec: &E,
        update: U,
        wrap_offset: R,
    ) -> Sweep<R> {
        let (n, l) = (self.n, self.clock.list as usize);
        let pairs = self.b.row_start[l][n] as usize;
        if par.built_for != Some(self.clock.rebuilds) {
            build_incoming(
                &self.b.row_start[l][..=n],
                &self.b.partner[l][..pairs],
                par.in_start,
                par.in_pair,
            );
            par.built_for = Some(self.clock.rebuilds);
        }
        let (periodic, le) = (self.periodic_x(), self.le_images());
        let touching = match self.scene.boundary {
            Boundary::Walls(_) => self.pair_phase(periodic, par, exec),
            Boundary::LeesEdwards { .. } => self.pair_phase(le, par, exec),
        };
        let max_d2 = match self.scene.boundary {
            Boundary::Walls(_) => self.disc_phase(update, periodic, par, exec),
            Boundary::LeesEdwards { .. } => {
                let wrap = LeesEdwards {
                    offset: wrap_offset,
                    ..le
                };
                self.disc_phase(update, wrap, par, exec)
            }
        };
        let nw = self.wall_discs;
        let start = &self.b.row_start[l][..=n];
        for w in 0..2 {
            let first = self.free + w * nw;
            self.clock.walls[w].f_ex = (first..first + nw).fold(R::ZERO, |s, i| {
                s + gathered(i, start, par.in_start, par.in_pair, par.pair_force).0[0]
            });
        }
        Sweep { touching, max_d2 }
    }

    /// Phase 1: every listed pair's contact, split into jobs by pair count.
    fn pair_phase<I: Images<R> + Send, E: Executor>(
        &mut self,
        images: I,
        par: &mut Parallel<'_, R>,
        exec: &E,
    ) -> u32 {
        let (n, l) = (self.n, self.clock.list as usize);
        let rot = if M::ROTATION { n } else { 0 };
        let b = &mut self.b;
        let start = &b.row_start[l][..=n];
        let pairs = start[n] as usize;
        let partner = &b.partner[l][..pairs];
        let mut history: &mut [R] = if M::ROTATION {
            &mut b.history[l][..pairs]
        } else {
            &mut []
        };
        let mut out: &mut [[R; 3]] = &mut par.pair_force[..pairs];
        let mut jobs = heapless::Vec::<PairJob<'_, R, I, M>, MAX_JOBS>::new();
        let mut row = 0;
        for k in 1..=par.jobs {
            let target = pairs * k / par.jobs;
            let end = if k == par.jobs {
                n
            } else {
                start
                    .partition_point(|&s| (s as usize) < target)
                    .clamp(row, n)
            };
            let (first, last) = (start[row] as usize, start[end] as usize);
            let (h, rest) = core::mem::take(&mut history).split_at_mut(if M::ROTATION {
                last - first
            } else {
                0
            });
            history = rest;
            let (o, rest) = core::mem::take(&mut out).split_at_mut(last - first);
            out = rest;
            let job = PairJob {
                law: &self.law,
                images,
                dt: self.scene.dt,
                pos: &b.discs.pos[..n],
                vel: &b.discs.vel[..n],
                spin: &b.discs.spin[..rot],
                start,
                partner,
                rows: row..end,
                first,
                history: h,
                out: o,
                touching: 0,
                model: PhantomData,
            };
            // Cannot fail: par.jobs <= MAX_JOBS.
            let _ = jobs.push(job);
            row = end;
        }
        exec.run(&mut jobs);
        jobs.iter().map(|j| j.touching).sum()
    }

    /// Phase 2: every free disc's force gathered and finished, split into jobs by disc count.
    fn disc_phase<U: Update<R> + Send, W: Images<R> + Send, E: Executor>(
        &mut self,
        update: U,
        wrap: W,
        par: &mut Parallel<'_, R>,
        exec: &E,
    ) -> R {
        let (n, l, f) = (self.n, self.clock.list as usize, self.free);
        let b = &mut self.b;
        let start = &b.row_start[l][..=n];
        let mut rest = b.discs.cut(f, M::ROTATION);
        let mut jobs = heapless::Vec::<DiscJob<'_, R, U, W, M>, MAX_JOBS>::new();
        let mut first = 0;
        for k in 1..=par.jobs {
            let end = f * k / par.jobs;
            let (chunk, tail) = rest.split(end - first, M::ROTATION);
            rest = tail;
            let job = DiscJob {
                discs: chunk,
                first,
                update,
                wrap,
                start,
                in_start: par.in_start,
                in_pair: par.in_pair,
                pair_force: par.pair_force,
                max_d2: R::ZERO,
                model: PhantomData,
            };
            // Cannot fail: par.jobs <= MAX_JOBS.
            let _ = jobs.push(job);
            first = end;
        }
        exec.run(&mut jobs);
        jobs.iter().fold(R::ZERO, |m, j| m.max(j.max_d2))
    }

    /// The seam offset after this step.
    fn next_seam_offset(&self) -> R {
        match self.scene.boundary {
            Boundary::LeesEdwards { speed } => wrap(
                self.clock.seam_offset + R::TWO * speed * self.scene.dt,
                self.scene.width,
            ),
            Boundary::Walls(_) => R::ZERO,
        }
    }

    /// Advances the state by one step dt with the scene's integrator.
    pub fn step(&mut self) -> Result<StepReport, StepError> {
        match self.scene.integrator {
            Integrator::AdamsBashforth2 => self.step_ab2(&mut SerialEngine),
            Integrator::VelocityVerlet => self.step_vv(&mut SerialEngine),
        }
    }

    /// [`step`](Self::step) with the force computation split into jobs that `exec` may run on
    /// several threads (module [`parallel`](super::parallel)). The result is bit-identical to
    /// `step` for any executor and job count. `par` must serve this simulation only.
    pub fn step_parallel<E: Executor>(
        &mut self,
        par: &mut Parallel<'_, R>,
        exec: &E,
    ) -> Result<StepReport, StepError> {
        let mut engine = ParallelEngine { par, exec };
        match self.scene.integrator {
            Integrator::AdamsBashforth2 => self.step_ab2(&mut engine),
            Integrator::VelocityVerlet => self.step_vv(&mut engine),
        }
    }

    /// Runs `steps` steps, stopping at the first error.
    pub fn run(&mut self, steps: u64) -> Result<(), StepError> {
        for _ in 0..steps {
            self.step()?;
        }
        Ok(())
    }

    /// Thesis scheme (2.39)-(2.40): forces at t, then velocities and positions.
    fn step_ab2<G: Engine<R, M>>(&mut self, engine: &mut G) -> Result<StepReport, StepError> {
        let rebuilt = self.ensure_list()?;
        let (dt, m, i) = (self.scene.dt, self.scene.mass, self.scene.inertia);
        let first = !self.clock.forces_valid;
        let half_dt = dt * R::HALF;
        let three = R::from_f64(3.0);
        // The first step has no F(t - dt): Euler.
        let (c_new, c_old) = if first {
            (dt, R::ZERO)
        } else {
            (three * half_dt, half_dt)
        };
        let scheme = AdamsBashforth2 {
            c_new: c_new / m,
            c_old: c_old / m,
            ci_new: c_new / i,
            ci_old: c_old / i,
            half_dt,
        };
        let offset = self.next_seam_offset();
        let out = engine.sweep(self, scheme, offset);
        let mut wall_move = R::ZERO;
        for w in 0..2 {
            let a = self.wall_acceleration(w, self.clock.walls[w].u);
            let wall = &mut self.clock.walls[w];
            if first {
                wall.a_prev = a;
            }
            let u_new = wall.u + half_dt * (three * a - wall.a_prev);
            let dx = half_dt * (wall.u + u_new);
            wall.x += dx;
            wall.u = u_new;
            wall.a_prev = a;
            wall_move = wall_move.max(dx.abs());
        }
        self.clock.forces_valid = true;
        self.finish_step(out.max_d2.sqrt().max(wall_move));
        Ok(StepReport {
            contacts: out.touching,
            rebuilt,
        })
    }

    /// Velocity Verlet with the predicted velocity (module [`integrate`]): a drift pass, then
    /// the pair loop and the velocity correction.
    fn step_vv<G: Engine<R, M>>(&mut self, engine: &mut G) -> Result<StepReport, StepError> {
        let mut rebuilt = false;
        if !self.clock.forces_valid {
            rebuilt |= self.ensure_list()?;
            let offset = self.clock.seam_offset;
            engine.sweep(self, StoreForce, offset);
            self.clock.forces_valid = true;
        }
        let (dt, m, inertia) = (self.scene.dt, self.scene.mass, self.scene.inertia);
        let half_dt = dt * R::HALF;
        let n = self.n;
        let wrap_le = LeesEdwards {
            offset: self.next_seam_offset(),
            ..self.le_images()
        };
        let periodic = self.periodic_x();
        let b = &mut self.b;
        let mut d = b.discs.cut(n, M::ROTATION);
        let coefficients = (dt, dt / m, dt / inertia);
        let max_d2 = match self.scene.boundary {
            Boundary::Walls(_) => {
                integrate::vv_drift::<R, _, M>(&mut d, self.free, coefficients, &periodic)
            }
            Boundary::LeesEdwards { .. } => {
                integrate::vv_drift::<R, _, M>(&mut d, self.free, coefficients, &wrap_le)
            }
        };
        let mut a_old = [R::ZERO; 2];
        let mut wall_move = R::ZERO;
        for (w, a_old) in a_old.iter_mut().enumerate() {
            *a_old = self.wall_acceleration(w, self.clock.walls[w].u);
            let wall = &mut self.clock.walls[w];
            let dx = dt * wall.u + half_dt * dt * *a_old;
            wall.x += dx;
            wall.u += dt * *a_old;
            wall_move = wall_move.max(dx.abs());
        }
        self.finish_step(max_d2.sqrt().max(wall_move));
        rebuilt |= self.ensure_list()?;
        let scheme = VerletCorrect {
            c: half_dt / m,
            ci: half_dt / inertia,
        };
        let offset = self.clock.seam_offset;
        let out = engine.sweep(self, scheme, offset);
        for (w, a_old) in a_old.iter().enumerate() {
            let a_new = self.wall_acceleration(w, self.clock.walls[w].u);
            self.clock.walls[w].u += half_dt * (a_new - *a_old);
        }
        self.place_walls();
        Ok(StepReport {
            contacts: out.touching,
            rebuilt,
        })
    }

    /// The end of every step's drift: walls placed, the seam advanced, the skin bookkeeping and
    /// the clock.
    fn finish_step(&mut self, max_move: R) {
        if let Boundary::LeesEdwards { speed } = self.scene.boundary {
            self.clock.seam_offset = self.next_seam_offset();
            self.clock.seam_drift += (R::TWO * speed * self.scene.dt).abs();
        }
        self.place_walls();
        self.clock.displacement += max_move;
        self.clock.time += self.scene.dt;
        self.clock.steps += 1;
    }
}

/// How a step computes its forces: the serial loop, or the two parallel phases.
trait Engine<R: Real, M: Model> {
    fn sweep<U: Update<R> + Send>(
        &mut self,
        sim: &mut Sim<'_, R, M>,
        update: U,
        wrap_offset: R,
    ) -> Sweep<R>;
}

struct SerialEngine;

impl<R: Real, M: Model> Engine<R, M> for SerialEngine {
    fn sweep<U: Update<R> + Send>(
        &mut self,
        sim: &mut Sim<'_, R, M>,
        update: U,
        wrap_offset: R,
    ) -> Sweep<R> {
        sim.run_sweep(update, wrap_offset)
    }
}

struct ParallelEngine<'p, 'a, R, E> {
    par: &'p mut Parallel<'a, R>,
    exec: &'p E,
}

impl<R: Real, M: Model, E: Executor> Engine<R, M> for ParallelEngine<'_, '_, R, E> {
    fn sweep<U: Update<R> + Send>(
        &mut self,
        sim: &mut Sim<'_, R, M>,
        update: U,
        wrap_offset: R,
    ) -> Sweep<R> {
        sim.run_parallel_sweep(self.par, self.exec, update, wrap_offset)
    }
}

/// Reorders the free discs (identity, position, velocity, previous force, spin, previous torque)
/// so that new disc k is old disc `order[k]`, the order being in `cell_of` or, with `inverse`,
/// in the partner list `list`. The force and torque accumulators (zero between steps) and the
/// row starts of `list` serve as scratch.
fn reorder<R: Real, M: Model>(
    b: &mut Buffers<'_, R>,
    inverse: bool,
    list: usize,
    n: usize,
    free: usize,
) {
    let Buffers {
        id,
        discs,
        cell_of,
        partner,
        row_start,
        ..
    } = b;
    let Discs {
        pos,
        vel,
        force,
        force_prev,
        spin,
        torque,
        torque_prev,
    } = discs;
    let order: &[u32] = if inverse {
        &partner[list][..n]
    } else {
        &cell_of[..n]
    };
    let order = &order[..free];
    gather(id, row_start[list], order);
    gather(pos, force, order);
    gather(vel, force, order);
    gather(force_prev, force, order);
    force[..free].fill([R::ZERO; 2]);
    if M::ROTATION {
        gather(spin, torque, order);
        gather(torque_prev, torque, order);
        torque[..free].fill(R::ZERO);
    }
}

/// Writes the inverse of the order in `cell_of` (new k = old order[k]) into partner list `list`:
/// inverse[old] = new.
fn invert_order<R>(b: &mut Buffers<'_, R>, list: usize, n: usize) {
    let inverse = &mut b.partner[list];
    for (k, &o) in b.cell_of[..n].iter().enumerate() {
        inverse[o as usize] = k as u32;
    }
}

/// Writes the row of every entry of the list with row starts `start` into `owner`, for the flat
/// pair loop. The rows must be increasing and inside `owner` (the rebuild's and
/// `check_resumed`'s invariant).
fn fill_owners(start: &[u32], owner: &mut [u32]) {
    for (i, row) in start.windows(2).enumerate() {
        owner[row[0] as usize..row[1] as usize].fill(i as u32);
    }
}

/// Borrows element `k` of a pair mutably and the other one shared.
fn split_pair<'s, T>(pair: &'s mut [&mut [T]; 2], k: usize) -> (&'s mut [T], &'s [T]) {
    let [a, b] = pair;
    if k == 0 {
        (a, b)
    } else {
        (b, a)
    }
}

//! The step's force computation split into strips (module [`parallel`](crate::dem::parallel)):
//! phase 1, every strip's crossing pairs; phase 2, every strip's own pair loop and the
//! integrator's finish of its discs, and in the last strip's job the walls' pass (module
//! [`walls`](crate::dem::walls)).

use super::*;

impl<R: Real, M: Model, L: ContactLaw<R>> Sim<'_, R, M, L> {
    /// The parallel counterpart of `run_sweep` (module [`parallel`](crate::dem::parallel)).
    pub(super) fn run_parallel_sweep<U: Update<R> + Send, E: Executor>(
        &mut self,
        par: &mut Parallel<'_, R>,
        exec: &E,
        update: U,
        wrap_offset: R,
        walls: WallMove<R>,
    ) -> Sweep<R> {
        let (n, l) = (self.n, self.clock.list as usize);
        if par.built_for != Some(self.clock.rebuilds) {
            let pairs = self.b.row_start[l][n] as usize;
            par.plan(
                &self.b.row_start[l][..=n],
                &self.b.partner[l][..pairs],
                self.free,
            );
            par.built_for = Some(self.clock.rebuilds);
        }
        if par.strips == 1 {
            // One strip crosses nothing: it is the serial loop.
            return self.run_sweep(update, wrap_offset, walls);
        }
        let (periodic, le) = (self.periodic_x(), self.le_images());
        let walls = self.wall_pass(walls);
        let (out, walls) = match self.scene.boundary {
            Boundary::Walls(_) => {
                let crossing = self.cross_phase(periodic, par, exec);
                let phase = Phase2 {
                    update,
                    walls,
                    crossing,
                };
                self.strip_phase(periodic, periodic, par, exec, phase)
            }
            Boundary::LeesEdwards { .. } => {
                let wrap = LeesEdwards {
                    offset: wrap_offset,
                    ..le
                };
                let crossing = self.cross_phase(le, par, exec);
                let phase = Phase2 {
                    update,
                    walls,
                    crossing,
                };
                self.strip_phase(le, wrap, par, exec, phase)
            }
        };
        if let Some(pass) = walls {
            self.clock.walls = pass.walls;
        }
        out
    }

    /// Velocity Verlet's drift of the free discs split by the current strips (evenly before the
    /// first split): the same arithmetic per disc as the serial drift, and the same largest
    /// squared displacement; the walls' drift in the last strip's job.
    pub(super) fn parallel_drift<W: Images<R> + Send, E: Executor>(
        &mut self,
        par: &Parallel<'_, R>,
        exec: &E,
        coefficients: (R, R, R),
        wrap: W,
        walls: &mut Option<WallPass<R>>,
    ) -> R {
        let (free, n) = (self.free, self.n);
        let strips = if par.built_for.is_some() {
            par.strips
        } else {
            par.jobs
        };
        let mut rest = self.b.discs.cut(n, M::ROTATION);
        let mut jobs = heapless::Vec::<DriftJob<'_, R, W, M>, MAX_JOBS>::new();
        let mut a = 0;
        for t in 0..strips {
            let z = if par.built_for.is_some() {
                (par.bound[t + 1] as usize).min(free)
            } else {
                free * (t + 1) / strips
            };
            let last = t + 1 == strips;
            let z = if last { free } else { z.max(a) };
            // The last strip's discs include the wall discs after its particles.
            let (discs, tail) = rest.split(if last { n - a } else { z - a }, M::ROTATION);
            rest = tail;
            // Cannot fail: strips <= MAX_JOBS.
            let _ = jobs.push(DriftJob {
                discs,
                free: z - a,
                coefficients,
                wrap,
                walls: if last { *walls } else { None },
                max_d2: R::ZERO,
                model: PhantomData,
            });
            a = z;
        }
        exec.run(&mut jobs);
        if let Some(p) = jobs.last().and_then(|j| j.walls) {
            *walls = Some(p);
        }
        jobs.iter().fold(R::ZERO, |m, j| m.max(j.max_d2))
    }

    /// Phase 1: every strip's crossing pairs, shared evenly among the jobs; returns how many
    /// touch.
    fn cross_phase<I: Images<R> + Send, E: Executor>(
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
        let mut history: &mut [R] = if M::ROTATION {
            &mut b.history[l][..pairs]
        } else {
            &mut []
        };
        let discs = Kinematics {
            pos: &b.discs.pos[..n],
            vel: &b.discs.vel[..n],
            spin: &b.discs.spin[..rot],
        };
        let slots = par.slot_bound[par.strips] as usize;
        let (mut force, mut touch) = (&mut par.cross_force[..slots], &mut par.cross_touch[..slots]);
        let mut jobs = heapless::Vec::<CrossJob<'_, R, I, M, L>, MAX_JOBS>::new();
        // The crossing pairs are shared out evenly, not by strip: all of a boundary's pairs
        // belong to the strip below it, and through a dense cluster they are many. The slots are
        // in list order, so a run of slots is a range of entries and of their histories.
        let mut first_entry = 0;
        for k in 0..par.strips {
            let slot_range = slots * k / par.strips..slots * (k + 1) / par.strips;
            let end_entry = if k + 1 == par.strips {
                pairs
            } else {
                par.cross_entry
                    .get(slot_range.end)
                    .map_or(pairs, |&p| (p as usize).clamp(first_entry, pairs))
            };
            let h = take_front::<R, M>(&mut history, end_entry - first_entry);
            let (f, f_rest) = core::mem::take(&mut force).split_at_mut(slot_range.len());
            let (c, c_rest) = core::mem::take(&mut touch).split_at_mut(slot_range.len());
            (force, touch) = (f_rest, c_rest);
            // Cannot fail: strips <= MAX_JOBS.
            let _ = jobs.push(CrossJob {
                law: &self.law,
                images,
                dt: self.scene.dt,
                discs,
                owner: &b.owner[..pairs],
                partner: &b.partner[l][..pairs],
                entries: &par.cross_entry[slot_range],
                first_entry,
                history: h,
                force: f,
                touch: c,
                touching: 0,
                model: PhantomData,
            });
            first_entry = end_entry;
        }
        exec.run(&mut jobs);
        jobs.iter().map(|j| j.touching).sum()
    }

    /// Phase 2: every strip's pair loop with the crossing forces, and its discs' finish; the
    /// last strip's job also runs the walls' pass, returned with its results.
    fn strip_phase<I: Images<R> + Send, U: Update<R> + Send, E: Executor>(
        &mut self,
        images: I,
        wrap: I,
        par: &mut Parallel<'_, R>,
        exec: &E,
        phase: Phase2<R, U>,
    ) -> (Sweep<R>, Option<WallPass<R>>) {
        let (n, l, free) = (self.n, self.clock.list as usize, self.free);
        let b = &mut self.b;
        let start = &b.row_start[l][..=n];
        let pairs = start[n] as usize;
        let mut history: &mut [R] = if M::ROTATION {
            &mut b.history[l][..pairs]
        } else {
            &mut []
        };
        let mut rest = b.discs.cut(n, M::ROTATION);
        let slots = par.slot_bound[par.strips] as usize;
        let mut jobs = heapless::Vec::<StripJob<'_, R, I, M, L, U>, MAX_JOBS>::new();
        for t in 0..par.strips {
            let (a, z) = (par.bound[t] as usize, par.bound[t + 1] as usize);
            let entries = start[a] as usize..start[z] as usize;
            let h = take_front::<R, M>(&mut history, entries.len());
            let (discs, tail) = rest.split(z - a, M::ROTATION);
            rest = tail;
            // Cannot fail: strips <= MAX_JOBS.
            let _ = jobs.push(StripJob {
                law: &self.law,
                images,
                wrap,
                dt: self.scene.dt,
                first: a as u32,
                free: free.clamp(a, z) - a,
                discs,
                owner: &b.owner[entries.clone()],
                partner: &b.partner[l][entries],
                history: h,
                crossing: Crossing {
                    force: &par.cross_force[..slots],
                    touch: &par.cross_touch[..slots],
                    incoming: &par.incoming[par.in_bound[t] as usize..par.in_bound[t + 1] as usize],
                    outgoing: par.slot_bound[t] as usize,
                },
                update: phase.update,
                walls: if t + 1 == par.strips {
                    phase.walls
                } else {
                    None
                },
                out: Sweep::default(),
                model: PhantomData,
            });
        }
        exec.run(&mut jobs);
        let walls = jobs.last().and_then(|j| j.walls);
        let out = jobs.iter().fold(
            Sweep {
                touching: phase.crossing,
                max_d2: R::ZERO,
                walls_moved: walls.map_or(R::ZERO, |p| p.moved),
            },
            |s, j| Sweep {
                touching: s.touching + j.out.touching,
                max_d2: s.max_d2.max(j.out.max_d2),
                ..s
            },
        );
        (out, walls)
    }
}

/// Splits the histories of the next `len` entries off the front of `history` (none for models
/// without rotation, whose history is empty).
fn take_front<'s, R, M: Model>(history: &mut &'s mut [R], len: usize) -> &'s mut [R] {
    let len = if M::ROTATION { len } else { 0 };
    let (front, rest) = core::mem::take(history).split_at_mut(len);
    *history = rest;
    front
}

/// What phase 2 needs beyond the split: the integrator's pass, the walls' pass (for the last
/// strip) and the touching crossing pairs of phase 1.
struct Phase2<R, U> {
    update: U,
    walls: Option<WallPass<R>>,
    crossing: u32,
}

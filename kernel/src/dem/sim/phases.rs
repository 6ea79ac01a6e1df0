//! The step's force computation split into jobs (module [`parallel`](crate::dem::parallel)):
//! phase 1, the pair contacts by rows of the neighbour list; phase 2, every free disc's force
//! gathered in the serial loop's order and finished by the integrator.

use super::*;

impl<R: Real, M: Model, L: ContactLaw<R>> Sim<'_, R, M, L> {
    /// The parallel counterpart of `run_sweep` (module [`parallel`](crate::dem::parallel)).
    pub(super) fn run_parallel_sweep<U: Update<R> + Send, E: Executor>(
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
        let mut jobs = heapless::Vec::<PairJob<'_, R, I, M, L>, MAX_JOBS>::new();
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
}

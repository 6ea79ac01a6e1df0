//! The step: the pair sweep (serial or split into jobs), the integrators (Adams-Bashforth-2 and
//! velocity Verlet), the walls and the seam, in the fixed order of the module doc of [`super`].

use super::*;

impl<R: Real, M: Model, L: ContactLaw<R>> Sim<'_, R, M, L> {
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
                sweep::<R, _, M, L, U>(law, &periodic, &periodic, dt, free, rows, &mut d, update)
            }
            Boundary::LeesEdwards { .. } => {
                let wrap = LeesEdwards {
                    offset: wrap_offset,
                    ..le
                };
                sweep::<R, _, M, L, U>(law, &le, &wrap, dt, free, rows, &mut d, update)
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

    /// The parallel counterpart of `run_sweep` (module [`parallel`](crate::dem::parallel)).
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
    /// several threads (module [`parallel`](crate::dem::parallel)). The result is bit-identical to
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
    fn step_ab2<G: Engine<R, M, L>>(&mut self, engine: &mut G) -> Result<StepReport, StepError> {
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
    fn step_vv<G: Engine<R, M, L>>(&mut self, engine: &mut G) -> Result<StepReport, StepError> {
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
trait Engine<R: Real, M: Model, L: ContactLaw<R>> {
    fn sweep<U: Update<R> + Send>(
        &mut self,
        sim: &mut Sim<'_, R, M, L>,
        update: U,
        wrap_offset: R,
    ) -> Sweep<R>;
}

struct SerialEngine;

impl<R: Real, M: Model, L: ContactLaw<R>> Engine<R, M, L> for SerialEngine {
    fn sweep<U: Update<R> + Send>(
        &mut self,
        sim: &mut Sim<'_, R, M, L>,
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

impl<R: Real, M: Model, L: ContactLaw<R>, E: Executor> Engine<R, M, L>
    for ParallelEngine<'_, '_, R, E>
{
    fn sweep<U: Update<R> + Send>(
        &mut self,
        sim: &mut Sim<'_, R, M, L>,
        update: U,
        wrap_offset: R,
    ) -> Sweep<R> {
        sim.run_parallel_sweep(self.par, self.exec, update, wrap_offset)
    }
}

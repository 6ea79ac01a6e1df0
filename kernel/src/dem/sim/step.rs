//! The step: the pair sweep (serial or split into jobs), the integrators (Adams-Bashforth-2 and
//! velocity Verlet), the walls and the seam, in the fixed order of the module doc of [`super`].

use super::*;

impl<R: Real, M: Model, L: ContactLaw<R>> Sim<'_, R, M, L> {
    /// Runs the pair loop and then `update` (module [`integrate`]), then the walls' pass with
    /// `motion` (module [`walls`]). Discs that move are wrapped with the seam offset
    /// `wrap_offset` (that of the new time).
    pub(super) fn run_sweep<U: Update<R>>(
        &mut self,
        update: U,
        wrap_offset: R,
        motion: WallMove<R>,
    ) -> Sweep<R> {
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
        let mut out = match self.scene.boundary {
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
        if let Some(mut pass) = self.wall_pass(motion) {
            pass.run(&mut self.b.discs.cut(n, M::ROTATION), free, M::ROTATION);
            self.clock.walls = pass.walls;
            out.walls_moved = pass.moved;
        }
        out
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
        let rebuilt = engine.ensure_list(self)?;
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
        let walls = WallMove::AdamsBashforth2 { first, half_dt };
        let out = self.forces(engine, scheme, offset, walls);
        self.clock.forces_valid = true;
        self.finish_step(out.max_d2.sqrt().max(out.walls_moved));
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
            rebuilt |= engine.ensure_list(self)?;
            let offset = self.clock.seam_offset;
            self.forces(engine, StoreForce, offset, WallMove::Hold);
            self.clock.forces_valid = true;
        }
        let (dt, m, inertia) = (self.scene.dt, self.scene.mass, self.scene.inertia);
        let half_dt = dt * R::HALF;
        let wrap_le = LeesEdwards {
            offset: self.next_seam_offset(),
            ..self.le_images()
        };
        let periodic = self.periodic_x();
        let coefficients = (dt, dt / m, dt / inertia);
        let mut walls = self.wall_pass(WallMove::Hold);
        let max_d2 = match self.scene.boundary {
            Boundary::Walls(_) => engine.drift(self, coefficients, periodic, &mut walls),
            Boundary::LeesEdwards { .. } => engine.drift(self, coefficients, wrap_le, &mut walls),
        };
        let (a_old, wall_move) = walls.map_or(([R::ZERO; 2], R::ZERO), |p| (p.a_old, p.moved));
        if let Some(p) = walls {
            self.clock.walls = p.walls;
        }
        self.finish_step(max_d2.sqrt().max(wall_move));
        rebuilt |= engine.ensure_list(self)?;
        let scheme = VerletCorrect {
            c: half_dt / m,
            ci: half_dt / inertia,
        };
        let offset = self.clock.seam_offset;
        let walls = WallMove::VerletCorrect { a_old, dt };
        let out = self.forces(engine, scheme, offset, walls);
        Ok(StepReport {
            contacts: out.touching,
            rebuilt,
        })
    }

    /// The pair loop and the integrator's pass with `update` (by `engine`), then the step's
    /// bookkeeping of the force arrays: the totals become the previous forces
    /// ([`Discs::trade_forces`](crate::dem::integrate::Discs::trade_forces)).
    fn forces<G: Engine<R, M, L>, U: Update<R> + Send>(
        &mut self,
        engine: &mut G,
        update: U,
        wrap_offset: R,
        walls: WallMove<R>,
    ) -> Sweep<R> {
        let out = engine.sweep(self, update, wrap_offset, walls);
        self.b.trade_forces();
        out
    }

    /// The end of every step's drift (the walls placed before it): the seam advanced, the skin
    /// bookkeeping and the clock.
    fn finish_step(&mut self, max_move: R) {
        if let Boundary::LeesEdwards { speed } = self.scene.boundary {
            self.clock.seam_offset = self.next_seam_offset();
            self.clock.seam_drift += (R::TWO * speed * self.scene.dt).abs();
        }
        self.clock.displacement += max_move;
        self.clock.time += self.scene.dt;
        self.clock.steps += 1;
    }
}

/// How a step rebuilds its list and computes its forces: serially, or split into jobs.
trait Engine<R: Real, M: Model, L: ContactLaw<R>> {
    fn ensure_list(&mut self, sim: &mut Sim<'_, R, M, L>) -> Result<bool, StepError>;

    /// Velocity Verlet's drift of the free discs and of the walls (`walls`, module [`walls`]);
    /// returns the discs' largest squared displacement.
    fn drift<W: Images<R> + Send>(
        &mut self,
        sim: &mut Sim<'_, R, M, L>,
        coefficients: (R, R, R),
        wrap: W,
        walls: &mut Option<WallPass<R>>,
    ) -> R;

    fn sweep<U: Update<R> + Send>(
        &mut self,
        sim: &mut Sim<'_, R, M, L>,
        update: U,
        wrap_offset: R,
        walls: WallMove<R>,
    ) -> Sweep<R>;
}

struct SerialEngine;

impl<R: Real, M: Model, L: ContactLaw<R>> Engine<R, M, L> for SerialEngine {
    fn ensure_list(&mut self, sim: &mut Sim<'_, R, M, L>) -> Result<bool, StepError> {
        sim.ensure_list()
    }

    fn drift<W: Images<R> + Send>(
        &mut self,
        sim: &mut Sim<'_, R, M, L>,
        coefficients: (R, R, R),
        wrap: W,
        walls: &mut Option<WallPass<R>>,
    ) -> R {
        let (n, free) = (sim.n, sim.free);
        let mut d = sim.b.discs.cut(n, M::ROTATION);
        walls::drift_with_walls::<R, W, M>(&mut d, free, coefficients, &wrap, walls.as_mut())
    }

    fn sweep<U: Update<R> + Send>(
        &mut self,
        sim: &mut Sim<'_, R, M, L>,
        update: U,
        wrap_offset: R,
        walls: WallMove<R>,
    ) -> Sweep<R> {
        sim.run_sweep(update, wrap_offset, walls)
    }
}

struct ParallelEngine<'p, 'a, R, E> {
    par: &'p mut Parallel<'a, R>,
    exec: &'p E,
}

impl<R: Real, M: Model, L: ContactLaw<R>, E: Executor> Engine<R, M, L>
    for ParallelEngine<'_, '_, R, E>
{
    fn ensure_list(&mut self, sim: &mut Sim<'_, R, M, L>) -> Result<bool, StepError> {
        sim.ensure_list_on(self.exec, self.par.jobs)
    }

    fn drift<W: Images<R> + Send>(
        &mut self,
        sim: &mut Sim<'_, R, M, L>,
        coefficients: (R, R, R),
        wrap: W,
        walls: &mut Option<WallPass<R>>,
    ) -> R {
        sim.parallel_drift(self.par, self.exec, coefficients, wrap, walls)
    }

    fn sweep<U: Update<R> + Send>(
        &mut self,
        sim: &mut Sim<'_, R, M, L>,
        update: U,
        wrap_offset: R,
        walls: WallMove<R>,
    ) -> Sweep<R> {
        sim.run_parallel_sweep(self.par, self.exec, update, wrap_offset, walls)
    }
}

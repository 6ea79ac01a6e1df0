//! Setting up the initial state: one disc at a time ([`Sim::set_particle`]), or random
//! non-overlapping positions and Maxwellian velocities ([`Sim::randomize`]).

use super::*;

impl<R: Real, M: Model, L: ContactLaw<R>> Sim<'_, R, M, L> {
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
            Boundary::Walls(_) => (-half + self.scene.diameter(), half - self.scene.diameter()),
            Boundary::LeesEdwards { .. } => (-half, half),
        }
    }

    /// Random non-overlapping positions (random sequential addition, up to 10,000 tries per
    /// disc) and Maxwellian velocities of temperature `theta` = <|c|^2> (each component has
    /// variance theta / 2 for m = 1; in general theta / (2m)), with the mean velocity removed;
    /// spins zero; walls at rest; time zero. A temperature that gives a disc faster than half a
    /// diameter per step is [`InitError::TooHot`].
    pub fn randomize(&mut self, rng: &mut Rng, theta: R) -> Result<(), InitError> {
        if !(theta >= R::ZERO) || !theta.is_finite() {
            return Err(InitError::BadTemperature);
        }
        self.reset_state();
        let (y_lo, y_hi) = self.free_region();
        let lx = self.scene.width;
        let d2 = self.scene.diameter().sq();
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
        let v_max = self.scene.diameter() * R::HALF / self.scene.dt;
        if !self.b.discs.vel[..f]
            .iter()
            .all(|&[vx, vy]| vx * vx + vy * vy <= v_max * v_max)
        {
            return Err(InitError::TooHot);
        }
        Ok(())
    }
}

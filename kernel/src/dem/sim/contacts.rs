//! Reading the contacts of the current state: each touching pair with its force, the elastic
//! contact energy, and the check that every disc is finite.

use super::*;

impl<R: Real, M: Model, L: ContactLaw<R>> Sim<'_, R, M, L> {
    /// Calls `visit` for every touching pair of the current neighbour list (nothing before the
    /// first step), with the contact law evaluated at the current state: the current overlap and
    /// relative velocity, the stored tangential displacement and no time step, i.e. the
    /// instantaneous forces F_n = k_n delta - eta_n v_n and F_t = -k_t u_t - eta_t v_t, Coulomb
    /// limited (module [`contact`](crate::dem::contact)). Pairs come in list order; j is a wall disc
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
                    pair_contact::<R, _, M, L>(&self.law, &periodic, R::ZERO, i, j, &discs, h)
                }
                Boundary::LeesEdwards { .. } => {
                    pair_contact::<R, _, M, L>(&self.law, &le, R::ZERO, i, j, &discs, h)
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

    /// The elastic energy stored in the contacts ([`ContactLaw::energy`]; for the linear law
    /// the sum over touching pairs of k_n delta^2 / 2 plus, for rotating models, k_t u_t^2 / 2
    /// of the tangential springs' stored histories). With the kinetic energies it is the
    /// conserved total of an elastic (eta = 0), frictionless gas.
    pub fn contact_energy(&self) -> R {
        let mut energy = R::ZERO;
        self.for_each_contact(|c| {
            let [normal, tangential] = self.law.energy(c.force.overlap, c.history);
            energy += normal;
            if M::ROTATION {
                energy += tangential;
            }
        });
        energy
    }

    /// Every free disc finite and (with walls) between the walls.
    pub(super) fn check_discs(&self) -> Result<(), StepError> {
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
}

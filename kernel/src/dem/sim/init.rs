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
        // Placed discs are linked into the list's cells (head per cell in `cell_start`, the next
        // disc of the same cell in `cell_of`; the rebuild overwrites both), so a candidate is
        // compared with the discs of its 3 x 3 cells instead of all placed ones: the same
        // accept/reject decisions, as every disc closer than sigma lies in those cells (cells are
        // a cutoff sigma + skin wide; a skin below 1e-6 sigma leaves too little margin for the
        // cell rounding, and then every placed disc is compared).
        let grid = self.grid;
        let cells = self.scene.skin >= self.scene.diameter() * R::from_f64(1e-6);
        let b = &mut self.b;
        let head = &mut b.cell_start[..grid.cells()];
        head.fill(NONE);
        let next = &mut b.cell_of[..self.free];
        let pos = &mut b.discs.pos;
        let mut unplaced = None;
        for i in 0..self.free {
            let mut placed = false;
            for _ in 0..TRIES {
                let x = rng.uniform::<R>() * lx;
                let y = y_lo + rng.uniform::<R>() * (y_hi - y_lo);
                let far = |j: usize| {
                    let [xj, yj] = pos[j];
                    let (dx, dy) = (x - xj, y - yj);
                    let (dx, dy, _) = match self.scene.boundary {
                        Boundary::Walls(_) => images.image(dx, dy, R::ZERO),
                        Boundary::LeesEdwards { .. } => le.image(dx, dy, R::ZERO),
                    };
                    dx * dx + dy * dy >= d2
                };
                let clear = if cells {
                    clear_of_cells(&grid, head, next, [x, y], far)
                } else {
                    (0..i).all(far)
                };
                if clear {
                    pos[i] = [x, y];
                    let cell = grid.cell([x, y]);
                    next[i] = head[cell];
                    head[cell] = i as u32;
                    placed = true;
                    break;
                }
            }
            if !placed {
                unplaced = Some(i);
                break;
            }
        }
        // Both as a new simulation has them (a checkpoint holds them; `cell_of` must hold an
        // order of disc indices).
        head.fill(0);
        next.fill(0);
        if let Some(placed) = unplaced {
            return Err(InitError::CannotPlace {
                placed,
                requested: self.free,
            });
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

/// The end of a cell's linked list of placed discs.
const NONE: u32 = u32::MAX;

/// Whether `far(j)` holds for every placed disc j in the 3 x 3 cells around `p` (all columns of
/// a row reached across a periodic y boundary, which a Lees-Edwards seam shifts); `head` and
/// `next` are the placed discs' linked cell lists.
fn clear_of_cells<R: Real>(
    grid: &Grid<R>,
    head: &[u32],
    next: &[u32],
    p: [R; 2],
    far: impl Fn(usize) -> bool,
) -> bool {
    let (row, column) = (grid.row(p[1]) as i64, grid.column(p[0]) as i64);
    let (nx, ny) = (grid.nx as i64, grid.ny as i64);
    for dr in -1..=1 {
        let mut r = row + dr;
        let wrapped = r < 0 || r >= ny;
        if wrapped {
            if !grid.periodic_y {
                continue;
            }
            r = r.rem_euclid(ny);
        }
        let columns = if wrapped || nx < 3 {
            0..nx
        } else {
            column - 1..column + 2
        };
        for c in columns {
            let cell = (r * nx + c.rem_euclid(nx)) as usize;
            let mut j = head.get(cell).copied().unwrap_or(NONE);
            while j != NONE {
                if !far(j as usize) {
                    return false;
                }
                j = next.get(j as usize).copied().unwrap_or(NONE);
            }
        }
    }
    true
}

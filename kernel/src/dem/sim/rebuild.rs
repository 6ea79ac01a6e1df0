//! The neighbour-list rebuild: when the list is stale, discs are re-sorted into cell order and
//! the list, its tangential histories and the row owners rebuilt (module doc of [`super`]).

use super::*;

impl<R: Real, M: Model, L: ContactLaw<R>> Sim<'_, R, M, L> {
    /// Rebuilds the neighbour list if the skin may have been crossed (or none exists), after
    /// putting the free discs in cell order (neighbours then sit close in memory). On error the
    /// discs are put back in their old order and the old list stays in force: the state is
    /// unchanged.
    pub(super) fn ensure_list(&mut self) -> Result<bool, StepError> {
        self.ensure_list_on(&InOrder, 1)
    }

    /// [`ensure_list`](Self::ensure_list) with the search and the history hand-over split into
    /// `jobs` jobs run by `exec` (module [`parallel`](crate::dem::parallel)): the same list.
    pub(super) fn ensure_list_on<E: Executor>(
        &mut self,
        exec: &E,
        jobs: usize,
    ) -> Result<bool, StepError> {
        let c = &self.clock;
        // Written so that a NaN displacement forces a rebuild (which then reports it).
        if c.list_valid && R::TWO * c.displacement + c.seam_drift <= self.scene.skin {
            return Ok(false);
        }
        self.check_discs()?;
        let (n, free) = (self.n, self.free);
        let cutoff = self.scene.diameter() + self.scene.skin;
        let (periodic, le) = (self.periodic_x(), self.le_images());
        let had_list = self.clock.list_valid;
        let new = 1 - self.clock.list as usize;
        let b = &mut self.b;
        // The free discs cell by cell (`cell_items[..free]` lists them in the new order), and
        // the wall discs' own cell list (they are not reordered) in `cell_items[free..]`.
        let (free_items, wall_items) = b.cell_items[..n].split_at_mut(free);
        let (free_cells, wall_cells) = b.cell_of[..n].split_at_mut(free);
        let pos = &b.discs.pos[..n];
        let grid = &self.grid;
        for_chunks(free_cells, (exec, jobs), |first, cells| {
            grid.cells_of(&pos[first..first + cells.len()], cells);
        });
        let mut bins = [
            BinJob {
                grid,
                pos: &pos[..free],
                first: 0,
                known: true,
                cell_of: free_cells,
                items: free_items,
                start: b.cell_start,
            },
            BinJob {
                grid,
                pos: &pos[free..],
                first: free as u32,
                known: false,
                cell_of: wall_cells,
                items: wall_items,
                start: b.wall_start,
            },
        ];
        if jobs > 1 {
            exec.run(&mut bins);
        } else {
            InOrder.run(&mut bins);
        }
        // The new order (new index k was old index order[k]), kept in `cell_of` for the
        // history hand-over: free discs in cell order, wall discs where they are.
        let order = &mut b.cell_of[..n];
        order[..free].copy_from_slice(&b.cell_items[..free]);
        for (w, o) in order.iter_mut().enumerate().skip(free) {
            *o = w as u32;
        }
        reorder::<R, M, E>(b, false, new, n, free, (exec, jobs));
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
            Boundary::Walls(_) => {
                let search = Search {
                    grid,
                    images: periodic,
                    seam_offset: R::ZERO,
                    cutoff,
                    free,
                    per_row,
                };
                build_list(&search, pos, &cells, new_start, new_partner, (exec, jobs))
            }
            Boundary::LeesEdwards { .. } => {
                let search = Search {
                    grid,
                    images: le,
                    seam_offset: le.offset,
                    cutoff,
                    free,
                    per_row,
                };
                build_list(&search, pos, &cells, new_start, new_partner, (exec, jobs))
            }
        };
        if let Err(e) = built {
            // Undo the reordering: gather with the inverse order.
            invert_order(b, new, n);
            reorder::<R, M, E>(b, true, new, n, free, (exec, jobs));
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
                let order = &b.cell_of[..n];
                carry_all(&old, order, new_start, new_partner, new_hist, (exec, jobs));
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
}

/// Reorders the free discs (identity, position, velocity, previous force, spin, previous torque)
/// so that new disc k is old disc `order[k]`, the order being in `cell_of` or, with `inverse`,
/// in the partner list `list`. The force and torque accumulators (zero between steps) and the
/// row starts of `list` serve as scratch. Each gather is split into `jobs` chunks on `exec`.
pub(super) fn reorder<R: Real, M: Model, E: Executor>(
    b: &mut Buffers<'_, R>,
    inverse: bool,
    list: usize,
    n: usize,
    free: usize,
    on: (&E, usize),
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
    gather(id, row_start[list], order, on);
    gather(pos, force, order, on);
    gather(vel, force, order, on);
    gather(force_prev, force, order, on);
    force[..free].fill([R::ZERO; 2]);
    if M::ROTATION {
        gather(spin, torque, order, on);
        gather(torque_prev, torque, order, on);
        torque[..free].fill(R::ZERO);
    }
}

/// Writes the inverse of the order in `cell_of` (new k = old order[k]) into partner list `list`:
/// inverse[old] = new.
pub(super) fn invert_order<R>(b: &mut Buffers<'_, R>, list: usize, n: usize) {
    let inverse = &mut b.partner[list];
    for (k, &o) in b.cell_of[..n].iter().enumerate() {
        inverse[o as usize] = k as u32;
    }
}

/// Writes the row of every entry of the list with row starts `start` into `owner`, for the flat
/// pair loop. The rows must be increasing and inside `owner` (the rebuild's and
/// `check_resumed`'s invariant).
pub(super) fn fill_owners(start: &[u32], owner: &mut [u32]) {
    for (i, row) in start.windows(2).enumerate() {
        // A loop, not `fill`: rows hold a few entries, and a call to memset per row cost more
        // than the rest of the rebuild's bookkeeping together.
        for o in &mut owner[row[0] as usize..row[1] as usize] {
            *o = i as u32;
        }
    }
}

/// Reorders the first `order.len()` entries of `a` so that new entry k is old entry `order[k]`,
/// through `scratch` (at least as long), in chunks on `on`.
fn gather<T: Copy + Send + Sync, E: Executor>(
    a: &mut [T],
    scratch: &mut [T],
    order: &[u32],
    on: (&E, usize),
) {
    let m = order.len();
    let source = &*a;
    for_chunks(&mut scratch[..m], on, |first, chunk| {
        for (s, &o) in chunk.iter_mut().zip(&order[first..]) {
            *s = source[o as usize];
        }
    });
    let copy = &scratch[..m];
    for_chunks(&mut a[..m], on, |first, chunk| {
        chunk.copy_from_slice(&copy[first..first + chunk.len()]);
    });
}

/// Borrows element `k` of a pair mutably and the other one shared.
pub(super) fn split_pair<'s, T>(pair: &'s mut [&mut [T]; 2], k: usize) -> (&'s mut [T], &'s [T]) {
    let [a, b] = pair;
    if k == 0 {
        (a, b)
    } else {
        (b, a)
    }
}

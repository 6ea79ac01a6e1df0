//! The Verlet neighbour list: every pair closer than the cutoff sigma + skin, found through the
//! cell list, stored as a half list in compressed rows (row i holds the partners j > i of disc
//! i), with one tangential-history slot per entry.
//!
//! The search relies on the free discs being stored in cell order (the rebuild sorts them so):
//! the free discs of cell c are then the index range `free_start[c]..free_start[c + 1]`, the
//! cells of one grid row are contiguous, and the partners j > i of free disc i among the free
//! discs of a run of adjacent cells are one index range, clipped below at i + 1 (a cell of lower
//! index holds only discs below i and clips to nothing). The 3 x 3 cells around a disc are so
//! three rows of at most two ranges each (two when the columns wrap around the periodic seam),
//! with no per-cell work. Wall discs (indices >= the free count, rigid, never sorted) have a cell
//! list of their own and are listed in the rows of the free discs they are near; wall rows are
//! empty (rigid walls do not interact with themselves). Within a row the free partners come
//! first, grid row by grid row, then the wall partners.
//!
//! The list stays valid while no pair can have closed the skin: the simulation rebuilds it when
//! twice the largest accumulated displacement plus the drift of the Lees-Edwards seam exceeds the
//! skin. At a rebuild the history of every pair that is still listed is carried over from the old
//! list (a touching pair is always still listed: it is within sigma < cutoff), so contacts keep
//! their history across rebuilds, the periodic seam and the sliding seam alike.

use super::boundary::Images;
use super::cells::Grid;
use super::storage::CapacityError;
use crate::Real;

/// Where to look and how far.
pub(crate) struct Search<'g, R, I> {
    pub grid: &'g Grid<R>,
    pub images: I,
    /// x shift of the row across the upper Lees-Edwards seam (0 with walls).
    pub seam_offset: R,
    pub cutoff: R,
    /// Discs below this index are free particles; the rest are wall discs.
    pub free: usize,
    pub per_row: usize,
}

/// The cell lists the search walks: the free discs' (ranges of the cell-sorted discs) and the
/// wall discs' (members listed).
pub(crate) struct CellLists<'s> {
    /// Free disc range of each cell (length cells + 1).
    pub free_start: &'s [u32],
    /// Wall disc members of each cell: `wall_items[wall_start[c]..wall_start[c + 1]]`.
    pub wall_start: &'s [u32],
    pub wall_items: &'s [u32],
}

/// One row's entries while it is filled.
struct Row<'p> {
    partner: &'p mut [u32],
    begin: usize,
    count: usize,
    per_row: usize,
    particle: usize,
}

impl Row<'_> {
    #[inline(always)]
    fn push(&mut self, j: u32) -> Result<(), CapacityError> {
        if self.count - self.begin >= self.per_row {
            return Err(CapacityError::Neighbours {
                particle: self.particle,
                capacity: self.per_row,
            });
        }
        if let Some(slot) = self.partner.get_mut(self.count) {
            *slot = j;
        }
        self.count += 1;
        Ok(())
    }
}

impl<R: Real, I: Images<R>> Search<'_, R, I> {
    /// Builds rows 0..pos.len() into `start` (length n + 1) and `partner`; returns the pair
    /// count. The free discs must be in cell order with `cells.free_start` their cell ranges.
    pub fn build(
        &self,
        pos: &[[R; 2]],
        cells: &CellLists<'_>,
        start: &mut [u32],
        partner: &mut [u32],
    ) -> Result<usize, CapacityError> {
        let free = self.free.min(pos.len());
        start[0] = 0;
        let count = self.build_rows(pos, cells, 0..free, &mut start[1..=free], partner)?;
        for s in start[free + 1..=pos.len()].iter_mut() {
            *s = count as u32;
        }
        Ok(count)
    }

    /// Builds the rows of free discs `rows` into `partner` from its start: `ends[k]` is the end
    /// of row `rows.start + k` (relative to `partner`). Returns the entries written.
    pub fn build_rows(
        &self,
        pos: &[[R; 2]],
        cells: &CellLists<'_>,
        rows: core::ops::Range<usize>,
        ends: &mut [u32],
        partner: &mut [u32],
    ) -> Result<usize, CapacityError> {
        let g = self.grid;
        let cutoff2 = self.cutoff * self.cutoff;
        let mut row = Row {
            partner,
            begin: 0,
            count: 0,
            per_row: self.per_row,
            particle: 0,
        };
        for (end, i) in ends.iter_mut().zip(rows) {
            let Some(&[xi, yi]) = pos.get(i) else {
                break;
            };
            row.begin = row.count;
            row.particle = i;
            let ry = g.row(yi) as i64;
            let runs = g.column_runs(
                g.column_index(xi - self.cutoff),
                g.column_index(xi + self.cutoff),
            );
            let mut walls = [(0usize, 0usize); 6];
            let mut wall_runs = 0;
            for d in -1i64..=1 {
                let mut r = ry + d;
                let mut row_runs = runs;
                if r < 0 || r >= g.ny as i64 {
                    if !g.periodic_y {
                        continue;
                    }
                    let shift = if r < 0 {
                        r += g.ny as i64;
                        self.seam_offset
                    } else {
                        r -= g.ny as i64;
                        -self.seam_offset
                    };
                    let xs = xi + shift;
                    row_runs = g.column_runs(
                        g.column_index(xs - self.cutoff),
                        g.column_index(xs + self.cutoff),
                    );
                }
                for &(a, b) in row_runs.as_slice() {
                    let first = r as usize * g.nx + a;
                    let last = r as usize * g.nx + b + 1;
                    let lo = (cells.free_start[first] as usize).max(i + 1);
                    let hi = cells.free_start[last] as usize;
                    for (j, &[xj, yj]) in pos.iter().enumerate().take(hi).skip(lo) {
                        let (dx, dy, _) = self.images.image(xi - xj, yi - yj, R::ZERO);
                        if dx * dx + dy * dy < cutoff2 {
                            row.push(j as u32)?;
                        }
                    }
                    let w = (
                        cells.wall_start[first] as usize,
                        cells.wall_start[last] as usize,
                    );
                    if w.0 < w.1 {
                        walls[wall_runs] = w;
                        wall_runs += 1;
                    }
                }
            }
            for &(lo, hi) in &walls[..wall_runs] {
                for &j in cells.wall_items.get(lo..hi).unwrap_or(&[]) {
                    let Some(&[xj, yj]) = pos.get(j as usize) else {
                        continue;
                    };
                    let (dx, dy, _) = self.images.image(xi - xj, yi - yj, R::ZERO);
                    if dx * dx + dy * dy < cutoff2 {
                        row.push(j)?;
                    }
                }
            }
            *end = row.count as u32;
        }
        Ok(row.count)
    }
}

/// One neighbour list: row starts, partners and (for rotating models) histories.
pub(crate) struct ListRef<'s, R> {
    pub start: &'s [u32],
    pub partner: &'s [u32],
    pub history: &'s [R],
}

/// Copies the history of every pair of `old` that is also in `new` (rows are short, so a linear
/// search of the old row is cheapest); new pairs start with zero history. The discs were
/// reordered between the lists: new index k was old index `order[k]`, so a pair (i, j) of the
/// new list was listed in the old row of whichever of the two came first in the old order (the
/// reorder can swap them: a disc that crosses into a lower row of cells, across the periodic
/// seam, comes before its partner afterwards). Only the new rows `rows` are done; `new_history`
/// holds their entries (from `new_start[rows.start]`).
pub(crate) fn carry_history<R: Real>(
    old: &ListRef<'_, R>,
    order: &[u32],
    rows: core::ops::Range<usize>,
    new_start: &[u32],
    new_partner: &[u32],
    new_history: &mut [R],
) {
    let base = new_start[rows.start] as usize;
    let old_history = |owner: u32, partner: u32| {
        let row = old.start[owner as usize] as usize..old.start[owner as usize + 1] as usize;
        old.partner[row.clone()]
            .iter()
            .position(|&q| q == partner)
            .and_then(|k| old.history.get(row.start + k).copied())
    };
    for i in rows {
        let o = order[i];
        let new_row = new_start[i] as usize..new_start[i + 1] as usize;
        let hist_row = new_row.start - base..new_row.end - base;
        for (&p, h) in new_partner[new_row]
            .iter()
            .zip(new_history[hist_row].iter_mut())
        {
            let was = order[p as usize];
            let (first, second) = if o < was { (o, was) } else { (was, o) };
            *h = old_history(first, second).unwrap_or(R::ZERO);
        }
    }
}

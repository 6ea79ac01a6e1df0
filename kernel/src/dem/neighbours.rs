//! The Verlet neighbour list: every pair closer than the cutoff sigma + skin, found through the
//! cell list, stored as a half list in compressed rows (row i holds the partners j > i of disc
//! i), with one tangential-history slot per entry.
//!
//! The list stays valid while no pair can have closed the skin: the simulation rebuilds it when
//! twice the largest accumulated displacement plus the drift of the Lees-Edwards seam exceeds the
//! skin. At a rebuild the history of every pair that is still listed is carried over from the old
//! list (a touching pair is always still listed: it is within sigma < cutoff), so contacts keep
//! their history across rebuilds, the periodic seam and the sliding seam alike. Pairs of two wall
//! discs are never listed (rigid walls do not interact with themselves).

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

impl<R: Real, I: Images<R>> Search<'_, R, I> {
    /// Builds rows 0..pos.len() into `start` (length n + 1) and `partner`; returns the pair
    /// count.
    pub fn build(
        &self,
        pos: &[[R; 2]],
        cell_items: &[u32],
        cell_start: &[u32],
        start: &mut [u32],
        partner: &mut [u32],
    ) -> Result<usize, CapacityError> {
        let g = self.grid;
        let cutoff2 = self.cutoff * self.cutoff;
        let mut count = 0usize;
        start[0] = 0;
        for (i, &[xi, yi]) in pos.iter().enumerate() {
            let row_begin = count;
            let ry = g.row(yi) as i64;
            for d in -1i64..=1 {
                let mut r = ry + d;
                let mut shift = R::ZERO;
                if r < 0 || r >= g.ny as i64 {
                    if !g.periodic_y {
                        continue;
                    }
                    if r < 0 {
                        r += g.ny as i64;
                        shift = self.seam_offset;
                    } else {
                        r -= g.ny as i64;
                        shift = -self.seam_offset;
                    }
                }
                let xs = xi + shift;
                let c0 = ((xs - self.cutoff) * g.inv_cx).floor().to_f64() as i64;
                let c1 = ((xs + self.cutoff) * g.inv_cx).floor().to_f64() as i64;
                for c in c0..=c1 {
                    let cell = r as usize * g.nx + c.rem_euclid(g.nx as i64) as usize;
                    let members =
                        &cell_items[cell_start[cell] as usize..cell_start[cell + 1] as usize];
                    for &j in members {
                        let ju = j as usize;
                        if ju <= i || (i >= self.free && ju >= self.free) {
                            continue;
                        }
                        let [xj, yj] = pos[ju];
                        let (dx, dy, _) = self.images.image(xi - xj, yi - yj, R::ZERO);
                        if dx * dx + dy * dy < cutoff2 {
                            if count - row_begin >= self.per_row {
                                return Err(CapacityError::Neighbours {
                                    particle: i,
                                    capacity: self.per_row,
                                });
                            }
                            partner[count] = j;
                            count += 1;
                        }
                    }
                }
            }
            start[i + 1] = count as u32;
        }
        Ok(count)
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
/// reordered between the lists: new index k was old index `order[k]`.
pub(crate) fn carry_history<R: Real>(
    old: &ListRef<'_, R>,
    order: &[u32],
    new_start: &[u32],
    new_partner: &[u32],
    new_history: &mut [R],
) {
    for (i, &o) in order.iter().enumerate() {
        let o = o as usize;
        let old_row = old.start[o] as usize..old.start[o + 1] as usize;
        let old_partners = &old.partner[old_row.clone()];
        let old_hist = &old.history[old_row];
        let new_row = new_start[i] as usize..new_start[i + 1] as usize;
        for (&p, h) in new_partner[new_row.clone()]
            .iter()
            .zip(new_history[new_row].iter_mut())
        {
            let was = order[p as usize];
            *h = old_partners
                .iter()
                .position(|&q| q == was)
                .and_then(|k| old_hist.get(k).copied())
                .unwrap_or(R::ZERO);
        }
    }
}

/// Reorders the first `order.len()` entries of `a` so that new entry k is old entry `order[k]`,
/// through `scratch` (at least as long).
pub(crate) fn gather<T: Copy>(a: &mut [T], scratch: &mut [T], order: &[u32]) {
    let m = order.len();
    for (s, &o) in scratch[..m].iter_mut().zip(order) {
        *s = a[o as usize];
    }
    a[..m].copy_from_slice(&scratch[..m]);
}

//! The cell list: a uniform grid of cells at least one cutoff wide, filled by a counting sort,
//! so that all neighbours of a disc within the cutoff lie in the 3 x 3 cells around it (with the
//! row across a Lees-Edwards seam shifted by the seam's offset). O(N) to build, no per-cell
//! capacity: cell members are stored contiguously, cell by cell, in increasing index order.

use super::error::SetupError;
use super::storage::CapacityError;
use crate::Real;

/// The grid geometry.
#[derive(Clone, Copy, Debug, PartialEq)]
pub(crate) struct Grid<R> {
    pub nx: usize,
    pub ny: usize,
    pub inv_cx: R,
    pub inv_cy: R,
    pub cx: R,
    pub y0: R,
    /// Periodic in y (Lees-Edwards) or clipped (walls).
    pub periodic_y: bool,
}

impl<R: Real> Grid<R> {
    /// A grid over x in [0, lx) and y in [y0, y1) with cells no smaller than `cutoff`; periodic
    /// directions need at least 3 cells so that the 3 x 3 stencil holds no cell twice.
    pub fn new(
        lx: R,
        y0: R,
        y1: R,
        cutoff: R,
        periodic_y: bool,
        capacity: usize,
    ) -> Result<Self, SetupError> {
        let count = |len: R| {
            let n = (len / cutoff).floor().to_f64();
            if n >= 1.0 {
                n.min(1e9) as usize
            } else {
                0
            }
        };
        let nx = count(lx);
        let ny = count(y1 - y0).max(1);
        if nx < 3 || (periodic_y && ny < 3) {
            return Err(SetupError::BoxTooSmall);
        }
        let needed = nx.saturating_mul(ny);
        if needed > capacity {
            return Err(CapacityError::Cells { needed, capacity }.into());
        }
        let cx = lx / R::from_u32(nx as u32);
        let cy = (y1 - y0) / R::from_u32(ny as u32);
        Ok(Self {
            nx,
            ny,
            inv_cx: R::ONE / cx,
            inv_cy: R::ONE / cy,
            cx,
            y0,
            periodic_y,
        })
    }

    /// The number of cells.
    pub fn cells(&self) -> usize {
        self.nx * self.ny
    }

    /// The column of x (any x; wrapped periodically).
    #[inline]
    pub fn column(&self, x: R) -> usize {
        let c = (x * self.inv_cx).floor().to_f64() as i64;
        c.rem_euclid(self.nx as i64) as usize
    }

    /// The row of y, clipped to the grid (a disc outside the walls lands in the edge row).
    #[inline]
    pub fn row(&self, y: R) -> usize {
        let r = ((y - self.y0) * self.inv_cy).floor().to_f64() as i64;
        r.clamp(0, self.ny as i64 - 1) as usize
    }

    /// Sorts discs 0..n into cells: `cell_of[i]` is the cell of disc i, the members of cell c are
    /// `items[start[c]..start[c + 1]]` in increasing order.
    pub fn bin(&self, pos: &[[R; 2]], cell_of: &mut [u32], items: &mut [u32], start: &mut [u32]) {
        let nc = self.cells();
        let start = &mut start[..=nc];
        start.fill(0);
        for (c, &[xi, yi]) in cell_of.iter_mut().zip(pos) {
            let cell = self.row(yi) * self.nx + self.column(xi);
            *c = cell as u32;
            start[cell] += 1;
        }
        let mut begin = 0;
        for s in start[..nc].iter_mut() {
            let count = *s;
            *s = begin;
            begin += count;
        }
        for (i, &c) in cell_of.iter().enumerate() {
            let slot = &mut start[c as usize];
            items[*slot as usize] = i as u32;
            *slot += 1;
        }
        for c in (1..=nc).rev() {
            start[c] = start[c - 1];
        }
        start[0] = 0;
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn counting_sort_puts_every_disc_in_its_cell_once() {
        let grid = Grid::<f64>::new(10.0, -5.0, 5.0, 1.2, false, 100).unwrap();
        assert_eq!((grid.nx, grid.ny), (8, 8));
        let pos = [
            [0.1, -4.9],
            [9.9, 4.9],
            [5.0, 0.0],
            [0.2, -4.95],
            [3.3, 7.0],
        ];
        let mut cell_of = [0u32; 5];
        let mut items = [0u32; 5];
        let mut start = [0u32; 65];
        grid.bin(&pos, &mut cell_of, &mut items, &mut start);
        assert_eq!(start[64], 5);
        assert_eq!(&items[start[0] as usize..start[1] as usize], &[0, 3]);
        for (i, &c) in cell_of.iter().enumerate() {
            let members = &items[start[c as usize] as usize..start[c as usize + 1] as usize];
            assert!(members.contains(&(i as u32)));
        }
        // y = 7 is above the grid: clipped into the top row.
        assert_eq!(cell_of[4] as usize / 8, 7);
    }

    #[test]
    fn too_small_boxes_and_too_many_cells_are_errors() {
        assert_eq!(
            Grid::<f64>::new(2.0, 0.0, 10.0, 1.0, false, 100),
            Err(SetupError::BoxTooSmall)
        );
        assert_eq!(
            Grid::<f64>::new(100.0, 0.0, 100.0, 1.0, false, 100),
            Err(SetupError::Capacity(CapacityError::Cells {
                needed: 10_000,
                capacity: 100
            }))
        );
    }
}

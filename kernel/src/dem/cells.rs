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

    /// The column of x (any x within two box widths of the box; wrapped periodically).
    #[inline]
    pub fn column(&self, x: R) -> usize {
        self.wrap_column(cell_index(x * self.inv_cx))
    }

    /// The unwrapped column index of x.
    #[inline]
    pub fn column_index(&self, x: R) -> i64 {
        cell_index(x * self.inv_cx)
    }

    /// A column index within two grid widths of the grid, wrapped into 0..nx.
    #[inline]
    pub fn wrap_column(&self, mut c: i64) -> usize {
        let nx = self.nx as i64;
        if c < 0 {
            c += nx;
        }
        if c < 0 {
            c += nx;
        }
        if c >= nx {
            c -= nx;
        }
        if c >= nx {
            c -= nx;
        }
        c.clamp(0, nx - 1) as usize
    }

    /// The columns c0..=c1 (unwrapped indices within two grid widths of the grid, c0 <= c1) as
    /// at most two runs of adjacent wrapped columns (a, b), a <= b: two when the range crosses
    /// the periodic seam. A range wider than the grid is cut to one grid width, so that no
    /// column appears twice.
    #[inline]
    pub fn column_runs(&self, c0: i64, c1: i64) -> Runs {
        let nx = self.nx;
        let a = self.wrap_column(c0);
        let len = ((c1 - c0).max(0) as usize + 1).min(nx);
        if a + len <= nx {
            Runs {
                runs: [(a, a + len - 1), (0, 0)],
                count: 1,
            }
        } else {
            Runs {
                runs: [(a, nx - 1), (0, a + len - 1 - nx)],
                count: 2,
            }
        }
    }

    /// The row of y, clipped to the grid (a disc outside the walls lands in the edge row).
    #[inline]
    pub fn row(&self, y: R) -> usize {
        cell_index((y - self.y0) * self.inv_cy).clamp(0, self.ny as i64 - 1) as usize
    }

    /// The cell of a position.
    #[inline]
    pub fn cell(&self, [x, y]: [R; 2]) -> usize {
        self.row(y) * self.nx + self.column(x)
    }

    /// Sorts the discs at `pos`, numbered from `first`, into cells by a counting sort: the
    /// members of cell c are `items[start[c]..start[c + 1]]`, in increasing order. `cell_of`
    /// (as long as `pos`) is scratch for each disc's cell.
    #[cfg(test)]
    pub fn bin(
        &self,
        pos: &[[R; 2]],
        first: u32,
        cell_of: &mut [u32],
        items: &mut [u32],
        start: &mut [u32],
    ) {
        self.cells_of(pos, cell_of);
        self.sort_by_cell(cell_of, pos.len(), first, items, start);
    }

    /// The cell of each position, into `cell_of` (the first part of [`bin`](Self::bin)).
    pub fn cells_of(&self, pos: &[[R; 2]], cell_of: &mut [u32]) {
        for (c, &p) in cell_of.iter_mut().zip(pos) {
            *c = self.cell(p) as u32;
        }
    }

    /// The counting sort of [`bin`](Self::bin) for the `count` discs whose cells are in
    /// `cell_of` (cells below [`cells`](Self::cells)).
    pub fn sort_by_cell(
        &self,
        cell_of: &[u32],
        count: usize,
        first: u32,
        items: &mut [u32],
        start: &mut [u32],
    ) {
        let nc = self.cells();
        let start = &mut start[..=nc];
        start.fill(0);
        for &c in cell_of.iter().take(count) {
            start[c as usize] += 1;
        }
        // Inclusive sums: start[c] is the end of cell c; filling backwards from the ends leaves
        // each start[c] at the beginning of cell c and the members in increasing order.
        let mut end = 0;
        for s in start[..nc].iter_mut() {
            end += *s;
            *s = end;
        }
        start[nc] = end;
        for (k, &c) in cell_of.iter().enumerate().take(count).rev() {
            let slot = &mut start[c as usize];
            *slot -= 1;
            items[*slot as usize] = first + k as u32;
        }
    }
}

/// One or two runs of adjacent columns ([`Grid::column_runs`]).
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub(crate) struct Runs {
    runs: [(usize, usize); 2],
    count: usize,
}

impl Runs {
    /// The runs (a, b), a <= b.
    #[inline]
    pub fn as_slice(&self) -> &[(usize, usize)] {
        &self.runs[..self.count.min(2)]
    }
}

/// floor(v) as an integer for v > -2^20, without a libm call: v + 2^20 is positive, so the
/// cast truncates it downwards. Near an integer the addition may round v onto it, so a disc
/// within ~1e-10 of a cell edge may be binned into the next cell; the map v -> index is still
/// monotone, and the cell list only needs that (a neighbour within [x - r, x + r] is binned
/// within [index(x - r), index(x + r)]), so binning and search stay consistent.
#[inline(always)]
fn cell_index<R: Real>(v: R) -> i64 {
    const SHIFT: f64 = (1u64 << 20) as f64;
    let shifted = v.to_f64() + SHIFT;
    if shifted > 0.0 {
        shifted as i64 - (1 << 20)
    } else {
        -(1 << 20)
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
        grid.bin(&pos, 10, &mut cell_of, &mut items, &mut start);
        assert_eq!(start[64], 5);
        assert_eq!(&items[start[0] as usize..start[1] as usize], &[10, 13]);
        for (k, &p) in pos.iter().enumerate() {
            let c = grid.cell(p);
            let members = &items[start[c] as usize..start[c + 1] as usize];
            assert!(members.contains(&(10 + k as u32)));
        }
        // y = 7 is above the grid: clipped into the top row.
        assert_eq!(grid.cell(pos[4]) / 8, 7);
    }

    #[test]
    fn column_runs_split_at_the_seam_and_never_repeat_a_column() {
        let grid = Grid::<f64>::new(10.0, -5.0, 5.0, 1.2, false, 100).unwrap();
        let runs = |c0, c1| grid.column_runs(c0, c1);
        assert_eq!(runs(2, 4).as_slice(), &[(2, 4)]);
        assert_eq!(runs(-1, 1).as_slice(), &[(7, 7), (0, 1)]);
        assert_eq!(runs(6, 8).as_slice(), &[(6, 7), (0, 0)]);
        assert_eq!(runs(8, 10).as_slice(), &[(0, 2)]);
        // Wider than the grid: every column once.
        assert_eq!(runs(3, 20).as_slice(), &[(3, 7), (0, 2)]);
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

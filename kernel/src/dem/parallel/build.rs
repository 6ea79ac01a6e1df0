//! The neighbour-list rebuild split into jobs (module doc of [`super`]): the search by ranges
//! of discs, each into its own part of the partner array, and the history hand-over by ranges
//! of rows. The list is the serial rebuild's, entry for entry.

use core::ops::Range;

use super::{Executor, Job, MAX_JOBS};
use crate::dem::boundary::Images;
use crate::dem::cells::Grid;
use crate::dem::neighbours::{carry_history, CellLists, ListRef, Search};
use crate::dem::storage::CapacityError;
use crate::Real;

/// The search of rows `rows` into `partner` (the range's own part; `ends` relative to it).
pub(crate) struct BuildJob<'s, R, I> {
    search: &'s Search<'s, R, I>,
    pos: &'s [[R; 2]],
    cells: &'s CellLists<'s>,
    rows: Range<usize>,
    ends: &'s mut [u32],
    partner: &'s mut [u32],
    result: Result<usize, CapacityError>,
}

impl<R: Real, I: Images<R> + Sync> Job for BuildJob<'_, R, I> {
    fn run(&mut self) {
        self.result = self.search.build_rows(
            self.pos,
            self.cells,
            self.rows.clone(),
            self.ends,
            self.partner,
        );
    }
}

/// [`Search::build`] split into `jobs` ranges of discs run by `exec`: the same list (and the
/// same error: that of the first row that overflows).
pub(crate) fn build_list<R: Real, I: Images<R> + Sync, E: Executor>(
    search: &Search<'_, R, I>,
    pos: &[[R; 2]],
    cells: &CellLists<'_>,
    start: &mut [u32],
    partner: &mut [u32],
    (exec, jobs): (&E, usize),
) -> Result<usize, CapacityError> {
    let n = pos.len();
    let free = search.free.min(n);
    let k = search.per_row;
    let jobs = jobs.clamp(1, MAX_JOBS);
    if jobs == 1 || free.saturating_mul(k) > partner.len() || start.len() <= n {
        return search.build(pos, cells, start, partner);
    }
    let bound = |t: usize| free * t / jobs;
    let mut list = heapless::Vec::<BuildJob<'_, R, I>, MAX_JOBS>::new();
    {
        let (mut ends, mut rest) = (&mut start[1..=free], &mut partner[..free * k]);
        for t in 0..jobs {
            let rows = bound(t)..bound(t + 1);
            let (e, e_rest) = core::mem::take(&mut ends).split_at_mut(rows.len());
            let (p, p_rest) = core::mem::take(&mut rest).split_at_mut(rows.len() * k);
            (ends, rest) = (e_rest, p_rest);
            // Cannot fail: jobs <= MAX_JOBS.
            let _ = list.push(BuildJob {
                search,
                pos,
                cells,
                rows,
                ends: e,
                partner: p,
                result: Ok(0),
            });
        }
        exec.run(&mut list);
    }
    let mut counts = [0usize; MAX_JOBS];
    for (count, job) in counts.iter_mut().zip(&list) {
        *count = job.result?;
    }
    drop(list);
    // Move the parts together in order (each moves down, never over a part not yet moved)
    // and make the row ends absolute.
    let mut offset = 0;
    for (t, &count) in counts.iter().enumerate().take(jobs) {
        let (rows, src) = (bound(t)..bound(t + 1), bound(t) * k);
        if t > 0 {
            partner.copy_within(src..src + count, offset);
            for e in &mut start[rows.start + 1..=rows.end] {
                *e += offset as u32;
            }
        }
        offset += count;
    }
    start[0] = 0;
    for s in &mut start[free + 1..=n] {
        *s = offset as u32;
    }
    Ok(offset)
}

/// The history hand-over of new rows `rows` (module `neighbours`, [`carry_history`]).
pub(crate) struct CarryJob<'s, R> {
    old: &'s ListRef<'s, R>,
    order: &'s [u32],
    rows: Range<usize>,
    start: &'s [u32],
    partner: &'s [u32],
    history: &'s mut [R],
}

impl<R: Real> Job for CarryJob<'_, R> {
    fn run(&mut self) {
        carry_history(
            self.old,
            self.order,
            self.rows.clone(),
            self.start,
            self.partner,
            self.history,
        );
    }
}

/// [`carry_history`] of all rows, split into `jobs` ranges run by `exec`.
pub(crate) fn carry_all<R: Real, E: Executor>(
    old: &ListRef<'_, R>,
    order: &[u32],
    start: &[u32],
    partner: &[u32],
    history: &mut [R],
    (exec, jobs): (&E, usize),
) {
    let n = order.len();
    let jobs = jobs.clamp(1, MAX_JOBS);
    let mut list = heapless::Vec::<CarryJob<'_, R>, MAX_JOBS>::new();
    let mut rest = &mut history[..start[n] as usize];
    for t in 0..jobs {
        let rows = n * t / jobs..n * (t + 1) / jobs;
        let len = (start[rows.end].saturating_sub(start[rows.start]) as usize).min(rest.len());
        let (h, h_rest) = core::mem::take(&mut rest).split_at_mut(len);
        rest = h_rest;
        // Cannot fail: jobs <= MAX_JOBS.
        let _ = list.push(CarryJob {
            old,
            order,
            rows,
            start,
            partner,
            history: h,
        });
    }
    exec.run(&mut list);
}

/// One counting sort into cells ([`Grid::sort_by_cell`]) of discs `first..` at `pos`, their
/// cells computed first unless `known`: the free discs' and the wall discs' sorts are
/// independent and run as two jobs.
pub(crate) struct BinJob<'s, R> {
    pub grid: &'s Grid<R>,
    pub pos: &'s [[R; 2]],
    pub first: u32,
    pub known: bool,
    pub cell_of: &'s mut [u32],
    pub items: &'s mut [u32],
    pub start: &'s mut [u32],
}

impl<R: Real> Job for BinJob<'_, R> {
    fn run(&mut self) {
        if !self.known {
            self.grid.cells_of(self.pos, self.cell_of);
        }
        let count = self.pos.len();
        self.grid
            .sort_by_cell(self.cell_of, count, self.first, self.items, self.start);
    }
}

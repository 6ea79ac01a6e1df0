//! A slice cut into contiguous chunks, one job each: the rebuild's per-disc passes (the cell
//! of each disc, the gathers of the reorder) split like the step.

use super::{Executor, Job, MAX_JOBS};

/// `f(first, chunk)` on one chunk of a slice, `first` being the chunk's offset in it.
struct ChunkJob<'s, T, F> {
    first: usize,
    chunk: &'s mut [T],
    f: &'s F,
}

impl<T: Send, F: Fn(usize, &mut [T]) + Sync> Job for ChunkJob<'_, T, F> {
    fn run(&mut self) {
        (self.f)(self.first, self.chunk);
    }
}

/// Runs `f(first, chunk)` on `jobs` contiguous chunks of `data` (the last ones may be empty),
/// on `exec`; with one job, on the whole slice here. `f` must give each element a result that
/// does not depend on the split.
pub(crate) fn for_chunks<T: Send, F: Fn(usize, &mut [T]) + Sync, E: Executor>(
    data: &mut [T],
    (exec, jobs): (&E, usize),
    f: F,
) {
    let jobs = jobs.clamp(1, MAX_JOBS);
    if jobs == 1 {
        f(0, data);
        return;
    }
    let n = data.len();
    let mut list = heapless::Vec::<ChunkJob<'_, T, F>, MAX_JOBS>::new();
    let mut rest = data;
    for t in 0..jobs {
        let (first, end) = (n * t / jobs, n * (t + 1) / jobs);
        let (chunk, tail) = core::mem::take(&mut rest).split_at_mut(end - first);
        rest = tail;
        // Cannot fail: jobs <= MAX_JOBS.
        let _ = list.push(ChunkJob {
            first,
            chunk,
            f: &f,
        });
    }
    exec.run(&mut list);
}

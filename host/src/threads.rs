//! The host's executor for the kernel's parallel step, and the one meaning of every command's
//! `--threads`: N worker threads in all (the calling thread is one of them), 0 for all cores.
//!
//! The thesis scene's step takes about 25 us on one core, and the parallel step hands out work
//! twice per step (module `dem::parallel` of the kernel), so a hand-out must cost well under a
//! microsecond. A general pool (rayon's `install`) parks the calling thread on a condition
//! variable and wakes workers through the kernel, tens of microseconds a round on this machine
//! (measured: the parallel step on rayon ran at 3.97e7 particle-steps/s on one thread against
//! 1.58e8 serial). [`Pool`] keeps its workers spinning on one atomic word between hand-outs
//! (parking them after [`SPIN`] without work), and the calling thread takes jobs too.
//!
//! Protocol: the caller writes the round's job table, then publishes the round number in one
//! atomic word; each thread runs a fixed share of the jobs, and each worker then says it is
//! done with the round, also with an empty share (a worker that was not waited for could read
//! the next round's table as this one's and run its jobs twice); the caller returns when all
//! have. The share is fixed (thread w of T runs the jobs k with
//! (len - 1 - k) mod T = w; the caller is thread 0 and so runs the last job) so that a strip of
//! the kernel's step stays on one core from step to step, with its data in that core's cache;
//! with jobs claimed first-come the strips changed cores at random and a step took up to twice as
//! long. The caller runs the last strip, the one with the wall discs and the walls' pass. Every
//! job is run exactly once, and the results do not depend on which thread ran it (the kernel's
//! jobs write disjoint data).
//!
//! Memory order: the round is published with a release store and read with acquire loads, so a
//! worker that sees it sees the table, the jobs and the cleared `done` written before it; each
//! worker's `done` increment is a release and the caller's wait an acquire, so the caller sees
//! every job's writes (and any panic flag) once it has seen all increments. The other accesses
//! are relaxed (on x86 the stores are then plain moves, not locked exchanges).

use std::cell::Cell;
use std::marker::PhantomData;
use std::panic::{catch_unwind, AssertUnwindSafe};
use std::sync::atomic::Ordering::{Acquire, Relaxed, Release};
use std::sync::atomic::{AtomicBool, AtomicPtr, AtomicU64, AtomicUsize};
use std::sync::Arc;
use std::thread::JoinHandle;
use std::time::{Duration, Instant};

use granshear_kernel::dem::{Executor, Job};

/// How long a worker spins without work before it parks.
pub const SPIN: Duration = Duration::from_micros(200);

/// Free discs from which `granshear run` uses all cores unless told (`--threads` not given):
/// below it the two hand-outs per step cost more than half a step saves (measured with
/// `granshear bench --side S --threads 2`, docs/PERFORMANCE.md).
pub const PARALLEL_FROM: usize = 2000;

/// Parses `--threads`: `auto` or 0 for all cores, N for N threads in all (1 to 64).
pub fn parse(s: &str) -> Result<usize, String> {
    let s = s.trim();
    if s.eq_ignore_ascii_case("auto") {
        return Ok(0);
    }
    match s.parse::<usize>() {
        Ok(n) if n <= granshear_kernel::dem::parallel::MAX_JOBS => Ok(n),
        Ok(n) => Err(format!(
            "{n} threads is more than the parallel step splits into (at most {})",
            granshear_kernel::dem::parallel::MAX_JOBS
        )),
        Err(_) => Err(format!(
            "{s:?} is not a thread count: give auto (or 0) for all cores, or a number"
        )),
    }
}

/// The threads for a run of `discs` free discs when `--threads` was not given: all cores from
/// [`PARALLEL_FROM`] discs on (when there is more than one), else 1. Prints the choice.
pub fn for_scene(discs: usize) -> anyhow::Result<usize> {
    let cores = std::thread::available_parallelism().map_or(1, usize::from);
    let threads = if discs >= PARALLEL_FROM { cores } else { 1 };
    let why = if cores == 1 {
        "one core".to_string()
    } else if threads == 1 {
        format!("{discs} discs, fewer than {PARALLEL_FROM}: the serial step is faster")
    } else {
        format!("{discs} discs, at least {PARALLEL_FROM}: the parallel step on all cores")
    };
    eprintln!("threads: {threads} ({why}; --threads N to choose)");
    Ok(threads)
}

/// The number of threads `--threads n` asks for: `n`, or all cores for 0. Warns (on stderr)
/// when `n` exceeds the cores: spinning workers then take turns on a core and every step waits
/// for the slowest.
pub fn count(n: usize) -> anyhow::Result<usize> {
    let cores = std::thread::available_parallelism().map(usize::from);
    if n > 0 {
        if let Ok(cores) = cores {
            if n > cores {
                eprintln!(
                    "warning: --threads {n} is more than this machine's {cores} cores; \
                     the threads will take turns and the parallel step will be slower"
                );
            }
        }
        return Ok(n);
    }
    cores.map_err(|e| anyhow::anyhow!("--threads 0 (all cores): cannot count the cores: {e}"))
}

/// Runs job `k` of the table at `jobs` (a `*mut J`).
type RunFn = unsafe fn(jobs: *mut (), k: usize);

/// Runs job `k` of a `[J]` whose first element is at `jobs`.
///
/// # Safety
/// `jobs` points to a live `[J]` of more than `k` elements, and no other reference to element
/// `k` exists while this runs.
unsafe fn run_job<J: Job>(jobs: *mut (), k: usize) {
    // SAFETY: by the caller's contract, element k is in bounds and exclusively ours.
    unsafe { (*jobs.cast::<J>().add(k)).run() }
}

/// What the caller and the workers share.
struct Shared {
    /// The current round (0: none yet).
    round: AtomicU64,
    /// The current round's job table: its start, its length and how to run an element.
    table: AtomicPtr<()>,
    len: AtomicUsize,
    run: AtomicUsize,
    /// Threads in all.
    threads: usize,
    /// Workers that have finished their share of the current round.
    done: AtomicUsize,
    /// A job panicked.
    panicked: AtomicBool,
    stop: AtomicBool,
}

impl Shared {
    /// Runs thread `w`'s share of the current round's jobs.
    fn work(&self, w: usize) {
        // The table was written before the round was published, and the next round's cannot be
        // written before every worker has finished this one (an empty share included: a worker
        // with nothing to do must not read the next round's table as this one's).
        let (table, len, run) = (
            self.table.load(Relaxed),
            self.len.load(Relaxed),
            self.run.load(Relaxed),
        );
        for k in (0..len).rev().skip(w).step_by(self.threads) {
            // SAFETY: `run` was stored from a `RunFn` for this round's table, which stays
            // alive until every worker is done with the round; job k belongs to this thread
            // alone.
            let result = catch_unwind(AssertUnwindSafe(|| unsafe {
                let run: RunFn = std::mem::transmute::<usize, RunFn>(run);
                run(table, k)
            }));
            if result.is_err() {
                self.panicked.store(true, Relaxed);
            }
        }
    }
}

/// A pool of spinning worker threads running the kernel's jobs (module doc). Not shareable
/// between threads: one caller at a time.
pub struct Pool {
    shared: Arc<Shared>,
    workers: Vec<JoinHandle<()>>,
    round: Cell<u64>,
    not_sync: PhantomData<Cell<()>>,
}

impl Pool {
    /// A pool of `threads` threads in all (>= 1): the caller and `threads - 1` workers.
    pub fn new(threads: usize) -> Result<Self, String> {
        let shared = Arc::new(Shared {
            round: AtomicU64::new(0),
            threads: threads.max(1),
            table: AtomicPtr::new(std::ptr::null_mut()),
            len: AtomicUsize::new(0),
            run: AtomicUsize::new(0),
            done: AtomicUsize::new(0),
            panicked: AtomicBool::new(false),
            stop: AtomicBool::new(false),
        });
        let mut workers = Vec::new();
        for w in 1..threads.max(1) {
            let s = Arc::clone(&shared);
            let handle = std::thread::Builder::new()
                .name(format!("granshear-worker-{w}"))
                .spawn(move || worker(&s, w))
                .map_err(|e| format!("cannot start {threads} threads: {e}"))?;
            workers.push(handle);
        }
        Ok(Self {
            shared,
            workers,
            round: Cell::new(0),
            not_sync: PhantomData,
        })
    }
}

/// Worker `w`: waits for a new round (spinning, then parked), does its share, waits again.
fn worker(s: &Shared, w: usize) {
    let mut seen = 0u64;
    loop {
        let mut since = None;
        let mut spins = 0u32;
        seen = loop {
            if s.stop.load(Relaxed) {
                return;
            }
            let round = s.round.load(Acquire);
            if round != seen {
                break round;
            }
            spins = spins.wrapping_add(1);
            if !spins.is_multiple_of(256) {
                std::hint::spin_loop();
                continue;
            }
            let start = *since.get_or_insert_with(Instant::now);
            if start.elapsed() > SPIN {
                std::thread::park();
            }
        };
        s.work(w);
        s.done.fetch_add(1, Release);
    }
}

impl Executor for Pool {
    fn run<J: Job>(&self, jobs: &mut [J]) {
        if self.workers.is_empty() || jobs.len() <= 1 {
            for job in jobs {
                job.run();
            }
            return;
        }
        let s = &*self.shared;
        // Round 0 means none: skip it when the counter wraps.
        let round = self.round.get().wrapping_add(1).max(1);
        self.round.set(round);
        s.done.store(0, Relaxed);
        s.table.store(jobs.as_mut_ptr().cast(), Relaxed);
        s.len.store(jobs.len(), Relaxed);
        s.run.store(run_job::<J> as RunFn as usize, Relaxed);
        s.round.store(round, Release);
        for w in &self.workers {
            w.thread().unpark();
        }
        s.work(0);
        while s.done.load(Acquire) < self.workers.len() {
            std::hint::spin_loop();
        }
        if s.panicked.swap(false, Relaxed) {
            panic!("a job of the parallel step panicked on a worker thread");
        }
    }
}

impl Drop for Pool {
    fn drop(&mut self) {
        self.shared.stop.store(true, Relaxed);
        for w in &self.workers {
            w.thread().unpark();
        }
        for w in self.workers.drain(..) {
            let _ = w.join();
        }
    }
}

#[cfg(test)]
mod tests {
    use super::Pool;
    use granshear_kernel::dem::{Executor, Job};

    /// A job that records which job it was and how often it ran.
    struct Count {
        k: usize,
        runs: usize,
        seen: usize,
    }

    impl Job for Count {
        fn run(&mut self) {
            self.runs += 1;
            self.seen = self.k;
        }
    }

    /// `len` fresh counting jobs, run by `pool` in one round.
    fn one_round(pool: &Pool, len: usize) -> Vec<Count> {
        let mut jobs: Vec<Count> = (0..len)
            .map(|k| Count {
                k,
                runs: 0,
                seen: usize::MAX,
            })
            .collect();
        pool.run(&mut jobs);
        jobs
    }

    #[test]
    fn every_job_runs_exactly_once_in_every_round() {
        for threads in [1, 2, 3, 5] {
            let pool = Pool::new(threads).unwrap();
            for round in 0..2000 {
                let len = 1 + round % 9;
                for (k, j) in one_round(&pool, len).iter().enumerate() {
                    assert_eq!((j.runs, j.seen), (1, k), "{threads} threads, round {round}");
                }
            }
        }
    }

    /// More threads than cores and rounds of two jobs: most workers have nothing to do in a
    /// round, and one that is late must not take the next round's jobs for its own.
    #[test]
    fn idle_workers_never_run_the_next_rounds_jobs() {
        let pool = Pool::new(8).unwrap();
        for round in 0..300 {
            for (k, j) in one_round(&pool, 2).iter().enumerate() {
                assert_eq!((j.runs, j.seen), (1, k), "round {round}");
            }
        }
    }

    #[test]
    fn workers_wake_from_parking() {
        let pool = Pool::new(2).unwrap();
        for _ in 0..3 {
            // Longer than the spin time: the worker parks between rounds.
            std::thread::sleep(super::SPIN * 3);
            let mut jobs: Vec<Count> = (0..4)
                .map(|k| Count {
                    k,
                    runs: 0,
                    seen: 0,
                })
                .collect();
            pool.run(&mut jobs);
            assert!(jobs.iter().all(|j| j.runs == 1));
        }
    }
}

//! The host's executor for the kernel's parallel step: a rayon thread pool.

use granshear_kernel::dem::{Executor, Job};
use rayon::prelude::*;

/// A pool of worker threads running the kernel's jobs.
pub struct Pool {
    pool: rayon::ThreadPool,
}

impl Pool {
    /// A pool of `threads` threads (>= 1).
    pub fn new(threads: usize) -> Result<Self, String> {
        rayon::ThreadPoolBuilder::new()
            .num_threads(threads.max(1))
            .build()
            .map(|pool| Self { pool })
            .map_err(|e| format!("cannot start {threads} threads: {e}"))
    }
}

impl Executor for Pool {
    fn run<J: Job>(&self, jobs: &mut [J]) {
        self.pool
            .install(|| jobs.par_iter_mut().for_each(|job| job.run()));
    }
}

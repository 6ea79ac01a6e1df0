//! The host's executor for the kernel's parallel step: a rayon thread pool; and the one
//! meaning of every command's `--threads N`: N worker threads, 0 for all cores.

use granshear_kernel::dem::{Executor, Job};
use rayon::prelude::*;

/// The number of threads `--threads n` asks for: `n`, or all cores for 0.
pub fn count(n: usize) -> anyhow::Result<usize> {
    if n > 0 {
        return Ok(n);
    }
    std::thread::available_parallelism()
        .map(usize::from)
        .map_err(|e| anyhow::anyhow!("--threads 0 (all cores): cannot count the cores: {e}"))
}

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

#[cfg(test)]
mod tests {
    use super::Pool;
    use granshear_kernel::dem::observe::state_hash;
    use granshear_kernel::dem::{Capacity, Frictional, Parallel, Scene, Sim};
    use granshear_kernel::rng::Rng;

    /// The hash after 400 steps of a 600-disc shear cell, serial (`threads` = 0) or on a pool.
    fn hash(threads: usize) -> u64 {
        let mut scene = Scene::<f64>::thesis();
        scene.particles = 600;
        scene.width = 50.0;
        scene.height = 50.0;
        let cap = Capacity::new(scene.discs(), 16, 2500);
        let size = cap.storage::<Frictional>();
        let (mut r, mut i) = (vec![0.0; size.reals], vec![0; size.indices]);
        let psize = Parallel::<f64>::storage(&cap);
        let (mut pr, mut pi) = (vec![0.0; psize.reals], vec![0; psize.indices]);
        let mut sim = Sim::<f64, Frictional>::new(&scene, &cap, &mut r, &mut i).unwrap();
        sim.randomize(&mut Rng::new(8), 2.0).unwrap();
        if threads == 0 {
            sim.run(400).unwrap();
        } else {
            let pool = Pool::new(threads).unwrap();
            let mut par = Parallel::new(&cap, &mut pr, &mut pi, 4 * threads).unwrap();
            for _ in 0..400 {
                sim.step_parallel(&mut par, &pool).unwrap();
            }
        }
        state_hash(&sim)
    }

    #[test]
    fn one_two_and_three_threads_give_the_serial_state_bit_for_bit() {
        let serial = hash(0);
        for threads in [1, 2, 3] {
            assert_eq!(hash(threads), serial, "{threads} threads");
        }
    }
}

//! The parallel step is bit-identical to the serial step for any job count and any threads:
//! the same scene run with `step` and with `step_parallel` split into 1, 2, 3 and 7 jobs, run in
//! order and on real threads, ends in the same state hash.

use granshear_kernel::dem::observe::state_hash;
use granshear_kernel::dem::{
    Boundary, Executor, Frictional, InOrder, Integrator, Job, Model, Parallel, Scene, Sim, Smooth,
};
use granshear_kernel::rng::Rng;
use granshear_tests::storage_for;

/// Runs each job on its own scoped thread.
struct Threads;

impl Executor for Threads {
    fn run<J: Job>(&self, jobs: &mut [J]) {
        std::thread::scope(|s| {
            for job in jobs.iter_mut() {
                s.spawn(move || job.run());
            }
        });
    }
}

fn scene(integrator: Integrator, lees_edwards: bool) -> Scene<f64> {
    let mut s = Scene::<f64>::thesis();
    s.particles = 500;
    s.width = 40.0;
    s.height = 40.0;
    s.integrator = integrator;
    if lees_edwards {
        s.boundary = Boundary::LeesEdwards { speed: 1.0 };
    }
    s
}

const STEPS: u64 = 600;

fn serial<M: Model>(scene: &Scene<f64>) -> u64 {
    let mut st = storage_for::<M>(scene, 16);
    let mut sim = Sim::<f64, M>::new(scene, &st.cap, &mut st.reals, &mut st.indices).unwrap();
    sim.randomize(&mut Rng::new(4), 2.0).unwrap();
    sim.run(STEPS).unwrap();
    state_hash(&sim)
}

fn parallel<M: Model, E: Executor>(scene: &Scene<f64>, jobs: usize, exec: &E) -> u64 {
    let mut st = storage_for::<M>(scene, 16);
    let size = Parallel::<f64>::storage(&st.cap);
    let (mut pr, mut pi) = (vec![0.0; size.reals], vec![0u32; size.indices]);
    let mut par = Parallel::new(&st.cap, &mut pr, &mut pi, jobs).unwrap();
    let mut sim = Sim::<f64, M>::new(scene, &st.cap, &mut st.reals, &mut st.indices).unwrap();
    sim.randomize(&mut Rng::new(4), 2.0).unwrap();
    let mut contacts = 0;
    for _ in 0..STEPS {
        contacts += sim.step_parallel(&mut par, exec).unwrap().contacts;
    }
    assert!(contacts > 0 && sim.clock().rebuilds > 1);
    state_hash(&sim)
}

fn check<M: Model>(integrator: Integrator, lees_edwards: bool) {
    let s = scene(integrator, lees_edwards);
    let reference = serial::<M>(&s);
    for jobs in [1, 2, 3, 7] {
        assert_eq!(
            parallel::<M, _>(&s, jobs, &InOrder),
            reference,
            "{jobs} jobs in order"
        );
    }
    for jobs in [2, 3] {
        assert_eq!(
            parallel::<M, _>(&s, jobs, &Threads),
            reference,
            "{jobs} threads"
        );
    }
}

#[test]
fn frictional_ab2_walls() {
    check::<Frictional>(Integrator::AdamsBashforth2, false);
}

#[test]
fn frictional_vv_lees_edwards() {
    check::<Frictional>(Integrator::VelocityVerlet, true);
}

#[test]
fn smooth_ab2_walls() {
    check::<Smooth>(Integrator::AdamsBashforth2, false);
}

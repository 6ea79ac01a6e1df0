//! The parallel step is bit-identical to the serial step for any job count and any threads:
//! the same scene run with `step` and with `step_parallel` split into 1, 2, 3 and 7 strips, run
//! in order and on real threads, ends in the same state hash; so does a split that runs out of
//! room for its crossing pairs (and falls back to fewer strips), and a rebuild that overflows a
//! row fails with the serial step's error.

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
    parallel_with::<M, E>(scene, jobs, Parallel::<f64>::room_for(scene, jobs), exec)
}

/// The hash after [`STEPS`] parallel steps with room for `cross` crossing pairs; checks that
/// the split used every strip asked for when the room is the estimate's.
fn parallel_with<M: Model, E: Executor>(
    scene: &Scene<f64>,
    jobs: usize,
    cross: usize,
    exec: &E,
) -> u64 {
    let mut st = storage_for::<M>(scene, 16);
    let size = Parallel::<f64>::storage(&st.cap, cross);
    let (mut pr, mut pi) = (vec![0.0; size.reals], vec![0u32; size.indices]);
    let mut par = Parallel::new(&st.cap, cross, &mut pr, &mut pi, jobs).unwrap();
    let mut sim = Sim::<f64, M>::new(scene, &st.cap, &mut st.reals, &mut st.indices).unwrap();
    sim.randomize(&mut Rng::new(4), 2.0).unwrap();
    let mut contacts = 0;
    for _ in 0..STEPS {
        contacts += sim.step_parallel(&mut par, exec).unwrap().contacts;
    }
    assert!(contacts > 0 && sim.clock().rebuilds > 1);
    if cross == Parallel::<f64>::room_for(scene, jobs) {
        assert_eq!(
            par.strips(),
            jobs,
            "the estimate's room holds a split into {jobs}"
        );
    }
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
fn frictional_vv_walls() {
    // The walls' velocity-Verlet correction runs in the last strip's job.
    check::<Frictional>(Integrator::VelocityVerlet, false);
}

#[test]
fn smooth_ab2_walls() {
    check::<Smooth>(Integrator::AdamsBashforth2, false);
}

#[test]
fn too_little_room_for_crossing_pairs_falls_back_to_fewer_strips() {
    let s = scene(Integrator::AdamsBashforth2, false);
    let reference = serial::<Frictional>(&s);
    // No room at all (one strip), and room for a few (fewer strips at some rebuilds).
    for cross in [0, 40] {
        assert_eq!(
            parallel_with::<Frictional, _>(&s, 7, cross, &Threads),
            reference,
            "room for {cross} crossing pairs"
        );
    }
}

#[test]
fn a_row_overflow_in_the_split_rebuild_is_the_serial_error() {
    // Room for 3 neighbours per disc: the first step's rebuild (split into jobs) finds a disc
    // with more within the cutoff.
    let mut s = scene(Integrator::AdamsBashforth2, false);
    s.particles = 900;
    let first_error = |jobs: usize| {
        let mut st = storage_for::<Frictional>(&s, 2);
        let mut sim =
            Sim::<f64, Frictional>::new(&s, &st.cap, &mut st.reals, &mut st.indices).unwrap();
        sim.randomize(&mut Rng::new(4), 2.0).unwrap();
        let cross = Parallel::<f64>::room_for(&s, jobs);
        let size = Parallel::<f64>::storage(&st.cap, cross);
        let (mut pr, mut pi) = (vec![0.0; size.reals], vec![0u32; size.indices]);
        let mut par = Parallel::new(&st.cap, cross, &mut pr, &mut pi, jobs).unwrap();
        (0..STEPS).find_map(|step| {
            let result = if jobs == 0 {
                sim.step()
            } else {
                sim.step_parallel(&mut par, &Threads)
            };
            result.err().map(|e| (step, format!("{e}")))
        })
    };
    let serial = first_error(0);
    assert!(serial.is_some(), "the scene must overflow a row");
    for jobs in [2, 3] {
        assert_eq!(first_error(jobs), serial, "{jobs} jobs");
    }
}

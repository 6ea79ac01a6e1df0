//! Checkpoint and restart: a run stopped after k steps, its buffers and clock copied (as a
//! checkpoint would save them) and resumed, ends in the bit-identical state of the run that went
//! straight through: positions, velocities, spins, contact histories, neighbour lists and the
//! integrator's previous forces are all in the saved state.

use granshear_kernel::dem::observe::state_hash;
use granshear_kernel::dem::sim::Clock;
use granshear_kernel::dem::{Frictional, Integrator, Scene, Sim};
use granshear_kernel::rng::Rng;
use granshear_tests::{storage_for, Storage};

fn scene(integrator: Integrator) -> Scene<f64> {
    let mut s = Scene::<f64>::thesis();
    s.particles = 400;
    s.width = 40.0;
    s.height = 40.0;
    s.integrator = integrator;
    s
}

/// Stopped after an even and after an odd number of steps: each step trades the accumulators'
/// and the previous forces' places in the buffer, and a released simulation must leave them
/// where `resume` reads them.
#[test]
fn a_resumed_run_is_bit_identical_to_a_straight_one() {
    let cases =
        [Integrator::AdamsBashforth2, Integrator::VelocityVerlet].map(|i| [(i, 700), (i, 701)]);
    for (integrator, stop) in cases.into_iter().flatten() {
        let scene = scene(integrator);
        let straight = {
            let mut st = storage_for::<Frictional>(&scene, 16);
            let mut sim =
                Sim::<f64, Frictional>::new(&scene, &st.cap, &mut st.reals, &mut st.indices)
                    .unwrap();
            sim.randomize(&mut Rng::new(11), 2.0).unwrap();
            sim.run(1500).unwrap();
            state_hash(&sim)
        };
        let mut st = storage_for::<Frictional>(&scene, 16);
        let clock = {
            let mut sim =
                Sim::<f64, Frictional>::new(&scene, &st.cap, &mut st.reals, &mut st.indices)
                    .unwrap();
            sim.randomize(&mut Rng::new(11), 2.0).unwrap();
            sim.run(stop).unwrap();
            *sim.clock()
        };
        // The "checkpoint": copies of the buffers and the clock, into fresh storage.
        let (mut reals, mut indices) = (st.reals.clone(), st.indices.clone());
        drop(st.reals);
        let mut sim =
            Sim::<f64, Frictional>::resume(&scene, &st.cap, &mut reals, &mut indices, clock)
                .unwrap();
        sim.run(1500 - stop).unwrap();
        assert_eq!(
            state_hash(&sim),
            straight,
            "{integrator:?}, stopped at {stop}"
        );
    }
}

/// The buffers and clock of `scene` after `steps` steps from seed 5.
fn checkpoint(scene: &Scene<f64>, steps: u64) -> (Storage, Clock<f64>) {
    let mut st = storage_for::<Frictional>(scene, 16);
    let clock = {
        let mut sim =
            Sim::<f64, Frictional>::new(scene, &st.cap, &mut st.reals, &mut st.indices).unwrap();
        sim.randomize(&mut Rng::new(5), 2.0).unwrap();
        sim.run(steps).unwrap();
        *sim.clock()
    };
    (st, clock)
}

/// A checkpoint's buffers come from a file: whatever they hold, `resume` and the steps after it
/// return errors and never panic (the kernel checks everything its loops index with, and
/// rebuilds the derived entry owners). Each trial corrupts one index of a valid checkpoint and
/// runs 40 steps; a rejected one must say why.
#[test]
fn corrupted_checkpoints_are_refused_or_harmless_never_a_panic() {
    let scene = scene(Integrator::AdamsBashforth2);
    let (st, clock) = checkpoint(&scene, 300);
    let n = scene.discs() as u32;
    let mut rng = Rng::new(99);
    let (mut refused, mut ran) = (0, 0);
    for trial in 0..400 {
        let (mut reals, mut indices) = (st.reals.clone(), st.indices.clone());
        // Half the trials anywhere, half in the parts the loops index with: the identities,
        // the row starts and the heads of the two pair lists (the index buffer's layout, in the
        // order `storage::Buffers::carve` takes it: identities, order, cell members (n each),
        // free and wall cell starts (cells + 1 each), two row starts (n + 1 each), two pair
        // lists and the owners (pairs each)).
        let (nn, cells, pairs) = (n as usize, st.cap.cells + 1, st.cap.pairs());
        let rows = 3 * nn + 2 * cells;
        let regions = [
            (0, nn),
            (rows, 2 * (nn + 1)),
            (rows + 2 * (nn + 1), 600),
            (rows + 2 * (nn + 1) + pairs, 600),
        ];
        let k = if trial % 2 == 0 {
            (rng.next_u64() % indices.len() as u64) as usize
        } else {
            let (at, len) = regions[(trial / 2) % 4];
            at + (rng.next_u64() % len as u64) as usize
        };
        indices[k] = match trial % 5 {
            0 => u32::MAX,
            1 => n,
            2 => n - 1,
            3 => 0,
            _ => (rng.next_u64() % (2 * n as u64)) as u32,
        };
        match Sim::<f64, Frictional>::resume(&scene, &st.cap, &mut reals, &mut indices, clock) {
            Ok(mut sim) => {
                let _ = sim.run(40);
                ran += 1;
            }
            Err(e) => {
                assert!(e.to_string().contains("checkpoint"), "{e}");
                refused += 1;
            }
        };
    }
    // The checks did catch something, and most corruptions (scratch, spare capacity) are
    // harmless.
    assert!(refused > 10 && ran > 100, "refused {refused}, ran {ran}");
    // A duplicated identity (the identities are the buffer's first n indices).
    let (mut reals, mut indices) = (st.reals.clone(), st.indices.clone());
    indices[0] = indices[1];
    let err = Sim::<f64, Frictional>::resume(&scene, &st.cap, &mut reals, &mut indices, clock)
        .unwrap_err();
    assert!(err.to_string().contains("identities"), "{err}");
}

/// The physical state of a checkpoint is checked too (`Sim::resume`): a disc outside the box,
/// one too fast for the step to resolve (half a diameter per step), a spin of more than a
/// radian per step, a non-finite previous force or a negative time are each refused with a
/// message, while the same state unchanged resumes.
#[test]
fn resumed_states_outside_the_box_or_too_fast_are_refused() {
    let scene = scene(Integrator::AdamsBashforth2);
    let (st, clock) = checkpoint(&scene, 50);
    // reals: pos, vel, force, force_prev ([x, y] per disc slot), then spin, per capacity slot
    let n = st.cap.particles;
    let (vel, force_prev, spin) = (2 * n, 6 * n, 8 * n);
    let v_max = 0.5 * scene.contact.diameter / scene.dt;
    let cases: [(usize, f64, &str); 7] = [
        (0, -1.0, "outside the box"),
        (0, scene.width + 1.0, "outside the box"),
        (1, 0.5 * scene.height, "outside the box"),
        (1, f64::NAN, "outside the box"),
        (vel, 1.01 * v_max, "half a diameter per step"),
        (spin, 1.01 / scene.dt, "a radian per step"),
        (force_prev, f64::INFINITY, "previous force"),
    ];
    let resume = |reals: &mut [f64], indices: &mut [u32], clock| {
        Sim::<f64, Frictional>::resume(&scene, &st.cap, reals, indices, clock).map(|_| ())
    };
    let (mut reals, mut indices) = (st.reals.clone(), st.indices.clone());
    assert!(resume(&mut reals, &mut indices, clock).is_ok());
    for (at, value, expected) in cases {
        let (mut reals, mut indices) = (st.reals.clone(), st.indices.clone());
        reals[at] = value;
        let err = resume(&mut reals, &mut indices, clock)
            .unwrap_err()
            .to_string();
        assert!(err.contains(expected), "reals[{at}] = {value}: {err}");
    }
    let mut late = clock;
    late.time = -1.0;
    let (mut reals, mut indices) = (st.reals.clone(), st.indices.clone());
    let err = resume(&mut reals, &mut indices, late)
        .unwrap_err()
        .to_string();
    assert!(err.contains("time"), "{err}");
}

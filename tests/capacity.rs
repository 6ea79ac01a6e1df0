//! Every capacity overflows into its typed error, never a panic or a dropped contact.

use granshear_kernel::dem::{
    Boundary, Capacity, CapacityError, Frictional, SetupError, Sim, StepError,
};
use granshear_kernel::rng::Rng;
use granshear_tests::{periodic_box, storage_for};

#[test]
fn too_many_discs_for_the_particle_capacity() {
    let scene = periodic_box(20.0, 10);
    let mut st = storage_for::<Frictional>(&scene, 8);
    let cap = Capacity::new(9, 8, st.cap.cells);
    let err = Sim::<f64, Frictional>::new(&scene, &cap, &mut st.reals, &mut st.indices).err();
    assert_eq!(
        err,
        Some(SetupError::Capacity(CapacityError::Particles {
            needed: 10,
            capacity: 9
        }))
    );
}

#[test]
fn wall_discs_count_against_the_particle_capacity() {
    let mut scene = periodic_box(20.0, 10);
    scene.boundary = Boundary::Walls(granshear_kernel::dem::WallParams::thesis());
    let mut st = storage_for::<Frictional>(&periodic_box(20.0, 10), 8);
    let err = Sim::<f64, Frictional>::new(&scene, &st.cap, &mut st.reals, &mut st.indices).err();
    assert_eq!(
        err,
        Some(SetupError::Capacity(CapacityError::Particles {
            needed: 50,
            capacity: 10
        }))
    );
}

#[test]
fn too_many_cells_for_the_cell_capacity() {
    let scene = periodic_box(20.0, 10);
    let mut st = storage_for::<Frictional>(&scene, 8);
    let cap = Capacity::new(10, 8, 100);
    let err = Sim::<f64, Frictional>::new(&scene, &cap, &mut st.reals, &mut st.indices).err();
    // 20 / 1.25 -> 16 cells a side (cutoff = diameter + the default skin 0.25).
    assert_eq!(
        err,
        Some(SetupError::Capacity(CapacityError::Cells {
            needed: 256,
            capacity: 100
        }))
    );
}

#[test]
fn too_many_neighbours_for_a_row() {
    // A dense gas (area fraction 0.5): some disc has two neighbours within 1.4 after the index
    // halving, which a one-entry row cannot hold.
    let scene = periodic_box(20.0, 255);
    let mut st = storage_for::<Frictional>(&scene, 1);
    let mut sim =
        Sim::<f64, Frictional>::new(&scene, &st.cap, &mut st.reals, &mut st.indices).unwrap();
    sim.randomize(&mut Rng::new(3), 1.0).unwrap();
    match sim.step() {
        Err(StepError::Capacity(CapacityError::Neighbours { capacity: 1, .. })) => {}
        other => panic!("expected a neighbour overflow, got {other:?}"),
    }
    // The state is unchanged by the failed step.
    assert_eq!(sim.clock().steps, 0);
}

#[test]
fn short_storage_is_refused() {
    let scene = periodic_box(20.0, 10);
    let mut st = storage_for::<Frictional>(&scene, 8);
    let n = st.indices.len();
    let err =
        Sim::<f64, Frictional>::new(&scene, &st.cap, &mut st.reals, &mut st.indices[..n - 1]).err();
    assert_eq!(
        err,
        Some(SetupError::Capacity(CapacityError::Storage {
            buffer: "indices",
            needed: n,
            given: n - 1
        }))
    );
}

/// Buffer sizes beyond `usize` are a `CapacityError::Overflow` from `Capacity::try_storage`
/// (every product and sum checked), and `Capacity::storage` then asks for `usize::MAX`, which no
/// buffer holds, so `Sim::new` refuses it instead of carving a wrapped-around size.
#[test]
fn capacities_whose_sizes_overflow_are_refused() {
    let big = usize::MAX / 4;
    for cap in [
        Capacity::new(big, 16, 100),
        Capacity::new(1000, big, 100),
        Capacity::new(1000, 16, usize::MAX),
    ] {
        assert!(
            matches!(
                cap.try_storage::<Frictional>(),
                Err(CapacityError::Overflow { .. })
            ),
            "{cap:?}"
        );
        assert_eq!(
            cap.storage::<Frictional>()
                .reals
                .max(cap.storage::<Frictional>().indices),
            usize::MAX
        );
        let scene = periodic_box(20.0, 10);
        let mut st = storage_for::<Frictional>(&scene, 8);
        let err = Sim::<f64, Frictional>::new(&scene, &cap, &mut st.reals, &mut st.indices).err();
        assert!(
            matches!(err, Some(SetupError::Capacity(_))),
            "{cap:?}: {err:?}"
        );
    }
    // just below the overflow the sizes are exact: n (8 + 3) + 2 P reals for n = 1000, K = 16
    let ok = Capacity::new(1000, 16, 100)
        .try_storage::<Frictional>()
        .unwrap();
    assert_eq!(ok.reals, 1000 * 11 + 2 * 16_000);
    assert_eq!(ok.indices, 5 * 1000 + 2 + 2 * 101 + 3 * 16_000);
}

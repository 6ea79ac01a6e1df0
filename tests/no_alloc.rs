//! The kernel never allocates: a counting global allocator sees zero allocations over 1,000
//! steps of a frictional shear cell with walls (and of a Lees-Edwards one), including neighbour
//! list rebuilds and observables. Storage is allocated by the test before counting starts.
//! (A plain `main`, no test harness: the harness's own threads would allocate meanwhile.)

use std::alloc::{GlobalAlloc, Layout, System};
use std::sync::atomic::{AtomicUsize, Ordering};

use granshear_kernel::dem::observe::{energies, state_hash, ProfileSums};
use granshear_kernel::dem::{Boundary, Frictional, Scene, Sim};
use granshear_kernel::rng::Rng;
use granshear_tests::storage_for;

struct Counting;

static ALLOCATIONS: AtomicUsize = AtomicUsize::new(0);

unsafe impl GlobalAlloc for Counting {
    unsafe fn alloc(&self, layout: Layout) -> *mut u8 {
        ALLOCATIONS.fetch_add(1, Ordering::SeqCst);
        unsafe { System.alloc(layout) }
    }
    unsafe fn dealloc(&self, ptr: *mut u8, layout: Layout) {
        unsafe { System.dealloc(ptr, layout) }
    }
}

#[global_allocator]
static GLOBAL: Counting = Counting;

fn count_allocations(boundary: Boundary<f64>) -> (usize, u64) {
    let mut scene = Scene::<f64>::thesis();
    scene.particles = 400;
    scene.width = 60.0;
    scene.height = 60.0;
    scene.boundary = boundary;
    let mut st = storage_for::<Frictional>(&scene, 16);
    let mut bins = vec![0.0f64; 6 * 60];
    let mut sim =
        Sim::<f64, Frictional>::new(&scene, &st.cap, &mut st.reals, &mut st.indices).unwrap();
    sim.randomize(&mut Rng::new(9), 1.0).unwrap();
    let mut profile = ProfileSums::from_buffer(&mut bins, 60).unwrap();
    let before = ALLOCATIONS.load(Ordering::SeqCst);
    let mut energy = 0.0;
    for _ in 0..1000 {
        sim.step().unwrap();
        energy += energies(&sim).total();
        profile.accumulate(&sim);
    }
    let after = ALLOCATIONS.load(Ordering::SeqCst);
    assert!(energy > 0.0 && sim.clock().rebuilds > 1);
    (after - before, state_hash(&sim))
}

fn main() {
    for (name, boundary) in [
        (
            "walls",
            Boundary::Walls(granshear_kernel::dem::WallParams::thesis()),
        ),
        ("lees-edwards", Boundary::LeesEdwards { speed: 1.0 }),
    ] {
        let (allocations, _) = count_allocations(boundary);
        assert_eq!(
            allocations, 0,
            "{name}: the kernel allocated {allocations} times in 1,000 steps"
        );
        println!("no_alloc {name}: 0 allocations in 1,000 steps");
    }
}

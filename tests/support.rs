//! Shared helpers for granshear's integration tests: owned storage for kernel simulations, and
//! the contact-law invariant checker that the fuzz target and the corpus replay share
//! ([`contact_invariants`]).

use granshear_kernel::dem::observe::ProfileSums;
use granshear_kernel::dem::stress::StressSums;
use granshear_kernel::dem::{Capacity, Model, Scene};

pub mod contact_invariants;

/// Owned buffers sized for a capacity and model.
pub struct Storage {
    /// The real buffer.
    pub reals: Vec<f64>,
    /// The index buffer.
    pub indices: Vec<u32>,
    /// The capacity they were sized for.
    pub cap: Capacity,
}

/// Storage for `scene` with `neighbours` list entries per disc and room for its cells.
pub fn storage_for<M: Model>(scene: &Scene<f64>, neighbours: usize) -> Storage {
    let cells = ((scene.width * scene.height) as usize).max(16);
    let cap = Capacity::new(scene.discs(), neighbours, cells);
    let size = cap.storage::<M>();
    Storage {
        reals: vec![0.0; size.reals],
        indices: vec![0; size.indices],
        cap,
    }
}

/// A doubly periodic box (Lees-Edwards at zero speed) of side `l` with `n` discs and the
/// thesis's contact law.
pub fn periodic_box(l: f64, n: usize) -> Scene<f64> {
    let mut s = Scene::thesis();
    s.width = l;
    s.height = l;
    s.particles = n;
    s.boundary = granshear_kernel::dem::Boundary::LeesEdwards { speed: 0.0 };
    s
}

/// The storage slot of the disc with identity `id` (the kernel keeps discs in cell order).
pub fn slot(view: &granshear_kernel::dem::sim::ParticleView<'_, f64>, id: u32) -> usize {
    view.id
        .iter()
        .position(|&k| k == id)
        .expect("no disc with that identity")
}

/// Owned storage for the kernel's profile sums over `bins` slabs.
pub struct ProfileStorage(Vec<f64>, usize);

impl ProfileStorage {
    /// Zeroed sums over `bins` slabs.
    pub fn new(bins: usize) -> Self {
        Self(vec![0.0; ProfileSums::<f64>::buffer_len(bins)], bins)
    }

    /// The kernel's view of them.
    pub fn sums(&mut self) -> ProfileSums<'_, f64> {
        ProfileSums::from_buffer(&mut self.0, self.1).expect("sized by buffer_len")
    }
}

/// Owned storage for the kernel's stress sums over `bins` slabs.
pub struct StressStorage(Vec<f64>, usize);

impl StressStorage {
    /// Zeroed sums over `bins` slabs.
    pub fn new(bins: usize) -> Self {
        Self(vec![0.0; StressSums::<f64>::buffer_len(bins)], bins)
    }

    /// The kernel's view of them.
    pub fn sums(&mut self) -> StressSums<'_, f64> {
        StressSums::from_buffer(&mut self.0, self.1).expect("sized by buffer_len")
    }
}

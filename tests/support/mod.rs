//! Shared helpers for granshear's integration tests: owned storage for kernel simulations, and
//! the contact-law invariant checker that the fuzz target and the corpus replay share
//! ([`contact_invariants`]), and the invariants of the host's scene reader and checkpoint
//! decoder that their fuzz targets and corpus replay share ([`host_invariants`]), and those of
//! C API call sequences ([`capi_invariants`]).

use granshear_kernel::dem::observe::ProfileSums;
use granshear_kernel::dem::stress::StressSums;
use granshear_kernel::dem::{Capacity, Model, Scene};

pub mod capi_invariants;
pub mod contact_invariants;
pub mod host_invariants;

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

/// The steady Couette model's own profile (y, nu, theta, u_x) on 180 unit slabs of a channel of
/// height 180 at the stresses (p, tau) and mean `nu_bar`, and the solution's u_x at the wall:
/// the data for fits that must return the model's parameters.
pub fn couette_profile(
    c: granshear_kernel::theory::coeffs::Coefficients<f64>,
    p: f64,
    tau: f64,
    nu_bar: f64,
) -> ([Vec<f64>; 4], f64) {
    use granshear_kernel::theory::steady::{Couette, Method};
    let prob = Couette::new(c, p, tau, 180.0).unwrap();
    let sol = prob.solve(nu_bar, Method::Quadrature, 1e-12).unwrap();
    let y: Vec<f64> = (0..180).map(|k| -89.5 + k as f64).collect();
    let n = y.len();
    let (mut nu, mut th, mut ux) = (vec![0.0; n], vec![0.0; n], vec![0.0; n]);
    prob.fill(&sol, &y, &mut nu, &mut th, &mut ux).unwrap();
    ([y, nu, th, ux], sol.profile.u_wall)
}

/// The fit of `profile` (from [`couette_profile`]) with `opts`, starting from `e`.
pub fn fit_profile(
    profile: &[Vec<f64>; 4],
    e: f64,
    opts: &granshear_kernel::theory::fit::FitOptions<f64>,
) -> Result<granshear_kernel::theory::fit::Fit<f64>, granshear_kernel::theory::fit::FitError<f64>> {
    use granshear_kernel::theory::fit::{fit, FitScratch, Measured};
    let [y, nu, th, ux] = profile;
    let m = Measured {
        y,
        nu,
        theta: th,
        ux,
    };
    let n = y.len();
    let (mut a, mut b, mut c) = (vec![0.0; n], vec![0.0; n], vec![0.0; n]);
    let mut scratch = FitScratch {
        nu: &mut a,
        theta: &mut b,
        ux: &mut c,
    };
    fit(e, &m, opts, &mut scratch)
}

//! One interactive shear cell for the page: the golden scene `frictional_ab2_walls` (300
//! frictional discs in a 50 x 50 cell between the thesis's bumpy walls), or the same cell with
//! the wall speed, the restitution and the friction coefficient the page's controls set.
//!
//! The simulation lives in owned buffers between calls and is continued with [`Sim::resume`],
//! which the kernel guarantees to be bit-identical to one uninterrupted run; the page checks
//! exactly that when it compares its hash after 2,000 steps with the desktop's.

use std::cell::RefCell;

use granshear_kernel::collision::normal::{eta_n_for, EndOfContact, NormalRestitution};
use granshear_kernel::dem::observe::{energies, state_hash, ProfileSums};
use granshear_kernel::dem::sim::Clock;
use granshear_kernel::dem::{Boundary, Capacity, Frictional, Scene, Sim};

use crate::golden::{self, Case, Failure};

/// The golden case the live cell starts from.
pub const CASE: Case = Case::FrictionalAb2Walls;
/// Slabs of the area-fraction profile nu(y) (2 diameters each in the 50-high cell).
pub const BINS: usize = 25;
/// Steps between two snapshots of the profile.
pub const SAMPLE_EVERY: u64 = 10;
/// Snapshots per profile window (1,000 steps, about 5 time units): the page shows the last
/// complete window, or the growing first one.
pub const WINDOW: u32 = 100;

/// What an export reports.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
#[repr(u32)]
pub enum Status {
    /// Done.
    Ok = 0,
    /// The restitution is outside (0, 1].
    BadRestitution = 1,
    /// The kernel rejected the scene (a parameter out of range).
    BadScene = 2,
    /// The random initial state could not be placed.
    InitFailed = 3,
    /// A step failed (the discs left the cell or overlapped too far).
    StepFailed = 4,
    /// No cell has been built yet.
    NoCell = 5,
}

impl From<Failure> for Status {
    fn from(f: Failure) -> Self {
        match f {
            Failure::Setup(_) => Status::BadScene,
            Failure::Init(_) => Status::InitFailed,
            Failure::Step(_) => Status::StepFailed,
        }
    }
}

/// What the page reads after each call, derived from the state.
#[derive(Debug, Default)]
struct View {
    /// x, y, vx per free disc, then x, y per wall disc (lower wall, then upper).
    frame: Vec<f64>,
    /// Disc-samples per slab in the current profile window, and its snapshots.
    counts: Vec<f64>,
    snapshots: u32,
    /// nu per slab: the last complete window, or the current one before the first completes.
    nu: Vec<f64>,
    complete: bool,
    /// The profile's scratch sums.
    scratch: Vec<f64>,
    /// Kinetic energy (translational + rotational) per free disc.
    energy: f64,
    hash: u64,
}

impl View {
    fn new() -> Self {
        Self {
            counts: vec![0.0; BINS],
            nu: vec![0.0; BINS],
            scratch: vec![0.0; ProfileSums::<f64>::buffer_len(BINS)],
            ..Self::default()
        }
    }

    /// Adds one profile snapshot of `sim`; closes the window after [`WINDOW`] of them.
    fn sample(&mut self, sim: &Sim<'_, f64, Frictional>) {
        let Some(mut sums) = ProfileSums::from_buffer(&mut self.scratch, BINS) else {
            return;
        };
        sums.accumulate(sim);
        for (c, s) in self.counts.iter_mut().zip(sums.count.iter()) {
            *c += s;
        }
        self.snapshots += 1;
        if self.snapshots >= WINDOW {
            self.profile(sim.scene());
            self.complete = true;
            self.counts.fill(0.0);
            self.snapshots = 0;
        }
    }

    /// nu per slab of the current window, through the kernel's slab average (thesis (4.2)).
    fn profile(&mut self, scene: &Scene<f64>) {
        let Some(mut sums) = ProfileSums::from_buffer(&mut self.scratch, BINS) else {
            return;
        };
        sums.count.copy_from_slice(&self.counts);
        sums.snapshots = self.snapshots;
        let i_over_m = scene.inertia / scene.mass;
        for (k, nu) in self.nu.iter_mut().enumerate() {
            *nu = sums
                .slab(
                    k,
                    scene.width,
                    scene.height,
                    scene.contact.diameter,
                    i_over_m,
                )
                .nu;
        }
    }

    /// Reads the frame, the energy and the hash off `sim`.
    fn observe(&mut self, sim: &Sim<'_, f64, Frictional>) {
        let p = sim.particles();
        let (walls, _) = sim.wall_discs();
        self.frame.clear();
        for (&[x, y], &[vx, _]) in p.pos.iter().zip(p.vel) {
            self.frame.extend_from_slice(&[x, y, vx]);
        }
        for &[x, y] in walls {
            self.frame.extend_from_slice(&[x, y]);
        }
        if !self.complete && self.snapshots > 0 {
            self.profile(sim.scene());
        }
        self.energy = energies(sim).total() / p.pos.len().max(1) as f64;
        self.hash = state_hash(sim);
    }
}

/// The live cell: its scene, its buffers and clock (the complete state), and the view.
#[derive(Debug)]
pub struct Live {
    scene: Scene<f64>,
    cap: Capacity,
    reals: Vec<f64>,
    indices: Vec<u32>,
    clock: Clock<f64>,
    view: View,
}

impl Live {
    /// The golden scene exactly (its hash after 2,000 steps is pinned), or, given `custom`, the
    /// same cell with those parameters and the same random start.
    pub fn new(custom: Option<Scene<f64>>) -> Result<Self, Status> {
        let scene = custom.unwrap_or_else(|| golden::scene(CASE));
        let cap = golden::capacity(&scene);
        let size = cap.storage::<Frictional>();
        let (mut reals, mut indices) = (vec![0.0; size.reals], vec![0; size.indices]);
        let mut view = View::new();
        let sim = match custom {
            None => golden::start::<Frictional>(CASE, &mut reals, &mut indices),
            Some(s) => golden::start_random::<Frictional>(&s, &mut reals, &mut indices),
        }?;
        view.observe(&sim);
        let clock = *sim.clock();
        // Released before the buffers move: the release puts them in their saved layout.
        drop(sim);
        Ok(Self {
            scene,
            cap,
            reals,
            indices,
            clock,
            view,
        })
    }

    /// Advances by `steps` steps, sampling the profile every [`SAMPLE_EVERY`].
    pub fn run(&mut self, steps: u32) -> Result<(), Status> {
        let Self {
            scene,
            cap,
            reals,
            indices,
            clock,
            view,
        } = self;
        let mut sim = Sim::<f64, Frictional>::resume(scene, cap, reals, indices, *clock)
            .map_err(|_| Status::BadScene)?;
        let mut result = Ok(());
        for _ in 0..steps {
            if sim.step().is_err() {
                result = Err(Status::StepFailed);
                break;
            }
            if sim.clock().steps % SAMPLE_EVERY == 0 {
                view.sample(&sim);
            }
        }
        *clock = *sim.clock();
        view.observe(&sim);
        result
    }
}

/// The golden cell with wall speed `speed` (U/2), normal restitution `e` (eta_n from it for the
/// linear law, overlap-zero end as the host derives it, eta_t = eta_n/2, dt = t_c/50) and
/// friction coefficient `mu`.
pub fn custom_scene(speed: f64, e: f64, mu: f64) -> Result<Scene<f64>, Status> {
    let mut scene = golden::scene(CASE);
    let m_red = scene.mass * 0.5;
    let eta_n = eta_n_for(e, scene.contact.k_n, m_red, EndOfContact::OverlapZero)
        .map_err(|_| Status::BadRestitution)?;
    scene.contact.eta_n = eta_n;
    scene.contact.eta_t = eta_n * 0.5;
    scene.contact.mu = mu;
    scene.dt = scene.contact_time() / 50.0;
    if let Boundary::Walls(w) = &mut scene.boundary {
        w.speed = speed;
    }
    Ok(scene)
}

thread_local! {
    static LIVE: RefCell<Option<Live>> = const { RefCell::new(None) };
}

/// Replaces the live cell by `build`'s result (none on failure).
fn rebuild(build: impl FnOnce() -> Result<Live, Status>) -> u32 {
    let built = build();
    let status = built.as_ref().err().copied().unwrap_or(Status::Ok);
    LIVE.with(|l| *l.borrow_mut() = built.ok());
    status as u32
}

/// `read` of the live cell, or `none` if there is none.
fn with<T>(none: T, read: impl FnOnce(&Live) -> T) -> T {
    LIVE.with(|l| l.borrow().as_ref().map_or(none, read))
}

/// Builds the golden cell; returns a [`Status`].
#[no_mangle]
pub extern "C" fn live_golden() -> u32 {
    rebuild(|| Live::new(None))
}

/// Builds the cell with the page's parameters ([`custom_scene`]); returns a [`Status`].
#[no_mangle]
pub extern "C" fn live_custom(speed: f64, e: f64, mu: f64) -> u32 {
    rebuild(|| Live::new(Some(custom_scene(speed, e, mu)?)))
}

/// Advances the cell by `steps` steps; returns a [`Status`]. After a failed step the cell
/// keeps the state before it.
#[no_mangle]
pub extern "C" fn live_run(steps: u32) -> u32 {
    LIVE.with(|l| match l.borrow_mut().as_mut() {
        Some(live) => live.run(steps).err().unwrap_or(Status::Ok) as u32,
        None => Status::NoCell as u32,
    })
}

/// The restitution of the thesis's printed dashpot (eta_n = 3, k_n = 3000, overlap zero): the
/// controls' starting value.
#[no_mangle]
pub extern "C" fn thesis_restitution() -> f64 {
    let c = golden::scene(CASE).contact;
    NormalRestitution::new(c.k_n, c.eta_n, 0.5, EndOfContact::OverlapZero).map_or(0.0, |r| r.e)
}

/// Exports a read of the live cell: `name() -> T`, `none` when no cell is built.
macro_rules! read_export {
    ($($(#[doc = $doc:literal])+ $name:ident -> $t:ty = $none:expr, |$l:ident| $read:expr;)+) => {
        $(
            $(#[doc = $doc])+
            #[no_mangle]
            pub extern "C" fn $name() -> $t {
                with($none, |$l| $read)
            }
        )+
    };
}

read_export! {
    /// Steps taken.
    live_steps -> f64 = 0.0, |l| l.clock.steps as f64;
    /// Simulated time.
    live_time -> f64 = 0.0, |l| l.clock.time;
    /// The state hash (as `tests/golden.rs` computes it).
    live_hash -> u64 = 0, |l| l.view.hash;
    /// Kinetic energy per free disc.
    live_energy -> f64 = 0.0, |l| l.view.energy;
    /// The cell's width (periodic in x).
    live_width -> f64 = 0.0, |l| l.scene.width;
    /// The cell's height, wall to wall (the walls sit at y = -height/2 and +height/2).
    live_height -> f64 = 0.0, |l| l.scene.height;
    /// Free discs.
    live_discs -> u32 = 0, |l| l.scene.particles as u32;
    /// Wall discs, both walls together.
    live_wall_discs -> u32 = 0, |l| 2 * l.scene.wall_discs() as u32;
    /// The frame: x, y, vx per free disc, then x, y per wall disc (f64, valid until the next
    /// call that builds or runs the cell).
    live_frame -> *const f64 = core::ptr::null(), |l| l.view.frame.as_ptr();
    /// nu per slab from the lower wall up (f64, [`BINS`] values, valid until the next call
    /// that builds or runs the cell).
    live_nu -> *const f64 = core::ptr::null(), |l| l.view.nu.as_ptr();
}

/// Slabs of the profile.
#[no_mangle]
pub extern "C" fn live_bins() -> u32 {
    BINS as u32
}

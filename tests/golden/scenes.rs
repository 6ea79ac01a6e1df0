//! The golden scenes: small seeded scenes whose state after a fixed number of steps is hashed
//! ([`state_hash`]) and pinned in `tests/golden.rs`. This file holds only the scenes (no std, no
//! heap: the caller passes the buffers), so that every place that must reproduce the pinned
//! hashes runs the very same code: `tests/golden.rs` natively (and cross-compiled for aarch64
//! under qemu-user), and `web/` compiled to wasm32 (in Node and in the browser page). Both
//! include it with `#[path]`.

use granshear_kernel::dem::observe::state_hash;
use granshear_kernel::dem::storage::StorageSize;
use granshear_kernel::dem::{
    Boundary, Capacity, Frictional, InitError, Integrator, Model, Scene, SetupError, Sim, Smooth,
    StepError,
};
use granshear_kernel::rng::Rng;

/// The pinned cases, named as their tests in `tests/golden.rs`.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Case {
    /// Frictional discs between the thesis's bumpy walls, Adams-Bashforth-2.
    FrictionalAb2Walls,
    /// Frictional discs with Lees-Edwards images at U/2 = 1, velocity Verlet.
    FrictionalVvLeesEdwards,
    /// Smooth discs between bumpy walls, Adams-Bashforth-2.
    SmoothAb2Walls,
    /// A compressed hexagonal patch of seven frictional discs (see [`place_patch`]).
    FrictionalAb2CompressedPatch,
}

impl Case {
    /// All cases, in the order they print.
    pub const ALL: [Case; 4] = [
        Case::FrictionalAb2Walls,
        Case::FrictionalVvLeesEdwards,
        Case::SmoothAb2Walls,
        Case::FrictionalAb2CompressedPatch,
    ];

    /// The name of the case's test in `tests/golden.rs` (scripts find its pinned hash by it).
    pub fn name(self) -> &'static str {
        match self {
            Case::FrictionalAb2Walls => "frictional_ab2_walls",
            Case::FrictionalVvLeesEdwards => "frictional_vv_lees_edwards",
            Case::SmoothAb2Walls => "smooth_ab2_walls",
            Case::FrictionalAb2CompressedPatch => "frictional_ab2_compressed_patch",
        }
    }

    /// Steps of t_c/50 before the hash is taken.
    pub fn steps(self) -> u64 {
        match self {
            Case::FrictionalAb2CompressedPatch => 300,
            _ => 2000,
        }
    }

    /// Whether the discs rotate and feel friction (the model [`Frictional`]; else [`Smooth`]).
    pub fn frictional(self) -> bool {
        self != Case::SmoothAb2Walls
    }
}

/// The scene of `case`. The three dilute cases: 300 discs in a 50 x 50 shear cell (area
/// fraction 0.094) with the thesis's contact law. The patch: 7 discs in a 20 x 20 periodic box
/// at rest (Lees-Edwards at speed 0).
pub fn scene(case: Case) -> Scene<f64> {
    let mut scene = Scene::<f64>::thesis();
    scene.particles = 300;
    scene.width = 50.0;
    scene.height = 50.0;
    match case {
        Case::FrictionalAb2Walls | Case::SmoothAb2Walls => {}
        Case::FrictionalVvLeesEdwards => {
            scene.integrator = Integrator::VelocityVerlet;
            scene.boundary = Boundary::LeesEdwards { speed: 1.0 };
        }
        Case::FrictionalAb2CompressedPatch => {
            scene.particles = 7;
            scene.width = 20.0;
            scene.height = 20.0;
            scene.boundary = Boundary::LeesEdwards { speed: 0.0 };
        }
    }
    scene
}

/// The capacity for `scene`: every disc, 16 list entries per disc, one cell per unit area (at
/// least 16). The cell count fixes the cell grid and with it the storage order, so it is part
/// of what the hashes pin.
pub fn capacity(scene: &Scene<f64>) -> Capacity {
    let cells = ((scene.width * scene.height) as usize).max(16);
    Capacity::new(scene.discs(), 16, cells)
}

/// The buffer sizes [`run`] needs for `case`.
pub fn storage(case: Case) -> StorageSize {
    let cap = capacity(&scene(case));
    if case.frictional() {
        cap.storage::<Frictional>()
    } else {
        cap.storage::<Smooth>()
    }
}

/// Why a golden run failed (none should: the scenes are fixed).
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Failure {
    /// The scene or the buffers were rejected.
    Setup(SetupError),
    /// The random initial state could not be placed.
    Init(InitError),
    /// A step failed.
    Step(StepError),
}

/// Builds the simulation of `case` in the caller's buffers (at least [`storage`] long) and
/// places its initial state.
pub fn start<'a, M: Model>(
    case: Case,
    reals: &'a mut [f64],
    indices: &'a mut [u32],
) -> Result<Sim<'a, f64, M>, Failure> {
    let scene = scene(case);
    if case != Case::FrictionalAb2CompressedPatch {
        return start_random(&scene, reals, indices);
    }
    let mut sim =
        Sim::<f64, M>::new(&scene, &capacity(&scene), reals, indices).map_err(Failure::Setup)?;
    place_patch(&mut sim);
    Ok(sim)
}

/// Builds a simulation of `scene` (with [`capacity`]) in the caller's buffers and draws the
/// dilute cases' random initial state: seed 2006, temperature 1.
pub fn start_random<'a, M: Model>(
    scene: &Scene<f64>,
    reals: &'a mut [f64],
    indices: &'a mut [u32],
) -> Result<Sim<'a, f64, M>, Failure> {
    let mut sim =
        Sim::<f64, M>::new(scene, &capacity(scene), reals, indices).map_err(Failure::Setup)?;
    sim.randomize(&mut Rng::new(2006), 1.0)
        .map_err(Failure::Init)?;
    Ok(sim)
}

/// The patch's six outer discs: (10 + 0.95 cos a, 0.95 sin a) for a = k pi/3, k = 0..5, as the
/// bits glibc's cos and sin gave when the hash was pinned. Written as bits because libms differ
/// in the last bit here (Rust's libm crate, which the kernel and wasm32 use, gives sin(2 pi/3)
/// one ulp away from glibc), and the hash must not depend on the platform's libm.
pub const PATCH_RING: [(u64, u64); 6] = [
    (0x4025_e666_6666_6666, 0x0000_0000_0000_0000),
    (0x4024_f333_3333_3333, 0x3fea_53c1_8fed_7c09),
    (0x4023_0ccc_cccc_cccd, 0x3fea_53c1_8fed_7c07),
    (0x4022_1999_9999_999a, 0xbcb6_0447_7489_877d),
    (0x4023_0ccc_cccc_cccd, 0xbfea_53c1_8fed_7c09),
    (0x4024_f333_3333_3334, 0xbfea_53c1_8fed_7c04),
];

/// A compressed hexagonal patch of seven discs (centre-to-centre 0.95, so the centre disc has
/// six contacts and the others three) with small random kicks: the summation order of a disc's
/// contributions (forces.rs) matters here, which the dilute scenes never exercise.
fn place_patch<M: Model>(sim: &mut Sim<'_, f64, M>) {
    let mut rng = Rng::new(7);
    let mut kick = || 0.3 * (rng.uniform::<f64>() - 0.5);
    sim.set_particle(0, (10.0, 0.0), (kick(), kick()), kick());
    for (k, &(x, y)) in PATCH_RING.iter().enumerate() {
        let pos = (f64::from_bits(x), f64::from_bits(y));
        sim.set_particle(k + 1, pos, (kick(), kick()), kick());
    }
}

/// Runs `case` for its [`Case::steps`] in the caller's buffers (at least [`storage`] long) and
/// returns the state hash.
pub fn run(case: Case, reals: &mut [f64], indices: &mut [u32]) -> Result<u64, Failure> {
    fn go<M: Model>(case: Case, reals: &mut [f64], indices: &mut [u32]) -> Result<u64, Failure> {
        let mut sim = start::<M>(case, reals, indices)?;
        sim.run(case.steps()).map_err(Failure::Step)?;
        Ok(state_hash(&sim))
    }
    if case.frictional() {
        go::<Frictional>(case, reals, indices)
    } else {
        go::<Smooth>(case, reals, indices)
    }
}

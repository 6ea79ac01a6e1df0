//! The scenes that the firmware runs on an emulated Cortex-M4F (`embedded/src/main.rs`, under
//! QEMU) and that the desktop test runs natively (`tests/qemu_scene.rs`). Both include this one
//! file with `#[path]`, so the scene, the step count and the pinned hashes cannot drift apart.
//!
//! Everything lives in stack arrays sized at compile time by the `const fn`
//! [`Capacity::storage`]: no heap, as on a microcontroller.
//!
//! The pinned hashes are the desktop's (x86-64). The desktop test asserts them, and the firmware
//! prints its own hashes next to them with `MATCH` or `MISMATCH`; `embedded/run.sh` fails unless
//! every line says `MATCH`.

use granshear_kernel::collision::{EndOfContact, NormalRestitution};
use granshear_kernel::dem::observe::{energies, state_hash};
use granshear_kernel::dem::{
    Boundary, Capacity, Frictional, InitError, Integrator, Scene, SetupError, Sim, StepError,
};
use granshear_kernel::rng::Rng;
use granshear_kernel::Real;

/// Free discs.
pub const PARTICLES: usize = 64;
/// Box width and height (wall to wall, or the Lees-Edwards period), in diameters.
pub const SIDE: f64 = 12.0;
/// Wall discs per wall of the walled case: round(SIDE / diameter).
pub const WALL_DISCS: usize = 12;
/// Steps of t_c / 50 each case runs.
pub const STEPS: u64 = 5000;
/// The seed of the random initial state.
pub const SEED: u64 = 2006;
/// The initial granular temperature <|c|^2>.
pub const THETA: f64 = 1.0;

/// Room for the walled case (the larger): its free discs and both walls' discs, 12 list
/// entries per disc (about 3 are used at this density), one cell per unit area.
pub const CAP: Capacity = Capacity::new(PARTICLES + 2 * WALL_DISCS, 12, 144);
pub const REALS: usize = CAP.storage::<Frictional>().reals;
pub const INDICES: usize = CAP.storage::<Frictional>().indices;

/// The two cases, each with frictional inelastic discs and the thesis's contact law.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Case {
    /// The thesis's shear cell between bumpy walls, Adams-Bashforth-2.
    WallsAb2,
    /// Lees-Edwards sliding images at U/2 = 1, velocity Verlet.
    LeesEdwardsVv,
}

impl Case {
    /// Both cases, in the order they run and print.
    pub const ALL: [Case; 2] = [Case::WallsAb2, Case::LeesEdwardsVv];

    /// A short name for the printed lines.
    pub fn name(self) -> &'static str {
        match self {
            Case::WallsAb2 => "walls-ab2",
            Case::LeesEdwardsVv => "lees-edwards-vv",
        }
    }
}

/// The desktop's hashes after [`STEPS`] steps: `(case, f64, f32 (libm), F32Fast (f32 through
/// micromath, the kernel's feature `micromath`))`. Replace one only with the desktop's printed
/// value (`cargo test -p granshear-tests --test qemu_scene --features micromath -- --nocapture`)
/// after a deliberate change to the physics or the summation order.
///
/// The micromath column equals the libm one: the DEM step needs only arithmetic, sqrt (libm's in
/// `F32Fast` too) and floor (exact in micromath at these magnitudes), and the initial state is
/// drawn in f64, so micromath changes nothing here; the contact-law check below is where it
/// shows.
pub const PINNED: [(Case, u64, u64, u64); 2] = [
    (
        Case::WallsAb2,
        0xc4f4_3f1e_a7d2_2b0e,
        0x8f1d_e748_6d51_5e0d,
        0x8f1d_e748_6d51_5e0d,
    ),
    (
        Case::LeesEdwardsVv,
        0xc6fa_33b8_fe31_0894,
        0xb186_d242_5fde_e3c7,
        0xb186_d242_5fde_e3c7,
    ),
];

/// The pinned hashes of `case`: (f64, f32, F32Fast).
pub fn pinned(case: Case) -> (u64, u64, u64) {
    let mut out = (0, 0, 0);
    for &(c, a, b, m) in &PINNED {
        if c == case {
            out = (a, b, m);
        }
    }
    out
}

/// What a run ends with.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Outcome {
    /// [`state_hash`] after the last step.
    pub hash: u64,
    /// Kinetic energy (translational and rotational) at the start.
    pub energy_start: f64,
    /// Kinetic energy at the end.
    pub energy_end: f64,
}

/// Why a run failed (none should: the scene is fixed).
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Failure {
    /// The scene or the capacity was rejected.
    Setup(SetupError),
    /// The random initial state could not be placed.
    Init(InitError),
    /// A step failed.
    Step(StepError),
}

/// The scene of `case` in precision `R`.
pub fn scene<R: Real>(case: Case) -> Scene<R> {
    let mut scene = Scene::<R>::thesis();
    scene.particles = PARTICLES;
    scene.width = R::from_f64(SIDE);
    scene.height = R::from_f64(SIDE);
    match case {
        Case::WallsAb2 => scene.integrator = Integrator::AdamsBashforth2,
        Case::LeesEdwardsVv => {
            scene.integrator = Integrator::VelocityVerlet;
            scene.boundary = Boundary::LeesEdwards { speed: R::ONE };
        }
    }
    scene
}

/// Runs `case` in precision `R` from the seeded random state for [`STEPS`] steps.
pub fn run<R: Real>(case: Case) -> Result<Outcome, Failure> {
    let scene = scene::<R>(case);
    let mut reals = [R::ZERO; REALS];
    let mut indices = [0u32; INDICES];
    let mut sim = Sim::<R, Frictional>::new(&scene, &CAP, &mut reals, &mut indices)
        .map_err(Failure::Setup)?;
    sim.randomize(&mut Rng::new(SEED), R::from_f64(THETA))
        .map_err(Failure::Init)?;
    let energy_start = energies(&sim).total().to_f64();
    sim.run(STEPS).map_err(Failure::Step)?;
    Ok(Outcome {
        hash: state_hash(&sim),
        energy_start,
        energy_end: energies(&sim).total().to_f64(),
    })
}

/// Dashpots of the contact-law check: eta_n = 6 i for i < LAW_POINTS, at the thesis's k_n =
/// 3000 and reduced mass 1/2, under- (eta_n < 77.46) and overdamped.
pub const LAW_POINTS: usize = 24;
/// Values per dashpot: e and t_c (force-zero end), e and t_c (overlap-zero end, 0 when the
/// discs never separate), and the oscillator's (x, x') at a third of the force-zero time (at half
/// of it x' = 0, all round-off).
pub const LAW_PER_POINT: usize = 6;
/// All values of the contact-law check.
pub const LAW_VALUES: usize = LAW_POINTS * LAW_PER_POINT;

/// The desktop's hashes of the contact-law check: (f64, f32 (libm), F32Fast (micromath)).
pub const PINNED_LAW: (u64, u64, u64) = (
    0x0fb9_c6fb_de10_7577,
    0x8365_7eb0_833a_bca2,
    0x3a8c_1723_e1a9_ca5f,
);

/// The largest deviation of the f32 contact-law values from the f64 ones that the check
/// accepts, relative to max(|f64 value|, 1e-3), for f32 (libm) and F32Fast (micromath). Measured
/// (docs/embedded.md): 1.1e-6 through libm (f32 round-off), 8.8e-3 through micromath (its exp
/// and atan2 approximations; the worst value is the force-zero restitution at eta_n = 66).
pub const LAW_TOLERANCE: (f64, f64) = (1e-5, 2e-2);

/// The contact-law check's values and their hash.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct LawOutcome {
    /// FNV-1a over the bits of the values (converted exactly to f64).
    pub hash: u64,
    /// The values, dashpot by dashpot.
    pub values: [f64; LAW_VALUES],
}

/// The restitution and contact times of the linear spring-dashpot for a range of dashpots, in
/// precision `R`: unlike the DEM step (which needs only arithmetic, sqrt and floor), this goes
/// through exp, sin, cos and atan2, the functions micromath replaces.
pub fn contact_law<R: Real>() -> LawOutcome {
    let k_n = R::from_f64(3000.0);
    let m_red = R::HALF;
    let mut values = [0.0; LAW_VALUES];
    for (i, out) in values.chunks_exact_mut(LAW_PER_POINT).enumerate() {
        let eta_n = R::from_f64(6.0 * i as f64);
        let zero = |r: NormalRestitution<R>| [r.e, r.t_c];
        let force = NormalRestitution::new(k_n, eta_n, m_red, EndOfContact::ForceZero)
            .map(zero)
            .unwrap_or([R::ZERO; 2]);
        let overlap = NormalRestitution::new(k_n, eta_n, m_red, EndOfContact::OverlapZero)
            .map(zero)
            .unwrap_or([R::ZERO; 2]);
        let osc = granshear_kernel::collision::oscillator::Oscillator::new(k_n, eta_n, m_red);
        let (x, v) = osc.state(force[1] / R::from_f64(3.0));
        for (o, r) in out
            .iter_mut()
            .zip([force[0], force[1], overlap[0], overlap[1], x, v])
        {
            *o = r.to_f64();
        }
    }
    let mut hash = 0xcbf2_9ce4_8422_2325u64;
    for v in values {
        for byte in v.to_bits().to_le_bytes() {
            hash ^= u64::from(byte);
            hash = hash.wrapping_mul(0x0000_0100_0000_01b3);
        }
    }
    LawOutcome { hash, values }
}

/// The largest deviation of `values` from `reference`, relative to max(|reference|, 1e-3).
pub fn deviation(values: &[f64; LAW_VALUES], reference: &[f64; LAW_VALUES]) -> f64 {
    values
        .iter()
        .zip(reference)
        .map(|(&v, &r)| {
            let d = v - r;
            let d = if d < 0.0 { -d } else { d };
            let s = if r < 0.0 { -r } else { r };
            d / if s > 1e-3 { s } else { 1e-3 }
        })
        .fold(0.0, |a: f64, d| if d > a { d } else { a })
}

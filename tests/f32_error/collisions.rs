//! Collisions in a given precision: head-on restitution measured through the DEM, oblique
//! restitution through `collision::experiment`, their analytic values, and the round-off model
//! the bounds of tests/f32_error.rs use.

use granshear_kernel::collision::experiment::{collide, CollisionSetup, Impact};
use granshear_kernel::collision::normal::NormalContact;
use granshear_kernel::dem::{Boundary, Capacity, Frictional, Integrator, Model, Scene, Sim};
use granshear_kernel::Real;

/// Owned kernel buffers for a capacity.
pub struct Buffers<R> {
    pub reals: Vec<R>,
    pub indices: Vec<u32>,
    pub cap: Capacity,
}

pub fn buffers<R: Real, M: Model>(cap: Capacity) -> Buffers<R> {
    let size = cap.storage::<M>();
    Buffers {
        reals: vec![R::ZERO; size.reals],
        indices: vec![0; size.indices],
        cap,
    }
}

/// A doubly periodic box (Lees-Edwards at rest) of side `l` with `n` discs, the thesis's law.
pub fn periodic_box<R: Real>(l: f64, n: usize) -> Scene<R> {
    let mut s = Scene::<R>::thesis();
    s.width = R::from_f64(l);
    s.height = R::from_f64(l);
    s.particles = n;
    s.boundary = Boundary::LeesEdwards { speed: R::ZERO };
    s
}

/// The slot of the disc with identity `id`.
pub fn slot(ids: &[u32], id: u32) -> usize {
    ids.iter()
        .position(|&k| k == id)
        .expect("no disc with that identity")
}

// ---------------------------------------------------------------------------------------------
// (a) Head-on restitution, as tests/two_body.rs measures it: two discs in a periodic box,
// touching `phase` of a step after 10 free steps, their centres near x = `centre` (5 in the
// 10 x 10 box of tests/two_body.rs; the f32 grid is coarser further from the origin).

/// The measured e of a head-on collision at relative speed `speed`, dt = t_c / `steps_per_tc`,
/// in a box of side `side`, centred at x = `centre`.
pub fn head_on_e<R: Real>(
    steps_per_tc: f64,
    speed: f64,
    phase: f64,
    side: f64,
    centre: f64,
) -> f64 {
    let mut scene = periodic_box::<R>(side, 2);
    scene.dt = scene.contact_time() / R::from_f64(steps_per_tc);
    let cells = ((side + 4.0) * (side + 4.0)) as usize;
    let mut b = buffers::<R, Frictional>(Capacity::new(2, 8, cells));
    let mut sim = Sim::<R, Frictional>::new(&scene, &b.cap, &mut b.reals, &mut b.indices).unwrap();
    let dt = scene.dt.to_f64();
    let gap = (10.0 + phase) * dt * speed;
    let (v, x0, x1) = (
        speed / 2.0,
        centre - 0.5 - gap / 2.0,
        centre + 0.5 + gap / 2.0,
    );
    let r = R::from_f64;
    sim.set_particle(0, (r(x0), R::ZERO), (r(v), R::ZERO), R::ZERO);
    sim.set_particle(1, (r(x1), R::ZERO), (r(-v), R::ZERO), R::ZERO);
    let mut touched = false;
    for _ in 0..100_000 {
        let rep = sim.step().unwrap();
        if rep.contacts > 0 {
            touched = true;
        } else if touched {
            break;
        }
    }
    let p = sim.particles();
    let (a, b) = (slot(p.id, 0), slot(p.id, 1));
    (p.vel[b][0].to_f64() - p.vel[a][0].to_f64()) / speed
}

/// The analytic e = exp(-pi a / b) of the thesis's law, evaluated in `R`.
pub fn e_theory<R: Real>() -> f64 {
    let c = Scene::<R>::thesis();
    NormalContact::new(c.contact.k_n, c.contact.eta_n, c.mass * R::HALF)
        .unwrap()
        .e
        .to_f64()
}

/// Over 16 contact phases: (largest |e_R - e_theory|, largest |e_R - e_f64|) with e_theory the
/// f64 formula, and the mean of e_R; in the 10 x 10 box at x = 5 unless `far` (the thesis's
/// 180 x 180 box at x = 171, where the f32 grid is 32 times coarser).
pub fn head_on_errors<R: Real>(steps_per_tc: f64, speed: f64, far: bool) -> (f64, f64, f64) {
    let (side, centre) = if far { (180.0, 171.0) } else { (10.0, 5.0) };
    let e = e_theory::<f64>();
    let (mut to_theory, mut to_f64, mut mean) = (0.0f64, 0.0f64, 0.0);
    for k in 0..16 {
        let phase = k as f64 / 16.0;
        let er = head_on_e::<R>(steps_per_tc, speed, phase, side, centre);
        let ed = head_on_e::<f64>(steps_per_tc, speed, phase, side, centre);
        to_theory = to_theory.max((er - e).abs());
        to_f64 = to_f64.max((er - ed).abs());
        mean += er / 16.0;
    }
    (to_theory, to_f64, mean)
}

// ---------------------------------------------------------------------------------------------
// (b) Oblique collisions through collision::experiment (pair at the box centre (5, 0)).

/// (e, beta) of one collision of the thesis's disc at `speed`, cot(gamma) `cot`, t_c/`spt`.
pub fn oblique<R: Real>(spt: f64, speed: f64, cot: f64) -> (f64, f64) {
    let s = CollisionSetup::<R>::thesis(Integrator::AdamsBashforth2, R::from_f64(spt));
    let size = CollisionSetup::<R>::capacity().storage::<Frictional>();
    let (mut reals, mut indices) = (vec![R::ZERO; size.reals], vec![0u32; size.indices]);
    let imp = Impact::new(R::from_f64(speed), R::from_f64(cot));
    let o = collide::<R, Frictional>(&s, &imp, &mut reals, &mut indices).unwrap();
    (o.e.to_f64(), o.beta.to_f64())
}

/// The analytic sticking restitution beta_0 of the thesis's disc, evaluated in `R`.
pub fn beta_0_theory<R: Real>() -> f64 {
    CollisionSetup::<R>::thesis(Integrator::AdamsBashforth2, R::from_f64(50.0))
        .tangential_theory()
        .unwrap()
        .beta_0
        .to_f64()
}

// ---------------------------------------------------------------------------------------------
// The round-off model the bounds use.

/// The spacing of f32 numbers at `x` (x > 0).
pub fn ulp32(x: f64) -> f64 {
    let f = x as f32;
    (f32::from_bits(f.to_bits() + 1) - f) as f64
}

/// The f32 error in a restitution coefficient predicted by position round-off, for a pair near
/// x (`x`, 5 in the collision experiments: ulp 4.8e-7): each step rounds x + v dt to the f32
/// grid, an error of standard deviation ulp/sqrt(12) per step, so the relative position of the
/// pair random-walks by ~sqrt(k) ulp/sqrt(12) after k steps; the spring turns that into a
/// velocity error omega_0^2 dt per step, summed over the N steps of the contact:
/// ~pi omega_0 sqrt(N) ulp/sqrt(12) (with N dt = t_c = pi/omega_0), relative to the normal
/// speed `v`. Measured |e_f32 - e_f64| over 16 phases is 0.07-1.0 times this for v = 0.01 and
/// 1 and N = 50, 200, 800 (docs/precision.md).
pub fn roundoff_estimate(steps_per_tc: f64, v: f64, x: f64) -> f64 {
    let s = Scene::<f64>::thesis();
    let omega_0 = (s.contact.k_n / (s.mass / 2.0)).sqrt();
    let sd = ulp32(x) / 12f64.sqrt();
    core::f64::consts::PI * omega_0 * steps_per_tc.sqrt() * sd / v
}

/// The unit round-off of f32, 2^-24 (half of `f32::EPSILON`).
pub const U32: f64 = 1.0 / (1u64 << 24) as f64;

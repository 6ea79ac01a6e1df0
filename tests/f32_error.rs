//! The error of the f32 kernel against the f64 one (docs/precision.md): head-on and oblique
//! restitution through the DEM, the energy of an elastic gas, and the statistics of a short
//! frictional shear run.
//!
//! The f32 backend is the one compiled in: libm by default, micromath's approximations with
//! `--features micromath` (this crate's feature, which enables `granshear-kernel/micromath`).
//! The DEM step itself calls no transcendental function, only `sqrt` (libm in both backends)
//! and `floor` (micromath's is exact in the range used), so the two f32 backends differ only in
//! the analytic formulas (exp, sin, cos, atan2) and in `hypot`, which the collision experiment
//! uses and which micromath computes with its ~5% approximate square root.

use granshear_kernel::collision::experiment::{collide, CollisionSetup, Impact};
use granshear_kernel::collision::normal::NormalContact;
use granshear_kernel::dem::{
    Boundary, Capacity, Frictional, Integrator, Model, Scene, Sim, Smooth,
};
use granshear_kernel::rng::Rng;
use granshear_kernel::Real;

/// Whether the kernel's f32 goes through micromath. Detected from the arithmetic rather than
/// from a cfg, so that both `--features micromath` (this crate's) and
/// `--features granshear-kernel/micromath` (which this crate cannot see as a cfg) assert the
/// bounds of the backend actually compiled in: micromath's sin(1) is 0.8421678, 7e-4 from the
/// correctly rounded 0.84147096 that libm gives.
fn micromath() -> bool {
    (<f32 as Real>::sin(1.0) - 0.841_470_96).abs() > 1e-6
}

/// The f32 backend of this build.
fn backend() -> &'static str {
    if micromath() {
        "f32+micromath"
    } else {
        "f32+libm"
    }
}

/// Owned kernel buffers for a capacity.
struct Buffers<R> {
    reals: Vec<R>,
    indices: Vec<u32>,
    cap: Capacity,
}

fn buffers<R: Real, M: Model>(cap: Capacity) -> Buffers<R> {
    let size = cap.storage::<M>();
    Buffers {
        reals: vec![R::ZERO; size.reals],
        indices: vec![0; size.indices],
        cap,
    }
}

/// A doubly periodic box (Lees-Edwards at rest) of side `l` with `n` discs, the thesis's law.
fn periodic_box<R: Real>(l: f64, n: usize) -> Scene<R> {
    let mut s = Scene::<R>::thesis();
    s.width = R::from_f64(l);
    s.height = R::from_f64(l);
    s.particles = n;
    s.boundary = Boundary::LeesEdwards { speed: R::ZERO };
    s
}

/// The slot of the disc with identity `id`.
fn slot(ids: &[u32], id: u32) -> usize {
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
fn head_on_e<R: Real>(steps_per_tc: f64, speed: f64, phase: f64, side: f64, centre: f64) -> f64 {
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
fn e_theory<R: Real>() -> f64 {
    let c = Scene::<R>::thesis();
    NormalContact::new(c.contact.k_n, c.contact.eta_n, c.mass * R::HALF)
        .unwrap()
        .e
        .to_f64()
}

/// Over 16 contact phases: (largest |e_R - e_theory|, largest |e_R - e_f64|) with e_theory the
/// f64 formula, and the mean of e_R; in the 10 x 10 box at x = 5 unless `far` (the thesis's
/// 180 x 180 box at x = 171, where the f32 grid is 32 times coarser).
fn head_on_errors<R: Real>(steps_per_tc: f64, speed: f64, far: bool) -> (f64, f64, f64) {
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
fn oblique<R: Real>(spt: f64, speed: f64, cot: f64) -> (f64, f64) {
    let s = CollisionSetup::<R>::thesis(Integrator::AdamsBashforth2, R::from_f64(spt));
    let size = CollisionSetup::<R>::capacity().storage::<Frictional>();
    let (mut reals, mut indices) = (vec![R::ZERO; size.reals], vec![0u32; size.indices]);
    let imp = Impact::new(R::from_f64(speed), R::from_f64(cot));
    let o = collide::<R, Frictional>(&s, &imp, &mut reals, &mut indices).unwrap();
    (o.e.to_f64(), o.beta.to_f64())
}

/// The analytic sticking restitution beta_0 of the thesis's disc, evaluated in `R`.
fn beta_0_theory<R: Real>() -> f64 {
    CollisionSetup::<R>::thesis(Integrator::AdamsBashforth2, R::from_f64(50.0))
        .tangential_theory()
        .unwrap()
        .beta_0
        .to_f64()
}

// ---------------------------------------------------------------------------------------------
// (c) An elastic smooth gas as in tests/elastic_gas.rs: 100 discs in 25 x 25, theta = 4.

/// (rms over t in [0, t_end] of (E(t) - E(0))/E(0), |E(t_end) - E(0)|/E(0)), with E summed in
/// f64 from the `R` state (so the f32 numbers are the dynamics' error, not the observer's).
fn gas<R: Real>(steps_per_tc: f64, seed: u64, t_end: f64) -> (f64, f64) {
    let mut scene = periodic_box::<R>(25.0, 100);
    scene.contact.eta_n = R::ZERO;
    scene.dt = scene.contact_time() / R::from_f64(steps_per_tc);
    let mut b = buffers::<R, Smooth>(Capacity::new(100, 16, 625));
    let mut sim = Sim::<R, Smooth>::new(&scene, &b.cap, &mut b.reals, &mut b.indices).unwrap();
    sim.randomize(&mut Rng::new(seed), R::from_f64(4.0))
        .unwrap();
    let energy = |sim: &Sim<'_, R, Smooth>| {
        let v2: f64 = sim
            .particles()
            .vel
            .iter()
            .map(|&[x, y]| x.to_f64().powi(2) + y.to_f64().powi(2))
            .sum();
        0.5 * v2 + sim.contact_energy().to_f64()
    };
    let e0 = energy(&sim);
    let steps = (t_end / scene.dt.to_f64()) as u64;
    let (mut sum2, mut last) = (0.0, 0.0);
    for _ in 0..steps {
        sim.step().unwrap();
        last = (energy(&sim) - e0) / e0;
        sum2 += last * last;
    }
    ((sum2 / steps as f64).sqrt(), last.abs())
}

// ---------------------------------------------------------------------------------------------
// (d) A short frictional shear run: the thesis's cell scaled to 400 discs (side 50.9, same area
// fraction 0.12), walls at +-1, dt = t_c/50, from a uniform start at theta = 1.

/// Slabs of the profiles.
const SLABS: usize = 8;

/// The statistics of one shear run.
#[derive(Clone, Debug)]
struct ShearStats {
    /// Mean kinetic energy per disc over each of four equal windows of the run.
    energy: [f64; 4],
    /// u_x per slab, pooled over the second half of the run (every 10th step).
    ux: [f64; SLABS],
    /// theta = <|c - u|^2> per slab, same samples.
    theta: [f64; SLABS],
}

fn shear_scene<R: Real>() -> Scene<R> {
    let mut s = Scene::<R>::thesis();
    let side = 180.0 * (400.0f64 / 5000.0).sqrt();
    s.particles = 400;
    s.width = R::from_f64(side);
    s.height = R::from_f64(side);
    s
}

fn shear_buffers<R: Real>() -> Buffers<R> {
    let s = shear_scene::<f64>();
    let cells = ((s.width + 20.0) * (s.height + 20.0)) as usize;
    buffers::<R, Frictional>(Capacity::new(s.discs(), 24, cells))
}

fn shear<R: Real>(seed: u64, steps: u64) -> ShearStats {
    let scene = shear_scene::<R>();
    let mut b = shear_buffers::<R>();
    let mut sim = Sim::<R, Frictional>::new(&scene, &b.cap, &mut b.reals, &mut b.indices).unwrap();
    sim.randomize(&mut Rng::new(seed), R::ONE).unwrap();
    let (h, n) = (scene.height.to_f64(), scene.particles as f64);
    let i_m = (scene.inertia / scene.mass).to_f64();
    let mut energy = [0.0; 4];
    let (mut count, mut vx, mut vy, mut v2) =
        ([0.0; SLABS], [0.0; SLABS], [0.0; SLABS], [0.0; SLABS]);
    for step in 0..steps {
        sim.step().unwrap();
        let p = sim.particles();
        let window = (4 * step / steps) as usize;
        let mut e = 0.0;
        for (k, &[ux, uy]) in p.vel.iter().enumerate() {
            let (ux, uy) = (ux.to_f64(), uy.to_f64());
            let w = p.spin[k].to_f64();
            e += 0.5 * (ux * ux + uy * uy) + 0.5 * i_m * w * w;
        }
        energy[window] += e / n / (steps as f64 / 4.0);
        if 2 * step >= steps && step % 10 == 0 {
            for (&[_, y], &[ux, uy]) in p.pos.iter().zip(p.vel) {
                let k = (((y.to_f64() + h / 2.0) / h) * SLABS as f64).floor();
                if (0.0..SLABS as f64).contains(&k) {
                    let (k, ux, uy) = (k as usize, ux.to_f64(), uy.to_f64());
                    count[k] += 1.0;
                    vx[k] += ux;
                    vy[k] += uy;
                    v2[k] += ux * ux + uy * uy;
                }
            }
        }
    }
    let mut ux = [0.0; SLABS];
    let mut theta = [0.0; SLABS];
    for k in 0..SLABS {
        let c = count[k].max(1.0);
        let (mx, my) = (vx[k] / c, vy[k] / c);
        ux[k] = mx;
        theta[k] = v2[k] / c - mx * mx - my * my;
    }
    ShearStats { energy, ux, theta }
}

/// The rms distance (minimum image in x) between the f64 and the `R` runs of the same seed
/// after each of `checkpoints` steps.
fn divergence<R: Real>(seed: u64, checkpoints: &[u64]) -> Vec<f64> {
    let (s64, sr) = (shear_scene::<f64>(), shear_scene::<R>());
    let (mut b64, mut br) = (shear_buffers::<f64>(), shear_buffers::<R>());
    let mut a =
        Sim::<f64, Frictional>::new(&s64, &b64.cap, &mut b64.reals, &mut b64.indices).unwrap();
    let mut b = Sim::<R, Frictional>::new(&sr, &br.cap, &mut br.reals, &mut br.indices).unwrap();
    a.randomize(&mut Rng::new(seed), 1.0).unwrap();
    b.randomize(&mut Rng::new(seed), R::ONE).unwrap();
    let w = s64.width;
    let dist = |a: &Sim<'_, f64, Frictional>, b: &Sim<'_, R, Frictional>| {
        let (pa, pb) = (a.particles(), b.particles());
        let mut sum = 0.0;
        for (i, &id) in pa.id.iter().enumerate() {
            let j = slot(pb.id, id);
            let mut dx = pa.pos[i][0] - pb.pos[j][0].to_f64();
            dx -= w * (dx / w).round();
            let dy = pa.pos[i][1] - pb.pos[j][1].to_f64();
            sum += dx * dx + dy * dy;
        }
        (sum / pa.id.len() as f64).sqrt()
    };
    let mut out = vec![dist(&a, &b)];
    let mut done = 0;
    for &c in checkpoints {
        a.run(c - done).unwrap();
        b.run(c - done).unwrap();
        done = c;
        out.push(dist(&a, &b));
    }
    out
}

/// Mean and standard error of the mean.
fn mean_se(x: &[f64]) -> (f64, f64) {
    let n = x.len() as f64;
    let m = x.iter().sum::<f64>() / n;
    let var = x.iter().map(|v| (v - m).powi(2)).sum::<f64>() / (n - 1.0);
    (m, (var / n).sqrt())
}

/// (mean of `b` - mean of `a`) in units of its standard error, with the variance pooled over
/// both samples (Student's two-sample t, len(a) + len(b) - 2 degrees of freedom).
fn z_score(a: &[f64], b: &[f64]) -> f64 {
    let ((ma, _), (mb, _)) = (mean_se(a), mean_se(b));
    let (na, nb) = (a.len() as f64, b.len() as f64);
    let ss = |x: &[f64], m: f64| x.iter().map(|v| (v - m).powi(2)).sum::<f64>();
    let var = (ss(a, ma) + ss(b, mb)) / (na + nb - 2.0);
    (mb - ma) / (var * (1.0 / na + 1.0 / nb)).sqrt()
}

/// Every field of two ensembles of shear runs as (name, z-score of the second against the
/// first).
fn shear_z_scores(a: &[ShearStats], b: &[ShearStats]) -> Vec<(String, f64)> {
    let col =
        |r: &[ShearStats], f: &dyn Fn(&ShearStats) -> f64| r.iter().map(f).collect::<Vec<_>>();
    let mut out = Vec::new();
    for w in 0..4 {
        let f = |s: &ShearStats| s.energy[w];
        out.push((format!("E window {w}"), z_score(&col(a, &f), &col(b, &f))));
    }
    for k in 0..SLABS {
        let f = |s: &ShearStats| s.ux[k];
        out.push((format!("ux slab {k}"), z_score(&col(a, &f), &col(b, &f))));
        let f = |s: &ShearStats| s.theta[k];
        out.push((format!("theta slab {k}"), z_score(&col(a, &f), &col(b, &f))));
    }
    out
}

// ---------------------------------------------------------------------------------------------
// The round-off model the bounds use.

/// The spacing of f32 numbers at `x` (x > 0).
fn ulp32(x: f64) -> f64 {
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
fn roundoff_estimate(steps_per_tc: f64, v: f64, x: f64) -> f64 {
    let s = Scene::<f64>::thesis();
    let omega_0 = (s.contact.k_n / (s.mass / 2.0)).sqrt();
    let sd = ulp32(x) / 12f64.sqrt();
    core::f64::consts::PI * omega_0 * steps_per_tc.sqrt() * sd / v
}

/// The largest relative error of micromath's `sqrt` (a bit trick, halving the exponent and
/// mantissa bits: (1 + m/2) / sqrt(1 + m) is at most 1.5 / sqrt 2 = 1.0607), which its `hypot`
/// uses: the collision experiment's impact speed is off by up to this fraction with the
/// micromath backend.
const MICROMATH_SQRT_ERROR: f64 = 0.0607;

// ---------------------------------------------------------------------------------------------
// (e) Speed.

/// Particle-steps per second of the thesis scene (5,000 discs, frictional, AB2, t_c/50, hot
/// start at theta = 1, single thread) over `steps` steps, like `granshear bench`.
fn rate<R: Real>(steps: u64) -> f64 {
    let scene = Scene::<R>::thesis();
    let mut b = buffers::<R, Frictional>(Capacity::new(scene.discs(), 24, 200 * 200));
    let mut sim = Sim::<R, Frictional>::new(&scene, &b.cap, &mut b.reals, &mut b.indices).unwrap();
    sim.randomize(&mut Rng::new(1), R::ONE).unwrap();
    let t = std::time::Instant::now();
    sim.run(steps).unwrap();
    scene.particles as f64 * steps as f64 / t.elapsed().as_secs_f64()
}

// ---------------------------------------------------------------------------------------------
// Tests (in debug: the shear one ~3 s, the gas ~2.5 s, the others < 0.3 s each).

#[test]
fn the_dem_step_needs_only_exact_functions() {
    // The DEM step calls sqrt (libm's, correctly rounded, in both f32 backends) and floor
    // (periodic wrapping, cell indices). micromath's floor truncates through i32, which is exact
    // for |x| < 2^31: check it on the range the step feeds it (x/W + 1/2 near [-1, 2], cell
    // coordinates up to ~1e4) so that the f32 DEM is bit-identical with either backend.
    // (Measured: every DEM number in docs/precision.md is the same to all digits printed.)
    let mut x = -3.0f32;
    while x < 3.0 {
        let f = <f32 as Real>::floor(x);
        assert!(
            f <= x && x < f + 1.0 && f == (f as i32) as f32,
            "floor({x}) = {f}"
        );
        x += 1.0 / 1024.0 + f32::EPSILON; // steps across the integers, not only on the grid
    }
    for k in [-1i32, 0, 1, 179, 180, 10_000] {
        let k = k as f32;
        for x in [k, k + 1e-3, k - 1e-3] {
            let f = <f32 as Real>::floor(x);
            assert!(f <= x && x < f + 1.0, "floor({x}) = {f}");
        }
    }
    assert_eq!(
        <f32 as Real>::sqrt(2.0),
        2f32.sqrt(),
        "sqrt must be correctly rounded"
    );
}

#[test]
fn analytic_restitution_in_f32() {
    let (e, b) = (e_theory::<f64>(), beta_0_theory::<f64>());
    let de = (e_theory::<f32>() - e).abs();
    let db = (beta_0_theory::<f32>() - b).abs();
    if micromath() {
        // e = exp(-pi a/b): micromath's exp splits x log2(e) into an integer (here 0) and a
        // fraction and sums 4 terms of the series at the fraction times ln 2 (-0.122 here):
        // truncation x^5/5! = 2.2e-7 (measured 1.9e-7); 1e-6 allows for the operands' rounding.
        assert!(de < 1e-6, "micromath e: {de:.2e}");
        // beta_0 = decay * (combination of sin and cos) at the end of contact; micromath's sin
        // and cos have a documented absolute error of 0.002, times the prefactor
        // e^(-a_t T)(1 + a_t/b_t) ~ 0.9: < 2e-3 (measured 3.9e-4).
        assert!(db < 2e-3, "micromath beta_0: {db:.2e}");
    } else {
        // libm: each step (sqrt, exp, sin, cos, divisions) rounds to ~1 ulp (6e-8): a few ulp
        // (measured 1.2e-8 in e, 3.0e-8 in beta_0); 1e-6 is ~16 ulp.
        assert!(de < 1e-6, "libm e: {de:.2e}");
        assert!(db < 1e-6, "libm beta_0: {db:.2e}");
    }
}

#[test]
fn head_on_restitution_in_f32() {
    // The DEM step is the same for both f32 backends (first test), so are these bounds.
    // Measured at speed 1 (worst over 16 phases): |e32 - e64| = 1.6e-4 at t_c/50 (0.7 of the
    // round-off estimate), 4.8e-4 at t_c/200 (1.0 of it): f32's error does not fall with dt
    // (the estimate grows as sqrt(N)) and at t_c/200 it is 30 times f64's discretisation error
    // (1.5e-5). Assert twice the estimate for the f32 part, and f64's own bound of
    // tests/two_body.rs (1e-3 at t_c/50) plus that for the distance to the analytic e.
    let e = e_theory::<f64>();
    for spt in [50.0, 200.0] {
        let est = roundoff_estimate(spt, 1.0, 5.0);
        let (to_theory, to_f64, _) = head_on_errors::<f32>(spt, 1.0, false);
        let (f64_to_theory, _, _) = head_on_errors::<f64>(spt, 1.0, false);
        assert!(
            to_f64 < 2.0 * est,
            "t_c/{spt}: |e32 - e64| = {to_f64:.2e}, estimate {est:.2e}"
        );
        assert!(
            to_theory < f64_to_theory + 2.0 * est && to_theory < 1e-3 + 2.0 * est,
            "t_c/{spt}: |e32 - {e}| = {to_theory:.2e} (f64: {f64_to_theory:.2e})"
        );
    }
    // At speed 0.01 the overlap is 100 times smaller against the same position grid: the error
    // scales as 1/v (measured 1.5e-2 at t_c/50, 0.6 of the estimate 2.4e-2).
    let est = roundoff_estimate(50.0, 0.01, 5.0);
    let (_, to_f64, _) = head_on_errors::<f32>(50.0, 0.01, false);
    assert!(to_f64 < 2.0 * est, "speed 0.01: {to_f64:.2e} vs {est:.2e}");
}

#[test]
fn oblique_restitution_in_f32() {
    // collision::experiment at speed 1, AB2, cot(gamma) = 1e4 (sticking), 1 (crossover
    // region), 0.3 (sliding). Measured libm: |de| <= 8.3e-4, |dbeta| <= 1.9e-4 (largest at
    // cot 0.3 and 1). The model: e suffers the head-on round-off at the normal speed |G_n|
    // (measured 0.05-1.0 of the estimate), beta the same at |G| (measured <= 0.7 of it); assert
    // twice that. With micromath the experiment's hypot (approximate sqrt) sets the impact up
    // at a speed up to 6.07% off (|G| is computed with the same hypot, so the ratios stay
    // consistent), which moves e and beta by 6.07% of their speed dependence, measured here in
    // f64 between speed 1 and 0.01 (0.016 in beta at cot 1: 1e-3; measured 1.0e-3).
    for spt in [50.0, 200.0] {
        for cot in [1e4, 1.0, 0.3] {
            let (e64, b64) = oblique::<f64>(spt, 1.0, cot);
            let (e32, b32) = oblique::<f32>(spt, 1.0, cot);
            let (mut e_extra, mut b_extra) = (0.0, 0.0);
            if micromath() {
                let (e_slow, b_slow) = oblique::<f64>(spt, 0.01, cot);
                e_extra = MICROMATH_SQRT_ERROR * (e64 - e_slow).abs();
                b_extra = MICROMATH_SQRT_ERROR * (b64 - b_slow).abs();
            }
            let g_n = cot / (1.0 + cot * cot).sqrt();
            let e_bound = 2.0 * roundoff_estimate(spt, g_n, 5.0) + e_extra;
            let b_bound = 2.0 * roundoff_estimate(spt, 1.0, 5.0) + b_extra;
            assert!(
                (e32 - e64).abs() < e_bound,
                "t_c/{spt} cot {cot}: e {e32} vs {e64}, bound {e_bound:.2e}"
            );
            assert!(
                (b32 - b64).abs() < b_bound,
                "t_c/{spt} cot {cot}: beta {b32} vs {b64}, bound {b_bound:.2e}"
            );
        }
    }
}

/// The unit round-off of f32, 2^-24 (half of `f32::EPSILON`).
const U32: f64 = 1.0 / (1u64 << 24) as f64;

#[test]
fn elastic_gas_energy_in_f32() {
    // rms relative energy error over t in [0, 2] (100 discs, theta 4), seeds 1-3. f64's is the
    // integrator's O(dt^2) error (1.3e-4 to 1.8e-4 at t_c/50, 3.6e-6 to 4.9e-6 at t_c/200);
    // f32 adds round-off, which random-walks: ~ sqrt(N) u for N steps, u = 2^-24 = 6e-8.
    //
    // At t_c/50 the round-off (sqrt(N) u = 3e-6) is 2% of the integration error, but the f32 and
    // f64 runs of one seed are different trajectories after a few hundred steps (chaos), and the
    // rms error of one run depends on its collisions (seed to seed: 1.3-1.8e-4). So compare the
    // two sets of three seeds statistically: within 4 standard errors (measured means 1.47e-4
    // f64, 1.46e-4 f32).
    let n = |spt: f64| 2.0 * spt / Scene::<f64>::thesis().contact_time();
    let (a, b): (Vec<f64>, Vec<f64>) = (1..=3)
        .map(|seed| (gas::<f64>(50.0, seed, 2.0).0, gas::<f32>(50.0, seed, 2.0).0))
        .unzip();
    let z = z_score(&a, &b);
    assert!(
        z.abs() < 4.0,
        "t_c/50: rms f64 {a:.3?}, f32 {b:.3?}, z = {z:.2}"
    );
    // At t_c/200 the round-off dominates: the round-off part sqrt(rms32^2 - rms64^2) measured
    // 1.7-3.0 sqrt(N) u (3.3 at t_c/800): f32 is 2-5 times worse than f64 here and does not
    // improve with dt (at t_c/800 it is 1.4-3.9e-5, 55-95 times f64's). Assert
    // rms32 < rms64 + 6 sqrt(N) u per seed (the different trajectories move rms64 by ~1e-6,
    // 5% of the bound).
    for seed in 1..=3 {
        let (r64, _) = gas::<f64>(200.0, seed, 2.0);
        let (r32, _) = gas::<f32>(200.0, seed, 2.0);
        let bound = r64 + 6.0 * n(200.0).sqrt() * U32;
        assert!(
            r32 < bound,
            "t_c/200 seed {seed}: rms f32 {r32:.2e}, f64 {r64:.2e}, bound {bound:.2e}"
        );
    }
}

#[test]
fn shear_statistics_in_f32_match_f64() {
    // Chaos: the f32 and f64 runs of one seed separate (rms distance 1.7e-6 at the start, from
    // rounding the initial state, 5e-3 after 3,000 steps, 0.35 after 10,000, 3.2 after 20,000),
    // so no trajectory is compared. Instead two independent ensembles, f64 seeds 1-6 and f32
    // seeds 7-12, 3,000 steps of the 400-disc shear cell: the mean energy in four windows and
    // u_x, theta in eight slabs over the second half. f32's round-off per collision (~2e-3 in e
    // at normal speed 1 for x up to 51 by the estimate above, mostly random) moves the fields far
    // less than the run-to-run spread (~2% in E, ~0.05 in u_x), so every
    // field must agree within 4 standard errors of the difference: Student's t with 10 degrees
    // of freedom exceeds 4 with probability 0.25%, and the seeds are fixed, so this is a
    // deterministic check of "indistinguishable at this sample size" (measured: max |z| in
    // docs/precision.md; f64 against f64 of other seeds gives the same spread of z).
    let steps = 3000;
    let a: Vec<ShearStats> = (1..=6).map(|s| shear::<f64>(s, steps)).collect();
    let b: Vec<ShearStats> = (7..=12).map(|s| shear::<f32>(s, steps)).collect();
    for (name, z) in shear_z_scores(&a, &b) {
        assert!(z.abs() < 4.0, "{name}: f32 - f64 = {z:.2} standard errors");
    }
}

// ---------------------------------------------------------------------------------------------
// The tables of docs/precision.md.

#[test]
#[ignore = "prints the tables of docs/precision.md; run in release with --ignored --nocapture"]
fn print_precision_tables() {
    println!("backend: {}", backend());
    let (e64, e32) = (e_theory::<f64>(), e_theory::<f32>());
    println!(
        "analytic e: f64 {e64:.9}, f32 {e32:.9} (diff {:.2e})",
        (e32 - e64).abs()
    );
    let (b64, b32) = (beta_0_theory::<f64>(), beta_0_theory::<f32>());
    println!(
        "analytic beta_0: f64 {b64:.9}, f32 {b32:.9} (diff {:.2e})",
        (b32 - b64).abs()
    );
    println!("head-on e: | centre | dt | speed | f64 |e - e_th| | f32 |e - e_th| | f32 |e - e64| | estimate | mean e f32 |");
    for far in [false, true] {
        for spt in [50.0, 200.0, 800.0] {
            for speed in [1.0, 0.01] {
                let (d, _, _) = head_on_errors::<f64>(spt, speed, far);
                let (t, f, m) = head_on_errors::<f32>(spt, speed, far);
                let x = if far { 171.0 } else { 5.0 };
                let est = roundoff_estimate(spt, speed, x);
                println!("| x = {x} | t_c/{spt} | {speed} | {d:.2e} | {t:.2e} | {f:.2e} | {est:.2e} | {m:.7} |");
            }
        }
    }
    println!(
        "oblique (AB2, collide): | dt | speed | cot | e64 | beta64 | e32 - e64 | beta32 - beta64 |"
    );
    for spt in [50.0, 200.0] {
        for speed in [1.0, 0.01] {
            for cot in [1e4, 1.0, 0.3] {
                let (e, b) = oblique::<f64>(spt, speed, cot);
                let (ef, bf) = oblique::<f32>(spt, speed, cot);
                println!(
                    "| t_c/{spt} | {speed} | {cot} | {e:.6} | {b:.6} | {:+.2e} | {:+.2e} |",
                    ef - e,
                    bf - b
                );
            }
        }
    }
    println!("elastic gas, t in [0, 2]: | dt | seed | f64 rms | f32 rms | f64 final | f32 final | sqrt(N) u |");
    for spt in [50.0, 200.0, 800.0] {
        for seed in 1..=3 {
            let (r64, l64) = gas::<f64>(spt, seed, 2.0);
            let (r32, l32) = gas::<f32>(spt, seed, 2.0);
            let n = 2.0 * spt / Scene::<f64>::thesis().contact_time();
            let rw = n.sqrt() * U32;
            println!(
                "| t_c/{spt} | {seed} | {r64:.2e} | {r32:.2e} | {l64:.2e} | {l32:.2e} | {rw:.2e} |"
            );
        }
    }
    for (steps, seeds) in [(3000u64, 6u64), (20_000, 8)] {
        println!("shear, 400 discs, {steps} steps of t_c/50, {seeds} seeds per ensemble:");
        let f64_a: Vec<ShearStats> = (1..=seeds).map(|s| shear::<f64>(s, steps)).collect();
        let f64_b: Vec<ShearStats> = (seeds + 1..=2 * seeds)
            .map(|s| shear::<f64>(s, steps))
            .collect();
        let f32_b: Vec<ShearStats> = (seeds + 1..=2 * seeds)
            .map(|s| shear::<f32>(s, steps))
            .collect();
        let mean = |r: &[ShearStats], f: &dyn Fn(&ShearStats) -> f64| {
            mean_se(&r.iter().map(f).collect::<Vec<_>>())
        };
        for w in 0..4 {
            let (m, s) = mean(&f64_a, &|r| r.energy[w]);
            let (m2, s2) = mean(&f32_b, &|r| r.energy[w]);
            println!("  E window {w}: f64 {m:.4} +- {s:.4}, f32 {m2:.4} +- {s2:.4}");
        }
        for k in 0..SLABS {
            let (m, s) = mean(&f64_a, &|r| r.ux[k]);
            let (m2, s2) = mean(&f32_b, &|r| r.ux[k]);
            let (t, u) = mean(&f64_a, &|r| r.theta[k]);
            let (t2, u2) = mean(&f32_b, &|r| r.theta[k]);
            println!("  slab {k}: ux f64 {m:+.4} +- {s:.4}, f32 {m2:+.4} +- {s2:.4}; theta f64 {t:.4} +- {u:.4}, f32 {t2:.4} +- {u2:.4}");
        }
        let fmt = |z: Vec<(String, f64)>| {
            let worst = z.iter().map(|x| x.1.abs()).fold(0.0, f64::max);
            let rms = (z.iter().map(|x| x.1 * x.1).sum::<f64>() / z.len() as f64).sqrt();
            format!("max |z| {worst:.2}, rms z {rms:.2} over {} fields", z.len())
        };
        println!(
            "  z f32 (seeds {}-{}) vs f64 (1-{seeds}): {}",
            seeds + 1,
            2 * seeds,
            fmt(shear_z_scores(&f64_a, &f32_b))
        );
        println!(
            "  z f64 (seeds {}-{}) vs f64 (1-{seeds}): {}",
            seeds + 1,
            2 * seeds,
            fmt(shear_z_scores(&f64_a, &f64_b))
        );
        println!(
            "  z f32 vs f64, same seeds {}-{}: {}",
            seeds + 1,
            2 * seeds,
            fmt(shear_z_scores(&f64_b, &f32_b))
        );
    }
    let cps = [100, 300, 1000, 3000, 10_000, 20_000];
    let d: Vec<String> = divergence::<f32>(1, &cps)
        .iter()
        .map(|x| format!("{x:.2e}"))
        .collect();
    println!("divergence f32 vs f64, seed 1, rms distance after 0 and {cps:?} steps: {d:?}");
}

#[test]
#[ignore = "speed; run in release with --ignored --nocapture print_speed"]
fn print_speed() {
    let steps = 20_000;
    for rep in 0..3 {
        let r64 = rate::<f64>(steps);
        let r32 = rate::<f32>(steps);
        println!(
            "repeat {rep}: {} vs f64, thesis scene, {steps} steps: f64 {r64:.3e}, f32 {r32:.3e} particle-steps/s (f32/f64 = {:.3})",
            backend(),
            r32 / r64
        );
    }
}

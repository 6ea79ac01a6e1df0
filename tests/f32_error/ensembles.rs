//! Many-body runs in a given precision: the energy of an elastic gas and the statistics of a
//! short frictional shear run, with the two-sample statistics that compare two ensembles.

use granshear_kernel::dem::{Capacity, Frictional, Scene, Sim, Smooth};
use granshear_kernel::rng::Rng;
use granshear_kernel::Real;

use crate::collisions::{buffers, periodic_box, slot, Buffers};

// ---------------------------------------------------------------------------------------------
// (c) An elastic smooth gas as in tests/elastic_gas.rs: 100 discs in 25 x 25, theta = 4.

/// (rms over t in [0, t_end] of (E(t) - E(0))/E(0), |E(t_end) - E(0)|/E(0)), with E summed in
/// f64 from the `R` state (so the f32 numbers are the dynamics' error, not the observer's).
pub fn gas<R: Real>(steps_per_tc: f64, seed: u64, t_end: f64) -> (f64, f64) {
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
pub const SLABS: usize = 8;

/// The statistics of one shear run.
#[derive(Clone, Debug)]
pub struct ShearStats {
    /// Mean kinetic energy per disc over each of four equal windows of the run.
    pub energy: [f64; 4],
    /// u_x per slab, pooled over the second half of the run (every 10th step).
    pub ux: [f64; SLABS],
    /// theta = <|c - u|^2> per slab, same samples.
    pub theta: [f64; SLABS],
}

pub fn shear_scene<R: Real>() -> Scene<R> {
    let mut s = Scene::<R>::thesis();
    let side = 180.0 * (400.0f64 / 5000.0).sqrt();
    s.particles = 400;
    s.width = R::from_f64(side);
    s.height = R::from_f64(side);
    s
}

pub fn shear_buffers<R: Real>() -> Buffers<R> {
    let s = shear_scene::<f64>();
    let cells = ((s.width + 20.0) * (s.height + 20.0)) as usize;
    buffers::<R, Frictional>(Capacity::new(s.discs(), 24, cells))
}

pub fn shear<R: Real>(seed: u64, steps: u64) -> ShearStats {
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
pub fn divergence<R: Real>(seed: u64, checkpoints: &[u64]) -> Vec<f64> {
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
pub fn mean_se(x: &[f64]) -> (f64, f64) {
    let n = x.len() as f64;
    let m = x.iter().sum::<f64>() / n;
    let var = x.iter().map(|v| (v - m).powi(2)).sum::<f64>() / (n - 1.0);
    (m, (var / n).sqrt())
}

/// (mean of `b` - mean of `a`) in units of its standard error, with the variance pooled over
/// both samples (Student's two-sample t, len(a) + len(b) - 2 degrees of freedom).
pub fn z_score(a: &[f64], b: &[f64]) -> f64 {
    let ((ma, _), (mb, _)) = (mean_se(a), mean_se(b));
    let (na, nb) = (a.len() as f64, b.len() as f64);
    let ss = |x: &[f64], m: f64| x.iter().map(|v| (v - m).powi(2)).sum::<f64>();
    let var = (ss(a, ma) + ss(b, mb)) / (na + nb - 2.0);
    (mb - ma) / (var * (1.0 / na + 1.0 / nb)).sqrt()
}

/// Every field of two ensembles of shear runs as (name, z-score of the second against the
/// first).
pub fn shear_z_scores(a: &[ShearStats], b: &[ShearStats]) -> Vec<(String, f64)> {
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

//! The DEM's stress in homogeneous simple shear against the kinetic theory's uniform shear
//! (theory::uniform, thesis (7.1)): smooth discs (no rotation, so the theory takes the bare e of
//! the contact law) sheared by Lees-Edwards boundaries in a box small enough to stay homogeneous.
//! The measured shear rate, temperature and stresses are compared with the theory at the same
//! area fraction and shear rate, and the energy balance (viscous heating -P_xy a against the
//! theory's dissipation chi (5.50) at the measured temperature) is checked: the DEM dissipates
//! twice what (5.50) says (docs/results/uniform-shear.md).
//!
//! The shear cases are slow (a million steps each): `cargo test --release -p granshear-tests
//! --test uniform_shear -- --ignored --nocapture`; the free-cooling case (Haff's law) runs by
//! default. The numbers are in docs/results/uniform-shear.md.

use granshear_kernel::collision::normal::NormalContact;
use granshear_kernel::dem::stress::StressSums;
use granshear_kernel::dem::{Boundary, Scene, Sim, Smooth};
use granshear_kernel::rng::Rng;
use granshear_kernel::theory::coeffs::CoefficientSet;
use granshear_kernel::theory::coeffs::Coefficients;
use granshear_kernel::theory::uniform::UniformShear;
use granshear_tests::{storage_for, ProfileStorage, StressStorage};

/// Particle density m / (pi sigma^2 / 4): DEM stress / RHO_P = the theory's (README).
const RHO_P: f64 = 4.0 / std::f64::consts::PI;

/// What one case measured: (nu, shear rate, theta, P_yy, P_xy, P_xx) in theory units.
struct Measured {
    nu: f64,
    a: f64,
    theta: f64,
    p_yy: f64,
    p_xy: f64,
    p_xx: f64,
}

/// `n` smooth discs in an `l` x `l` Lees-Edwards box at U/2 = 1 (shear rate 2/l): `warm` steps
/// to the steady state, then `samples` snapshots `every` steps apart, 20 slabs.
fn shear(l: f64, n: usize, warm: u64, samples: u32, every: u64) -> Measured {
    let mut scene = Scene::<f64>::thesis();
    scene.particles = n;
    scene.width = l;
    scene.height = l;
    scene.boundary = Boundary::LeesEdwards { speed: 1.0 };
    let mut st = storage_for::<Smooth>(&scene, 16);
    let mut sim = Sim::<f64, Smooth>::new(&scene, &st.cap, &mut st.reals, &mut st.indices).unwrap();
    sim.randomize(&mut Rng::new(41), 1.0).unwrap();
    sim.run(warm).unwrap();
    let bins = 20;
    let (mut ps, mut ss) = (ProfileStorage::new(bins), StressStorage::new(bins));
    let (mut prof, mut stress): (_, StressSums<'_, f64>) = (ps.sums(), ss.sums());
    for _ in 0..samples {
        sim.run(every).unwrap();
        prof.accumulate(&sim);
        stress.accumulate(&sim);
    }
    let slabs: Vec<_> = (0..bins)
        .map(|k| (prof.slab(k, l, l, 1.0, 0.125), stress.slab(k, l, l, 1.0)))
        .collect();
    let mean = |f: &dyn Fn(usize) -> f64| (0..bins).map(f).sum::<f64>() / bins as f64;
    // Shear rate: least squares of u_x against y.
    let (my, mu) = (mean(&|k| slabs[k].0.y), mean(&|k| slabs[k].0.ux));
    let sxy = mean(&|k| (slabs[k].0.y - my) * (slabs[k].0.ux - mu));
    let syy = mean(&|k| (slabs[k].0.y - my).powi(2));
    Measured {
        nu: n as f64 * std::f64::consts::FRAC_PI_4 / (l * l),
        a: sxy / syy,
        theta: mean(&|k| slabs[k].0.theta),
        p_yy: mean(&|k| slabs[k].1.yy) / RHO_P,
        p_xy: mean(&|k| slabs[k].1.xy) / RHO_P,
        p_xx: mean(&|k| slabs[k].1.xx) / RHO_P,
    }
}

#[test]
#[ignore = "a million steps per case; run in release, numbers in docs/results/uniform-shear.md"]
fn homogeneous_shear_against_the_uniform_shear_theory() {
    let p = Scene::<f64>::thesis().contact;
    let e = NormalContact::new(p.k_n, p.eta_n, 0.5).unwrap().e;
    let c = Coefficients::new(e, CoefficientSet::Printed).unwrap();
    let cc = Coefficients::new(e, CoefficientSet::Corrected).unwrap();
    println!("bare e = {e:.6}; theory units (stress / rho_p); printed set, then the corrected one");
    println!("| nu | a (DEM) | theta DEM | theta theory | P_yy DEM | P_yy theory | P_xy DEM | P_xy theory (at theta DEM) | heating / chi(theta DEM) | P_xx / P_yy DEM |");
    println!("| --- | --- | --- | --- | --- | --- | --- | --- | --- | --- |");
    let mut ratios = Vec::new();
    let mut corrected = Vec::new();
    for (l, n) in [(40.0, 102), (40.0, 204), (30.0, 229)] {
        let m = shear(l, n, 400_000, 600, 1_000);
        let t = UniformShear::from_shear_rate(&c, m.nu, m.a);
        let mu = c.at(m.nu).mu.v;
        let tau_at = -mu * m.theta.sqrt() * m.a / 2.0;
        let ratio = -m.p_xy * m.a / c.chi(m.nu, m.theta, 0.0);
        ratios.push((m.p_xy / tau_at, ratio));
        let tc = UniformShear::from_shear_rate(&cc, m.nu, m.a);
        let tau_c = -cc.at(m.nu).mu.v * m.theta.sqrt() * m.a / 2.0;
        let ratio_c = -m.p_xy * m.a / cc.chi(m.nu, m.theta, 0.0);
        corrected.push((m.p_xy / tau_c, ratio_c, m.theta / tc.theta));
        println!(
            "corrected: theta theory {:.4e} (DEM / theory {:.3}), P_xy theory at theta DEM {:+.4e}, heating / chi {:.3}",
            tc.theta,
            m.theta / tc.theta,
            tau_c,
            ratio_c
        );
        println!(
            "| {:.3} | {:.5} | {:.4e} | {:.4e} | {:.4e} | {:.4e} | {:+.4e} | {:+.4e} | {:.3} | {:.3} |",
            m.nu,
            m.a,
            m.theta,
            t.theta,
            m.p_yy,
            t.p_yy,
            m.p_xy,
            tau_at,
            ratio,
            m.p_xx / m.p_yy
        );
    }
    for (visc, heat) in ratios {
        // The viscosity at the measured temperature: first-order Chapman-Enskog at e = 0.885
        // is good to ~10-20% in dilute uniform shear.
        assert!(
            (visc - 1.0).abs() < 0.25,
            "P_xy / theory at theta DEM = {visc}"
        );
        // The energy balance: viscous heating -P_xy a equals the DEM's dissipation, which is
        // twice (5.50) as printed (docs/results/uniform-shear.md): the 2D hard-disc collision integral gives
        // (1 - e^2) sqrt(2/pi) nu^2 g theta^(3/2), twice (5.50)'s 1/sqrt(2 pi). Measured 2.0-2.3
        // (soft discs, the onset of clustering at nu = 0.1): within 20% of 2, far from 1.
        assert!(
            (heat / 2.0 - 1.0).abs() < 0.2,
            "heating / chi(5.50) = {heat}"
        );
    }
    for (visc, heat, theta) in corrected {
        // The corrected set (chi twice (5.50), first-Sonine viscosity): the same budgets, now
        // around 1. Its viscosity is 2/(1+e) = 1.06 times the printed one in the dilute limit.
        assert!(
            (visc - 1.0).abs() < 0.25,
            "corrected P_xy / theory = {visc}"
        );
        assert!((heat - 1.0).abs() < 0.2, "heating / corrected chi = {heat}");
        // theta from the energy balance at the measured shear rate: theta ~ tau a / chi, so
        // the two 20-25% budgets above bound it to within 40%.
        assert!(
            (theta - 1.0).abs() < 0.4,
            "theta DEM / corrected theory = {theta}"
        );
    }
}

/// Haff's law, a second and shear-free DEM measurement of the dissipation: a homogeneously
/// cooling gas of smooth discs obeys (1/2) nu dtheta/dt = -chi, i.e. with chi = C nu^2 g
/// theta^(3/2), 1/sqrt(theta) grows linearly at the rate C nu g. The measured C is compared with
/// (5.50)'s (1 - e^2)/sqrt(2 pi) and with the collision integral's (1 - e^2) sqrt(2/pi).
#[test]
fn free_cooling_dissipates_twice_the_printed_chi() {
    use granshear_kernel::dem::observe::energies;
    use granshear_kernel::theory::coeffs::radial;
    let p = Scene::<f64>::thesis().contact;
    let e = NormalContact::new(p.k_n, p.eta_n, 0.5).unwrap().e;
    let (l, n) = (40.0, 204);
    let mut scene = Scene::<f64>::thesis();
    scene.particles = n;
    scene.width = l;
    scene.height = l;
    scene.boundary = Boundary::LeesEdwards { speed: 0.0 };
    let mut st = storage_for::<Smooth>(&scene, 16);
    let mut sim = Sim::<f64, Smooth>::new(&scene, &st.cap, &mut st.reals, &mut st.indices).unwrap();
    sim.randomize(&mut Rng::new(43), 1.0).unwrap();
    let nu = n as f64 * std::f64::consts::FRAC_PI_4 / (l * l);
    // theta = <|c|^2> (the mean velocity stays zero: momentum is conserved).
    let theta = |s: &Sim<'_, f64, Smooth>| 2.0 * energies(s).translational / n as f64;
    // 1/sqrt(theta) against t over t = 0..30, sampled every 1,000 steps; least-squares slope.
    let (mut ts, mut ys) = (vec![], vec![]);
    while sim.clock().time < 30.0 {
        ts.push(sim.clock().time);
        ys.push(1.0 / theta(&sim).sqrt());
        sim.run(1000).unwrap();
    }
    let k = ts.len() as f64;
    let (mt, my) = (ts.iter().sum::<f64>() / k, ys.iter().sum::<f64>() / k);
    let slope = ts
        .iter()
        .zip(&ys)
        .map(|(t, y)| (t - mt) * (y - my))
        .sum::<f64>()
        / ts.iter().map(|t| (t - mt).powi(2)).sum::<f64>();
    let c_measured = slope / (nu * radial(nu).v);
    let printed = (1.0 - e * e) / (2.0 * std::f64::consts::PI).sqrt();
    let integral = (1.0 - e * e) * (2.0 / std::f64::consts::PI).sqrt();
    println!(
        "free cooling, nu = {nu:.3}, e = {e:.4}: C measured {c_measured:.4}, (5.50) {printed:.4}, collision integral {integral:.4}; theta {:.3} -> {:.3}",
        1.0 / ys[0].powi(2),
        1.0 / ys[ys.len() - 1].powi(2)
    );
    // Soft discs and statistics of 204 discs: within 15% of the collision integral, and so
    // nearly twice (5.50).
    assert!(
        (c_measured / integral - 1.0).abs() < 0.15,
        "C = {c_measured}"
    );
}

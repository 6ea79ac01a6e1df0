//! The 1D relaxation hydrodynamics (kernel `theory::relax`, thesis ch. 8): conservation, the
//! momentum budget against the wall stresses, convergence orders in time and space, the
//! stability limit, typed errors.

use granshear_kernel::theory::coeffs::{CoefficientSet, Coefficients};
use granshear_kernel::theory::relax::{
    Channel, Field, Full, Integrator, Model, Relax, RelaxError, Simplified, Walls,
};

const JJ: Walls<f64> = Walls::JohnsonJackson {
    phi: 0.20,
    big_phi: 0.24,
};

fn channel(height: f64, cells: usize, walls: Walls<f64>) -> Channel<f64> {
    Channel {
        height,
        cells,
        wall_speed: 1.0,
        walls,
    }
}

/// A smooth non-uniform start: a density bump, linear shear, a small u_y, theta varying.
fn start(k: usize, y: f64, height: f64) -> [f64; 4] {
    let _ = k;
    let s = y / height;
    let nu = 0.12 + 0.05 * (-(s * s) * 30.0).exp();
    [
        nu,
        2.0 * s,
        0.01 * (std::f64::consts::PI * s).sin() * (1.0 - 4.0 * s * s),
        1.0 + 0.3 * s,
    ]
}

struct Problem {
    state: Vec<f64>,
    work: Vec<f64>,
}

impl Problem {
    fn new(cells: usize) -> Self {
        Problem {
            state: vec![0.0; 4 * cells],
            work: vec![0.0; 24 * cells],
        }
    }

    fn relax<M: Model>(&mut self, ch: Channel<f64>, set: CoefficientSet) -> Relax<'_, f64, M> {
        let c = Coefficients::new(0.798, set).unwrap();
        let mut r = Relax::<f64, M>::new(ch, c, &mut self.state, &mut self.work).unwrap();
        for k in 0..ch.cells {
            let y = r.y(k);
            let [nu, ux, uy, th] = start(k, y, ch.height);
            r.set_cell(k, nu, ux, uy, th);
        }
        r.check().unwrap();
        r
    }
}

/// Runs `steps` steps of `dt` from [`start`] and returns the primitive fields, cell by cell.
fn evolve<M: Model>(
    ch: Channel<f64>,
    set: CoefficientSet,
    dt: f64,
    steps: u32,
    integ: Integrator,
) -> Vec<[f64; 4]> {
    let mut p = Problem::new(ch.cells);
    let mut r = p.relax::<M>(ch, set);
    for _ in 0..steps {
        r.step(dt, integ).unwrap();
    }
    (0..ch.cells).map(|k| r.cell(k)).collect()
}

/// Largest difference over cells and fields, each field scaled by its largest magnitude.
fn max_diff(a: &[[f64; 4]], b: &[[f64; 4]]) -> f64 {
    let mut worst = 0.0f64;
    for f in 0..4 {
        let scale = a.iter().fold(0.0f64, |m, v| m.max(v[f].abs())).max(1e-300);
        for (x, y) in a.iter().zip(b) {
            worst = worst.max((x[f] - y[f]).abs() / scale);
        }
    }
    worst
}

#[test]
fn mass_is_conserved_to_rounding() {
    for set in [CoefficientSet::Printed, CoefficientSet::Corrected] {
        for walls in [JJ, Walls::NoSlipAdiabatic] {
            let ch = channel(60.0, 60, walls);
            let mut p = Problem::new(60);
            let mut r = p.relax::<Full>(ch, set);
            let m0 = r.totals()[0];
            for _ in 0..400 {
                r.step(0.05, Integrator::Rkc).unwrap();
            }
            // Each step adds N face-flux differences that cancel exactly but for rounding:
            // ~ N eps per step relative, 400 steps: 60 * 400 * 1.1e-16 = 3e-12.
            let m1 = r.totals()[0];
            assert!(
                ((m1 - m0) / m0).abs() < 3e-12,
                "{set} {walls:?}: {m0} -> {m1}"
            );
        }
    }
}

#[test]
fn time_convergence_orders() {
    // Same start, t = 2, dt halved: the differences between successive dt fall by 2^p.
    let ch = channel(30.0, 30, JJ);
    for (integ, order, dt0) in [(Integrator::Rk4, 4.0, 0.02), (Integrator::Rkc, 2.0, 0.02)] {
        let runs: Vec<_> = (0..4)
            .map(|j| {
                let dt = dt0 / f64::from(1u32 << j);
                evolve::<Full>(ch, CoefficientSet::Corrected, dt, 100 << j, integ)
            })
            .collect();
        let e1 = max_diff(&runs[0], &runs[1]);
        let e2 = max_diff(&runs[1], &runs[2]);
        let e3 = max_diff(&runs[2], &runs[3]);
        let (p1, p2) = ((e1 / e2).log2(), (e2 / e3).log2());
        println!(
            "{integ:?}: differences {e1:.3e} {e2:.3e} {e3:.3e}, observed orders {p1:.3} {p2:.3}"
        );
        // In the asymptotic range the next term changes the observed order by O(dt): within
        // 0.25 of the design order at the two finest pairs.
        assert!(
            (p1 - order).abs() < 0.25 && (p2 - order).abs() < 0.25,
            "{integ:?}"
        );
    }
}

#[test]
fn grid_convergence_order() {
    // t = 1 with a small RK4 dt (time error far below the space error); the coarse cells
    // against the average of the two fine cells they contain.
    let h0 = 40.0;
    let runs: Vec<_> = (0..4)
        .map(|j| {
            let n = 40usize << j;
            evolve::<Full>(
                channel(h0, n, JJ),
                CoefficientSet::Corrected,
                0.0005,
                2000,
                Integrator::Rk4,
            )
        })
        .collect();
    let restrict = |fine: &[[f64; 4]]| -> Vec<[f64; 4]> {
        fine.chunks(2)
            .map(|c| {
                let mut v = [0.0; 4];
                for f in 0..4 {
                    v[f] = 0.5 * (c[0][f] + c[1][f]);
                }
                v
            })
            .collect()
    };
    let e: Vec<f64> = (0..3)
        .map(|j| max_diff(&runs[j], &restrict(&runs[j + 1])))
        .collect();
    let (p1, p2) = ((e[0] / e[1]).log2(), (e[1] / e[2]).log2());
    println!(
        "grid differences {:.3e} {:.3e} {:.3e}, orders {p1:.3} {p2:.3}",
        e[0], e[1], e[2]
    );
    // Second order (central differences, second-order wall extrapolation); the coarsest grid
    // (h = 1 against a density bump of width ~7) is not yet asymptotic: the finest pair only.
    assert!((p2 - 2.0).abs() < 0.3, "grid order {p2}");
}

/// The amplitude of Fourier mode `k` of the deviation from uniform shear (nu0, a y, 0, th0),
/// each field scaled by its base value (a Delta for the velocities).
fn mode_amplitude(r: &Relax<'_, f64, Full>, k: f64, base: [f64; 4]) -> f64 {
    let n = r.channel().cells;
    let mut sum = 0.0;
    for f in 0..4 {
        let (mut c, mut s) = (0.0, 0.0);
        for j in 0..n {
            let y = r.y(j);
            let v = r.cell(j);
            let dev = match f {
                1 => v[1] - base[1] * y,
                0 | 3 => v[f] - base[f],
                _ => v[f],
            };
            c += dev * (k * y).cos();
            s += dev * (k * y).sin();
        }
        let scale = if f == 1 || f == 2 {
            base[1] * r.channel().height
        } else {
            base[f]
        };
        sum += (c * c + s * s) / (scale * scale);
    }
    sum.sqrt()
}

#[test]
fn linear_modes_decay_at_the_stability_codes_rates() {
    // Uniform shear with Lees-Edwards images (no walls) is an exact steady state of the
    // discrete equations; a 1e-6 perturbation of one Fourier mode k_y = 2 pi m / Delta then
    // decays at the leading eigenvalue of L(0, k_y) (theory::stability, an independent code).
    // Budget: the central differences see k_y^2 replaced by (2 sin(k h / 2) / h)^2, a relative
    // error (k h)^2 / 12 = 3e-3 at m = 3 (twice that on k^4 terms); the subleading modes have
    // decayed by < 1e-4 relative to the leading one by t1 (rates more than 2e-3 faster at
    // m = 1, 9e-3 at m = 3), bending the measured slope by < 1e-3 of it; RKC at dt 0.5 and the
    // quadratic terms at amplitude 1e-6 add < 1e-4. Tolerance 1%.
    use granshear_kernel::theory::stability::dispersion::spectrum;
    use granshear_kernel::theory::stability::{BaseState, Coefficients as Lin, Variant};
    use granshear_kernel::theory::uniform::UniformShear;
    let (nu0, e, delta, n) = (0.12, 0.798, 100.0, 100usize);
    for set in [CoefficientSet::Printed, CoefficientSet::Corrected] {
        let c = Coefficients::new(e, set).unwrap();
        let a = 2.0 / delta;
        let th0 = UniformShear::from_shear_rate(&c, nu0, a).theta;
        let b = BaseState::new(nu0, e, th0, set).unwrap();
        let lin = Lin::new(&b, Variant::Derived);
        for (mode, t1, t2) in [(1u32, 6000.0, 12000.0), (3, 1000.0, 2000.0)] {
            let k = 2.0 * std::f64::consts::PI * f64::from(mode) / delta;
            let sigma = spectrum(&lin, 0.0, k).unwrap().values[0];
            assert!(sigma.im == 0.0, "leading mode is real");
            let mut p = Problem::new(n);
            let ch = channel(delta, n, Walls::ShearPeriodic);
            let mut r = Relax::<f64, Full>::new(ch, c, &mut p.state, &mut p.work).unwrap();
            for j in 0..n {
                let ph = k * r.y(j);
                let eps = 1e-6;
                r.set_cell(
                    j,
                    nu0 * (1.0 + eps * ph.cos()),
                    a * r.y(j) + eps * a * delta * ph.sin(),
                    eps * a * delta * (ph + 1.0).cos(),
                    th0 * (1.0 + eps * (ph + 2.0).sin()),
                );
            }
            let base = [nu0, a, 0.0, th0];
            let dt = 0.5;
            let mut amp = [0.0; 2];
            for (slot, t_end) in [(0, t1), (1, t2)] {
                while r.time() < t_end - 1e-9 {
                    r.step(dt, Integrator::Rkc).unwrap();
                }
                amp[slot] = mode_amplitude(&r, k, base);
            }
            let rate = (amp[1] / amp[0]).ln() / (t2 - t1);
            println!(
                "{set} m = {mode}: PDE rate {rate:.6e}, stability code {:.6e}",
                sigma.re
            );
            assert!(
                ((rate - sigma.re) / sigma.re).abs() < 0.01,
                "{set} m = {mode}: {rate} vs {}",
                sigma.re
            );
        }
    }
}

#[test]
fn momentum_changes_by_the_wall_stresses() {
    // d/dt int nu u dy = P(bottom wall) - P(top wall) for the full model (no flux of mass
    // through the walls). Trapezoid over steps of dt against the change: the difference is
    // the trapezoid's O(dt^2) error, so it falls 4x when dt halves.
    let ch = channel(40.0, 40, JJ);
    let mut misfit = [[0.0; 2]; 2];
    for (j, dt) in [0.01, 0.005].into_iter().enumerate() {
        let mut p = Problem::new(40);
        let mut r = p.relax::<Full>(ch, CoefficientSet::Corrected);
        let m0 = r.totals();
        let mut integral = [0.0; 2];
        let mut w = r.wall_stress();
        let steps = (1.0 / dt) as u32;
        for _ in 0..steps {
            r.step(dt, Integrator::Rk4).unwrap();
            let w1 = r.wall_stress();
            for f in 0..2 {
                integral[f] += 0.5 * dt * ((w[0][f] - w[1][f]) + (w1[0][f] - w1[1][f]));
            }
            w = w1;
        }
        let m1 = r.totals();
        for f in 0..2 {
            misfit[j][f] = (m1[f + 1] - m0[f + 1]) - integral[f];
            println!(
                "dt {dt}: momentum {f}: change {:.6e}, wall integral {:.6e}",
                m1[f + 1] - m0[f + 1],
                integral[f]
            );
        }
    }
    for (f, (coarse, fine)) in misfit[0].iter().zip(&misfit[1]).enumerate() {
        let ratio = coarse / fine;
        assert!(
            (ratio - 4.0).abs() < 0.5,
            "component {f}: misfit ratio {ratio}"
        );
    }
}

#[test]
fn steps_beyond_the_stability_limit_are_refused() {
    let ch = channel(60.0, 60, JJ);
    let mut p = Problem::new(60);
    let mut r = p.relax::<Full>(ch, CoefficientSet::Corrected);
    let limit = r.rk4_limit();
    match r.step(2.0 * limit, Integrator::Rk4) {
        Err(RelaxError::Unstable { limit: l, dt, .. }) => {
            assert_eq!(l, limit);
            assert_eq!(dt, 2.0 * limit);
        }
        other => panic!("{other:?}"),
    }
    // The state is untouched by a refused step, and 0.9 of the limit runs (the bound is a
    // Gershgorin bound, so the true limit is at least this).
    assert_eq!(r.time(), 0.0);
    let m0 = r.totals()[0];
    for _ in 0..200 {
        let dt = 0.9 * r.rk4_limit();
        r.step(dt, Integrator::Rk4).unwrap();
    }
    assert!(((r.totals()[0] - m0) / m0).abs() < 1e-12);
    // RKC refuses a CFL beyond its limit with the limit in the message.
    let err = r.step(1e3, Integrator::Rkc).unwrap_err();
    assert!(matches!(err, RelaxError::Unstable { .. }));
    assert!(err.to_string().contains("choose dt <="), "{err}");
}

#[test]
fn bad_input_is_a_typed_error() {
    let c = Coefficients::new(0.798, CoefficientSet::Corrected).unwrap();
    let (mut s, mut w) = (vec![0.0; 40], vec![0.0; 240]);
    let bad =
        |ch: Channel<f64>, s: &mut [f64], w: &mut [f64]| Relax::<f64, Full>::new(ch, c, s, w).err();
    assert!(matches!(
        bad(channel(10.0, 2, JJ), &mut s, &mut w),
        Some(RelaxError::BadChannel(_))
    ));
    assert!(matches!(
        bad(channel(-1.0, 10, JJ), &mut s, &mut w),
        Some(RelaxError::BadChannel(_))
    ));
    let neg = Walls::JohnsonJackson {
        phi: -0.1,
        big_phi: 0.2,
    };
    assert!(matches!(
        bad(channel(10.0, 10, neg), &mut s, &mut w),
        Some(RelaxError::BadChannel(_))
    ));
    assert!(matches!(
        bad(channel(10.0, 11, JJ), &mut s, &mut w),
        Some(RelaxError::Storage {
            which: "state",
            need: 44,
            got: 40
        })
    ));
    // A negative temperature in cell 3 is reported with its field and position.
    let mut r = Relax::<f64, Full>::new(channel(10.0, 10, JJ), c, &mut s, &mut w).unwrap();
    for k in 0..10 {
        r.set_cell(k, 0.1, 0.0, 0.0, if k == 3 { -1.0 } else { 1.0 });
    }
    match r.check() {
        Err(RelaxError::NonPhysical {
            field: Field::Theta,
            y,
            value,
            ..
        }) => {
            assert_eq!((y, value), (-1.5, -1.0));
        }
        other => panic!("{other:?}"),
    }
    assert!(matches!(
        r.step(f64::NAN, Integrator::Rkc),
        Err(RelaxError::BadStep)
    ));
}

#[test]
fn simplified_model_conserves_mass_and_tracks_the_full_one_early() {
    // Both models from the same start: mass to rounding in both; over a short time the
    // dropped terms (eta, chi's div-u part, momentum advection) are small because u_y is
    // 1% of the wall speed: the fields agree to ~u_y.
    let ch = channel(60.0, 60, JJ);
    let full = evolve::<Full>(ch, CoefficientSet::Corrected, 0.05, 100, Integrator::Rkc);
    let simp = evolve::<Simplified>(ch, CoefficientSet::Corrected, 0.05, 100, Integrator::Rkc);
    let mass = |v: &[[f64; 4]]| v.iter().map(|c| c[0]).sum::<f64>();
    assert!(((mass(&full) - mass(&simp)) / mass(&full)).abs() < 1e-13);
    let worst = full
        .iter()
        .zip(&simp)
        .fold(0.0f64, |m, (a, b)| m.max((a[3] - b[3]).abs() / a[3]));
    println!("largest relative theta difference at t = 5: {worst:.3e}");
    assert!(worst < 0.05);
}

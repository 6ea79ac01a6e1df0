//! The relaxation PDE's long-time state against the steady Couette problem closed by the same
//! Johnson-Jackson walls, solved independently by shooting (kernel `theory::walled`).

use granshear_kernel::theory::coeffs::{CoefficientSet, Coefficients};
use granshear_kernel::theory::relax::{Channel, Full, Integrator, Relax, Walls};
use granshear_kernel::theory::walled::WalledCouette;

/// The PDE on `cells` cells run to time `t_end` from a uniform gas: (nu, theta, u_x) per cell,
/// the cell centres, and the last step's relative change per unit time.
fn pde_steady(
    c: Coefficients<f64>,
    height: f64,
    cells: usize,
    nu_bar: f64,
    t_end: f64,
) -> (Vec<[f64; 4]>, Vec<f64>, [[f64; 2]; 2]) {
    let ch = Channel {
        height,
        cells,
        wall_speed: 1.0,
        walls: Walls::JohnsonJackson {
            phi: 0.2,
            big_phi: 0.24,
        },
    };
    let (mut s, mut w) = (vec![0.0; 4 * cells], vec![0.0; 24 * cells]);
    let mut r = Relax::<f64, Full>::new(ch, c, &mut s, &mut w).unwrap();
    for k in 0..cells {
        let y = r.y(k);
        r.set_cell(k, nu_bar, 2.0 * y / height, 0.0, 0.1);
    }
    while r.time() < t_end {
        let dt = 0.9 * r.rkc_limit();
        r.step(dt, Integrator::Rkc).unwrap();
    }
    let ys = (0..cells).map(|k| r.y(k)).collect();
    ((0..cells).map(|k| r.cell(k)).collect(), ys, r.wall_stress())
}

#[test]
#[cfg_attr(
    debug_assertions,
    ignore = "35 s in debug, 3 s in release: run with --release (.ci/run does)"
)]
fn long_time_state_is_the_walled_steady_solution() {
    // A 20-sigma channel (narrow enough that uniform shear is stable, sec. 7.4) at the thesis's
    // nu_bar and walls. The PDE on 20, 40, 80 cells from a uniform gas to t = 8000 (hundreds
    // of thermal times, so the transient is below rounding) against the shooting solution:
    // the fields differ at the grid's second order, and the wall stresses extrapolated from
    // 40 and 80 cells (Richardson, error O(h^4) ~ 1e-8) equal the BVP's p and tau to 1e-6.
    let (height, nu_bar) = (20.0, 0.12);
    let c = Coefficients::new(0.798, CoefficientSet::Corrected).unwrap();
    let bvp = WalledCouette {
        coeffs: c,
        height,
        wall_speed: 1.0,
        phi: 0.2,
        big_phi: 0.24,
    };
    let mut diffs = Vec::new();
    let mut stresses = Vec::new();
    let mut sol = None;
    for cells in [20usize, 40, 80] {
        let (f, y, ws) = pde_steady(c, height, cells, nu_bar, 8000.0);
        // Both walls carry the same stresses in the steady state (momentum balance).
        assert!((ws[0][0] - ws[1][0]).abs() < 1e-12 && (ws[0][1] - ws[1][1]).abs() < 1e-12);
        let guess = [f[cells / 2][0], ws[1][1], ws[1][0]];
        let s = *sol.get_or_insert_with(|| bvp.solve(nu_bar, guess).unwrap());
        let (mut nu, mut th, mut ux) = (vec![0.0; cells], vec![0.0; cells], vec![0.0; cells]);
        bvp.fill(&s, &y, &mut nu, &mut th, &mut ux).unwrap();
        let worst = (0..cells).fold(0.0f64, |m, k| {
            m.max((f[k][0] - nu[k]).abs() / nu[k])
                .max((f[k][3] - th[k]).abs() / th[k])
                .max((f[k][1] - ux[k]).abs())
        });
        println!(
            "{cells} cells: largest difference from the BVP {worst:.3e}; p {:.9e}, tau {:.9e}",
            ws[1][1], ws[1][0]
        );
        diffs.push(worst);
        stresses.push([ws[1][1], ws[1][0]]);
    }
    let s = sol.unwrap();
    println!(
        "BVP: nu0 {:.9} p {:.9e} tau {:.9e} ({} Newton steps, residual {:.1e})",
        s.nu0, s.p, s.tau, s.iterations, s.residual
    );
    for pair in diffs.windows(2) {
        let order = (pair[0] / pair[1]).log2();
        assert!((order - 2.0).abs() < 0.2, "grid order {order}");
    }
    for (j, exact) in [s.p, s.tau].into_iter().enumerate() {
        let rich = (4.0 * stresses[2][j] - stresses[1][j]) / 3.0;
        let rel = ((rich - exact) / exact).abs();
        println!("stress {j}: Richardson {rich:.9e} against the BVP {exact:.9e}: {rel:.2e}");
        assert!(rel < 1e-6, "{rel}");
    }
}

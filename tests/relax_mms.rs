//! A manufactured solution of the full relaxation operator with its Johnson-Jackson wall terms
//! (kernel `theory::relax`): smooth fields that satisfy the continuum wall conditions (8.4),
//! (8.6) exactly, the continuum rates they would have computed independently of the solver
//! (pointwise fluxes from the fields' exact derivatives, their divergence by fourth-order
//! differences with a step 1e-3), and that source handed to the solver as its forcing, so the
//! fields are a steady solution of the forced equations. The solver's steady state must
//! converge to them at the scheme's second order, wall cells included.

use granshear_kernel::theory::coeffs::{CoefficientSet, Coefficients};
use granshear_kernel::theory::relax::{Channel, Full, Integrator, Relax, Walls};
use std::f64::consts::PI;

const DELTA: f64 = 20.0;
const U: f64 = 1.0;
const PHI: f64 = 0.2;
const BIG_PHI: f64 = 0.24;

/// The manufactured fields on s = 2 y / Delta in [-1, 1].
struct Fields {
    c: Coefficients<f64>,
    alpha: f64,
    beta: f64,
    gamma: f64,
    theta_ends: [f64; 2],
    slopes: [f64; 2],
}

impl Fields {
    fn nu(&self, s: f64) -> (f64, f64) {
        (
            0.15 + 0.04 * (PI * s).cos() + 0.02 * s,
            -0.04 * PI * (PI * s).sin() + 0.02,
        )
    }
    fn uy(&self, s: f64) -> (f64, f64) {
        (0.05 * (PI * s).sin(), 0.05 * PI * (PI * s).cos())
    }
    fn ux(&self, s: f64) -> (f64, f64) {
        let (a, b, g) = (self.alpha, self.beta, self.gamma);
        (
            a * s + b * s * s * s + g * s * s,
            a + 3.0 * b * s * s + 2.0 * g * s,
        )
    }
    /// Cubic Hermite between the wall values with the wall slopes (d/ds), plus a bump with
    /// zero value and slope at both walls.
    fn theta(&self, s: f64) -> (f64, f64) {
        let t = 0.5 * (s + 1.0);
        let (h00, h10, h01, h11) = (
            2.0 * t * t * t - 3.0 * t * t + 1.0,
            t * t * t - 2.0 * t * t + t,
            -2.0 * t * t * t + 3.0 * t * t,
            t * t * t - t * t,
        );
        let (d00, d10, d01, d11) = (
            6.0 * t * t - 6.0 * t,
            3.0 * t * t - 4.0 * t + 1.0,
            -6.0 * t * t + 6.0 * t,
            3.0 * t * t - 2.0 * t,
        );
        let [tb, tt] = self.theta_ends;
        let [mb, mt] = self.slopes.map(|m| 2.0 * m); // d/dt = 2 d/ds
        let w = 1.0 - s * s;
        let v = h00 * tb + h10 * mb + h01 * tt + h11 * mt + 0.2 * w * w;
        let dt = d00 * tb + d10 * mb + d01 * tt + d11 * mt;
        (v, 0.5 * dt - 0.8 * s * w)
    }

    /// (nu, u_x, u_y, theta) and their y-derivatives at y.
    fn at(&self, y: f64) -> ([f64; 4], [f64; 4]) {
        let s = 2.0 * y / DELTA;
        let k = 2.0 / DELTA;
        let (n, nd) = self.nu(s);
        let (ux, uxd) = self.ux(s);
        let (uy, uyd) = self.uy(s);
        let (th, thd) = self.theta(s);
        ([n, ux, uy, th], [k * nd, k * uxd, k * uyd, k * thd])
    }

    /// Fields whose u_x and theta satisfy the Johnson-Jackson conditions at both walls.
    fn new(c: Coefficients<f64>) -> Self {
        let mut f = Fields {
            c,
            alpha: 0.0,
            beta: 0.0,
            gamma: 0.1,
            theta_ends: [1.0, 1.3],
            slopes: [0.0, 0.0],
        };
        let wall = |f: &Fields, s: f64| {
            let (n, _) = f.nu(s);
            let t = c.values(n);
            (t, 0.25 * PI * PHI * n * t.g, 0.25 * PI * BIG_PHI * n * t.g)
        };
        // Momentum (8.4): bottom (mu/2) u_x' = c (u_x + U), top -(mu/2) u_x' = c (u_x - U), with
        // u_x' = (2/Delta) d/ds: two linear equations for alpha, beta.
        let (tb, cb, _) = wall(&f, -1.0);
        let (tt, ct, _) = wall(&f, 1.0);
        let g = f.gamma;
        let (mb, mt) = (tb.mu / DELTA, tt.mu / DELTA);
        let m = [[mb + cb, 3.0 * mb + cb], [mt + ct, 3.0 * mt + ct]];
        let r = [cb * (g + U) + 2.0 * g * mb, ct * (U - g) - 2.0 * g * mt];
        let det = m[0][0] * m[1][1] - m[0][1] * m[1][0];
        f.alpha = (r[0] * m[1][1] - m[0][1] * r[1]) / det;
        f.beta = (m[0][0] * r[1] - r[0] * m[1][0]) / det;
        // Energy (8.6): q = -kappa theta^(1/2) theta' - lambda theta^(3/2) nu' equals
        // c theta^(1/2) u_sl^2 - Phi' theta^(3/2) at the bottom and its negative at the top.
        for (j, s) in [(0usize, -1.0f64), (1, 1.0)] {
            let (t, cf, cd) = wall(&f, s);
            let th = f.theta_ends[j];
            let sq = th.sqrt();
            let (ux, _) = f.ux(s);
            let slip = ux - s * U;
            let sign = -s; // +1 at the bottom
            let q = sign * (cf * sq * slip * slip - cd * th * sq);
            let nu_y = 2.0 / DELTA * f.nu(s).1;
            let theta_y = -(q + t.lambda * th * sq * nu_y) / (t.kappa * sq);
            f.slopes[j] = theta_y * DELTA / 2.0;
        }
        f
    }

    /// Fluxes (mass, x momentum, y momentum, thermal energy) at y, from the exact fields.
    fn fluxes(&self, y: f64) -> [f64; 4] {
        let ([n, ux, uy, th], d) = self.at(y);
        let t = self.c.values(n);
        let sq = th.sqrt();
        let pxy = -t.mu * 0.5 * sq * d[1];
        let pyy = t.p * th - (t.eta + 0.5 * t.mu) * sq * d[2]; // traceless strain (corrected)
        let q = -t.kappa * sq * d[3] - t.lambda * th * sq * d[0];
        [
            n * uy,
            n * ux * uy + pxy,
            n * uy * uy + pyy,
            0.5 * n * th * uy + q,
        ]
    }

    /// The continuum rates d(nu, nu u_x, nu u_y, nu theta / 2)/dt at y.
    fn rates(&self, y: f64) -> [f64; 4] {
        let h = 1e-3;
        let mut div = [0.0; 4];
        for (st, w) in [(-2.0, 1.0), (-1.0, -8.0), (1.0, 8.0), (2.0, -1.0)] {
            let f = self.fluxes(y + st * h);
            for i in 0..4 {
                div[i] += w * f[i] / (12.0 * h);
            }
        }
        let ([n, _, _, th], d) = self.at(y);
        let t = self.c.values(n);
        let sq = th.sqrt();
        let pxy = -t.mu * 0.5 * sq * d[1];
        let pyy = t.p * th - (t.eta + 0.5 * t.mu) * sq * d[2];
        let work = -pxy * d[1] - pyy * d[2];
        let chi = t.chi0 * th * sq - t.chi1 * th * d[2];
        [-div[0], -div[1], -div[2], -div[3] + work - chi]
    }
}

/// The forced solver's steady state on `cells` cells against the exact fields: the largest
/// error of (nu, u_x, u_y, theta), each relative to its scale.
fn error(fields: &Fields, cells: usize) -> f64 {
    let ch = Channel {
        height: DELTA,
        cells,
        wall_speed: U,
        walls: Walls::JohnsonJackson {
            phi: PHI,
            big_phi: BIG_PHI,
        },
    };
    let ys: Vec<f64> = (0..cells)
        .map(|k| -0.5 * DELTA + (k as f64 + 0.5) * DELTA / cells as f64)
        .collect();
    let mut forcing = vec![0.0; 4 * cells];
    for (k, &y) in ys.iter().enumerate() {
        let r = fields.rates(y);
        for i in 0..4 {
            forcing[i * cells + k] = -r[i];
        }
    }
    let (mut s, mut w) = (vec![0.0; 4 * cells], vec![0.0; 24 * cells]);
    let mut r = Relax::<f64, Full>::new(ch, fields.c, &mut s, &mut w).unwrap();
    r.set_forcing(Some(&forcing)).unwrap();
    for (k, &y) in ys.iter().enumerate() {
        let ([n, ux, uy, th], _) = fields.at(y);
        r.set_cell(k, n, ux, uy, th);
    }
    while r.time() < 4000.0 {
        let dt = 0.9 * r.rkc_limit();
        r.step(dt, Integrator::Rkc).unwrap();
    }
    let mut worst = 0.0f64;
    for (k, &y) in ys.iter().enumerate() {
        let (ex, _) = fields.at(y);
        let got = r.cell(k);
        let scale = [ex[0], U, 0.05, ex[3]];
        for i in 0..4 {
            worst = worst.max((got[i] - ex[i]).abs() / scale[i]);
        }
    }
    worst
}

#[test]
#[cfg_attr(
    debug_assertions,
    ignore = "20 s in debug, 2 s in release: run with --release (.ci/run does)"
)]
fn manufactured_solution_converges_at_second_order_with_the_walls() {
    let c = Coefficients::new(0.8, CoefficientSet::Corrected).unwrap();
    let f = Fields::new(c);
    // The fields are physical (theta > 0) and really satisfy the walls' conditions.
    assert!((0..=200).all(|k| f.theta(-1.0 + 0.01 * k as f64).0 > 0.1));
    let e: Vec<f64> = [20usize, 40, 80].iter().map(|&n| error(&f, n)).collect();
    let orders: Vec<f64> = e.windows(2).map(|p| (p[0] / p[1]).log2()).collect();
    println!("errors {e:?}, orders {orders:?}");
    // Central differences and the second-order wall closures: order 2 (0.25 for the
    // pre-asymptotic coarsest pair).
    for o in &orders {
        assert!((o - 2.0).abs() < 0.25, "order {o}");
    }
}

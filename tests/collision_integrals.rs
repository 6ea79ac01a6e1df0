//! An independent Monte Carlo evaluation of the 2D Enskog collision integrals of smooth inelastic
//! hard discs (diameter sigma = 1, mass m = 1, restitution e), against the kernel's
//! `Coefficients::new(e, CoefficientSet::Corrected)`, with the printed set's values and their
//! distance shown beside them.
//!
//! # What is integrated
//!
//! Discs 1 and 2 touch with the unit vector k from 1 to 2; g = c1 - c2, and they collide iff
//! g.k > 0, when c1' = c1 - alpha (g.k) k, c2' = c2 + alpha (g.k) k with alpha = (1 + e)/2. The
//! rate density of collisions per unit area (each pair once) is
//! (1/2) n^2 g0 int dk dc1 dc2 f(c1) f(c2) (g.k) Theta(g.k), f the Maxwellian of variance T per
//! component, n = 4 nu / pi, T = theta / 2. A quantity is that rate times what one collision
//! carries; the theory's is the real one divided by rho_p = 4/pi, so every integral
//! I[Q] = int dk dc1 dc2 f1 f2 (g.k) Theta Q enters as (2 nu^2 g0 / pi) I[Q], and each estimator
//! below is a coefficient divided by nu^2 g0 (the only place nu and g0 appear: they are checked
//! against the kernel's `radial` and nu-dependence at nu = 0.1 and 0.4).
//!
//! Enskog's spatial correction: the pair function f(x - k/2, c1) f(x + k/2, c2) expanded at the
//! midpoint multiplies the integrand by 1 + (1/2) k.(grad ln f(c2) - grad ln f(c1)): a velocity
//! gradient A_ij = d_i u_j gives the factor 1 - k_i A_ij g_j / (2T), a temperature gradient
//! 1 + (k.grad T)(C2^2 - C1^2)/(4 T^2). Each first-order coefficient is the integral of that
//! first-order part itself (no finite differences).
//!
//! # Sampling
//!
//! The centre-of-mass velocity G = (c1 + c2)/2 (variance T/2) and g (variance 2T) of two
//! Maxwellian discs are independent Gaussians. Both are drawn from Gaussians `SPREAD` = 1.4
//! times wider (Box-Muller on the kernel's seeded `Rng`, both deviates used) and weighted by the
//! density ratio, bounded by SPREAD^4: the integrands grow like powers of the speeds, and this
//! cuts the variances 3 to 15 times. The angle psi of k from g is drawn with density cos(psi)/2
//! on (-pi/2, pi/2) (sin psi = 2u - 1), so int dk (g.k) Theta Q = 2|g| E_psi[Q]:
//! I[Q] = E[2|g| w_G w_g Q], no sample wasted on receding pairs. Isotropy is used to average
//! diagonal quantities over the x and y axes and the moments of 6 and 7 over both components
//! (which is their average over rotations). One set of draws serves every restitution; the
//! ratios of 6 and 7 take the same draws at e and at e = 1.
//!
//! # Tolerance
//!
//! Every estimate carries its standard error from the sample variance (ratios by the delta
//! method, var(x - R y) / (N mean(y)^2)); a check passes when |MC - analytic| < 5 SE. N is chosen
//! so that the relative SE is at most about 0.3% (0.1-0.3% by quantity; the ratios near e = 1
//! less, being close to 1 on correlated draws). The seed is fixed: the run is deterministic.
//!
//! # Analytic values (theory units; derivation sketched)
//!
//! With |g| Rayleigh of scale sqrt(2T) = sqrt(theta), <|g|^2> = 2 theta, <|g|^3> = 3
//! sqrt(pi/2) theta^(3/2), <|g|^4> = 8 theta^2, int_{-pi/2}^{pi/2} cos^3 = 4/3, cos^4: 3 pi/8,
//! and int dk k_i k_j k_l k_m = (pi/4)(d_ij d_lm + d_il d_jm + d_im d_jl):
//!
//! 1. Dissipation, Q = (1 - e^2)(g.k)^2 / 4: chi0 = (1 - e^2) sqrt(2/pi) nu^2 g0 (the printed
//!    (5.50) is half).
//! 2. Its dilation part (A = D delta, div u = 2D): the extra (g.k) of the weight gives
//!    chi1 = (3/4)(1 - e^2) nu^2 g0 (printed: 3/8).
//! 3. Collisional pressure, sigma k_i times the impulse alpha (g.k) k_j on 2: (1 + e) nu^2 g0
//!    theta / 2 = (p(nu) - nu/2) theta.
//! 4. First order in A: P_ij = -(1/4) sqrt(2/pi)(1 + e) nu^2 g0 theta^(1/2) (delta_ij div u +
//!    2 D_ij) = -eta theta^(1/2) div u delta_ij - mu_c theta^(1/2) (D_ij - delta_ij div u / 2)
//!    with eta = mu_c = (1 + e) nu^2 g0 / sqrt(2 pi) (the rotation drops out). Written with the
//!    full D_ij, as (5.46) is, the bulk coefficient is eta / 2 (row "eta full D").
//! 5. Heat flux, sigma k_i times the energy (c2'^2 - c2^2)/2 gained by 2: only the G-odd part
//!    alpha (g.k)(G.k) of that energy meets the weight's -G.g, <G_a G_b> = (T/2) delta_ab, and
//!    int dk k_i k_j = pi delta_ij give q = -(1/4) sqrt(2/pi)(1 + e) nu^2 g0 theta^(1/2)
//!    grad theta: kappa_c = (1 + e) nu^2 g0 / (2 sqrt(2 pi)) = (4/pi) nu^2 g0 kappa(0) with the
//!    dilute kappa(0) = sqrt(2 pi)/8. Table 5.1's last term of kappa (the printed set),
//!    sqrt(2 pi)(1/(2 pi))(1 + e) nu^2 g = (1 + e) nu^2 g / sqrt(2 pi), is twice that (the
//!    corrected set uses the derived value); the MC sides with the derivation, which in 3D gives Chapman and Cowling's
//!    (2/3) n^2 sigma^4 g0 sqrt(pi T), the f^(0) part of the Enskog conductivity.
//! 6. With f = f_M (1 + b c_x c_y): the production of c1x c1y + c2x c2y per b is, for each draw,
//!    alpha A + alpha^2 B; the angular averages give <A> : <B> = -4/3 : 4/5, so
//!    nu_eta(e) / nu_eta(1) = alpha (5 - 3 alpha)/2 = (1 + e)(7 - 3e)/8, the corrected kinetic
//!    mu's; the printed 1/((7 - 3e) g) implies (7 - 3e)/4.
//! 7. With f = f_M (1 + b c_x (c^2/(2T) - 2)), the same for c_x (c^2/(2T) - 2) (the cubic
//!    terms in alpha cancel between the discs): the first-Sonine value without the a2
//!    correction (Garzo & Dufty 1999, d = 2), nu_kappa(e) / nu_kappa(1) = (1 + e)(19 - 15e)/8,
//!    which the printed kappa's 1/((1 + e)(19 - 15e) g) uses (both sets).
//!
//! The kernel's values are read from `Coefficients` where it exposes them (chi0, chi1, p, eta,
//! and the ratios from mu(0) and kappa(0), where only the kinetic 1/g terms survive); mu_c and
//! kappa_c are not separate accessors and are written from table 5.1.
//!
//! `cargo test -p granshear-tests --test collision_integrals -- --nocapture` prints the table.

use granshear_kernel::rng::Rng;
use granshear_kernel::theory::coeffs::{radial, CoefficientSet, Coefficients};
use granshear_kernel::Real;
use std::sync::OnceLock;

const PI: f64 = core::f64::consts::PI;
/// The granular temperature of the Maxwellian (not 1, so that the powers of theta are checked).
const THETA: f64 = 1.5;
/// Draws (each used at every restitution).
const DRAWS: usize = 500_000;
/// The sampled G and g are this much wider than the Maxwellian's (importance sampling: the
/// integrands grow like powers of the speeds; 1.4 minimises the SEs within 10%).
const SPREAD: f64 = 1.4;
const RESTITUTIONS: [f64; 3] = [0.5, 0.8, 0.95];
const DENSITIES: [f64; 2] = [0.1, 0.4];
/// The pass mark, in standard errors.
const PASS: f64 = 5.0;

/// Running sums of one estimator.
#[derive(Clone, Copy, Debug, Default)]
struct Stat {
    n: f64,
    s1: f64,
    s2: f64,
}

impl Stat {
    fn push(&mut self, x: f64) {
        self.n += 1.0;
        self.s1 += x;
        self.s2 += x * x;
    }
    fn mean(&self) -> f64 {
        self.s1 / self.n
    }
    /// Standard error of the mean, from the sample variance.
    fn se(&self) -> f64 {
        let var = (self.s2 - self.s1 * self.s1 / self.n) / (self.n - 1.0);
        (var / self.n).sqrt()
    }
}

/// The ratio of two means taken on the same draws.
#[derive(Clone, Copy, Debug, Default)]
struct Ratio {
    x: Stat,
    y: Stat,
    sxy: f64,
}

impl Ratio {
    fn push(&mut self, x: f64, y: f64) {
        self.x.push(x);
        self.y.push(y);
        self.sxy += x * y;
    }
    fn value(&self) -> f64 {
        self.x.s1 / self.y.s1
    }
    /// Delta method: var(x - R y) / (N mean(y)^2).
    fn se(&self) -> f64 {
        let (n, r) = (self.x.n, self.value());
        let (mx, my) = (self.x.mean(), self.y.mean());
        let vxx = self.x.s2 / n - mx * mx;
        let vyy = self.y.s2 / n - my * my;
        let vxy = self.sxy / n - mx * my;
        let var = (vxx - 2.0 * r * vxy + r * r * vyy) * n / (n - 1.0);
        (var / n).sqrt() / my.abs()
    }
}

type V2 = [f64; 2];

fn dot(a: V2, b: V2) -> f64 {
    a[0] * b[0] + a[1] * b[1]
}

fn add(a: V2, b: V2, s: f64) -> V2 {
    [a[0] + s * b[0], a[1] + s * b[1]]
}

/// A 2D Gaussian vector `SPREAD` times wider than N(0, var) per component (Box-Muller, both
/// deviates), with the importance weight N(0, var) / proposal at it.
fn widened_gaussian(rng: &mut Rng, var: f64) -> (V2, f64) {
    // 1 - u lies in (0, 1], so the logarithm is finite.
    let u1 = 1.0 - rng.uniform::<f64>();
    let phi = 2.0 * PI * rng.uniform::<f64>();
    let r = SPREAD * var.sqrt() * (-2.0 * Real::ln(u1)).sqrt();
    let x = [r * Real::cos(phi), r * Real::sin(phi)];
    let s2 = SPREAD * SPREAD;
    let weight = s2 * Real::exp(-dot(x, x) / (2.0 * var) * (1.0 - 1.0 / s2));
    (x, weight)
}

/// One sampled collision: velocities, contact normal, and the weight (module doc).
struct Draw {
    c1: V2,
    c2: V2,
    g: V2,
    k: V2,
    gk: f64,
    w: f64,
}

fn draw(rng: &mut Rng, t: f64) -> Draw {
    let (g, wg) = widened_gaussian(rng, 2.0 * t);
    let (cm, wcm) = widened_gaussian(rng, 0.5 * t);
    let gn = dot(g, g).sqrt();
    let gh = if gn > 0.0 {
        [g[0] / gn, g[1] / gn]
    } else {
        [1.0, 0.0]
    };
    // psi with density cos(psi)/2: sin psi uniform on (-1, 1).
    let s = 2.0 * rng.uniform::<f64>() - 1.0;
    let c = (1.0 - s * s).sqrt();
    let k = [c * gh[0] - s * gh[1], c * gh[1] + s * gh[0]];
    Draw {
        c1: add(cm, g, 0.5),
        c2: add(cm, g, -0.5),
        g,
        k,
        gk: gn * c,
        w: 2.0 * gn * wg * wcm,
    }
}

/// The post-collision velocities at restitution `e`.
fn post(d: &Draw, e: f64) -> (V2, V2) {
    let j = 0.5 * (1.0 + e) * d.gk;
    (add(d.c1, d.k, -j), add(d.c2, d.k, j))
}

/// The moments of sections 6 and 7 in both their components, whose products averaged over the
/// two are the average over rotations: the traceless (c_x c_y, (c_x^2 - c_y^2)/2) and the
/// vector c (c^2/(2T) - 2).
fn shear_moment(c: V2) -> V2 {
    [c[0] * c[1], 0.5 * (c[0] * c[0] - c[1] * c[1])]
}

fn heat_moment(c: V2, t: f64) -> V2 {
    let h = dot(c, c) / (2.0 * t) - 2.0;
    [c[0] * h, c[1] * h]
}

/// Production of `psi` summed over both discs in one collision, times its pre-collision value
/// (the rotation average of one component's).
fn production(d: &Draw, e: f64, psi: impl Fn(V2) -> V2) -> f64 {
    let (c1p, c2p) = post(d, e);
    let before = add(psi(d.c1), psi(d.c2), 1.0);
    let after = add(psi(c1p), psi(c2p), 1.0);
    0.5 * d.w * dot(before, add(after, before, -1.0))
}

/// The estimators at one restitution, each a coefficient / (nu^2 g0) in theory units.
#[derive(Clone, Copy, Debug, Default)]
struct Integrals {
    chi0: Stat,
    chi1: Stat,
    p_c: Stat,
    p_xy0: Stat,
    eta: Stat,
    mu_c: Stat,
    eta_full_d: Stat,
    kappa_c: Stat,
    nu_eta: Ratio,
    nu_kappa: Ratio,
}

impl Integrals {
    fn push(&mut self, d: &Draw, e: f64, t: f64) {
        let theta = 2.0 * t;
        let unit = 2.0 / PI;
        let alpha = 0.5 * (1.0 + e);
        let loss = 0.25 * (1.0 - e * e) * d.gk * d.gk;
        // First-order weights: pure dilation A = delta (D = 1, div u = 2), simple shear A_yx = 1,
        // dT/dx = 1.
        let dilation = -d.gk / (2.0 * t);
        let shear = -d.k[1] * d.g[0] / (2.0 * t);
        self.chi0.push(unit * d.w * loss / (theta * theta.sqrt()));
        self.chi1
            .push(-unit * d.w * loss * dilation / (2.0 * theta));
        // Mean of P_xx and P_yy: k_i alpha (g.k) k_i / 2.
        let p_diag = 0.5 * alpha * d.gk;
        self.p_c.push(unit * d.w * p_diag / theta);
        let p_xy = alpha * d.gk * d.k[0] * d.k[1];
        self.p_xy0.push(unit * d.w * p_xy / theta);
        let eta = -unit * d.w * p_diag * dilation / (2.0 * theta.sqrt());
        let mu_c = -2.0 * unit * d.w * p_xy * shear / theta.sqrt();
        self.eta.push(eta);
        self.mu_c.push(mu_c);
        self.eta_full_d.push(eta - 0.5 * mu_c);
        // Heat flux q_i = k_i (c2'^2 - c2^2)/2 with the gradient along i: the weight's k_i and the
        // flux's k_i average to 1/2 over i = x, y.
        let (_, c2p) = post(d, e);
        let gained = 0.5 * (dot(c2p, c2p) - dot(d.c2, d.c2));
        let gradient = (dot(d.c2, d.c2) - dot(d.c1, d.c1)) / (4.0 * t * t);
        self.kappa_c
            .push(-unit * d.w * 0.5 * gained * gradient / (2.0 * theta.sqrt()));
        self.nu_eta.push(
            production(d, e, shear_moment),
            production(d, 1.0, shear_moment),
        );
        let heat = |c| heat_moment(c, t);
        self.nu_kappa
            .push(production(d, e, heat), production(d, 1.0, heat));
    }
}

/// The Monte Carlo, run once and shared by the tests: one set of draws, every restitution.
fn integrals() -> &'static [Integrals; 3] {
    static CELL: OnceLock<[Integrals; 3]> = OnceLock::new();
    CELL.get_or_init(|| {
        let t = 0.5 * THETA;
        let mut rng = Rng::new(0x5eed_c011_1510);
        let mut out = [Integrals::default(); 3];
        for _ in 0..DRAWS {
            let d = draw(&mut rng, t);
            for (acc, &e) in out.iter_mut().zip(&RESTITUTIONS) {
                acc.push(&d, e, t);
            }
        }
        out
    })
}

fn coefficients(e: f64, set: CoefficientSet) -> Coefficients<f64> {
    Coefficients::new(e, set).expect("e in [0, 1]")
}

/// One line of the table: an MC estimate (value, SE) against the expected value, and
/// optionally the printed set's.
struct Row {
    name: &'static str,
    e: f64,
    nu: Option<f64>,
    mc: f64,
    se: f64,
    expected: f64,
    printed: Option<f64>,
}

impl Row {
    fn z(&self, reference: f64) -> f64 {
        (self.mc - reference) / self.se
    }
    fn line(&self) -> String {
        let nu = self.nu.map_or("   -".to_string(), |nu| format!("{nu:4.2}"));
        let printed = self.printed.map_or(String::new(), |p| {
            format!("  printed {p:10.6} ({:+9.1} SE)", self.z(p))
        });
        format!(
            "{:<12} e={:4.2} nu={nu}  MC {:10.6} +- {:8.6} ({:5.2}%)  analytic {:10.6} ({:+5.2} SE){printed}",
            self.name,
            self.e,
            self.mc,
            self.se,
            100.0 * self.se / self.mc.abs(),
            self.expected,
            self.z(self.expected),
        )
    }
}

/// Prints the rows as one block and asserts each within `PASS` SE of its expected value.
fn check(rows: &[Row]) {
    let table: Vec<String> = rows.iter().map(Row::line).collect();
    println!("\n{}", table.join("\n"));
    for r in rows {
        assert!(r.z(r.expected).abs() < PASS, "{}", r.line());
    }
}

/// A row per (e, nu) for a coefficient estimated / (nu^2 g0): `kernel(e, set, nu)` gives the
/// expected (corrected) and printed values.
fn density_rows(
    name: &'static str,
    stat: fn(&Integrals) -> Stat,
    kernel: fn(f64, CoefficientSet, f64) -> f64,
    show_printed: bool,
) -> Vec<Row> {
    let mut rows = Vec::new();
    for (acc, &e) in integrals().iter().zip(&RESTITUTIONS) {
        let s = stat(acc);
        for &nu in &DENSITIES {
            let scale = nu * nu * radial(nu).v;
            rows.push(Row {
                name,
                e,
                nu: Some(nu),
                mc: s.mean() * scale,
                se: s.se() * scale,
                expected: kernel(e, CoefficientSet::Corrected, nu),
                printed: show_printed.then(|| kernel(e, CoefficientSet::Printed, nu)),
            });
        }
    }
    rows
}

/// Asserts that the printed value is rejected (more than 10 SE away) in every row.
fn assert_printed_rejected(rows: &[Row]) {
    for r in rows {
        let p = r.printed.expect("row with a printed value");
        assert!(r.z(p).abs() > 10.0, "printed not rejected: {}", r.line());
    }
}

#[test]
fn dissipation_at_zero_divergence() {
    let rows = density_rows(
        "chi0",
        |a| a.chi0,
        |e, set, nu| coefficients(e, set).chi0(nu).v,
        true,
    );
    check(&rows);
    assert_printed_rejected(&rows);
}

#[test]
fn dissipation_dilation_part() {
    let rows = density_rows(
        "chi1",
        |a| a.chi1,
        |e, set, nu| coefficients(e, set).chi1(nu).v,
        true,
    );
    check(&rows);
    assert_printed_rejected(&rows);
}

#[test]
fn collisional_pressure() {
    let mut rows = density_rows(
        "p - nu/2",
        |a| a.p_c,
        |e, set, nu| coefficients(e, set).p(nu).v - nu / 2.0,
        false,
    );
    // No zeroth-order shear stress.
    rows.extend(density_rows("P_xy(0)", |a| a.p_xy0, |_, _, _| 0.0, false));
    check(&rows);
}

#[test]
fn collisional_bulk_and_shear_viscosity() {
    let mut rows = density_rows(
        "eta",
        |a| a.eta,
        |e, set, nu| coefficients(e, set).eta(nu).v,
        false,
    );
    let mu_c = |e: f64, _, nu: f64| (1.0 + e) * nu * nu * radial(nu).v / (2.0 * PI).sqrt();
    rows.extend(density_rows("mu_c", |a| a.mu_c, mu_c, false));
    // The bulk coefficient of the full-D form (5.46): eta / 2; the printed set uses eta there.
    let full = density_rows(
        "eta full D",
        |a| a.eta_full_d,
        |e, set, nu| match set {
            CoefficientSet::Printed => coefficients(e, set).eta(nu).v,
            _ => coefficients(e, set).eta(nu).v / 2.0,
        },
        true,
    );
    assert_printed_rejected(&full);
    rows.extend(full);
    check(&rows);
}

#[test]
fn collisional_heat_flux() {
    // Expected: "printed" is table 5.1's last term of kappa, rejected; "corrected" is that
    // term minus the kernel's own printed - corrected kappa (the sets differ in this term
    // only), so the MC checks the kernel's corrected conductivity.
    let rows = density_rows(
        "kappa_c",
        |a| a.kappa_c,
        |e, set, nu| {
            let table = (1.0 + e) * nu * nu * radial(nu).v / (2.0 * PI).sqrt();
            match set {
                CoefficientSet::Printed => table,
                _ => {
                    let printed = coefficients(e, CoefficientSet::Printed).kappa(nu).v;
                    table - (printed - coefficients(e, set).kappa(nu).v)
                }
            }
        },
        true,
    );
    check(&rows);
    assert_printed_rejected(&rows);
}

/// Rows of a collision-frequency ratio nu(e)/nu(1) against the kernel's kinetic coefficient
/// at nu = 0, `kinetic(e=1)/kinetic(e)`, for both sets.
fn ratio_rows(
    name: &'static str,
    ratio: fn(&Integrals) -> Ratio,
    kinetic: fn(&Coefficients<f64>) -> f64,
) -> Vec<Row> {
    let kernel = |e: f64, set| kinetic(&coefficients(1.0, set)) / kinetic(&coefficients(e, set));
    integrals()
        .iter()
        .zip(&RESTITUTIONS)
        .map(|(acc, &e)| {
            let r = ratio(acc);
            Row {
                name,
                e,
                nu: None,
                mc: r.value(),
                se: r.se(),
                expected: kernel(e, CoefficientSet::Corrected),
                printed: Some(kernel(e, CoefficientSet::Printed)),
            }
        })
        .collect()
}

#[test]
fn kinetic_viscosity_collision_frequency() {
    let rows = ratio_rows("nu_eta", |a| a.nu_eta, |c| c.mu(0.0).v);
    for (r, &e) in rows.iter().zip(&RESTITUTIONS) {
        // The kernel's corrected ratio is the first-Sonine (1 + e)(7 - 3e)/8.
        assert!((r.expected - (1.0 + e) * (7.0 - 3.0 * e) / 8.0).abs() < 1e-12);
    }
    check(&rows);
    assert_printed_rejected(&rows[..1]);
}

#[test]
fn kinetic_conductivity_collision_frequency() {
    let rows = ratio_rows("nu_kappa", |a| a.nu_kappa, |c| c.kappa(0.0).v);
    for (r, &e) in rows.iter().zip(&RESTITUTIONS) {
        assert!((r.expected - (1.0 + e) * (19.0 - 15.0 * e) / 8.0).abs() < 1e-12);
    }
    check(&rows);
}

//! What `granshear collide` prints first: the contact law's analytic restitution (e, t_c,
//! beta_0, Walton's slope, cot gamma_0) beside the numbers the thesis prints, with why they
//! differ.

use granshear_kernel::collision::experiment::CollisionSetup;
use granshear_kernel::collision::normal::NormalRestitution;
use granshear_kernel::collision::tangential::TangentialRestitution;
use granshear_kernel::dem::NormalForce;

/// The analytic values beside the thesis's printed ones.
pub(super) fn print_summary(
    setup: &CollisionSetup<f64>,
    n: &NormalRestitution<f64>,
    t: &TangentialRestitution<f64>,
) {
    let c = &setup.contact;
    let law = match c.normal_force {
        NormalForce::Linear => "linear (contact ends when the overlap closes)",
        NormalForce::Repulsive => "repulsive (contact ends when the force vanishes)",
    };
    println!(
        "contact law: k_n = {}, eta_n = {:.6}, k_t = {}, eta_t = {:.6}, mu = {}, {law}",
        c.k_n, c.eta_n, c.k_t, c.eta_t, c.mu
    );
    println!(
        "discs: m = {}, I = {} m sigma^2, A = 1 + m sigma^2/(4I) = {}; damping {:?}",
        setup.mass,
        setup.inertia,
        t.a_factor,
        n.damping()
    );
    println!();
    println!(
        "{:<14} {:>12} {:>12}  why they differ",
        "quantity", "granshear", "thesis"
    );
    let thesis_params = (c.k_n, c.eta_n, c.k_t, c.eta_t, c.mu) == (3000.0, 3.0, 750.0, 1.5, 0.2)
        && t.a_factor == 3.0
        && c.normal_force == NormalForce::Linear;
    let note = |s: &str| {
        if thesis_params {
            s.to_string()
        } else {
            format!("(parameters differ from the thesis's) {s}")
        }
    };
    println!(
        "{:<14} {:>12.6} {:>12}  {}",
        "e",
        n.e,
        "0.85",
        if (n.e - 0.85).abs() < 1e-9 {
            "the thesis's stated e (sec. 4.2), with eta_n derived from it; its printed eta_n = 3 gives 0.8854".to_string()
        } else {
            note("(3.26) with k_n=3000, eta_n=3 gives 0.8854; 0.85 is stated in sec. 4.2 and needs eta_n=4.0017 (--e 0.85)")
        }
    );
    println!(
        "{:<14} {:>12.6} {:>12}  how long the force acts (pi/b (3.25) for the linear law); the overlap lasts {:.6}; the thesis prints no number",
        "t_c", n.t_c, "-", n.t_overlap
    );
    println!(
        "{:<14} {:>12.6} {:>12}  {}",
        "beta_0",
        t.beta_0,
        "0.769235",
        note("the sticking oscillator (M/A) u'' + eta_t u' + k_t u = 0 over t_c; the printed (3.27) evaluated literally gives 0.7665, no consistent reading gives 0.769235")
    );
    println!(
        "{:<14} {:>12.6} {:>12}  {}",
        "Walton slope",
        t.slope,
        "1.12442",
        note("mu (1+e) A with A = 3 for discs; (3.31) writes A = 7/2 (spheres, 1.3198 with e = 0.8854); 1.12442 implies e = 0.874 (A=3) or 0.606 (A=7/2)")
    );
    println!(
        "{:<14} {:>12.6} {:>12}  (1 + beta_0)/slope; gamma_0 = {:.4} rad = {:.2} deg; the thesis prints none",
        "cot gamma_0",
        t.cot_gamma_0,
        "-",
        t.gamma_0,
        t.gamma_0.to_degrees()
    );
    println!(
        "{:<14} {:>12.6} {:>12}  the DEM's sliding slope: friction mu |F_n| also acts under the linear law's attractive tail",
        "Coulomb slope", t.slope_coulomb, "-"
    );
}

//! `F32Fast` (f32 through micromath, feature `micromath`) against `f32` and f64: the closed-form
//! restitution within micromath's documented accuracy, and the DEM bit-identical to `f32`'s.

use granshear_kernel::{F32Fast, Real};

use crate::collisions::{beta_0_theory, e_theory, head_on_e, oblique};
use crate::ensembles::{gas, shear};

#[test]
fn floor_is_exact_where_the_dem_step_calls_it() {
    // The DEM step calls sqrt and hypot (libm's in F32Fast, correctly rounded / accurate) and
    // floor (periodic wrapping, cell indices). micromath's floor truncates through i32, which is
    // exact for |x| < 2^31: check it on the range the step feeds it (x/W + 1/2 near [-1, 2], cell
    // coordinates up to ~1e4), which makes the F32Fast DEM bit-identical to f32's.
    let floor = |x: f32| <F32Fast as Real>::floor(F32Fast(x)).0;
    let mut x = -3.0f32;
    while x < 3.0 {
        let f = floor(x);
        assert!(
            f <= x && x < f + 1.0 && f == <f32 as Real>::floor(x),
            "floor({x}) = {f}"
        );
        x += 1.0 / 1024.0 + f32::EPSILON; // steps across the integers, not only on the grid
    }
    for k in [-1i32, 0, 1, 179, 180, 10_000] {
        let k = k as f32;
        for x in [k, k + 1e-3, k - 1e-3] {
            assert_eq!(floor(x), <f32 as Real>::floor(x), "floor({x})");
        }
    }
    assert_eq!(
        <F32Fast as Real>::sqrt(F32Fast(2.0)).0,
        2f32.sqrt(),
        "sqrt must be correctly rounded"
    );
}

#[test]
fn analytic_restitution_within_micromaths_accuracy() {
    let (e, b) = (e_theory::<f64>(), beta_0_theory::<f64>());
    let de = (e_theory::<F32Fast>() - e).abs();
    let db = (beta_0_theory::<F32Fast>() - b).abs();
    // e = exp(-pi a/b): micromath's exp splits x log2(e) into an integer (here 0) and a
    // fraction and sums 4 terms of the series at the fraction times ln 2 (-0.122 here):
    // truncation x^5/5! = 2.2e-7 (measured 1.9e-7); 1e-6 allows for the operands' rounding.
    assert!(de < 1e-6, "micromath e: {de:.2e}");
    // beta_0 = decay * (combination of sin and cos) at the end of contact; micromath's sin and
    // cos have a documented absolute error of 0.002, times the prefactor
    // e^(-a_t T)(1 + a_t/b_t) ~ 0.9: < 2e-3 (measured 3.9e-4).
    assert!(db < 2e-3, "micromath beta_0: {db:.2e}");
    // And it is micromath that computed them: sin(1) is 7e-4 from libm's.
    assert!((Real::sin(F32Fast(1.0)).0 - <f32 as Real>::sin(1.0)).abs() > 1e-4);
}

#[test]
fn the_dem_is_bit_identical_to_f32() {
    // Head-on collisions at four contact phases (tests/f32_error.rs's experiment).
    for k in 0..4 {
        let phase = k as f64 / 4.0;
        let fast = head_on_e::<F32Fast>(50.0, 1.0, phase, 10.0, 5.0);
        let plain = head_on_e::<f32>(50.0, 1.0, phase, 10.0, 5.0);
        assert_eq!(fast.to_bits(), plain.to_bits(), "head-on e, phase {phase}");
    }
    // Oblique collisions: the experiment's set-up and the measured e and beta use hypot and
    // sqrt only (atan2 gives the reported turn angle, which is not compared).
    for cot in [1e4, 1.0, 0.3] {
        let (fast, plain) = (
            oblique::<F32Fast>(50.0, 1.0, cot),
            oblique::<f32>(50.0, 1.0, cot),
        );
        assert_eq!(fast.0.to_bits(), plain.0.to_bits(), "oblique e, cot {cot}");
        assert_eq!(
            fast.1.to_bits(),
            plain.1.to_bits(),
            "oblique beta, cot {cot}"
        );
    }
    // An elastic gas and a frictional shear run (many collisions, walls, wrapping, cells).
    let (fast, plain) = (gas::<F32Fast>(50.0, 1, 1.0), gas::<f32>(50.0, 1, 1.0));
    assert_eq!(fast.0.to_bits(), plain.0.to_bits(), "gas energy error");
    let (fast, plain) = (shear::<F32Fast>(1, 600), shear::<f32>(1, 600));
    for (a, b) in fast
        .energy
        .iter()
        .chain(&fast.ux)
        .zip(plain.energy.iter().chain(&plain.ux))
    {
        assert_eq!(a.to_bits(), b.to_bits(), "shear energy or u_x");
    }
}

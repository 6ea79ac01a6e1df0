//! Unit tests of the steady solver.

use super::*;

#[test]
fn g_is_negative_exactly_below_the_critical_eps() {
    let c = Coefficients::new(0.798f64, CoefficientSet::Printed).unwrap();
    for &nu in &[0.01, 0.12, 0.31, 0.6, 0.85] {
        let probe = Couette::new(c, 1.0, -1e-3, 180.0).unwrap();
        let ec = probe.critical_eps(nu);
        let below = Couette::new(c, 1.0, -(0.999 * ec).sqrt(), 180.0).unwrap();
        let above = Couette::new(c, 1.0, -(1.001 * ec).sqrt(), 180.0).unwrap();
        assert!(
            below.local(nu).g < 0.0 && above.local(nu).g > 0.0,
            "nu = {nu}"
        );
        // F > 0: kappa P'/P > 0 and lambda <= 0.
        assert!(below.local(nu).f > 0.0);
    }
}

#[test]
fn rejects_bad_parameters_and_grids() {
    let c = Coefficients::new(0.798f64, CoefficientSet::Printed).unwrap();
    assert_eq!(
        Couette::new(c, 0.0, -1e-3, 180.0).err(),
        Some(SteadyError::InvalidPressure)
    );
    assert_eq!(
        Couette::new(c, 0.1, 0.0, 180.0).err(),
        Some(SteadyError::InvalidShearStress)
    );
    let prob = Couette::new(c, 0.1, -0.0017, 180.0).unwrap();
    let sol = prob.solve(0.12, Method::Quadrature, 1e-12).unwrap();
    let (mut a, mut b, mut u) = ([0.0; 2], [0.0; 2], [0.0; 2]);
    assert_eq!(
        prob.fill(&sol, &[0.0, 91.0], &mut a, &mut b, &mut u),
        Err(SteadyError::InvalidGrid)
    );
    assert_eq!(
        prob.fill(&sol, &[0.0], &mut a, &mut b, &mut u),
        Err(SteadyError::InvalidGrid)
    );
    assert_eq!(
        prob.solve(0.95, Method::Quadrature, 1e-12).err(),
        Some(SteadyError::InvalidMeanDensity)
    );
}

//! Error bars: the standard error of an ensemble mean, and of a time mean by block averaging.
//!
//! - Ensemble: n independent runs give values x_i; the mean's standard error is s / sqrt(n),
//!   s the sample standard deviation (n - 1 in the denominator).
//! - Time mean of one run: successive samples are correlated, so s / sqrt(n) would be too small
//!   by the factor sqrt(tau_int), tau_int = 1 + 2 sum_{k>=1} rho(k) the integrated
//!   autocorrelation time in samples. rho is estimated from the series and summed up to Sokal's
//!   self-consistent window, the smallest M with M >= [`WINDOW_C`] tau_int(M) (A. Sokal, "Monte
//!   Carlo methods in statistical mechanics", 1996, sec. 3). The series is then cut into blocks
//!   of b = ceil([`BLOCK_PER_TAU`] tau_int) samples and the error is the standard error of the
//!   block means (Flyvbjerg and Petersen, J. Chem. Phys. 91, 461, 1989). Block means that far
//!   apart are nearly independent; the variance of the mean is still underestimated by about
//!   (tau_int - 1) / (2 b) ~ 1/10 relative (for an AR(1) series, from its exact block variance),
//!   the price of keeping enough blocks. With fewer than [`MIN_BLOCKS`] blocks the error is
//!   itself uncertain by more than 1 / sqrt(2 (MIN_BLOCKS - 1)) ~ 27 % and flagged.

/// Sokal's window constant.
pub const WINDOW_C: f64 = 5.0;
/// Block length in units of the integrated autocorrelation time.
pub const BLOCK_PER_TAU: f64 = 5.0;
/// Fewer blocks than this: the error of the time mean comes from tau_int instead.
pub const MIN_BLOCKS: usize = 8;

/// A mean with its standard error.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Estimate {
    /// The mean.
    pub mean: f64,
    /// Its standard error (NaN if it cannot be estimated, e.g. one sample).
    pub se: f64,
    /// Number of values (runs for an ensemble, samples for a time series).
    pub n: usize,
}

/// The time mean of one run's series with its block-average error.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Blocked {
    /// Mean and block standard error; n is the number of samples.
    pub estimate: Estimate,
    /// Integrated autocorrelation time, in samples.
    pub tau_int: f64,
    /// Block length, in samples.
    pub block: usize,
    /// Number of blocks used.
    pub blocks: usize,
    /// The standard error from the autocorrelation time instead of blocks,
    /// sqrt(tau_int s^2 / n) (Sokal 1996, eq. 3.21): still defined where the window holds too
    /// few blocks.
    pub se_tau: f64,
}

/// Mean and standard error s / sqrt(n) of independent values (NaNs skipped).
pub fn ensemble(values: &[f64]) -> Estimate {
    let v: Vec<f64> = values.iter().copied().filter(|x| x.is_finite()).collect();
    let n = v.len();
    if n == 0 {
        return Estimate {
            mean: f64::NAN,
            se: f64::NAN,
            n,
        };
    }
    let mean = v.iter().sum::<f64>() / n as f64;
    let se = if n > 1 {
        let var = v.iter().map(|x| (x - mean) * (x - mean)).sum::<f64>() / (n - 1) as f64;
        (var / n as f64).sqrt()
    } else {
        f64::NAN
    };
    Estimate { mean, se, n }
}

/// The integrated autocorrelation time of `x` in samples, with Sokal's window (at most n / 4
/// lags; 1 for a constant or too short series).
pub fn tau_int(x: &[f64]) -> f64 {
    let n = x.len();
    if n < 4 {
        return 1.0;
    }
    let mean = x.iter().sum::<f64>() / n as f64;
    let d: Vec<f64> = x.iter().map(|v| v - mean).collect();
    let c0 = d.iter().map(|v| v * v).sum::<f64>() / n as f64;
    if c0 <= 0.0 {
        return 1.0;
    }
    let mut tau = 1.0;
    for m in 1..=n / 4 {
        let cm = d[..n - m]
            .iter()
            .zip(&d[m..])
            .map(|(a, b)| a * b)
            .sum::<f64>()
            / n as f64;
        tau += 2.0 * cm / c0;
        if m as f64 >= WINDOW_C * tau {
            break;
        }
    }
    tau.max(1.0)
}

/// The mean of `x` with its block-average standard error, the block length chosen from the
/// series' autocorrelation (module doc). Samples beyond the last whole block are left out of the
/// error but not of the mean.
pub fn blocked(x: &[f64]) -> Blocked {
    let n = x.len();
    let tau = tau_int(x);
    let block = ((BLOCK_PER_TAU * tau).ceil() as usize).clamp(1, n.max(1));
    let blocks = n / block;
    let means: Vec<f64> = (0..blocks)
        .map(|j| x[j * block..(j + 1) * block].iter().sum::<f64>() / block as f64)
        .collect();
    let se = ensemble(&means).se;
    let mean = if n == 0 {
        f64::NAN
    } else {
        x.iter().sum::<f64>() / n as f64
    };
    Blocked {
        estimate: Estimate { mean, se, n },
        tau_int: tau,
        block,
        blocks,
        se_tau: se_from_tau(x, tau),
    }
}

fn se_from_tau(x: &[f64], tau: f64) -> f64 {
    let n = x.len();
    if n < 2 {
        return f64::NAN;
    }
    let mean = x.iter().sum::<f64>() / n as f64;
    let var = x.iter().map(|v| (v - mean) * (v - mean)).sum::<f64>() / (n - 1) as f64;
    (tau * var / n as f64).sqrt()
}

impl Blocked {
    /// The standard error of the time mean: from the blocks if there are at least
    /// [`MIN_BLOCKS`], else from tau_int.
    pub fn se(&self) -> f64 {
        if self.blocks >= MIN_BLOCKS {
            self.estimate.se
        } else {
            self.se_tau
        }
    }
}

/// The ratio of time means R = <a> / <b> of two series (a pooled fraction, e.g. binary contacts
/// over all contacts) with its block error: tau_int and the block length from the linearised
/// series a - R b (the delta method), the error from the spread of the blocks' own ratios.
pub fn blocked_ratio(a: &[f64], b: &[f64]) -> Blocked {
    let n = a.len().min(b.len());
    let (sa, sb) = (a[..n].iter().sum::<f64>(), b[..n].iter().sum::<f64>());
    let ratio = if sb != 0.0 { sa / sb } else { f64::NAN };
    let z: Vec<f64> = (0..n).map(|k| a[k] - ratio * b[k]).collect();
    let tau = tau_int(&z);
    let block = ((BLOCK_PER_TAU * tau).ceil() as usize).clamp(1, n.max(1));
    let blocks = n / block;
    let ratios: Vec<f64> = (0..blocks)
        .map(|j| {
            let r = j * block..(j + 1) * block;
            a[r.clone()].iter().sum::<f64>() / b[r].iter().sum::<f64>()
        })
        .collect();
    let mean_b = sb / n.max(1) as f64;
    Blocked {
        estimate: Estimate {
            mean: ratio,
            se: ensemble(&ratios).se,
            n,
        },
        tau_int: tau,
        block,
        blocks,
        se_tau: se_from_tau(&z, tau) / mean_b.abs(),
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use granshear_kernel::rng::Rng;

    fn normal(rng: &mut Rng) -> f64 {
        rng.normal::<f64>()
    }

    /// x_t = phi x_{t-1} + sqrt(1 - phi^2) eps_t: stationary, unit variance, rho(k) = phi^k.
    fn ar1(rng: &mut Rng, phi: f64, n: usize) -> Vec<f64> {
        let mut x = normal(rng);
        (0..n)
            .map(|_| {
                x = phi * x + (1.0 - phi * phi).sqrt() * normal(rng);
                x
            })
            .collect()
    }

    /// The exact variance of the mean of n samples of the unit AR(1) series:
    /// (1/n) [(1 + phi)/(1 - phi) - 2 phi (1 - phi^n) / (n (1 - phi)^2)].
    fn ar1_var_of_mean(phi: f64, n: usize) -> f64 {
        let nf = n as f64;
        ((1.0 + phi) / (1.0 - phi)
            - 2.0 * phi * (1.0 - phi.powi(n as i32)) / (nf * (1.0 - phi).powi(2)))
            / nf
    }

    /// The pooled ratio of two iid series a = 2 b + noise: R = 2 within its error, and the
    /// block and tau errors agree with the delta-method error sd(a - 2 b) / (sqrt(n) <b>)
    /// within the sampling error of a standard deviation from the blocks, taken four times (the
    /// tau error within 10 %, three times its sampling error sqrt((2M + 1) / n) at M ~ 5).
    #[test]
    fn ratio_of_means_with_its_error() {
        let mut rng = Rng::new(3);
        let n = 20_000;
        let b: Vec<f64> = (0..n).map(|_| 10.0 + normal(&mut rng)).collect();
        let a: Vec<f64> = b.iter().map(|x| 2.0 * x + normal(&mut rng)).collect();
        let r = blocked_ratio(&a, &b);
        let delta = 1.0 / ((n as f64).sqrt() * 10.0);
        assert!((r.estimate.mean - 2.0).abs() < 5.0 * delta, "{r:?}");
        let tol = 4.0 / (2.0 * (r.blocks - 1) as f64).sqrt();
        assert!(
            (r.estimate.se / delta - 1.0).abs() < tol,
            "{r:?} vs {delta}"
        );
        assert!((r.se_tau / delta - 1.0).abs() < 0.1, "{r:?} vs {delta}");
    }

    #[test]
    fn ensemble_of_known_values() {
        let e = ensemble(&[1.0, 2.0, 3.0, 4.0]);
        // s^2 = 5/3, se = sqrt(5/12)
        assert_eq!(e.mean, 2.5);
        assert!((e.se - (5.0f64 / 12.0).sqrt()).abs() < 1e-15);
        assert!(ensemble(&[7.0]).se.is_nan());
    }

    /// The ensemble standard error over M runs, each the mean of n iid unit-variance samples,
    /// estimates 1 / sqrt(n M): averaged over R repeats, <se^2> n M = 1 within the sampling error
    /// of a chi-square with M - 1 degrees of freedom, sqrt(2 / (R (M - 1))), taken four times.
    #[test]
    fn ensemble_se_of_iid_means_matches_the_analytic_variance() {
        let mut rng = Rng::new(2006);
        let (m, n, r) = (8, 200, 200);
        let mut sum = 0.0;
        for _ in 0..r {
            let means: Vec<f64> = (0..m)
                .map(|_| (0..n).map(|_| normal(&mut rng)).sum::<f64>() / n as f64)
                .collect();
            sum += ensemble(&means).se.powi(2) * (n * m) as f64;
        }
        let ratio = sum / r as f64;
        let tol = 4.0 * (2.0 / (r as f64 * (m - 1) as f64)).sqrt();
        assert!((ratio - 1.0).abs() < tol, "{ratio} vs 1 +- {tol}");
    }

    /// tau_int of AR(1) is (1 + phi) / (1 - phi); Sokal's estimate has a relative standard
    /// deviation of about sqrt(2 (2M + 1) / n) (Sokal 1996, eq. 3.19) with M ~ 5 tau, taken four
    /// times, plus the tail the window cuts off, 2 phi^(M+1) / (1 - phi).
    #[test]
    fn tau_int_of_ar1() {
        let mut rng = Rng::new(7);
        for phi in [0.0, 0.5, 0.9] {
            let n = 200_000;
            let x = ar1(&mut rng, phi, n);
            let exact = (1.0 + phi) / (1.0 - phi);
            let m = WINDOW_C * exact;
            let tail = 2.0 * phi.powf(m.floor() + 1.0) / (1.0 - phi);
            let tol = 4.0 * (2.0 * (2.0 * m + 1.0) / n as f64).sqrt() * exact + tail;
            let got = tau_int(&x);
            assert!(
                (got - exact).abs() < tol,
                "phi {phi}: {got} vs {exact} +- {tol}"
            );
        }
    }

    /// The exact expectation of the block estimator se^2 for the unit AR(1) series with
    /// `blocks` blocks of `b` samples: E[s^2] / blocks, where E[s^2] = V - 2 / (B (B - 1))
    /// sum_d (B - d) C_d over the block means' variance V (the variance of a mean of b samples)
    /// and covariances C_d = phi^((d - 1) b + 1) (1 - phi^b)^2 / (b (1 - phi))^2.
    fn ar1_expected_block_se2(phi: f64, b: usize, blocks: usize) -> f64 {
        let v = ar1_var_of_mean(phi, b);
        let bf = b as f64;
        let nb = blocks as f64;
        let cov: f64 = (1..blocks)
            .map(|d| {
                let c = phi.powi(((d - 1) * b + 1) as i32) * (1.0 - phi.powi(b as i32)).powi(2)
                    / (bf * (1.0 - phi)).powi(2);
                (nb - d as f64) * c
            })
            .sum();
        (v - 2.0 * cov / (nb * (nb - 1.0))) / nb
    }

    /// The block error of AR(1) runs against the exact expectation of the estimator (above):
    /// over R independent runs, sum se^2 / sum E[se^2] = 1 within the sampling error of a
    /// chi-square with blocks - 1 degrees of freedom, sqrt(2 / (R (blocks - 1))), taken four
    /// times. And the method's bias, E[se^2] against the exact variance of the mean, stays
    /// below (tau - 1) / b + 1 / blocks (the leading terms of the block-correlation bias).
    #[test]
    fn block_error_matches_the_exact_variance_of_the_mean() {
        let mut rng = Rng::new(11);
        for (phi, n, r) in [(0.0, 4_000, 100), (0.9, 40_000, 100)] {
            let (mut got, mut expected) = (0.0, 0.0);
            let mut fewest = usize::MAX;
            let mut worst_bias: f64 = 0.0;
            for _ in 0..r {
                let b = blocked(&ar1(&mut rng, phi, n));
                got += b.estimate.se.powi(2);
                let e = ar1_expected_block_se2(phi, b.block, b.blocks);
                let v = ar1_var_of_mean(phi, b.block * b.blocks);
                expected += e;
                fewest = fewest.min(b.blocks);
                let tau = (1.0 + phi) / (1.0 - phi);
                let bound = (tau - 1.0) / b.block as f64 + 1.0 / b.blocks as f64;
                worst_bias = worst_bias.max((1.0 - e / v).abs() / bound);
            }
            let ratio = got / expected;
            let tol = 4.0 * (2.0 / (r as f64 * (fewest - 1) as f64)).sqrt();
            assert!(
                (ratio - 1.0).abs() < tol,
                "phi {phi}: sum se^2 / sum E[se^2] = {ratio}, 1 +- {tol} (>= {fewest} blocks)"
            );
            assert!(
                worst_bias <= 1.0,
                "phi {phi}: bias {worst_bias} of its bound"
            );
        }
    }
}

//! Error bars of the ladder: block averages over time within a run, then the mean and its
//! standard error over independent runs (seeds).
//!
//! A run's time series is cut into `B` equal blocks; the blocks' means are its samples (long
//! enough blocks are nearly independent, so their scatter over sqrt(B) is the run's own
//! standard error). The seeds' run means are independent by construction: the error bar the
//! tables show is their standard error, sd / sqrt(S). The pooled within-run estimate
//! sqrt(sum se_i^2) / S is kept beside it as a check (it is smaller when the blocks are too short
//! to be independent).

/// A mean with its standard error.
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct Estimate {
    /// The mean.
    pub mean: f64,
    /// Its standard error (NaN from fewer than two values).
    pub se: f64,
}

impl Estimate {
    /// The mean of `values` and its standard error sd / sqrt(n) (sd with n - 1).
    pub fn of(values: &[f64]) -> Self {
        let n = values.len() as f64;
        if values.is_empty() {
            return Self {
                mean: f64::NAN,
                se: f64::NAN,
            };
        }
        let mean = values.iter().sum::<f64>() / n;
        let se = if values.len() < 2 {
            f64::NAN
        } else {
            let var = values.iter().map(|v| (v - mean).powi(2)).sum::<f64>() / (n - 1.0);
            (var / n).sqrt()
        };
        Self { mean, se }
    }

    /// The relative error of `theory` against this measurement, theory / mean - 1.
    pub fn rel(&self, theory: f64) -> f64 {
        theory / self.mean - 1.0
    }
}

/// The means of `blocks` equal consecutive blocks of `series` (a remainder of fewer than
/// `blocks` samples at the end is dropped).
pub fn block_means(series: &[f64], blocks: usize) -> Vec<f64> {
    let len = series.len() / blocks.max(1);
    if len == 0 {
        return Vec::new();
    }
    series
        .chunks_exact(len)
        .take(blocks)
        .map(|c| c.iter().sum::<f64>() / len as f64)
        .collect()
}

/// The estimate over seeds from their run estimates: the mean of the run means with the
/// standard error over seeds; and the pooled within-run standard error of that mean.
pub fn over_seeds(runs: &[Estimate]) -> (Estimate, f64) {
    let means: Vec<f64> = runs.iter().map(|r| r.mean).collect();
    let pooled = runs.iter().map(|r| r.se * r.se).sum::<f64>().sqrt() / runs.len().max(1) as f64;
    (Estimate::of(&means), pooled)
}

/// Least-squares slope of y against x.
pub fn slope(x: &[f64], y: &[f64]) -> f64 {
    let n = x.len().min(y.len()) as f64;
    let mx = x.iter().sum::<f64>() / n;
    let my = y.iter().sum::<f64>() / n;
    let sxy: f64 = x.iter().zip(y).map(|(a, b)| (a - mx) * (b - my)).sum();
    let sxx: f64 = x.iter().map(|a| (a - mx).powi(2)).sum();
    sxy / sxx
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn mean_and_standard_error() {
        let e = Estimate::of(&[1.0, 2.0, 3.0, 4.0]);
        assert_eq!(e.mean, 2.5);
        // sd = sqrt(5/3), se = sd / 2
        assert!((e.se - (5.0f64 / 3.0).sqrt() / 2.0).abs() < 1e-15);
        assert!(Estimate::of(&[1.0]).se.is_nan());
        assert!((e.rel(2.0) + 0.2).abs() < 1e-15);
    }

    #[test]
    fn blocks_and_slopes() {
        let s: Vec<f64> = (0..10).map(|k| k as f64).collect();
        assert_eq!(block_means(&s, 3), vec![1.0, 4.0, 7.0]);
        assert!(block_means(&s, 20).is_empty());
        let y: Vec<f64> = s.iter().map(|x| 3.0 * x - 1.0).collect();
        assert!((slope(&s, &y) - 3.0).abs() < 1e-14);
        let (m, pooled) = over_seeds(&[
            Estimate { mean: 1.0, se: 0.3 },
            Estimate { mean: 3.0, se: 0.4 },
        ]);
        assert_eq!(m.mean, 2.0);
        assert!((m.se - 1.0).abs() < 1e-15 && (pooled - 0.25).abs() < 1e-15);
    }
}

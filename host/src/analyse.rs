//! What a run shows, measured the same way for every run: the energy's approach to its
//! plateau, and the dense clusters in the area-fraction profiles.
//!
//! - Energy plateau: the energy is averaged over consecutive windows of `window` time units; the
//!   plateau is reached at the start of the first window from which the windowed mean changes by
//!   less than `tol` (relative) from one window to the next, for three windows in a row. This
//!   is a definition, not a fit: the window means are written beside it so the reader can judge.
//! - Clusters: each profile interval's nu(y), smoothed over five slabs, has a cluster at each
//!   local maximum above 1.5 times the mean area fraction; maxima closer than `merge` slabs are one
//!   cluster (the higher is kept). Their positions against t show formation, migration and
//!   merging.

/// Mean of `e` over consecutive windows `[t0 + k w, t0 + (k+1) w)`: (window start, mean).
pub fn windows(t: &[f64], e: &[f64], w: f64) -> Vec<(f64, f64)> {
    let mut out = Vec::new();
    let Some(&t0) = t.first() else {
        return out;
    };
    let (mut k, mut sum, mut n) = (0u64, 0.0, 0usize);
    for (&ti, &ei) in t.iter().zip(e) {
        let kk = ((ti - t0) / w).floor() as u64;
        if kk != k {
            if n > 0 {
                out.push((t0 + k as f64 * w, sum / n as f64));
            }
            k = kk;
            sum = 0.0;
            n = 0;
        }
        sum += ei;
        n += 1;
    }
    // the last window only if it is complete
    if n > 0
        && t.last()
            .is_some_and(|&tl| tl - (t0 + k as f64 * w) >= 0.99 * w)
    {
        out.push((t0 + k as f64 * w, sum / n as f64));
    }
    out
}

/// Start of the first window from which three consecutive relative changes are below `tol`.
pub fn plateau(win: &[(f64, f64)], tol: f64) -> Option<f64> {
    let rel: Vec<f64> = win
        .windows(2)
        .map(|p| ((p[1].1 - p[0].1) / p[0].1).abs())
        .collect();
    (0..rel.len().saturating_sub(2))
        .find(|&k| rel[k..k + 3].iter().all(|&r| r < tol))
        .map(|k| win[k].0)
}

/// A cluster in one profile interval.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Peak {
    /// Interval time.
    pub t: f64,
    /// Slab centre of the maximum.
    pub y: f64,
    /// Smoothed area fraction there.
    pub nu: f64,
}

/// The clusters of one interval's profile `nu` at slab centres `y`.
pub fn peaks(t: f64, y: &[f64], nu: &[f64], merge: usize) -> Vec<Peak> {
    let n = nu.len();
    if n < 3 {
        return Vec::new();
    }
    let mean = nu.iter().sum::<f64>() / n as f64;
    let sm: Vec<f64> = (0..n)
        .map(|k| {
            let (a, b) = (k.saturating_sub(2), (k + 3).min(n));
            nu[a..b].iter().sum::<f64>() / (b - a) as f64
        })
        .collect();
    let mut found: Vec<(usize, f64)> = Vec::new();
    for k in 1..n - 1 {
        if sm[k] >= sm[k - 1] && sm[k] > sm[k + 1] && sm[k] > 1.5 * mean {
            match found.last_mut() {
                Some(last) if k - last.0 < merge => {
                    if sm[k] > last.1 {
                        *last = (k, sm[k]);
                    }
                }
                _ => found.push((k, sm[k])),
            }
        }
    }
    found
        .into_iter()
        .map(|(k, v)| Peak { t, y: y[k], nu: v })
        .collect()
}

/// The densest slab (smoothed over five slabs) of the lower (y < 0) and upper (y >= 0) halves:
/// [(y, nu) below, (y, nu) above]. Tracks the two near-wall bands before they are clusters.
pub fn densest_halves(y: &[f64], nu: &[f64]) -> [(f64, f64); 2] {
    let n = nu.len();
    let mut best = [(f64::NAN, f64::NEG_INFINITY); 2];
    for (k, &yk) in y.iter().enumerate().take(n) {
        let (a, b) = (k.saturating_sub(2), (k + 3).min(n));
        let v = nu[a..b].iter().sum::<f64>() / (b - a) as f64;
        let h = usize::from(yk >= 0.0);
        if v > best[h].1 {
            best[h] = (yk, v);
        }
    }
    best
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn windows_and_plateau() {
        // E = 100 e^{-t/50} + 10, sampled every 1: the window means change by 6.4 % from the
        // 200 to the 300 window and by < 1 % after, so the plateau starts at 300.
        let t: Vec<f64> = (0..1000).map(|k| k as f64).collect();
        let e: Vec<f64> = t
            .iter()
            .map(|&t| 100.0 * (-t / 50.0).exp() + 10.0)
            .collect();
        let w = windows(&t, &e, 100.0);
        assert_eq!(w.len(), 10);
        assert_eq!(windows(&t[..950], &e[..950], 100.0).len(), 9); // 900..949 is incomplete
        assert_eq!(w[0].0, 0.0);
        let p = plateau(&w, 0.02).unwrap();
        assert_eq!(p, 300.0);
        assert_eq!(plateau(&w[..3], 0.02), None);
    }

    #[test]
    fn two_clusters_then_one() {
        let y: Vec<f64> = (0..100).map(|k| k as f64 - 49.5).collect();
        let bump = |c: f64| move |yy: f64| 0.5 * (-(yy - c).powi(2) / 8.0).exp();
        let two: Vec<f64> = y
            .iter()
            .map(|&v| 0.05 + bump(-20.0)(v) + bump(25.0)(v))
            .collect();
        let p = peaks(1.0, &y, &two, 10);
        assert_eq!(p.len(), 2);
        assert!(
            (p[0].y + 20.0).abs() <= 1.0 && (p[1].y - 25.0).abs() <= 1.0,
            "{p:?}"
        );
        let one: Vec<f64> = y.iter().map(|&v| 0.05 + bump(0.0)(v)).collect();
        assert_eq!(peaks(2.0, &y, &one, 10).len(), 1);
        let [lo, hi] = densest_halves(&y, &two);
        assert!((lo.0 + 20.0).abs() <= 1.0 && (hi.0 - 25.0).abs() <= 1.0);
        let flat = vec![0.1; 100];
        assert!(peaks(3.0, &y, &flat, 10).is_empty());
    }
}

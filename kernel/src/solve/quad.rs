//! Gauss-Legendre panel quadrature with a spectral cumulative-integration matrix.
//!
//! On a panel `[a, b]` with the `M = 8` Gauss-Legendre nodes `s_k = a + h (x_k + 1)/2`,
//! `h = b - a`:
//!
//! ```text
//! int_a^b f ds          ~ (h/2) sum_l w_l f(s_l)             (exact for degree 2M-1 = 15)
//! int_a^{s_k} f ds      ~ (h/2) sum_l S_kl f(s_l)            (exact for degree M-1 = 7)
//! S_kl = int_{-1}^{x_k} L_l(x) dx
//! ```
//!
//! where `L_l` is the Lagrange polynomial through the nodes. The second line lets a nested
//! integral (an integrand that itself contains a running integral, as in the thesis's (6.20))
//! be evaluated with one function evaluation per node instead of `M`. `S` is computed once, in
//! f64, by integrating each `L_l` with the same Gauss rule on `[-1, x_k]` (exact: degree 7).
//!
//! Source: nodes and weights from Abramowitz & Stegun table 25.4 (n = 8, 15 digits); the
//! integration matrix as in Greengard, "Spectral integration and two-point boundary value
//! problems", SIAM J. Numer. Anal. 28 (1991).

use crate::Real;

/// Nodes per panel.
pub const M: usize = 8;

const X: [f64; M] = [
    -0.960_289_856_497_536_2,
    -0.796_666_477_413_626_7,
    -0.525_532_409_916_329,
    -0.183_434_642_495_649_8,
    0.183_434_642_495_649_8,
    0.525_532_409_916_329,
    0.796_666_477_413_626_7,
    0.960_289_856_497_536_2,
];
const W: [f64; M] = [
    0.101_228_536_290_376_26,
    0.222_381_034_453_374_47,
    0.313_706_645_877_887_3,
    0.362_683_783_378_362,
    0.362_683_783_378_362,
    0.313_706_645_877_887_3,
    0.222_381_034_453_374_47,
    0.101_228_536_290_376_26,
];

fn lagrange(l: usize, x: f64) -> f64 {
    let mut v = 1.0;
    for (k, xk) in X.iter().enumerate() {
        if k != l {
            v *= (x - xk) / (X[l] - xk);
        }
    }
    v
}

/// The 8-point Gauss-Legendre rule on [-1, 1] with its cumulative-integration matrix.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct GaussPanel<R> {
    /// Nodes on [-1, 1].
    pub x: [R; M],
    /// Weights (sum 2).
    pub w: [R; M],
    /// `s[k][l] = int_{-1}^{x_k} L_l`.
    pub s: [[R; M]; M],
    /// Barycentric weights of the nodes, `1 / prod_{k != l} (x_l - x_k)`.
    pub bary: [R; M],
}

impl<R: Real> GaussPanel<R> {
    /// Builds the rule (about 4,000 flops; build once and keep).
    pub fn new() -> Self {
        let mut s = [[R::ZERO; M]; M];
        for (k, row) in s.iter_mut().enumerate() {
            let half = (X[k] + 1.0) / 2.0;
            for (l, sl) in row.iter_mut().enumerate() {
                let mut acc = 0.0;
                for q in 0..M {
                    acc += W[q] * lagrange(l, -1.0 + half * (X[q] + 1.0));
                }
                *sl = R::from_f64(acc * half);
            }
        }
        let mut bary = [R::ZERO; M];
        for (l, b) in bary.iter_mut().enumerate() {
            let mut prod = 1.0;
            for (k, xk) in X.iter().enumerate() {
                if k != l {
                    prod *= X[l] - xk;
                }
            }
            *b = R::from_f64(1.0 / prod);
        }
        GaussPanel {
            x: X.map(R::from_f64),
            w: W.map(R::from_f64),
            s,
            bary,
        }
    }

    /// The degree-7 interpolant of the node values `f` at `x` in [-1, 1] (barycentric form,
    /// second kind; exact at the nodes).
    pub fn interpolate(&self, f: &[R; M], x: R) -> R {
        let mut num = R::ZERO;
        let mut den = R::ZERO;
        for ((xl, bl), fl) in self.x.iter().zip(self.bary.iter()).zip(f.iter()) {
            let dx = x - *xl;
            if dx == R::ZERO {
                return *fl;
            }
            let t = *bl / dx;
            num += t * *fl;
            den += t;
        }
        num / den
    }

    /// `int_a^s` of the interpolant of the node values `f` on `[a, b]`, for `s` in `[a, b]`
    /// (the interpolant integrated exactly by the Gauss rule on `[a, s]`).
    pub fn running_at(&self, a: R, b: R, f: &[R; M], s: R) -> R {
        let xs = R::TWO * (s - a) / (b - a) - R::ONE;
        let half = (xs + R::ONE) * R::HALF;
        let mut acc = R::ZERO;
        for q in 0..M {
            acc += self.w[q] * self.interpolate(f, -R::ONE + half * (self.x[q] + R::ONE));
        }
        acc * half * (b - a) * R::HALF
    }

    /// The Legendre expansion of the degree-7 interpolant of the node values `f`:
    /// `c_j = (2j + 1)/2 sum_k w_k f_k P_j(x_k)` (exact, the rule having degree 15).
    pub fn legendre(&self, f: &[R; M]) -> Legendre<R> {
        let mut c = [R::ZERO; M];
        for ((x, w), fk) in self.x.iter().zip(self.w.iter()).zip(f.iter()) {
            let p = legendre_values(*x);
            for (cj, pj) in c.iter_mut().zip(p.iter()) {
                *cj += *w * *fk * *pj;
            }
        }
        for (j, cj) in c.iter_mut().enumerate() {
            *cj *= R::from_u32(2 * j as u32 + 1) * R::HALF;
        }
        Legendre { c }
    }

    /// Maps `s` in `[a, b]` to `x` in [-1, 1].
    pub fn to_unit(&self, a: R, b: R, s: R) -> R {
        R::TWO * (s - a) / (b - a) - R::ONE
    }

    /// The nodes mapped onto `[a, b]`.
    pub fn nodes(&self, a: R, b: R) -> [R; M] {
        let h = (b - a) * R::HALF;
        self.x.map(|x| a + h * (x + R::ONE))
    }

    /// `int_a^b f` from values at the mapped nodes.
    pub fn integral(&self, a: R, b: R, f: &[R; M]) -> R {
        let mut acc = R::ZERO;
        for (w, fl) in self.w.iter().zip(f.iter()) {
            acc += *w * *fl;
        }
        acc * (b - a) * R::HALF
    }

    /// `int_a^{s_k} f` for every node `s_k`, from values at the mapped nodes.
    pub fn running(&self, a: R, b: R, f: &[R; M]) -> [R; M] {
        let h = (b - a) * R::HALF;
        let mut out = [R::ZERO; M];
        for (o, row) in out.iter_mut().zip(self.s.iter()) {
            let mut acc = R::ZERO;
            for (sl, fl) in row.iter().zip(f.iter()) {
                acc += *sl * *fl;
            }
            *o = acc * h;
        }
        out
    }
}

/// P_0 .. P_M at x (three-term recurrence).
#[inline]
fn legendre_values<R: Real>(x: R) -> [R; M + 1] {
    let mut p = [R::ZERO; M + 1];
    p[0] = R::ONE;
    p[1] = x;
    for j in 1..M {
        let jj = R::from_u32(j as u32);
        p[j + 1] = ((jj + jj + R::ONE) * x * p[j] - jj * p[j - 1]) / (jj + R::ONE);
    }
    p
}

/// A polynomial of degree < M on [-1, 1] as a Legendre series: value and running integral in
/// O(M) per point.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Legendre<R> {
    /// Coefficients of P_0 .. P_{M-1}.
    pub c: [R; M],
}

impl<R: Real> Legendre<R> {
    /// (p(x), int_{-1}^x p) using int_{-1}^x P_0 = x + 1 and
    /// int_{-1}^x P_j = (P_{j+1} - P_{j-1}) / (2j + 1).
    #[inline]
    pub fn value_and_integral(&self, x: R) -> (R, R) {
        let p = legendre_values(x);
        let mut v = self.c[0];
        let mut i = self.c[0] * (x + R::ONE);
        for j in 1..M {
            v += self.c[j] * p[j];
            i += self.c[j] * (p[j + 1] - p[j - 1]) / R::from_u32(2 * j as u32 + 1);
        }
        (v, i)
    }
}

impl<R: Real> Default for GaussPanel<R> {
    fn default() -> Self {
        Self::new()
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn exact_for_polynomials_and_smooth_running_integrals() {
        let q = GaussPanel::<f64>::new();
        let (a, b) = (0.5, 2.0);
        let nodes = q.nodes(a, b);
        // Degree 15 exactly: int x^15 = (b^16 - a^16)/16; rounding ~1e-15 relative.
        let f = nodes.map(|x| x.powi(15));
        let exact = (b.powi(16) - a.powi(16)) / 16.0;
        assert!((q.integral(a, b, &f) - exact).abs() < 1e-13 * exact);
        // Running integral of exp: spectral error ~ h^8/8! ~ 1e-6 per unit, far less here.
        let f = nodes.map(libm::exp);
        let run = q.running(a, b, &f);
        for (k, r) in run.iter().enumerate() {
            let ex = libm::exp(nodes[k]) - libm::exp(a);
            assert!((r - ex).abs() < 1e-8, "{k}: {r} vs {ex}");
        }
        // Interpolated running integral at an arbitrary point.
        let s = 1.234;
        let ex = libm::exp(s) - libm::exp(a);
        assert!((q.running_at(a, b, &f, s) - ex).abs() < 1e-8);
        assert!((q.interpolate(&f, q.to_unit(a, b, s)) - libm::exp(s)).abs() < 1e-7);
        // The Legendre form gives the same polynomial.
        let l = q.legendre(&f);
        let x = q.to_unit(a, b, s);
        let (v, i) = l.value_and_integral(x);
        assert!((v - q.interpolate(&f, x)).abs() < 1e-13);
        assert!((i * (b - a) / 2.0 - q.running_at(a, b, &f, s)).abs() < 1e-13);
    }
}

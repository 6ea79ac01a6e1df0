//! The radial distribution at contact g(nu) of a gas of discs: Henderson's (5.13), the thesis's,
//! and Torquato's 2D form, which diverges at random close packing; each with exact derivatives
//! (as [`Jet`]s) for the transport functions of [`crate::theory::coeffs`].

use crate::solve::jet::Jet;
use crate::Real;

/// Area fraction of the hexagonal close packing of equal discs, pi / (2 sqrt 3) = 0.9069.
pub const CLOSE_PACKING: f64 = 0.906_899_682_117_108_9;

/// The radial distribution at contact g(nu).
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq, Hash)]
pub enum Radial {
    /// Henderson's (5.13), `g = (16 - 7 nu) / (16 (1 - nu)^2)`: the thesis's; its pole is at
    /// nu = 1, so p(nu) stays finite at close packing.
    #[default]
    Henderson,
    /// Torquato's 2D form (Phys. Rev. E 51, 3170 (1995)): Henderson's up to the freezing point
    /// nu_f = 0.69, then `g(nu_f) (nu_c - nu_f) / (nu_c - nu)`, diverging at random close
    /// packing nu_c = 0.82 ([`TORQUATO_RCP`]).
    Torquato,
}

/// Freezing area fraction of Torquato's 2D radial distribution.
pub const TORQUATO_FREEZING: f64 = 0.69;

/// Random close packing of discs, where Torquato's g diverges.
pub const TORQUATO_RCP: f64 = 0.82;

impl Radial {
    /// `"henderson"` or `"torquato"`.
    pub fn name(self) -> &'static str {
        match self {
            Radial::Henderson => "henderson",
            Radial::Torquato => "torquato",
        }
    }

    /// The largest area fraction the distribution allows: hexagonal close packing for
    /// Henderson's, random close packing (its pole) for Torquato's.
    pub fn max_density(self) -> f64 {
        match self {
            Radial::Henderson => CLOSE_PACKING,
            Radial::Torquato => TORQUATO_RCP,
        }
    }
}

/// Radial distribution at contact (5.13) and its exact derivatives:
/// `g = (16 - 7 nu) / (16 (1 - nu)^2)`, `g' = (25 - 7 nu) / (16 (1 - nu)^3)`,
/// `g'' = (68 - 14 nu) / (16 (1 - nu)^4)`.
#[inline]
pub fn radial<R: Real>(nu: R) -> Jet<R> {
    let c16 = R::from_f64(16.0);
    let w = R::ONE - nu;
    let w2 = w * w;
    let den = c16 * w2;
    Jet {
        v: (c16 - R::from_f64(7.0) * nu) / den,
        d: (R::from_f64(25.0) - R::from_f64(7.0) * nu) / (den * w),
        dd: (R::from_f64(68.0) - R::from_f64(14.0) * nu) / (den * w2),
    }
}

/// Torquato's 2D g(nu) ([`Radial::Torquato`]) as a jet, with its third derivative (for the
/// second derivative of lambda). Below the freezing point it is Henderson's (5.13), whose
/// g''' = (258 - 42 nu) / (16 (1 - nu)^5).
#[inline]
pub(crate) fn torquato<R: Real>(nu: R) -> (Jet<R>, R) {
    let f = R::from_f64;
    let nf = f(TORQUATO_FREEZING);
    if nu <= nf {
        let w = R::ONE - nu;
        let w5 = w * w * w * w * w;
        return (radial(nu), (f(258.0) - f(42.0) * nu) / (f(16.0) * w5));
    }
    let wf = R::ONE - nf;
    let a = (f(16.0) - f(7.0) * nf) / (f(16.0) * wf * wf) * (f(TORQUATO_RCP) - nf);
    let w = f(TORQUATO_RCP) - nu;
    let w2 = w * w;
    (
        Jet {
            v: a / w,
            d: a / w2,
            dd: R::TWO * a / (w2 * w),
        },
        f(6.0) * a / (w2 * w2),
    )
}

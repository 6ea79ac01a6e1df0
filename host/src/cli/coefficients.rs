//! The `--coefficients printed|corrected` option shared by every command that uses the kinetic
//! theory (kernel `theory::coeffs::CoefficientSet`; docs/theory.md), and `--radial` for the
//! commands that reach the dense limit.

use clap::ValueEnum;
use granshear_kernel::theory::coeffs::{CoefficientSet, Radial};

/// Which transport coefficients the theory uses.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq, ValueEnum)]
pub enum CoefficientsArg {
    /// Table 5.1 and (5.50) as the thesis prints them (to redraw its figures as published).
    Printed,
    /// Derived from the 2D collision integrals: chi twice (5.50), traceless strain rate,
    /// first-Sonine kinetic viscosity, half the collisional conductivity (docs/theory.md).
    #[default]
    Corrected,
}

impl From<CoefficientsArg> for CoefficientSet {
    fn from(a: CoefficientsArg) -> Self {
        match a {
            CoefficientsArg::Printed => CoefficientSet::Printed,
            CoefficientsArg::Corrected => CoefficientSet::Corrected,
        }
    }
}

/// Which radial distribution at contact the theory uses.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq, ValueEnum)]
pub enum RadialArg {
    /// Henderson's (5.13), the thesis's: finite at close packing.
    #[default]
    Henderson,
    /// Torquato's 2D form: Henderson's up to nu = 0.69, diverging at random close packing 0.82.
    Torquato,
}

impl From<RadialArg> for Radial {
    fn from(a: RadialArg) -> Self {
        match a {
            RadialArg::Henderson => Radial::Henderson,
            RadialArg::Torquato => Radial::Torquato,
        }
    }
}

//! Restitution coefficients from the contact law (thesis ch. 3).

pub mod normal;

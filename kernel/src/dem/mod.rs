//! The discrete element method for frictional, inelastic discs.

//! Kinetic theory of the sheared granular gas (thesis ch. 5-9).

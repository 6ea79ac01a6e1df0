//! A seeded random generator that gives the same numbers on every platform.

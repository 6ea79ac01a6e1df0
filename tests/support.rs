//! Shared helpers for granshear's integration tests.

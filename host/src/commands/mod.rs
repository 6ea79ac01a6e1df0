//! One module per subcommand of `granshear` (the [`crate::cli::Command`] variants): each holds
//! its clap arguments, its `run` and what only it needs.

pub mod aggregate;
pub mod bench;
pub mod collide;
pub mod ladder;
pub mod plot;
pub mod relax;
pub mod reproduce;
pub mod run;
pub mod stability;
pub mod steady;
pub mod sweep;
pub mod walled;

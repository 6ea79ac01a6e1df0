//! The discrete element method for frictional, inelastic discs.

pub mod boundary;
mod cells;
pub mod contact;
pub mod contacts;
pub mod error;
mod forces;
pub mod friction;
pub mod integrate;
pub mod model;
mod neighbours;
pub mod observe;
pub mod parallel;
pub mod params;
pub mod scene;
pub mod sim;
pub mod storage;
pub mod stress;
mod walls;

pub use boundary::{Boundary, WallParams};
pub use contact::{
    ContactLaw, ContactParams, HertzMindlin, HertzParams, LinearSpringDashpot, NormalForce,
};
pub use error::{InitError, SetupError, StepError};
pub use model::{Frictional, Model, Smooth};
pub use parallel::{Executor, InOrder, Job, Parallel};
pub use scene::{Integrator, Scene};
pub use sim::{PairContact, Sim, StepReport};
pub use storage::{Capacity, CapacityError};

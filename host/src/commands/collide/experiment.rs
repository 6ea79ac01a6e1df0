//! The two-body experiments `granshear collide` runs: the kernel's DEM collision in owned
//! storage ([`Storage`]) and the contact law converged in dt ([`converged_beta`]).

use anyhow::Result;
use granshear_kernel::collision::converged::{converged_collision, SlidingRule};
use granshear_kernel::collision::experiment::{collide, CollisionSetup, Impact, Outcome};
use granshear_kernel::dem::Frictional;

/// beta of the setup's contact law at `cot`, converged in dt: the kernel's
/// [`converged_collision`] with t_c/`steps` Runge-Kutta steps (16384: within 2e-5 of the
/// limit; 65536: within ~1e-5; tests/collision_tangential.rs).
pub(super) fn converged_beta(setup: &CollisionSetup<f64>, cot: f64, steps: u32) -> Result<f64> {
    converged_collision(
        &setup.contact,
        SlidingRule::Shorten,
        setup.mass,
        setup.inertia,
        cot,
        steps,
    )
    .map(|o| o.beta)
    .map_err(|e| anyhow::anyhow!("converged collision at cot(gamma) = {cot}: {e}"))
}

/// Owned storage for the kernel's experiment (the kernel does not allocate).
pub(super) struct Storage {
    reals: Vec<f64>,
    indices: Vec<u32>,
}

impl Storage {
    pub(super) fn new() -> Self {
        let size = CollisionSetup::<f64>::capacity().storage::<Frictional>();
        Self {
            reals: vec![0.0; size.reals],
            indices: vec![0; size.indices],
        }
    }

    pub(super) fn collide(
        &mut self,
        s: &CollisionSetup<f64>,
        i: &Impact<f64>,
    ) -> Result<Outcome<f64>> {
        collide::<f64, Frictional>(s, i, &mut self.reals, &mut self.indices)
            .map_err(|e| anyhow::anyhow!("{e}"))
    }
}

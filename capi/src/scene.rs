//! The scene as C sees it ([`GsScene`], its `GS_*` codes), checked into the kernel's `Scene`,
//! and the capacity that sizes its storage.

use std::ffi::c_int;

use granshear_kernel::dem::{Boundary, Capacity, Integrator, Scene, WallParams};

use crate::error::{guard, null, Failure, GsStatus};

/// `GsScene::boundary`: bumpy walls at y = -height/2 and +height/2 moving at -speed and +speed.
pub const GS_WALLS: c_int = 0;
/// `GsScene::boundary`: Lees-Edwards periodic images in y sliding at 2 speed per height.
pub const GS_LEES_EDWARDS: c_int = 1;
/// `GsScene::model`: frictional discs (tangential spring, Coulomb sliding, spins).
pub const GS_FRICTIONAL: c_int = 0;
/// `GsScene::model`: smooth discs (normal force only, no spins).
pub const GS_SMOOTH: c_int = 1;
/// `GsScene::integrator`: Adams-Bashforth-2.
pub const GS_AB2: c_int = 0;
/// `GsScene::integrator`: velocity Verlet.
pub const GS_VV: c_int = 1;

/// Most neighbour-list entries per disc a scene may ask for.
pub const GS_MAX_NEIGHBOURS: u32 = 1024;

/// The parameters of a scene. Fill it with `gs_scene_thesis` and change what you need; the
/// contact law, masses and wall relaxation are the thesis's (docs/capi.md).
#[repr(C)]
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct GsScene {
    /// Free discs N. Thesis: 5000.
    pub particles: usize,
    /// Box width W (periodic in x), in disc diameters. Thesis: 180.
    pub width: f64,
    /// Box height (wall to wall, or the Lees-Edwards period). Thesis: 180.
    pub height: f64,
    /// `GS_WALLS` or `GS_LEES_EDWARDS`. Thesis: walls.
    pub boundary: c_int,
    /// Wall speed U/2 (walls) or the Lees-Edwards speed (the upper image moves at +speed, the
    /// lower at -speed). Thesis: 1.
    pub speed: f64,
    /// `GS_FRICTIONAL` or `GS_SMOOTH`. Thesis: frictional.
    pub model: c_int,
    /// `GS_AB2` or `GS_VV`. Thesis: Adams-Bashforth-2.
    pub integrator: c_int,
    /// Time steps per contact time: dt = t_c / tc_over_dt (>= 10). Default 50. (A divisor rather
    /// than a factor so that the default dt is bit-identical to the kernel's t_c / 50.)
    pub tc_over_dt: f64,
    /// Neighbour-list skin (> 0). Default 0.25.
    pub skin: f64,
    /// Seed of the random initial state.
    pub seed: u64,
    /// Initial granular temperature theta = <|c|^2> of the Maxwellian velocities (>= 0).
    pub temperature: f64,
    /// Neighbour-list entries per disc (1 to `GS_MAX_NEIGHBOURS`). Default 16.
    pub neighbours: u32,
}

impl GsScene {
    /// The thesis defaults, seed 2006 and temperature 1.
    pub fn thesis() -> Self {
        let s = Scene::<f64>::thesis();
        let speed = match s.boundary {
            Boundary::Walls(w) => w.speed,
            Boundary::LeesEdwards { speed } => speed,
        };
        Self {
            particles: s.particles,
            width: s.width,
            height: s.height,
            boundary: GS_WALLS,
            speed,
            model: GS_FRICTIONAL,
            integrator: GS_AB2,
            tc_over_dt: 50.0,
            skin: s.skin,
            seed: 2006,
            temperature: 1.0,
            neighbours: 16,
        }
    }

    /// The kernel's scene, checked.
    pub(crate) fn to_kernel(self) -> Result<Scene<f64>, Failure> {
        let mut s = Scene::<f64>::thesis();
        s.particles = self.particles;
        s.width = self.width;
        s.height = self.height;
        s.skin = self.skin;
        s.boundary = match self.boundary {
            GS_WALLS => Boundary::Walls(WallParams {
                speed: self.speed,
                ..WallParams::thesis()
            }),
            GS_LEES_EDWARDS => Boundary::LeesEdwards { speed: self.speed },
            b => return Err(Failure::param(format!("unknown boundary {b}"))),
        };
        s.integrator = match self.integrator {
            GS_AB2 => Integrator::AdamsBashforth2,
            GS_VV => Integrator::VelocityVerlet,
            i => return Err(Failure::param(format!("unknown integrator {i}"))),
        };
        if !matches!(self.model, GS_FRICTIONAL | GS_SMOOTH) {
            return Err(Failure::param(format!("unknown model {}", self.model)));
        }
        if !(self.tc_over_dt.is_finite() && self.tc_over_dt > 0.0) {
            return Err(Failure::param("tc_over_dt must be finite and > 0"));
        }
        s.dt = s.contact_time() / self.tc_over_dt;
        if !(1..=GS_MAX_NEIGHBOURS).contains(&self.neighbours) {
            return Err(Failure::param(format!(
                "neighbours must be 1 to {GS_MAX_NEIGHBOURS}, got {}",
                self.neighbours
            )));
        }
        s.validate().map_err(Failure::setup)?;
        Ok(s)
    }
}

/// The capacity for scene `s`: all its discs, `neighbours` entries per disc, and at least the
/// cells the box needs (the grid's cells are at least a cutoff > 1 wide, so (W + 1) (H + 1)
/// bound them). The results do not depend on the capacity as long as none overflows.
pub(crate) fn capacity(s: &Scene<f64>, neighbours: usize) -> Result<Capacity, Failure> {
    let too_large = || {
        Failure::new(
            GsStatus::GsErrCapacity,
            "the scene is too large to allocate",
        )
    };
    let cells = (s.width.ceil() + 1.0) * (s.height.ceil() + 1.0);
    if !cells.is_finite() || cells >= 1e12 {
        return Err(too_large());
    }
    let cells = (cells as usize).max(16);
    let n = s.discs();
    // Capacity::storage sums at most n (11 + 5 neighbours) + 2 cells + 4 elements per buffer:
    // refuse what would overflow.
    neighbours
        .checked_mul(5)
        .and_then(|k| k.checked_add(16))
        .and_then(|k| k.checked_mul(n))
        .and_then(|k| k.checked_add(cells.checked_mul(2)?))
        .and_then(|k| k.checked_add(8))
        .ok_or_else(too_large)?;
    Ok(Capacity::new(n, neighbours, cells))
}

/// Fills `scene` with the thesis defaults (5000 frictional discs in 180 x 180 between bumpy
/// walls moving at +-1, Adams-Bashforth-2, dt = t_c / 50, skin 0.25, 16 neighbours per disc),
/// seed 2006 and temperature 1. Returns `GS_OK` or `GS_ERR_NULL`.
///
/// # Safety
///
/// `scene` is NULL or points to writable memory for one `GsScene`.
#[no_mangle]
pub unsafe extern "C" fn gs_scene_thesis(scene: *mut GsScene) -> c_int {
    guard(|| {
        if scene.is_null() {
            return Err(null("scene"));
        }
        // SAFETY: non-null, and the caller promises it is valid for writing one GsScene.
        unsafe { scene.write(GsScene::thesis()) };
        Ok(())
    })
}

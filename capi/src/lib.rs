//! The C API of the granshear kernel: an opaque simulation handle for C, C++ and Fortran (via
//! C's `bind(c)`), generated into `include/granshear.h` by cbindgen (see `docs/capi.md`).
//!
//! Design: the handle [`GsSim`] owns the kernel's two storage buffers and the `Sim` that borrows
//! them. The buffers are boxed slices turned into raw pointers with `Box::into_raw`; the `Sim`
//! gets `'static` borrows of them, and `Drop for GsSim` drops the `Sim` first and only then
//! frees the buffers with `Box::from_raw`. The borrows never outlive the handle because the `Sim`
//! is private to it.
//!
//! Every entry point catches panics (`catch_unwind`) and returns an error code instead, checks
//! its pointers for null and its buffers for length, and records a message for
//! [`gs_last_error_message`] on failure. Enumerated parameters are plain `int`s checked against
//! the `GS_*` constants, so no value from C can be an invalid Rust enum.

#![deny(unsafe_op_in_unsafe_fn)]
#![warn(missing_docs)]

use std::cell::RefCell;
use std::ffi::{c_char, c_int};
use std::fmt::Display;
use std::panic::{catch_unwind, AssertUnwindSafe};
use std::ptr;

use granshear_kernel::dem::observe::{energies, state_hash};
use granshear_kernel::dem::{
    Boundary, Capacity, Frictional, InitError, Integrator, Model, Scene, SetupError, Sim, Smooth,
    StepError, WallParams,
};
use granshear_kernel::rng::Rng;

/// The status codes the functions return as `int`: 0 for success, negative for each kind of
/// error. (An enum in the header so that the negative values need no macro parentheses; the
/// functions return `int`, never this type, so C cannot hand Rust an invalid value.)
#[repr(C)]
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum GsStatus {
    /// Success.
    GsOk = 0,
    /// A required pointer argument is NULL.
    GsErrNull = -1,
    /// An output buffer is shorter than the call needs.
    GsErrBuffer = -2,
    /// A scene parameter is out of range (including an unknown boundary, model or integrator code,
    /// a negative or non-finite temperature, or a wall speed or temperature that moves a wall or
    /// a disc more than half a diameter per step).
    GsErrParam = -3,
    /// A capacity is too small: a disc has more neighbours within the cutoff than the scene's
    /// `neighbours` allows, or the scene is too large to size.
    GsErrCapacity = -4,
    /// The box is narrower than three cutoffs (diameter + skin) in a periodic direction.
    GsErrBoxTooSmall = -5,
    /// dt does not resolve the contact: `tc_over_dt` must be at least 10.
    GsErrStepTooLarge = -6,
    /// Random placement could not fit the discs without overlap (area fraction too high).
    GsErrPlacement = -7,
    /// A disc's position or velocity became NaN or infinite during a step.
    GsErrNonFinite = -8,
    /// A disc left the region between the walls during a step.
    GsErrEscaped = -9,
    /// The storage could not be allocated.
    GsErrAlloc = -10,
    /// An internal panic was caught (a bug; please report it). A handle that panicked is poisoned:
    /// every later call on it returns this code, except `gs_free`.
    GsErrPanic = -11,
    /// An error the kernel added after this API was written (a bug in the API; please report it).
    GsErrInternal = -12,
}

impl GsStatus {
    /// Every status, for decoding.
    const ALL: [Self; 13] = [
        Self::GsOk,
        Self::GsErrNull,
        Self::GsErrBuffer,
        Self::GsErrParam,
        Self::GsErrCapacity,
        Self::GsErrBoxTooSmall,
        Self::GsErrStepTooLarge,
        Self::GsErrPlacement,
        Self::GsErrNonFinite,
        Self::GsErrEscaped,
        Self::GsErrAlloc,
        Self::GsErrPanic,
        Self::GsErrInternal,
    ];

    /// The `int` a function returns.
    pub const fn code(self) -> c_int {
        self as c_int
    }

    /// The status of an `int` code, if it is one.
    pub fn from_code(code: c_int) -> Option<Self> {
        Self::ALL.into_iter().find(|s| s.code() == code)
    }
}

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
    fn to_kernel(self) -> Result<Scene<f64>, Failure> {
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

/// A failure: an error code and its message.
#[derive(Debug)]
struct Failure {
    status: GsStatus,
    message: String,
}

impl Failure {
    fn new(status: GsStatus, message: impl Display) -> Self {
        Self {
            status,
            message: message.to_string(),
        }
    }

    fn param(message: impl Display) -> Self {
        Self::new(GsStatus::GsErrParam, message)
    }

    fn setup(e: SetupError) -> Self {
        let code = match e {
            SetupError::Param(_) => GsStatus::GsErrParam,
            SetupError::Capacity(_) => GsStatus::GsErrCapacity,
            SetupError::BoxTooSmall => GsStatus::GsErrBoxTooSmall,
            SetupError::StepTooLarge => GsStatus::GsErrStepTooLarge,
            SetupError::WallTooFast => GsStatus::GsErrParam,
            _ => GsStatus::GsErrInternal,
        };
        Self::new(code, e)
    }

    fn init(e: InitError) -> Self {
        let code = match e {
            InitError::CannotPlace { .. } => GsStatus::GsErrPlacement,
            InitError::BadTemperature | InitError::TooHot => GsStatus::GsErrParam,
            _ => GsStatus::GsErrInternal,
        };
        Self::new(code, e)
    }

    fn step(e: StepError) -> Self {
        let code = match e {
            StepError::Capacity(_) => GsStatus::GsErrCapacity,
            StepError::NonFinite { .. } => GsStatus::GsErrNonFinite,
            StepError::Escaped { .. } => GsStatus::GsErrEscaped,
            _ => GsStatus::GsErrInternal,
        };
        Self::new(code, e)
    }
}

thread_local! {
    /// The message of the last failed call on this thread.
    static LAST_ERROR: RefCell<String> = const { RefCell::new(String::new()) };
}

/// Records `f`'s message for this thread and returns its code.
fn fail(f: Failure) -> c_int {
    LAST_ERROR.with(|m| *m.borrow_mut() = f.message);
    f.status.code()
}

/// Runs an entry point's body, turning `Err` and panics into error codes.
fn guard(body: impl FnOnce() -> Result<(), Failure>) -> c_int {
    match catch_unwind(AssertUnwindSafe(body)) {
        Ok(Ok(())) => GsStatus::GsOk.code(),
        Ok(Err(f)) => fail(f),
        Err(payload) => {
            let what = payload
                .downcast_ref::<&str>()
                .map(|s| s.to_string())
                .or_else(|| payload.downcast_ref::<String>().cloned())
                .unwrap_or_else(|| "unknown panic".into());
            fail(Failure::new(
                GsStatus::GsErrPanic,
                format!("internal panic (a bug, please report it): {what}"),
            ))
        }
    }
}

fn null(what: &str) -> Failure {
    Failure::new(GsStatus::GsErrNull, format!("{what} is NULL"))
}

/// The simulation of one model.
enum Inner {
    Frictional(Sim<'static, f64, Frictional>),
    Smooth(Sim<'static, f64, Smooth>),
}

/// Runs `$body` with `$s` bound to the simulation, whatever its model.
macro_rules! with_sim {
    ($inner:expr, $s:ident => $body:expr) => {
        match $inner {
            Inner::Frictional($s) => $body,
            Inner::Smooth($s) => $body,
        }
    };
}

/// An opaque simulation handle: made by `gs_new`, freed by `gs_free`. Not to be used by two
/// threads at once.
pub struct GsSim {
    /// The simulation; `None` only while the handle is being built or dropped. Declared and
    /// dropped before the buffers it borrows.
    inner: Option<Inner>,
    /// The real buffer, from `Box::into_raw`; freed in `Drop`.
    reals: *mut [f64],
    /// The index buffer, from `Box::into_raw`; freed in `Drop`.
    indices: *mut [u32],
    /// Set while a call runs the simulation; still set afterwards only if that call panicked.
    busy: bool,
}

impl Drop for GsSim {
    fn drop(&mut self) {
        // End the Sim's borrows of the buffers before freeing them.
        self.inner = None;
        // SAFETY: both pointers come from `Box::into_raw` in `GsSim::new`, are freed only here
        // (Drop runs once), and the only borrows of them were held by the Sim dropped above.
        unsafe {
            drop(Box::from_raw(self.reals));
            drop(Box::from_raw(self.indices));
        }
    }
}

/// A zeroed boxed slice of `len` elements, or `GS_ERR_ALLOC`.
fn alloc<T: Copy + Default>(len: usize, what: &str) -> Result<Box<[T]>, Failure> {
    let mut v = Vec::new();
    v.try_reserve_exact(len).map_err(|_| {
        Failure::new(
            GsStatus::GsErrAlloc,
            format!("cannot allocate the {what} buffer ({len} elements)"),
        )
    })?;
    v.resize(len, T::default());
    Ok(v.into_boxed_slice())
}

impl GsSim {
    /// Builds the handle: the scene checked, the storage allocated, the initial state drawn.
    fn new(scene: &GsScene) -> Result<Self, Failure> {
        let s = scene.to_kernel()?;
        match scene.model {
            GS_FRICTIONAL => Self::with_model::<Frictional>(scene, &s, Inner::Frictional),
            _ => Self::with_model::<Smooth>(scene, &s, Inner::Smooth),
        }
    }

    fn with_model<M: Model>(
        scene: &GsScene,
        s: &Scene<f64>,
        wrap: fn(Sim<'static, f64, M>) -> Inner,
    ) -> Result<Self, Failure> {
        let cap = capacity(s, scene.neighbours as usize)?;
        let size = cap.storage::<M>();
        let reals = alloc::<f64>(size.reals, "real")?;
        let indices = alloc::<u32>(size.indices, "index")?;
        let mut sim = GsSim {
            inner: None,
            reals: Box::into_raw(reals),
            indices: Box::into_raw(indices),
            busy: false,
        };
        // SAFETY: the pointers come from `Box::into_raw` just above, so they are valid, aligned
        // and initialised; these are the only references made from them, and they live in
        // `sim.inner`, which `Drop` clears before freeing the buffers.
        let (reals, indices) = unsafe { (&mut *sim.reals, &mut *sim.indices) };
        let mut k = Sim::<f64, M>::new(s, &cap, reals, indices).map_err(Failure::setup)?;
        k.randomize(&mut Rng::new(scene.seed), scene.temperature)
            .map_err(Failure::init)?;
        sim.inner = Some(wrap(k));
        Ok(sim)
    }

    /// The simulation, unless an earlier call panicked.
    fn inner(&mut self) -> Result<&mut Inner, Failure> {
        match (&mut self.inner, self.busy) {
            (Some(inner), false) => Ok(inner),
            _ => Err(Failure::new(
                GsStatus::GsErrPanic,
                "the handle is poisoned by an internal panic in an earlier call; free it",
            )),
        }
    }
}

/// The capacity for scene `s`: all its discs, `neighbours` entries per disc, and at least the
/// cells the box needs (the grid's cells are at least a cutoff > 1 wide, so (W + 1) (H + 1)
/// bound them). The results do not depend on the capacity as long as none overflows.
fn capacity(s: &Scene<f64>, neighbours: usize) -> Result<Capacity, Failure> {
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

/// Makes a simulation of `scene` with discs placed at random without overlap (seeded by
/// `scene->seed`) with Maxwellian velocities of `scene->temperature`, and stores its handle in
/// `*out` (NULL on failure). Returns `GS_OK` or a negative `GS_ERR_*` code.
///
/// # Safety
///
/// `scene` is NULL or points to a `GsScene`; `out` is NULL or points to writable memory for one
/// pointer.
#[no_mangle]
pub unsafe extern "C" fn gs_new(scene: *const GsScene, out: *mut *mut GsSim) -> c_int {
    guard(|| {
        if out.is_null() {
            return Err(null("out"));
        }
        // SAFETY: non-null, and the caller promises it is valid for writing one pointer.
        unsafe { out.write(ptr::null_mut()) };
        // SAFETY: the caller promises `scene` is NULL or points to a GsScene.
        let scene = unsafe { scene.as_ref() }.ok_or_else(|| null("scene"))?;
        let sim = Box::into_raw(Box::new(GsSim::new(scene)?));
        // SAFETY: as above.
        unsafe { out.write(sim) };
        Ok(())
    })
}

/// The handle behind `sim`, or `GS_ERR_NULL`.
///
/// # Safety
///
/// `sim` is NULL or a live handle from `gs_new` that no other thread is using.
unsafe fn handle<'a>(sim: *mut GsSim) -> Result<&'a mut GsSim, Failure> {
    // SAFETY: the caller's contract: NULL or a live, unshared handle from `gs_new`.
    unsafe { sim.as_mut() }.ok_or_else(|| null("sim"))
}

/// Advances `sim` by `steps` time steps. Returns `GS_OK` or a negative code: `GS_ERR_CAPACITY`
/// (raise `neighbours`), `GS_ERR_NON_FINITE` or `GS_ERR_ESCAPED`; after an error the state is
/// that at the failure and the handle can still be read and freed.
///
/// # Safety
///
/// `sim` is NULL or a live handle from `gs_new` that no other thread is using.
#[no_mangle]
pub unsafe extern "C" fn gs_step(sim: *mut GsSim, steps: u64) -> c_int {
    guard(|| {
        // SAFETY: forwarded from this function's contract.
        let h = unsafe { handle(sim) }?;
        h.inner()?;
        h.busy = true;
        let inner = h.inner.as_mut().ok_or_else(|| null("sim"))?;
        let r = with_sim!(inner, s => s.run(steps));
        h.busy = false;
        r.map_err(Failure::step)
    })
}

/// The number of free discs (`scene->particles`), or 0 if `sim` is NULL.
///
/// # Safety
///
/// `sim` is NULL or a live handle from `gs_new` that no other thread is using.
#[no_mangle]
pub unsafe extern "C" fn gs_particle_count(sim: *mut GsSim) -> usize {
    let mut n = 0;
    let code = guard(|| {
        // SAFETY: forwarded from this function's contract.
        let inner = unsafe { handle(sim) }?.inner()?;
        n = with_sim!(inner, s => s.scene().particles);
        Ok(())
    });
    if code == GsStatus::GsOk.code() {
        n
    } else {
        0
    }
}

/// Copies one [x, y] pair per disc into `out` by identity: disc `id` at `out[2 id]`,
/// `out[2 id + 1]`, whatever the kernel's storage order.
///
/// # Safety
///
/// As `gs_positions`.
unsafe fn copy_out(
    sim: *mut GsSim,
    out: *mut f64,
    len: usize,
    what: &str,
    pick: fn(&granshear_kernel::dem::sim::ParticleView<'_, f64>, usize) -> [f64; 2],
) -> c_int {
    guard(|| {
        // SAFETY: forwarded from the caller's contract.
        let inner = unsafe { handle(sim) }?.inner()?;
        if out.is_null() {
            return Err(null(what));
        }
        with_sim!(inner, s => {
            let p = s.particles();
            let need = 2 * p.id.len();
            if len < need {
                return Err(Failure::new(
                    GsStatus::GsErrBuffer,
                    format!("{what} holds {len} doubles but {need} are needed (2 per disc)"),
                ));
            }
            // SAFETY: non-null, and the caller promises `len` writable doubles at `out`, of
            // which we use the first `need`; nothing else refers to the caller's memory here.
            let out = unsafe { std::slice::from_raw_parts_mut(out, need) };
            for (slot, &id) in p.id.iter().enumerate() {
                let [a, b] = pick(&p, slot);
                let id = id as usize;
                out[2 * id] = a;
                out[2 * id + 1] = b;
            }
        });
        Ok(())
    })
}

/// Copies the disc positions into `xy` by identity (disc `id` at `xy[2 id]` = x in [0, W) and
/// `xy[2 id + 1]` = y). `len` is the number of doubles at `xy`, at least 2 `gs_particle_count`.
/// Returns `GS_OK`, `GS_ERR_NULL` or `GS_ERR_BUFFER`.
///
/// # Safety
///
/// `sim` is NULL or a live handle from `gs_new` that no other thread is using; `xy` is NULL or
/// points to `len` writable doubles.
#[no_mangle]
pub unsafe extern "C" fn gs_positions(sim: *mut GsSim, xy: *mut f64, len: usize) -> c_int {
    // SAFETY: forwarded from this function's contract.
    unsafe { copy_out(sim, xy, len, "xy", |p, k| p.pos[k]) }
}

/// Copies the disc velocities into `v` by identity (disc `id` at `v[2 id]`, `v[2 id + 1]`), as
/// `gs_positions`.
///
/// # Safety
///
/// As `gs_positions`, with `v` for `xy`.
#[no_mangle]
pub unsafe extern "C" fn gs_velocities(sim: *mut GsSim, v: *mut f64, len: usize) -> c_int {
    // SAFETY: forwarded from this function's contract.
    unsafe { copy_out(sim, v, len, "v", |p, k| p.vel[k]) }
}

/// The kernel's golden state hash (over the bits of every position, velocity, spin and wall),
/// or 0 if `sim` is NULL or poisoned (with the last error set).
///
/// # Safety
///
/// `sim` is NULL or a live handle from `gs_new` that no other thread is using.
#[no_mangle]
pub unsafe extern "C" fn gs_state_hash(sim: *mut GsSim) -> u64 {
    let mut h = 0;
    guard(|| {
        // SAFETY: forwarded from this function's contract.
        let inner = unsafe { handle(sim) }?.inner()?;
        h = with_sim!(inner, s => state_hash(s));
        Ok(())
    });
    h
}

/// The simulated time, or NaN if `sim` is NULL or poisoned (with the last error set).
///
/// # Safety
///
/// `sim` is NULL or a live handle from `gs_new` that no other thread is using.
#[no_mangle]
pub unsafe extern "C" fn gs_time(sim: *mut GsSim) -> f64 {
    let mut t = f64::NAN;
    guard(|| {
        // SAFETY: forwarded from this function's contract.
        let inner = unsafe { handle(sim) }?.inner()?;
        t = with_sim!(inner, s => s.clock().time);
        Ok(())
    });
    t
}

/// Energies of the free discs.
#[repr(C)]
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct GsEnergy {
    /// sum m v^2 / 2.
    pub translational: f64,
    /// sum I omega^2 / 2 (0 for smooth discs).
    pub rotational: f64,
    /// Elastic energy stored in the contact springs (normal and tangential).
    pub contact: f64,
}

/// Stores the energies of `sim` in `*out`. Returns `GS_OK` or `GS_ERR_NULL`.
///
/// # Safety
///
/// `sim` is NULL or a live handle from `gs_new` that no other thread is using; `out` is NULL or
/// points to writable memory for one `GsEnergy`.
#[no_mangle]
pub unsafe extern "C" fn gs_energy(sim: *mut GsSim, out: *mut GsEnergy) -> c_int {
    guard(|| {
        // SAFETY: forwarded from this function's contract.
        let inner = unsafe { handle(sim) }?.inner()?;
        if out.is_null() {
            return Err(null("out"));
        }
        let e = with_sim!(inner, s => {
            let k = energies(s);
            GsEnergy {
                translational: k.translational,
                rotational: k.rotational,
                contact: s.contact_energy(),
            }
        });
        // SAFETY: non-null, and the caller promises it is valid for writing one GsEnergy.
        unsafe { out.write(e) };
        Ok(())
    })
}

/// Frees a handle from `gs_new` and its storage. NULL is ignored.
///
/// # Safety
///
/// `sim` is NULL or a live handle from `gs_new` that no other thread is using; it must not be
/// used again.
#[no_mangle]
pub unsafe extern "C" fn gs_free(sim: *mut GsSim) {
    guard(|| {
        if !sim.is_null() {
            // SAFETY: the caller passes a live handle from `gs_new`, which made it with
            // `Box::into_raw`, and gives up its use.
            drop(unsafe { Box::from_raw(sim) });
        }
        Ok(())
    });
}

/// A static, NUL-terminated description of an error code (never NULL; "unknown error code"
/// for codes this API does not define).
#[no_mangle]
pub extern "C" fn gs_error_message(code: c_int) -> *const c_char {
    let s = match GsStatus::from_code(code) {
        None => c"unknown error code",
        Some(GsStatus::GsOk) => c"success",
        Some(GsStatus::GsErrNull) => c"a required pointer is NULL",
        Some(GsStatus::GsErrBuffer) => c"an output buffer is too short",
        Some(GsStatus::GsErrParam) => c"a scene parameter is out of range",
        Some(GsStatus::GsErrCapacity) => {
            c"a capacity is too small for the scene (raise neighbours)"
        }
        Some(GsStatus::GsErrBoxTooSmall) => {
            c"the box is narrower than three cutoffs in a periodic direction"
        }
        Some(GsStatus::GsErrStepTooLarge) => {
            c"dt does not resolve the contact (tc_over_dt must be >= 10)"
        }
        Some(GsStatus::GsErrPlacement) => {
            c"the discs cannot be placed without overlap (area fraction too high)"
        }
        Some(GsStatus::GsErrNonFinite) => c"a disc's position or velocity became non-finite",
        Some(GsStatus::GsErrEscaped) => c"a disc left the region between the walls",
        Some(GsStatus::GsErrAlloc) => c"the storage could not be allocated",
        Some(GsStatus::GsErrPanic) => c"internal panic (a bug; the handle is poisoned)",
        Some(GsStatus::GsErrInternal) => c"internal error (a bug)",
    };
    s.as_ptr()
}

/// Copies the message of the last failed call on this thread (more specific than
/// `gs_error_message`; empty if none failed) into `buf` as a NUL-terminated string truncated to
/// `len - 1` bytes, like snprintf. Returns the message's full length in bytes (without the
/// NUL); `buf` may be NULL when `len` is 0, to ask for the length.
///
/// # Safety
///
/// `buf` is NULL or points to `len` writable bytes.
#[no_mangle]
pub unsafe extern "C" fn gs_last_error_message(buf: *mut c_char, len: usize) -> usize {
    let mut full = 0;
    guard(|| {
        LAST_ERROR.with(|m| {
            let m = m.borrow();
            full = m.len();
            if buf.is_null() || len == 0 {
                return;
            }
            let n = full.min(len - 1);
            // SAFETY: non-null, and the caller promises `len` writable bytes at `buf`; we write
            // n + 1 <= len of them from our own string, which does not overlap the caller's.
            unsafe {
                ptr::copy_nonoverlapping(m.as_ptr().cast::<c_char>(), buf, n);
                buf.add(n).write(0);
            }
        });
        Ok(())
    });
    full
}

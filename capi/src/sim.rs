//! The simulation handle [`GsSim`] (the kernel's `Sim` and the buffers it borrows, see the
//! crate doc) and the entry points that make, step, read and free it.

use std::ffi::c_int;
use std::ptr;

use granshear_kernel::dem::observe::{energies, state_hash};
use granshear_kernel::dem::{Frictional, Model, Scene, Sim, Smooth};
use granshear_kernel::rng::Rng;

use crate::error::{guard, null, Failure, GsStatus};
use crate::scene::{capacity, GsScene, GS_FRICTIONAL};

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

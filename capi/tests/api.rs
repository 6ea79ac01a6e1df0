//! The C API called from Rust as C would: the golden hash, identity order, the kernel's results
//! through the handle, and every NULL-pointer, short-buffer and bad-parameter error.

use std::ffi::{c_int, CStr};
use std::ptr;

use granshear_capi::*;
use granshear_kernel::dem::observe::state_hash;
use granshear_kernel::dem::{Boundary, Capacity, Integrator, Scene, Sim, Smooth};
use granshear_kernel::rng::Rng;

const OK: c_int = GsStatus::GsOk.code();

fn thesis() -> GsScene {
    let mut s = std::mem::MaybeUninit::<GsScene>::uninit();
    // SAFETY: a valid pointer to one GsScene; gs_scene_thesis initialises it on success.
    assert_eq!(unsafe { gs_scene_thesis(s.as_mut_ptr()) }, OK);
    // SAFETY: initialised by the successful call above.
    unsafe { s.assume_init() }
}

/// The golden scene of tests/golden.rs (300 discs in 50 x 50).
fn golden_scene() -> GsScene {
    let mut s = thesis();
    s.particles = 300;
    s.width = 50.0;
    s.height = 50.0;
    s
}

/// A handle for `scene`, or the error code.
fn new(scene: &GsScene) -> Result<*mut GsSim, c_int> {
    let mut sim = ptr::null_mut();
    // SAFETY: valid pointers to a scene and to a pointer.
    match unsafe { gs_new(scene, &mut sim) } {
        OK => Ok(sim),
        code => {
            assert!(sim.is_null(), "gs_new left a handle after failing");
            Err(code)
        }
    }
}

fn last_error() -> String {
    // SAFETY: NULL with length 0 asks for the length only.
    let len = unsafe { gs_last_error_message(ptr::null_mut(), 0) };
    let mut buf = vec![0u8; len + 1];
    // SAFETY: `buf` holds len + 1 writable bytes.
    let full = unsafe { gs_last_error_message(buf.as_mut_ptr().cast(), buf.len()) };
    assert_eq!(full, len);
    CStr::from_bytes_with_nul(&buf)
        .unwrap()
        .to_str()
        .unwrap()
        .to_owned()
}

fn positions(sim: *mut GsSim) -> Vec<f64> {
    // SAFETY: a live handle.
    let n = unsafe { gs_particle_count(sim) };
    let mut xy = vec![f64::NAN; 2 * n];
    // SAFETY: a live handle and 2 n writable doubles.
    assert_eq!(unsafe { gs_positions(sim, xy.as_mut_ptr(), xy.len()) }, OK);
    xy
}

#[test]
fn the_golden_scene_gives_the_golden_hash() {
    let sim = new(&golden_scene()).unwrap();
    // SAFETY: a live handle, used by this thread only, freed once at the end.
    unsafe {
        assert_eq!(gs_step(sim, 2000), OK);
        assert_eq!(gs_state_hash(sim), 0x20db_8d11_81ac_029d);
        let t = gs_time(sim);
        let dt = Scene::<f64>::thesis().dt;
        assert!((t - 2000.0 * dt).abs() < 1e-9, "time {t}");
        gs_free(sim);
    }
}

#[test]
fn the_thesis_time_step_is_bit_identical_to_the_kernels() {
    let k = Scene::<f64>::thesis();
    assert_eq!(k.contact_time() / thesis().tc_over_dt, k.dt);
}

/// Smooth discs, velocity Verlet, Lees-Edwards: the handle's results equal the kernel's run
/// directly (with another capacity), and the copies come out by identity.
#[test]
fn a_smooth_lees_edwards_run_matches_the_kernel_by_identity() {
    let mut g = golden_scene();
    g.model = GS_SMOOTH;
    g.integrator = GS_VV;
    g.boundary = GS_LEES_EDWARDS;
    g.speed = 0.5;
    g.seed = 11;
    g.temperature = 2.0;
    let sim = new(&g).unwrap();
    // SAFETY: a live handle.
    assert_eq!(unsafe { gs_step(sim, 500) }, OK);

    let mut scene = Scene::<f64>::thesis();
    scene.particles = 300;
    scene.width = 50.0;
    scene.height = 50.0;
    scene.integrator = Integrator::VelocityVerlet;
    scene.boundary = Boundary::LeesEdwards { speed: 0.5 };
    let cap = Capacity::new(300, 24, 4000);
    let size = cap.storage::<Smooth>();
    let (mut reals, mut indices) = (vec![0.0; size.reals], vec![0; size.indices]);
    let mut k = Sim::<f64, Smooth>::new(&scene, &cap, &mut reals, &mut indices).unwrap();
    k.randomize(&mut Rng::new(11), 2.0).unwrap();
    k.run(500).unwrap();

    // SAFETY: a live handle.
    assert_eq!(unsafe { gs_state_hash(sim) }, state_hash(&k));
    let xy = positions(sim);
    let mut v = vec![0.0; xy.len()];
    // SAFETY: a live handle and enough writable doubles.
    assert_eq!(unsafe { gs_velocities(sim, v.as_mut_ptr(), v.len()) }, OK);
    let p = k.particles();
    assert!(
        p.id.iter()
            .enumerate()
            .any(|(slot, &id)| slot != id as usize),
        "the storage order should be permuted after rebuilds"
    );
    for (slot, &id) in p.id.iter().enumerate() {
        let id = id as usize;
        assert_eq!(
            [xy[2 * id], xy[2 * id + 1]],
            p.pos[slot],
            "position of {id}"
        );
        assert_eq!([v[2 * id], v[2 * id + 1]], p.vel[slot], "velocity of {id}");
    }
    let mut e = GsEnergy::default();
    // SAFETY: a live handle and a valid GsEnergy.
    assert_eq!(unsafe { gs_energy(sim, &mut e) }, OK);
    let ke = granshear_kernel::dem::observe::energies(&k);
    assert_eq!(e.translational, ke.translational);
    assert_eq!(e.rotational, 0.0);
    assert_eq!(e.contact, k.contact_energy());
    // SAFETY: a live handle, freed once.
    unsafe { gs_free(sim) };
}

#[test]
fn null_pointers_are_errors() {
    let null = GsStatus::GsErrNull.code();
    let scene = golden_scene();
    let mut out = ptr::null_mut();
    let mut xy = [0.0; 4];
    let mut e = GsEnergy::default();
    // SAFETY: every pointer is NULL or valid; the functions must reject the NULLs.
    unsafe {
        assert_eq!(gs_scene_thesis(ptr::null_mut()), null);
        assert_eq!(gs_new(ptr::null(), &mut out), null);
        assert!(last_error().contains("scene is NULL"), "{}", last_error());
        assert_eq!(gs_new(&scene, ptr::null_mut()), null);
        assert_eq!(gs_step(ptr::null_mut(), 1), null);
        assert_eq!(gs_particle_count(ptr::null_mut()), 0);
        assert_eq!(gs_positions(ptr::null_mut(), xy.as_mut_ptr(), 4), null);
        assert_eq!(gs_velocities(ptr::null_mut(), xy.as_mut_ptr(), 4), null);
        assert_eq!(gs_state_hash(ptr::null_mut()), 0);
        assert!(gs_time(ptr::null_mut()).is_nan());
        assert_eq!(gs_energy(ptr::null_mut(), &mut e), null);
        gs_free(ptr::null_mut());

        let mut small = golden_scene();
        small.particles = 2;
        let sim = new(&small).unwrap();
        assert_eq!(gs_positions(sim, ptr::null_mut(), 4), null);
        assert_eq!(gs_velocities(sim, ptr::null_mut(), 4), null);
        assert_eq!(gs_energy(sim, ptr::null_mut()), null);
        assert!(last_error().contains("out is NULL"));
        gs_free(sim);
    }
}

#[test]
fn short_buffers_are_errors_and_leave_them_untouched() {
    let mut s = golden_scene();
    s.particles = 5;
    let sim = new(&s).unwrap();
    let mut xy = [-7.0; 9];
    // SAFETY: a live handle; `xy` holds 9 doubles, one short of 2 x 5.
    unsafe {
        assert_eq!(gs_particle_count(sim), 5);
        assert_eq!(
            gs_positions(sim, xy.as_mut_ptr(), 9),
            GsStatus::GsErrBuffer.code()
        );
        assert_eq!(
            last_error(),
            "xy holds 9 doubles but 10 are needed (2 per disc)"
        );
        assert_eq!(
            gs_velocities(sim, xy.as_mut_ptr(), 0),
            GsStatus::GsErrBuffer.code()
        );
        assert!(xy.iter().all(|&x| x == -7.0));
        gs_free(sim);
    }
}

#[test]
fn the_last_error_message_truncates_like_snprintf() {
    let mut s = golden_scene();
    s.boundary = 9;
    assert_eq!(new(&s), Err(GsStatus::GsErrParam.code()));
    assert_eq!(last_error(), "unknown boundary 9");
    let mut buf = [b'x'; 8];
    // SAFETY: `buf` holds 8 writable bytes.
    let full = unsafe { gs_last_error_message(buf.as_mut_ptr().cast(), buf.len()) };
    assert_eq!(full, "unknown boundary 9".len());
    assert_eq!(&buf, b"unknown\0");
}

#[test]
fn bad_scenes_give_their_codes() {
    let code = |f: fn(&mut GsScene)| {
        let mut s = golden_scene();
        f(&mut s);
        new(&s).map(|sim| {
            // SAFETY: a live handle, freed once.
            unsafe { gs_free(sim) }
        })
    };
    let param = Err(GsStatus::GsErrParam.code());
    assert_eq!(code(|s| s.model = 2), param);
    assert_eq!(code(|s| s.integrator = -1), param);
    assert_eq!(code(|s| s.tc_over_dt = 0.0), param);
    assert_eq!(code(|s| s.tc_over_dt = f64::NAN), param);
    assert_eq!(code(|s| s.neighbours = 0), param);
    assert_eq!(code(|s| s.neighbours = GS_MAX_NEIGHBOURS + 1), param);
    assert_eq!(code(|s| s.temperature = -1.0), param);
    assert_eq!(code(|s| s.width = -1.0), param);
    assert_eq!(code(|s| s.skin = 0.0), param);
    assert_eq!(code(|s| s.speed = -1.0), param);
    assert_eq!(
        code(|s| s.tc_over_dt = 5.0),
        Err(GsStatus::GsErrStepTooLarge.code())
    );
    assert_eq!(
        code(|s| {
            s.boundary = GS_LEES_EDWARDS;
            s.height = 2.0;
        }),
        Err(GsStatus::GsErrBoxTooSmall.code())
    );
    assert_eq!(
        code(|s| s.particles = 3000),
        Err(GsStatus::GsErrPlacement.code())
    );
    assert_eq!(
        code(|s| {
            s.width = 1e300;
            s.height = 1e300;
        }),
        Err(GsStatus::GsErrCapacity.code())
    );
    assert!(last_error().contains("too large"));
    assert_eq!(
        code(|s| s.particles = usize::MAX / 4),
        Err(GsStatus::GsErrCapacity.code())
    );
    assert_eq!(code(|s| s.model = GS_SMOOTH), Ok(()));
}

/// A dense gas with one neighbour-list entry per disc overflows at the first rebuild: the step
/// reports the capacity, and the handle can still be read and freed.
#[test]
fn a_neighbour_overflow_is_a_step_error() {
    let mut s = golden_scene();
    s.particles = 1200;
    s.neighbours = 1;
    let sim = new(&s).unwrap();
    // SAFETY: a live handle, freed once.
    unsafe {
        assert_eq!(gs_step(sim, 10), GsStatus::GsErrCapacity.code());
        assert!(last_error().contains("raise the neighbour capacity"));
        assert_eq!(positions(sim).len(), 2400);
        gs_free(sim);
    }
}

#[test]
fn every_code_has_a_static_message() {
    for code in -20..=5 {
        let m = gs_error_message(code);
        assert!(!m.is_null());
        // SAFETY: gs_error_message returns a static NUL-terminated string.
        let m = unsafe { CStr::from_ptr(m) }.to_str().unwrap();
        match GsStatus::from_code(code) {
            Some(_) => assert_ne!(m, "unknown error code", "code {code}"),
            None => assert_eq!(m, "unknown error code", "code {code}"),
        }
    }
}

//! The page's interface, natively: the live cell stepped in uneven chunks (through
//! `Sim::resume` between them) ends in the state of one uninterrupted golden run, its profile
//! counts every disc, the restitution control inverts (3.26), and bad parameters give a status,
//! never a panic.

use granshear_web::golden::{self, Case};
use granshear_web::live::{self, Status, BINS, CASE};

#[test]
fn the_live_cell_in_chunks_equals_the_uninterrupted_golden_run() {
    assert_eq!(live::live_golden(), Status::Ok as u32);
    // Uneven chunks, summing to the golden run's 2,000 steps.
    for chunk in [1, 7, 500, 1, 1491] {
        assert_eq!(live::live_run(chunk), Status::Ok as u32);
    }
    assert_eq!(live::live_steps(), CASE.steps() as f64);
    let uninterrupted = golden::hash(Case::FrictionalAb2Walls).expect("the golden run");
    assert_eq!(live::live_hash(), uninterrupted);
}

#[test]
fn the_profile_counts_every_disc_and_the_frame_lies_in_the_cell() {
    assert_eq!(live::live_golden(), Status::Ok as u32);
    // One complete window: 100 snapshots, one every 10 steps.
    assert_eq!(live::live_run(1000), Status::Ok as u32);
    let (w, h, n) = (
        live::live_width(),
        live::live_height(),
        live::live_discs() as usize,
    );
    // SAFETY: live_nu points to BINS f64 of the live cell, untouched until the next call.
    let nu = unsafe { std::slice::from_raw_parts(live::live_nu(), BINS) };
    // Every disc centre lies between the walls, so the slabs' mean area fraction is the cell's,
    // N (pi/4) / (W H), up to round-off in the sums of 100 snapshots.
    let mean = nu.iter().sum::<f64>() / BINS as f64;
    let cell = n as f64 * std::f64::consts::FRAC_PI_4 / (w * h);
    assert!(
        (mean - cell).abs() < 1e-12 * cell,
        "mean nu {mean} vs {cell}"
    );
    let walls = live::live_wall_discs() as usize;
    // SAFETY: live_frame points to 3 n + 2 walls f64 of the live cell, as above.
    let frame = unsafe { std::slice::from_raw_parts(live::live_frame(), 3 * n + 2 * walls) };
    for d in frame[..3 * n].chunks_exact(3) {
        assert!(
            (0.0..w).contains(&d[0]) && d[1].abs() <= h / 2.0,
            "disc at {d:?}"
        );
    }
    // The wall discs sit on their walls, at y = -H/2 and +H/2.
    for d in frame[3 * n..].chunks_exact(2) {
        assert_eq!(d[1].abs(), h / 2.0, "wall disc at {d:?}");
    }
}

#[test]
fn the_restitution_control_gives_back_the_thesis_dashpot() {
    // e of eta_n = 3 (k_n = 3000, M = 1/2), and eta_n from that e by the closed-form inverse:
    // both are a handful of libm operations, so they agree to round-off.
    let e = live::thesis_restitution();
    assert!((e - 0.8853567).abs() < 1e-6, "e = {e}");
    let scene = live::custom_scene(1.0, e, 0.2).expect("a valid scene");
    assert!(
        (scene.contact.eta_n - 3.0).abs() < 1e-12,
        "{}",
        scene.contact.eta_n
    );
    assert_eq!(scene.contact.eta_t, scene.contact.eta_n / 2.0);
    assert!((scene.dt * 50.0 - scene.contact_time()).abs() < 1e-15);
}

#[test]
fn bad_parameters_give_a_status_and_no_cell() {
    let bad_e = Status::BadRestitution as u32;
    let bad_scene = Status::BadScene as u32;
    for (speed, e, mu, want) in [
        (1.0, 1.5, 0.2, bad_e),
        (1.0, 0.0, 0.2, bad_e),
        (1.0, f64::NAN, 0.2, bad_e),
        (-1.0, 0.9, 0.2, bad_scene),
        (f64::NAN, 0.9, 0.2, bad_scene),
        (1.0, 0.9, -0.1, bad_scene),
        (1.0, 0.9, f64::INFINITY, bad_scene),
    ] {
        assert_eq!(live::live_custom(speed, e, mu), want, "{speed} {e} {mu}");
        assert_eq!(live::live_run(10), Status::NoCell as u32);
        assert_eq!((live::live_hash(), live::live_discs()), (0, 0));
        assert!(live::live_frame().is_null());
    }
    assert_eq!(live::live_custom(2.0, 0.7, 0.5), Status::Ok as u32);
    assert_eq!(live::live_run(100), Status::Ok as u32);
}

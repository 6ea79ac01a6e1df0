//! Contacts across the periodic seam (x = 0 = W) and the Lees-Edwards seam (y = +-Delta/2) give
//! the same forces, torques and histories as the same pair in the middle of the box: an oblique,
//! spinning frictional contact is followed for 80 steps (approach, first touch, the contact with
//! its tangential history) in both places and its relative motion compared; any difference in
//! force, torque or history would show in the relative velocity or the spins.

use granshear_kernel::dem::{Boundary, Frictional, Scene, Sim, WallParams};
use granshear_tests::{periodic_box, slot, storage_for};

/// Relative position, relative velocity and both spins of discs 0 and 1 (minimum image,
/// computed independently of the kernel's image code).
fn relative(sim: &Sim<'_, f64, Frictional>, du_image: f64) -> [f64; 6] {
    let p = sim.particles();
    let (w, h) = (sim.scene().width, sim.scene().height);
    let off = sim.clock().seam_offset;
    let (a, b) = (slot(&p, 0), slot(&p, 1));
    let mut dx = p.pos[a][0] - p.pos[b][0];
    let mut dy = p.pos[a][1] - p.pos[b][1];
    let mut dvx = p.vel[a][0] - p.vel[b][0];
    if dy > h / 2.0 {
        dy -= h;
        dx -= off;
        dvx -= du_image;
    } else if dy < -h / 2.0 {
        dy += h;
        dx += off;
        dvx += du_image;
    }
    dx -= w * (dx / w).round();
    [dx, dy, dvx, p.vel[a][1] - p.vel[b][1], p.spin[a], p.spin[b]]
}

/// Runs the pair placed at `a` and `a + d` for 80 steps and returns its relative trajectory.
fn trajectory(scene: &Scene<f64>, a: (f64, f64), d: (f64, f64), dvx_image: f64) -> Vec<[f64; 6]> {
    let mut st = storage_for::<Frictional>(scene, 8);
    let mut sim =
        Sim::<f64, Frictional>::new(scene, &st.cap, &mut st.reals, &mut st.indices).unwrap();
    // Disc 0 at a, disc 1 at a - d (d = x_0 - x_1 = (0.3, 1.02), oblique), approaching and
    // spinning.
    sim.set_particle(0, a, (0.1, -0.8), 3.0);
    sim.set_particle(1, (a.0 - d.0, a.1 - d.1), (-0.2 + dvx_image, 0.4), -1.0);
    (0..80)
        .map(|_| {
            sim.step().unwrap();
            relative(&sim, scene.boundary_image_speed())
        })
        .collect()
}

trait ImageSpeed {
    fn boundary_image_speed(&self) -> f64;
}

impl ImageSpeed for Scene<f64> {
    fn boundary_image_speed(&self) -> f64 {
        match self.boundary {
            Boundary::LeesEdwards { speed } => 2.0 * speed,
            _ => 0.0,
        }
    }
}

fn assert_same(seam: &[[f64; 6]], middle: &[[f64; 6]]) {
    // The two runs differ only by the round-off of the image shift (|x| ~ 100, eps ~ 2e-16,
    // amplified by the stiff contact over 80 steps): 1e-9 is generous for round-off and far
    // below any physical difference (the relative velocity changes by O(1) in the contact).
    let touched = seam.iter().any(|r| (r[0].hypot(r[1])) < 1.0);
    assert!(touched, "the pair never touched");
    for (k, (a, b)) in seam.iter().zip(middle).enumerate() {
        for c in 0..6 {
            assert!(
                (a[c] - b[c]).abs() < 1e-9,
                "step {k}, component {c}: {a:?} vs {b:?}"
            );
        }
    }
}

#[test]
fn contact_across_the_periodic_x_seam_matches_the_middle() {
    let mut scene = Scene::<f64>::thesis();
    scene.particles = 2;
    scene.width = 20.0;
    scene.height = 20.0;
    scene.boundary = Boundary::Walls(WallParams::thesis());
    let d = (0.3, 1.02);
    let seam = trajectory(&scene, (0.1, 0.0), d, 0.0);
    let middle = trajectory(&scene, (10.1, 0.0), d, 0.0);
    assert_same(&seam, &middle);
}

#[test]
fn contact_across_the_lees_edwards_seam_matches_the_middle() {
    let mut scene = periodic_box(20.0, 2);
    scene.boundary = Boundary::LeesEdwards { speed: 1.0 };
    // Disc 0 just above the lower edge, disc 1 "below" it, i.e. just under the upper edge: its
    // image one period down is shifted by the seam offset and moves at -2 relative to it.
    // The seam offset is 0 at t = 0, so the image sits directly below.
    let d = (0.3, 1.02);
    let seam = {
        let mut st = storage_for::<Frictional>(&scene, 8);
        let mut sim =
            Sim::<f64, Frictional>::new(&scene, &st.cap, &mut st.reals, &mut st.indices).unwrap();
        sim.set_particle(0, (5.0, -9.6), (0.1, -0.8), 3.0);
        // x_1 = x_0 - d in the image below; the disc itself is one period up and moves 2 faster.
        sim.set_particle(1, (5.0 - d.0, -9.6 - d.1 + 20.0), (-0.2 + 2.0, 0.4), -1.0);
        (0..80)
            .map(|_| {
                sim.step().unwrap();
                relative(&sim, 2.0)
            })
            .collect::<Vec<_>>()
    };
    let middle = trajectory(&scene, (5.0, 0.5), d, 0.0);
    assert_same(&seam, &middle);
}

/// A touching pair whose storage order flips at a rebuild (the upper disc crosses the periodic
/// y seam into the lowest row of cells while the lower one is still in the highest: the cell
/// order puts the upper disc first after the rebuild) keeps its tangential history: the
/// collision, drifting up at 5 through the seam, is the same collision drifting in the middle.
#[test]
fn a_contact_whose_order_flips_at_a_rebuild_keeps_its_history() {
    let scene = periodic_box(20.0, 2);
    let d = (0.3, 1.02);
    let drift = 5.0;
    let run = |a: (f64, f64)| {
        let mut st = storage_for::<Frictional>(&scene, 8);
        let mut sim =
            Sim::<f64, Frictional>::new(&scene, &st.cap, &mut st.reals, &mut st.indices).unwrap();
        sim.set_particle(0, a, (0.1, -0.8 + drift), 3.0);
        sim.set_particle(1, (a.0 - d.0, a.1 - d.1), (-0.2, 0.4 + drift), -1.0);
        (0..200)
            .map(|_| {
                sim.step().unwrap();
                relative(&sim, 0.0)
            })
            .collect::<Vec<_>>()
    };
    let seam = run((5.0, 10.0 - 0.3));
    let middle = run((5.0, 0.0));
    assert_same(&seam, &middle);
}

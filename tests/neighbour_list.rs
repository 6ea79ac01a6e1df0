//! The neighbour list misses no contact: the elastic energy the kernel sums over its listed
//! touching pairs (`Sim::contact_energy`) equals the same energy summed over every pair of discs
//! by brute force, with a minimum image computed here independently of the kernel's, in dense
//! sheared scenes with walls and with Lees-Edwards seams, across many rebuilds. A missed pair
//! would leave out its k_n delta^2 / 2 (>= 1e-6 for any overlap above 2e-5); the two sums differ
//! only by rounding (~1e-14 relative).

use granshear_kernel::dem::{Boundary, Scene, Sim, Smooth, WallParams};
use granshear_kernel::rng::Rng;
use granshear_tests::storage_for;

/// sum over all touching pairs (free-free and free-wall) of k_n delta^2 / 2.
fn brute_force_energy(sim: &Sim<'_, f64, Smooth>) -> f64 {
    let scene = sim.scene();
    let (w, h, sigma, k_n) = (
        scene.width,
        scene.height,
        scene.contact.diameter,
        scene.contact.k_n,
    );
    let periodic_y = matches!(scene.boundary, Boundary::LeesEdwards { .. });
    let off = sim.clock().seam_offset;
    let p = sim.particles();
    let (walls, _) = sim.wall_discs();
    let touch = |a: [f64; 2], b: [f64; 2]| {
        let (mut dx, mut dy) = (a[0] - b[0], a[1] - b[1]);
        if periodic_y && dy > h / 2.0 {
            dy -= h;
            dx -= off;
        } else if periodic_y && dy < -h / 2.0 {
            dy += h;
            dx += off;
        }
        dx -= w * (dx / w).round();
        let r = (dx * dx + dy * dy).sqrt();
        if r < sigma {
            0.5 * k_n * (sigma - r).powi(2)
        } else {
            0.0
        }
    };
    let mut e = 0.0;
    for (i, &a) in p.pos.iter().enumerate() {
        for &b in &p.pos[i + 1..] {
            e += touch(a, b);
        }
        for &b in walls {
            e += touch(a, b);
        }
    }
    e
}

fn dense_scene(boundary: Boundary<f64>) -> Scene<f64> {
    let mut s = Scene::thesis();
    s.width = 24.0;
    s.height = 24.0;
    s.particles = 200; // nu ~ 0.27
    s.boundary = boundary;
    s
}

fn check(scene: &Scene<f64>) {
    let mut st = storage_for::<Smooth>(scene, 16);
    let mut sim = Sim::<f64, Smooth>::new(scene, &st.cap, &mut st.reals, &mut st.indices).unwrap();
    sim.randomize(&mut Rng::new(7), 4.0).unwrap();
    let mut touching_checks = 0;
    for _ in 0..40 {
        sim.run(50).unwrap();
        let (listed, brute) = (sim.contact_energy(), brute_force_energy(&sim));
        assert!(
            (listed - brute).abs() <= 1e-12 * brute.max(1e-300),
            "step {}: listed pairs {listed:e}, all pairs {brute:e}",
            sim.clock().steps
        );
        if brute > 0.0 {
            touching_checks += 1;
        }
    }
    assert!(sim.clock().rebuilds > 10, "too few rebuilds to test");
    assert!(touching_checks > 30, "too few states with contacts");
}

#[test]
fn no_contact_is_missed_with_walls() {
    let mut walls = WallParams::thesis();
    walls.speed = 3.0;
    check(&dense_scene(Boundary::Walls(walls)));
}

#[test]
fn no_contact_is_missed_across_lees_edwards_seams() {
    check(&dense_scene(Boundary::LeesEdwards { speed: 3.0 }));
}

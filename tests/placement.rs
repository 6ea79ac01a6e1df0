//! `Sim::randomize` compares a candidate position only with the discs in its 3 x 3 cells; the
//! decisions must be those of comparing with every placed disc. A skin below 1e-6 sigma takes
//! the comparison with every disc, so the same seed must give the same positions for that skin
//! and for list cells of other sizes, with walls and across a Lees-Edwards seam; and no two
//! discs may overlap.

use granshear_kernel::dem::{Boundary, Frictional, Scene, Sim};
use granshear_kernel::rng::Rng;
use granshear_tests::storage_for;

fn positions(scene: &Scene<f64>) -> Vec<[f64; 2]> {
    let mut st = storage_for::<Frictional>(scene, 32);
    let mut sim =
        Sim::<f64, Frictional>::new(scene, &st.cap, &mut st.reals, &mut st.indices).unwrap();
    sim.randomize(&mut Rng::new(11), 1.0).unwrap();
    let view = sim.particles();
    let mut out = vec![[0.0; 2]; view.pos.len()];
    for (&id, &p) in view.id.iter().zip(view.pos) {
        out[id as usize] = p;
    }
    out
}

fn check(boundary: Boundary<f64>) {
    let mut s = Scene::<f64>::thesis();
    // Dense (area fraction 0.5): many candidates are rejected, near the seams too.
    s.particles = 1000;
    s.width = 40.0;
    s.height = 40.0;
    s.boundary = boundary;
    s.skin = 1e-7;
    let every_disc = positions(&s);
    for skin in [0.25, 2.0] {
        s.skin = skin;
        assert_eq!(positions(&s), every_disc, "skin {skin}");
    }
    let lx = s.width;
    for (i, a) in every_disc.iter().enumerate() {
        for b in &every_disc[i + 1..] {
            let dx = (a[0] - b[0]) - lx * ((a[0] - b[0]) / lx).round();
            let dy = a[1] - b[1];
            let dy = match boundary {
                Boundary::LeesEdwards { .. } => dy - s.height * (dy / s.height).round(),
                Boundary::Walls(_) => dy,
            };
            assert!(
                dx * dx + dy * dy >= 1.0 - 1e-12,
                "overlap of {a:?} and {b:?}"
            );
        }
    }
}

#[test]
fn walls_same_positions_as_comparing_with_every_disc() {
    check(Scene::<f64>::thesis().boundary);
}

#[test]
fn lees_edwards_same_positions_as_comparing_with_every_disc() {
    check(Boundary::LeesEdwards { speed: 1.0 });
}

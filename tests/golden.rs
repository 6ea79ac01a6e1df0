//! Golden outputs: the state of small seeded scenes after a fixed number of steps, hashed over
//! the bits of every position, velocity, spin and wall, is pinned here. CI runs this file in
//! debug and in release, and cross-compiled for aarch64 under qemu-user: the hashes must agree,
//! and must not change unless the physics or the summation order changes deliberately. If it
//! does, rerun with `--nocapture`, check the change is intended, and replace the constant with
//! the printed hash (say why in the commit).
//!
//! The scenes are in `golden/scenes.rs`, shared with the wasm build (`web/`). Scripts read the
//! pinned constants from this file by test name (`tests/golden-hash.sh`), so keep each hash
//! literal in its test function.

#[allow(dead_code)] // Case::ALL is for the wasm build
#[path = "golden/scenes.rs"]
mod scenes;

use scenes::Case;

/// Runs `case` in buffers of the size it needs and prints its hash.
fn golden_hash(case: Case) -> u64 {
    let size = scenes::storage(case);
    let mut reals = vec![0.0; size.reals];
    let mut indices = vec![0; size.indices];
    let h = scenes::run(case, &mut reals, &mut indices)
        .unwrap_or_else(|e| panic!("{}: {e:?}", case.name()));
    println!("{}: {h:#018x}", case.name());
    h
}

/// 300 discs in a 50 x 50 shear cell (area fraction 0.094, the thesis's parameters), seed 2006,
/// temperature 1, 2,000 steps of t_c/50.
#[test]
fn frictional_ab2_walls() {
    assert_eq!(golden_hash(Case::FrictionalAb2Walls), 0x20db_8d11_81ac_029d);
}

#[test]
fn frictional_vv_lees_edwards() {
    assert_eq!(
        golden_hash(Case::FrictionalVvLeesEdwards),
        0x5a7f_95c4_016f_37c8
    );
}

#[test]
fn smooth_ab2_walls() {
    assert_eq!(golden_hash(Case::SmoothAb2Walls), 0x5506_18c9_ddce_8e18);
}

/// Seven discs in a compressed hexagonal patch, 300 steps: pins the summation order of a disc's
/// several contacts.
#[test]
fn frictional_ab2_compressed_patch() {
    assert_eq!(
        golden_hash(Case::FrictionalAb2CompressedPatch),
        0x644d_b059_f277_36b7
    );
}

/// The patch's ring, pinned as bits in `golden/scenes.rs`, is what its comment says: within a
/// few ulp (libms differ by about one) of (10 + 0.95 cos a, 0.95 sin a), a = k pi/3, with cos
/// and sin from the `libm` crate (the kernel's, the same bits on every platform), not the
/// platform's.
#[test]
fn patch_ring_is_the_hexagon() {
    for (k, &(x, y)) in scenes::PATCH_RING.iter().enumerate() {
        let a = std::f64::consts::FRAC_PI_3 * k as f64;
        let (x, y) = (f64::from_bits(x), f64::from_bits(y));
        assert!(
            (x - (10.0 + 0.95 * libm::cos(a))).abs() < 1e-14,
            "disc {k}: x = {x}"
        );
        assert!((y - 0.95 * libm::sin(a)).abs() < 1e-14, "disc {k}: y = {y}");
    }
}

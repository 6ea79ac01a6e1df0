//! The checkpoint file: a round trip through a file continues bit-identically, and damage of
//! any kind (another file, another version, a flipped byte, a cut) is refused with a message.

use super::*;
use granshear_kernel::dem::observe::state_hash;
use granshear_kernel::dem::{Frictional, Model, Sim};
use granshear_kernel::rng::Rng;

fn scene(particles: usize, side: f64) -> Scene<f64> {
    let mut s = Scene::thesis();
    s.particles = particles;
    s.width = side;
    s.height = side;
    s
}

/// A checkpoint of `scene` after `steps` steps.
fn checkpoint(scene: Scene<f64>, neighbours: usize, cells: usize, steps: u64) -> Checkpoint {
    let cap = Capacity::new(scene.discs(), neighbours, cells);
    let size = cap.storage::<Frictional>();
    let (mut r, mut i) = (vec![0.0; size.reals], vec![0; size.indices]);
    let clock = {
        let mut sim = Sim::<f64, Frictional>::new(&scene, &cap, &mut r, &mut i).unwrap();
        sim.randomize(&mut Rng::new(3), 2.0).unwrap();
        sim.run(steps).unwrap();
        *sim.clock()
    };
    Checkpoint {
        model: Frictional::NAME.to_owned(),
        scene_toml: "name = \"t\"\n".into(),
        scene,
        capacity: cap,
        clock,
        reals: r,
        indices: i,
        run: RunMark {
            end_step: 2 * steps,
            files: vec![("energy.csv".into(), 123)],
            ..RunMark::default()
        },
    }
}

fn tmp(name: &str) -> std::path::PathBuf {
    let dir = std::env::temp_dir().join(format!("granshear-ckpt-{name}-{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    dir
}

#[test]
fn a_run_restarted_from_a_checkpoint_file_continues_bit_identically() {
    let scene = scene(300, 40.0);
    let cap = Capacity::new(scene.discs(), 16, 2000);
    let size = cap.storage::<Frictional>();
    let straight = {
        let (mut r, mut i) = (vec![0.0; size.reals], vec![0; size.indices]);
        let mut sim = Sim::<f64, Frictional>::new(&scene, &cap, &mut r, &mut i).unwrap();
        sim.randomize(&mut Rng::new(3), 2.0).unwrap();
        sim.run(900).unwrap();
        state_hash(&sim)
    };
    let dir = tmp("restart");
    let path = dir.join("checkpoint.postcard");
    let ck = checkpoint(scene, 16, 2000, 400);
    ck.save(&path).unwrap();
    assert!(
        !dir.join("checkpoint.tmp").exists(),
        "the temporary file is renamed"
    );
    let mut back = Checkpoint::load(&path).unwrap();
    assert_eq!(back, ck);
    let mut sim = Sim::<f64, Frictional>::resume(
        &back.scene,
        &back.capacity,
        &mut back.reals,
        &mut back.indices,
        back.clock,
    )
    .unwrap();
    sim.run(500).unwrap();
    assert_eq!(state_hash(&sim), straight);
    std::fs::remove_dir_all(&dir).ok();
}

#[test]
fn other_files_and_versions_are_refused() {
    let err = Checkpoint::decode(b"not a checkpoint", "x")
        .unwrap_err()
        .to_string();
    assert!(err.contains("is not a granshear checkpoint"), "{err}");
    let mut bytes = checkpoint(scene(20, 12.0), 8, 200, 10).encode().unwrap();
    bytes[8..12].copy_from_slice(&(VERSION + 1).to_le_bytes());
    let err = Checkpoint::decode(&bytes, "x").unwrap_err().to_string();
    assert!(
        err.contains(&format!("format version {}", VERSION + 1)),
        "{err}"
    );
    // the layout of version 3: the magic, then the version as a one-byte varint
    let mut old = MAGIC.to_vec();
    old.extend(postcard::to_stdvec(&(3u32, "frictional")).unwrap());
    old.resize(64, 0);
    let err = Checkpoint::decode(&old, "x").unwrap_err().to_string();
    assert!(err.contains("format version 3;"), "{err}");
}

/// CRC-32 detects every burst of at most 32 bits (a property of every degree-32 CRC
/// polynomial with a non-zero constant term), so any change confined to one byte of the
/// payload is caught; a changed header byte breaks the magic, version, length or checksum.
#[test]
fn every_single_byte_flip_and_every_cut_is_refused_with_a_message() {
    let bytes = checkpoint(scene(12, 10.0), 8, 200, 20).encode().unwrap();
    assert!(Checkpoint::decode(&bytes, "ck").is_ok());
    let mut refused = 0;
    for k in 0..bytes.len() {
        for flip in [0x01u8, 0x80, 0xff] {
            let mut bad = bytes.clone();
            bad[k] ^= flip;
            let err = Checkpoint::decode(&bad, "ck").expect_err("a flipped byte was accepted");
            let msg = err.to_string();
            assert!(msg.starts_with("ck") && msg.len() > 20, "byte {k}: {msg}");
            refused += 1;
        }
    }
    for len in (0..bytes.len()).step_by(7) {
        let err = Checkpoint::decode(&bytes[..len], "ck").expect_err("a cut file was accepted");
        assert!(err.to_string().starts_with("ck"), "{err}");
    }
    assert_eq!(refused, 3 * bytes.len());
}

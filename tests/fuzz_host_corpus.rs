//! Replays the corpora of the host's fuzz targets and the C API's (`fuzz/corpus/scene_reader/`,
//! `fuzz/corpus/capi_calls/`,
//! `fuzz/corpus/checkpoint_resume/`) through the checkers the targets use
//! (`granshear_tests::host_invariants`), so `cargo test` on stable holds every case the fuzzer
//! kept. The seeds (`seed-<name>`) are generated here: the shipped scenes and a few bad ones,
//! and checkpoints of small runs (walls and Lees-Edwards, both models) with and without their
//! header. They are written with `GRANSHEAR_WRITE_SEEDS=1 cargo test --test fuzz_host_corpus`
//! and otherwise only replayed: a seed made before a change of the scenes or the physics is
//! still a valid input, so a change elsewhere never makes this test fail by itself.

use std::fs;
use std::path::{Path, PathBuf};

use granshear_io::output::checkpoint::{Checkpoint, RunMark};
use granshear_io::scene;
use granshear_kernel::dem::{Frictional, Model, Sim, Smooth};
use granshear_kernel::rng::Rng;
use granshear_tests::capi_invariants::{check_capi_calls, check_capi_sequence};
use granshear_tests::host_invariants::{check_checkpoint_bytes, check_scene_text};

fn dir(target: &str) -> PathBuf {
    Path::new(env!("CARGO_MANIFEST_DIR"))
        .join("fuzz/corpus")
        .join(target)
}

const TINY: &str = "[particles]\ncount = 12\n[box]\nwidth = 10.0\nheight = 10.0\n";

/// The scene-reader seeds: every shipped scene, and texts each refused for another reason.
fn scene_seeds() -> Vec<(String, Vec<u8>)> {
    let mut seeds: Vec<(String, Vec<u8>)> = Vec::new();
    let scenes = Path::new(env!("CARGO_MANIFEST_DIR")).join("scenes");
    // The scene files themselves (scenes/sweeps/ holds sweep files, not scenes).
    let mut shipped: Vec<_> = fs::read_dir(&scenes)
        .unwrap()
        .map(|e| e.unwrap().path())
        .filter(|p| p.is_file() && p.extension().is_some_and(|x| x == "toml"))
        .collect();
    shipped.sort();
    for p in shipped {
        let name = p.file_stem().unwrap().to_string_lossy().into_owned();
        seeds.push((name, fs::read(&p).unwrap()));
    }
    for (name, text) in [
        ("empty", ""),
        ("tiny", TINY),
        ("tiny-smooth-le", "model = \"smooth\"\n[particles]\ncount = 12\n[box]\nwidth = 10.0\nheight = 10.0\n[boundary]\nkind = \"lees-edwards\"\n"),
        ("unknown-key", "[particles]\ncolor = 1\n"),
        ("wrong-type", "[box]\nwidth = \"wide\"\n"),
        ("too-many", "[particles]\ncount = 10000000\n[box]\nwidth = 10000.0\nheight = 10000.0\n"),
        ("fast-wall", "[boundary]\nspeed = 100.0\n"),
        ("e-and-eta", "[contact]\ne = 0.8\neta_n = 3.0\n"),
        ("not-toml", "[[[\n"),
    ] {
        seeds.push((name.to_string(), text.as_bytes().to_vec()));
    }
    seeds
}

/// A checkpoint of `text`'s scene after 20 steps.
fn checkpoint<M: Model>(text: &str) -> Checkpoint {
    let r = scene::from_text("seed.toml", text, "seed").unwrap();
    let size = r.storage::<M>().unwrap();
    let (mut reals, mut indices) = (vec![0.0; size.reals], vec![0u32; size.indices]);
    let clock = {
        let mut sim = Sim::<f64, M>::new(&r.scene, &r.capacity, &mut reals, &mut indices).unwrap();
        sim.randomize(&mut Rng::new(r.seed), r.temperature).unwrap();
        sim.run(20).unwrap();
        *sim.clock()
    };
    let run = RunMark {
        end_step: 40,
        ..RunMark::default()
    };
    Checkpoint::of::<M>(&r, clock, reals, indices, run)
}

/// The checkpoint seeds: mode byte 0 and a payload (the checker adds the header), or mode 1
/// and a whole file.
fn checkpoint_seeds() -> Vec<(String, Vec<u8>)> {
    let le = "model = \"smooth\"\n[particles]\ncount = 12\n[box]\nwidth = 10.0\nheight = 10.0\n[boundary]\nkind = \"lees-edwards\"\n";
    let walls = checkpoint::<Frictional>(TINY).encode().unwrap();
    let smooth = checkpoint::<Smooth>(le).encode().unwrap();
    let payload = |file: &[u8]| [&[0u8][..], &file[24..]].concat();
    let whole = |file: &[u8]| [&[1u8][..], file].concat();
    let mut far = checkpoint::<Frictional>(TINY);
    far.reals[0] = 1e6; // a disc far outside the box
    vec![
        ("walls-payload".into(), payload(&walls)),
        ("walls-file".into(), whole(&walls)),
        ("lees-edwards-smooth-payload".into(), payload(&smooth)),
        (
            "outside-the-box-payload".into(),
            payload(&far.encode().unwrap()),
        ),
        ("empty".into(), vec![0]),
    ]
}

/// Writes the seeds when asked; checks that each is on disk.
fn seeds_are_present(target: &str, seeds: &[(String, Vec<u8>)]) {
    let write = std::env::var_os("GRANSHEAR_WRITE_SEEDS").is_some();
    if write {
        fs::create_dir_all(dir(target)).unwrap();
    }
    for (name, bytes) in seeds {
        let path = dir(target).join(format!("seed-{name}"));
        if write {
            fs::write(&path, bytes).unwrap();
        }
        assert!(
            path.is_file(),
            "{} is missing: write it with GRANSHEAR_WRITE_SEEDS=1 cargo test --test fuzz_host_corpus",
            path.display()
        );
    }
}

fn replay(target: &str, check: fn(&[u8]) -> Result<(), String>, at_least: usize) {
    let mut files: Vec<_> = fs::read_dir(dir(target))
        .unwrap_or_else(|e| panic!("{}: {e}", dir(target).display()))
        .map(|e| e.unwrap().path())
        .collect();
    files.sort();
    assert!(files.len() >= at_least, "{target}: {} files", files.len());
    let failures: Vec<String> = files
        .iter()
        .filter_map(|p| {
            check(&fs::read(p).unwrap())
                .err()
                .map(|e| format!("{}: {e}", p.display()))
        })
        .collect();
    assert!(failures.is_empty(), "{}", failures.join("\n"));
}

#[test]
fn scene_reader_seeds_are_present_and_the_corpus_keeps_the_invariants() {
    seeds_are_present("scene_reader", &scene_seeds());
    replay("scene_reader", check_scene_text, 14);
}

#[test]
fn checkpoint_seeds_are_present_and_the_corpus_keeps_the_invariants() {
    seeds_are_present("checkpoint_resume", &checkpoint_seeds());
    replay("checkpoint_resume", check_checkpoint_bytes, 5);
}

/// The seeds reach what they are for: the valid checkpoints resume (the checker's deepest
/// path), the moved disc is refused by `Sim::resume`, and every single-byte change of a whole
/// file is refused by the header checks.
#[test]
fn the_checkpoint_seeds_reach_the_resume() {
    let ck = checkpoint::<Frictional>(TINY);
    let r = scene::from_text("stored", &ck.scene_toml, "x").unwrap();
    let (mut reals, mut indices) = (ck.reals.clone(), ck.indices.clone());
    assert!(Sim::<f64, Frictional>::resume(
        &r.scene,
        &r.capacity,
        &mut reals,
        &mut indices,
        ck.clock
    )
    .is_ok());
    reals = ck.reals.clone();
    reals[0] = 1e6;
    let err =
        Sim::<f64, Frictional>::resume(&r.scene, &r.capacity, &mut reals, &mut indices, ck.clock)
            .unwrap_err()
            .to_string();
    assert!(err.contains("outside the box"), "{err}");
    let file = ck.encode().unwrap();
    for k in (0..file.len()).step_by(97) {
        let mut bad = file.clone();
        bad[k] ^= 0x40;
        assert!(Checkpoint::decode(&bad, "x").is_err(), "byte {k}");
    }
}

/// The C API call-sequence seeds: the thesis scene shrunk, each boundary, model and
/// integrator, bad fields, and call sequences of each kind.
fn capi_seeds() -> Vec<(String, Vec<u8>)> {
    let calls: Vec<u8> = (0..16).flat_map(|k| [k as u8, 20, 0, 1]).collect();
    let small = |fields: [u8; 13]| [&fields[..], &calls[..]].concat();
    vec![
        (
            "walls".into(),
            small([12, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 1]),
        ),
        (
            "lees-edwards-smooth-vv".into(),
            small([12, 0, 0, 2, 0, 2, 2, 0, 0, 0, 0, 0, 2]),
        ),
        (
            "nan-width".into(),
            small([12, 5, 2, 0, 0, 0, 0, 0, 0, 0, 0, 0, 3]),
        ),
        (
            "no-discs".into(),
            small([0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 4]),
        ),
        (
            "too-crowded".into(),
            small([64, 3, 0, 3, 0, 0, 0, 0, 0, 0, 0, 0, 5]),
        ),
        (
            "zero-neighbours".into(),
            small([30, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 1, 6]),
        ),
        (
            "unknown-codes".into(),
            small([12, 0, 0, 3, 200, 0, 3, 77, 0, 0, 0, 0, 7]),
        ),
        (
            "coarse-step".into(),
            small([12, 0, 0, 0, 0, 0, 0, 3, 0, 0, 0, 0, 8]),
        ),
        ("empty".into(), Vec::new()),
    ]
}

#[test]
fn capi_seeds_are_present_and_the_corpus_keeps_the_invariants() {
    seeds_are_present("capi_calls", &capi_seeds());
    replay("capi_calls", check_capi_calls, 9);
    // the valid scenes reach the call sequence on a live handle
    for (name, bytes) in &capi_seeds()[..2] {
        let live = check_capi_sequence(bytes).unwrap();
        assert!(live, "{name} does not get a simulation");
    }
}

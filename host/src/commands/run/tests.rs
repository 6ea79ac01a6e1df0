//! Tests of `granshear run`: outputs, resume, refusal to overwrite.

use super::*;
use crate::output::columns::ENERGY_COLUMNS;
use crate::output::table::read_columns;
use clap::Parser;

const TINY: &str = r#"
name = "tiny"
seed = 3
[particles]
count = 200
temperature = 1.0
[box]
width = 30.0
height = 30.0
[time]
dt_over_tc = 0.02
duration = 3.0
[output]
energy_interval = 0.05
profile_interval = 1.0
profile_sample_interval = 0.1
slabs = 10
dump_interval = 1.0
"#;

fn tmp(name: &str) -> PathBuf {
    let p = std::env::temp_dir().join(format!("granshear-run-{name}-{}", std::process::id()));
    let _ = std::fs::remove_dir_all(&p);
    p
}

/// `granshear run ARGS...` as the command line parses it.
fn parse(args: &[&str]) -> RunArgs {
    let argv = ["granshear", "run"].iter().chain(args).copied();
    match crate::cli::Cli::try_parse_from(argv).unwrap().command {
        Some(crate::cli::Command::Run(a)) => a,
        other => panic!("{other:?}"),
    }
}

fn lcm(a: u64, b: u64) -> u64 {
    let gcd = |mut a: u64, mut b: u64| {
        while b != 0 {
            (a, b) = (b, a % b);
        }
        a
    };
    a / gcd(a, b) * b
}

/// The run's data files, read.
fn data(out: &Path) -> Vec<Vec<u8>> {
    record::DATA
        .iter()
        .map(|f| std::fs::read(out.join(f)).unwrap())
        .collect()
}

#[test]
fn a_run_resumed_from_its_checkpoint_ends_where_a_straight_run_ends() {
    // The first run ends on a step where every output is due, so that its closing rows (the
    // energy row and dump frame written at a run's last step) are rows of the straight run too.
    let text = TINY.replace("dt_over_tc = 0.02", "dt = 0.001");
    let mut r3 = scene::from_text("tiny.toml", &text, "tiny").unwrap();
    let (dt, o) = (r3.scene.dt, r3.outputs);
    let n = [
        o.energy_interval,
        o.profile_interval,
        o.profile_sample_interval,
        o.dump_interval,
    ]
    .map(|t| every(t, dt))
    .into_iter()
    .fold(1, lcm);
    assert!(n < 20_000, "{n}");
    r3.length = Length::Steps(n);
    let mut r6 = r3.clone();
    r6.length = Length::Steps(2 * n);
    let (straight, first, second) = (tmp("straight"), tmp("first"), tmp("second"));
    execute(&r6, &straight, false, Some(1), false).unwrap();
    execute(&r3, &first, false, Some(1), false).unwrap();
    // n more steps from the checkpoint after n steps, into a new folder: the whole run there,
    // byte for byte (the files of the first n steps copied, the rest appended).
    let steps = n.to_string();
    let (f, s) = (first.display().to_string(), second.display().to_string());
    let summary = run(&parse(&[
        "--resume",
        &f,
        "--steps",
        &steps,
        "--out",
        &s,
        "--no-plots",
    ]))
    .unwrap();
    assert_eq!(summary.steps, n);
    for (k, (a, b)) in data(&second).iter().zip(data(&straight)).enumerate() {
        assert!(*a == b, "the resumed {} differs", record::DATA[k]);
    }
    // the first run is complete: a resume without a new length is refused
    let err = format!("{:#}", run(&parse(&["--resume", &f])).unwrap_err());
    assert!(
        err.contains("is complete") && err.contains("--time"),
        "{err}"
    );
    // A scene file beside the checkpoint must be its scene; each differing field is named.
    let dir = tmp("other");
    std::fs::create_dir_all(&dir).unwrap();
    let other = dir.join("other.toml");
    let text = TINY
        .replace("width = 30.0", "width = 31.0")
        .replace("seed = 3", "seed = 4");
    std::fs::write(&other, text).unwrap();
    let o = other.display().to_string();
    let err = format!(
        "{:#}",
        run(&parse(&[&o, "--resume", &f, "--steps", "9"])).unwrap_err()
    );
    assert!(
        err.contains("box.width: 30.0 in the checkpoint, 31.0 in the file")
            && err.contains("seed: 3 in the checkpoint, 4 in the file"),
        "{err}"
    );
    for d in [straight, first, second, dir] {
        std::fs::remove_dir_all(d).ok();
    }
}

#[test]
fn one_two_and_three_threads_write_identical_results() {
    let r = scene::from_text("tiny.toml", TINY, "tiny").unwrap();
    let files = |threads: usize| {
        let out = tmp(&format!("threads{threads}"));
        execute(&r, &out, false, Some(threads), false).unwrap();
        let read = |f: &str| std::fs::read(out.join(f)).unwrap();
        let all = (
            read("energy.csv"),
            read("profiles.csv"),
            read("dump.lammpstrj"),
            [read("stress.csv"), read("contacts.csv")],
        );
        std::fs::remove_dir_all(&out).ok();
        all
    };
    let one = files(1);
    assert!(one.0.len() > 100 && one.1.len() > 100);
    assert!(files(2) == one, "2 threads differ from 1");
    assert!(files(3) == one, "3 threads differ from 1");
}

#[test]
fn an_elastic_hertz_gas_keeps_its_energy_and_writes_no_checkpoint() {
    // Smooth discs, no dashpot, no shear. At the rows with no contact the kinetic energy is
    // E(0) up to the collisions' integration error: |e - 1| <= 4.5e-5 per collision at t_c/50
    // (second order from 1.1e-5 at t_c/100, tests/contact_hertz.rs), on ~2 collisions per disc
    // in 3 time units at this area fraction (0.17), each moving E by at most 2 |e - 1| of a
    // pair's share 2/N: ~2e-4 in all; 1e-3 allows for the fastest pairs.
    let text = TINY.replace("seed = 3", "seed = 3\nmodel = \"smooth\"")
        + "[boundary]\nkind = \"lees-edwards\"\nspeed = 0.0\n[contact]\nlaw = \"hertz\"\neta_n = 0.0\n";
    let r = scene::from_text("tiny.toml", &text, "tiny").unwrap();
    assert!(r.hertz_scene().is_some());
    let out = tmp("hertz");
    execute(&r, &out, false, Some(1), false).unwrap();
    let e = read_columns(&out.join("energy.csv"), &["e_total"]).unwrap();
    let pairs = read_columns(&out.join("contacts.csv"), &["pairs"]).unwrap();
    let (e, pairs) = (&e.data[0], &pairs.data[0]);
    let free: Vec<f64> = e
        .iter()
        .zip(pairs)
        .filter(|(_, &p)| p == 0.0)
        .map(|(x, _)| (x / e[0] - 1.0).abs())
        .collect();
    assert!(free.len() >= 3, "{} rows without contacts", free.len());
    let worst = free.iter().fold(0.0f64, |m, &x| m.max(x));
    assert!(worst < 1e-3, "worst relative change {worst}");
    assert!(!out.join("checkpoint.postcard").exists());
    std::fs::remove_dir_all(&out).unwrap();
}

#[test]
fn a_tiny_scene_end_to_end() {
    let r = scene::from_text("tiny.toml", TINY, "tiny").unwrap();
    let out = tmp("e2e");
    let s = execute(&r, &out, false, Some(1), true).unwrap();
    assert_eq!(s.steps, r.length.steps(r.scene.dt));

    // headers exactly as documented
    let head = |f: &str| {
        std::fs::read_to_string(out.join(f))
            .unwrap()
            .lines()
            .next()
            .unwrap()
            .to_string()
    };
    assert_eq!(
        head("energy.csv"),
        "t,e_trans,e_rot,e_total,wall_lo_ux,wall_hi_ux"
    );
    assert_eq!(head("profiles.csv"), "t,y,nu,ux,uy,theta,omega,theta_rot");
    assert_eq!(
        head("stress.csv"),
        "t,y,pxx,pxy,pyx,pyy,pxx_kin,pxy_kin,pyy_kin"
    );
    assert_eq!(
        head("contacts.csv"),
        "t,pairs,wall_pairs,in_contact,binary,sliding"
    );

    // t = 0: a Maxwellian of theta = <|c|^2> = 1 has e_trans = N theta / 2 up to sampling
    // error (relative sd sqrt(1/N) for the 2N Gaussian components, mean removed), no spin,
    // walls at rest.
    let e = read_columns(&out.join("energy.csv"), &ENERGY_COLUMNS).unwrap();
    let n = 200.0;
    assert_eq!(e.get("t")[0], 0.0);
    let e0 = e.get("e_trans")[0];
    assert!(
        (e0 / (n * 0.5) - 1.0).abs() < 4.0 / n.sqrt(),
        "e_trans(0) = {e0}"
    );
    assert_eq!(e.get("e_rot")[0], 0.0);
    assert_eq!(e.get("wall_lo_ux")[0], 0.0);
    // walls relax at rate gamma_w = 10: at t = 3 they are at -+1 within e^-30 plus the kicks
    let last = e.rows() - 1;
    assert!((e.get("t")[last] - 3.0).abs() < r.scene.dt);
    assert!(
        (e.get("wall_lo_ux")[last] + 1.0).abs() < 1e-3,
        "{}",
        e.get("wall_lo_ux")[last]
    );
    assert!((e.get("wall_hi_ux")[last] - 1.0).abs() < 1e-3);
    // e_total = e_trans + e_rot; inelastic collisions start spinning the discs
    for k in 0..e.rows() {
        let sum = e.get("e_trans")[k] + e.get("e_rot")[k];
        assert!((e.get("e_total")[k] - sum).abs() <= 1e-12 * sum);
    }
    assert!(e.get("e_rot")[last] > 0.0);

    // profiles: 3 intervals of 10 slabs; the area fraction integrates to the disc count
    let p = read_columns(&out.join("profiles.csv"), &["t", "y", "nu"]).unwrap();
    assert_eq!(p.rows(), 30);
    assert!((p.get("t")[0] - 0.5).abs() < 0.01);
    let nu_mean: f64 = p.get("nu")[..10].iter().sum::<f64>() / 10.0;
    let expected = n * std::f64::consts::PI / 4.0 / (30.0 * 30.0);
    assert!(
        (nu_mean - expected).abs() < 1e-9 * expected,
        "{nu_mean} vs {expected}"
    );

    // stress: the same 3 x 10 rows; the pressure is positive and the kinetic part of P_xx
    // is part of the total (the contact virial of repulsive contacts adds to it).
    let st = read_columns(&out.join("stress.csv"), &["t", "pxx", "pyy", "pxx_kin"]).unwrap();
    assert_eq!(st.rows(), 30);
    assert_eq!(st.get("t"), p.get("t"));
    assert!((0..30).all(|k| st.get("pxx")[k] > 0.0 && st.get("pyy")[k] > 0.0));
    // contacts: one row per energy row; binary contacts are particle-particle contacts,
    // whose discs are in contact.
    let c = read_columns(
        &out.join("contacts.csv"),
        &["t", "pairs", "in_contact", "binary"],
    )
    .unwrap();
    assert_eq!(c.get("t"), e.get("t"));
    assert!((0..c.rows()).all(|k| {
        let (pairs, binary, touching) = (
            c.get("pairs")[k],
            c.get("binary")[k],
            c.get("in_contact")[k],
        );
        binary <= pairs && 2.0 * binary <= touching
    }));
    assert!(c.get("pairs").iter().sum::<f64>() > 0.0);

    // dump: frames at t = 0, 1, 2, 3, each with all discs and wall discs by identity
    let frames = crate::output::dump::read(&out.join("dump.lammpstrj")).unwrap();
    assert_eq!(frames.len(), 4);
    let nw = r.scene.wall_discs();
    assert_eq!(frames[0].discs.len(), 200 + 2 * nw);
    assert!(frames[3]
        .discs
        .iter()
        .take(200)
        .enumerate()
        .all(|(k, d)| d.id as usize == k));

    // plots
    for f in [
        "energy.svg",
        "spacetime-nu.svg",
        "spacetime-theta.svg",
        "profiles-late.svg",
        "stress-late.svg",
    ] {
        assert!(out.join(f).exists(), "{f}");
    }
    assert!(out.join("snapshots").read_dir().unwrap().count() >= 4);
    // the late stress profile (the last of the 3 intervals) and its summary lines
    let late = read_columns(&out.join("stress-late.csv"), &["y", "pyy"]).unwrap();
    assert_eq!(late.rows(), 10);
    let summary = std::fs::read_to_string(out.join("summary.txt")).unwrap();
    assert!(summary.contains("late stress") && summary.contains("% of the particles in contact"));

    // the results are protected
    let again = execute(&r, &out, false, Some(1), false)
        .unwrap_err()
        .to_string();
    assert!(
        again.contains("--force") && again.contains("scene.toml"),
        "{again}"
    );
    assert!(execute(&r, &out, true, Some(1), false).is_ok());
    // the resolved scene reads back to the same scene
    let back = scene::load(&out.join("scene.toml")).unwrap();
    assert_eq!(back.scene, r.scene);
    std::fs::remove_dir_all(&out).unwrap();
}

#[test]
fn a_bad_scene_fails_before_anything_is_written() {
    let dir = tmp("bad");
    std::fs::create_dir_all(&dir).unwrap();
    let scene = dir.join("bad.toml");
    std::fs::write(&scene, "[contact]\nk_n = -1.0\n").unwrap();
    let out = dir.join("out");
    let args = parse(&[
        &scene.display().to_string(),
        "--out",
        &out.display().to_string(),
        "--no-plots",
    ]);
    let e = format!("{:#}", run(&args).unwrap_err());
    assert!(
        e.contains("bad.toml") && e.contains("line 2") && e.contains("contact.k_n"),
        "{e}"
    );
    assert!(!out.exists());
    std::fs::remove_dir_all(&dir).unwrap();
}

#[test]
fn the_run_is_reproducible_from_its_seed() {
    let r = scene::from_text("tiny.toml", TINY, "tiny").unwrap();
    let mut r = r;
    r.length = Length::Steps(300);
    let (a, b) = (tmp("seed-a"), tmp("seed-b"));
    execute(&r, &a, false, Some(1), false).unwrap();
    execute(&r, &b, false, Some(1), false).unwrap();
    let read = |d: &Path| std::fs::read_to_string(d.join("energy.csv")).unwrap();
    assert_eq!(read(&a), read(&b));
    std::fs::remove_dir_all(&a).unwrap();
    std::fs::remove_dir_all(&b).unwrap();
}

#[test]
fn checkpoints_do_not_change_the_results() {
    let r = scene::from_text("tiny.toml", TINY, "tiny").unwrap();
    let files = |every_time: Option<f64>| {
        let out = tmp(&format!("schedule{}", every_time.is_some()));
        let opts = Options {
            force: false,
            threads: Some(1),
            plots: false,
            checkpoints: Schedule {
                every_time,
                every_wall: None,
            },
        };
        execute_with(&r, &out, &opts).unwrap();
        let all = (
            data(&out),
            std::fs::read(out.join("checkpoint.postcard")).unwrap(),
        );
        std::fs::remove_dir_all(&out).ok();
        all
    };
    // a checkpoint every 7 steps (dt = 0.02 t_c) against only the first and the last
    let (a, b) = (files(Some(7.0 * r.scene.dt)), files(None));
    for (k, (x, y)) in a.0.iter().zip(&b.0).enumerate() {
        assert!(x == y, "{} differs", record::DATA[k]);
    }
    assert!(a.1 == b.1, "the final checkpoints differ");
}

/// Every file under `dir` with its contents.
fn contents(dir: &Path) -> std::collections::BTreeMap<PathBuf, Vec<u8>> {
    let mut all = std::collections::BTreeMap::new();
    let mut stack = vec![dir.to_path_buf()];
    while let Some(d) = stack.pop() {
        for e in std::fs::read_dir(&d).unwrap() {
            let p = e.unwrap().path();
            if p.is_dir() {
                stack.push(p);
            } else {
                all.insert(p.clone(), std::fs::read(&p).unwrap());
            }
        }
    }
    all
}

#[test]
fn a_folder_with_earlier_outputs_is_refused_and_force_leaves_none_of_them() {
    let mut r = scene::from_text("tiny.toml", TINY, "tiny").unwrap();
    r.length = Length::Steps(300);
    let out = tmp("users");
    std::fs::create_dir_all(out.join("snapshots")).unwrap();
    std::fs::write(out.join("summary.txt"), "my notes").unwrap();
    std::fs::write(out.join("energy.svg"), "<svg/>").unwrap();
    let stale = out.join("snapshots/t0000099.00.svg");
    std::fs::write(&stale, "<svg/>").unwrap();
    let before = contents(&out);
    let err = format!("{:#}", execute(&r, &out, false, Some(1), true).unwrap_err());
    assert!(
        err.contains("energy.svg, snapshots, summary.txt") && err.contains("--force"),
        "{err}"
    );
    assert!(contents(&out) == before, "a refused run changed the folder");
    execute(&r, &out, true, Some(1), true).unwrap();
    assert!(!stale.exists(), "--force left the earlier run's snapshot");
    assert_ne!(std::fs::read(out.join("summary.txt")).unwrap(), b"my notes");
    // a folder holding a run names the resume command
    let err = format!(
        "{:#}",
        execute(&r, &out, false, Some(1), false).unwrap_err()
    );
    assert!(
        err.contains(&format!("granshear run --resume {}", out.display())),
        "{err}"
    );
    std::fs::remove_dir_all(&out).ok();
}

#[test]
fn a_failed_resume_leaves_the_folder_as_it_was() {
    let mut r = scene::from_text("tiny.toml", TINY, "tiny").unwrap();
    r.length = Length::Steps(300);
    let out = tmp("failed-resume");
    execute(&r, &out, false, Some(1), false).unwrap();
    let o = out.display().to_string();
    let scene_file = out.join("other.toml");
    std::fs::write(&scene_file, TINY.replace("count = 200", "count = 201")).unwrap();
    let before = contents(&out);
    let new = tmp("failed-resume-new");
    let n = new.display().to_string();
    let s = scene_file.display().to_string();
    for (args, expected) in [
        (vec!["--resume", &o], "is complete"),
        (
            vec![&s, "--resume", &o, "--steps", "5"],
            "particles.count: 200 in the checkpoint, 201 in the file",
        ),
        (
            vec!["--resume", &o, "--steps", "5", "--out", &o, "--time", "1"],
            "cannot be used with",
        ),
        (vec!["--resume", &n], "no checkpoint"),
    ] {
        let err = match crate::cli::Cli::try_parse_from(
            ["granshear", "run"].iter().chain(&args).copied(),
        ) {
            Err(e) => e.to_string(),
            Ok(_) => format!("{:#}", run(&parse(&args)).unwrap_err()),
        };
        assert!(err.contains(expected), "{args:?}: {err}");
        assert!(contents(&out) == before, "{args:?} changed the folder");
        assert!(!new.exists(), "{args:?} created {n}");
    }
    // a damaged checkpoint: refused, and nothing else changes
    let ck = out.join("checkpoint.postcard");
    let mut bytes = std::fs::read(&ck).unwrap();
    let k = bytes.len() / 2;
    bytes[k] ^= 0x10;
    std::fs::write(&ck, &bytes).unwrap();
    let before = contents(&out);
    let err = format!(
        "{:#}",
        run(&parse(&["--resume", &o, "--steps", "5", "--out", &n])).unwrap_err()
    );
    assert!(err.contains("checksum mismatch"), "{err}");
    assert!(contents(&out) == before && !new.exists());
    std::fs::remove_dir_all(&out).ok();
}

#[test]
fn a_gas_at_rest_between_still_walls_runs_and_is_plotted() {
    let text = TINY
        .replace("temperature = 1.0", "temperature = 0.0")
        .replace("[box]", "[boundary]\nspeed = 0.0\n[box]");
    let mut r = scene::from_text("rest.toml", &text, "rest").unwrap();
    r.length = Length::Steps(200);
    let out = tmp("rest");
    execute(&r, &out, false, Some(1), true).unwrap();
    // nothing moves: every energy is zero, the plot is drawn on a linear axis
    let e = read_columns(&out.join("energy.csv"), &["e_total"]).unwrap();
    assert!(e.get("e_total").iter().all(|&v| v == 0.0));
    assert!(out.join("energy.svg").exists());
    std::fs::remove_dir_all(&out).ok();
}

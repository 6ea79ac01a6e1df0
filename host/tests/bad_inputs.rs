//! Bad inputs, one row each: the command, the scene file it reads (if any), and a piece of the
//! message it must print. Every row must fail (non-zero exit status), say what is wrong in
//! those words, and leave no output folder behind.
//!
//! `{scene}` in a row's arguments is the row's scene file, `{out}` a folder that must not be
//! created, `{run}` the folder of a small finished run (made once).

use std::path::{Path, PathBuf};
use std::process::Command;

/// (arguments, scene text, expected piece of the message)
const ROWS: &[(&str, &str, &str)] = &[
    // scene sizes: estimated before anything is allocated
    (
        "run {scene} --out {out}",
        "[particles]\ncount = 10000000\n[box]\nwidth = 10000.0\nheight = 10000.0\n",
        "the simulation state would take",
    ),
    (
        "run {scene} --out {out}",
        "[box]\nwidth = 1e12\n",
        "more than the limit of 4 GiB",
    ),
    (
        "run {scene} --out {out}",
        "[capacity]\ncells = 1000000000000000000\n",
        "capacity.cells = 1000000000000000000",
    ),
    (
        "run {scene} --out {out}",
        "[capacity]\nneighbours = 100000000000\n",
        "capacity.neighbours = 100000000000",
    ),
    (
        "run {scene} --out {out}",
        "[capacity]\nneighbours = 4611686018427387904\n",
        "larger than the address space",
    ),
    (
        "run {scene} --out {out}",
        "[particles]\ncount = 0\n",
        "particles.count = 0: must be between 1",
    ),
    // physics hazards
    (
        "run {scene} --out {out}",
        "[boundary]\nspeed = 100.0\n",
        "less than the contact time",
    ),
    (
        "run {scene} --out {out}",
        "[boundary]\nspeed = 1e308\n",
        "diameters per step",
    ),
    (
        "run {scene} --out {out}",
        "[boundary]\nkind = \"lees-edwards\"\nspeed = 1e308\n",
        "diameters per step",
    ),
    (
        "run {scene} --out {out}",
        "[boundary]\nspeed = nan\n",
        "must be a finite number",
    ),
    (
        "run {scene} --out {out}",
        "[contact]\nk_n = -1.0\n",
        "contact.k_n",
    ),
    (
        "run {scene} --out {out}",
        "[contact]\nk_nn = 1.0\n",
        "unknown field `k_nn`",
    ),
    (
        "run {scene} --out {out}",
        "[particles]\ntemperature = 1e12\n",
        "particles.temperature = 1000000000000: the thermal speeds",
    ),
    // run's flags
    (
        "run {scene} --out {out} --steps -5",
        "",
        "-5: must not be negative",
    ),
    (
        "run {scene} --out {out} --steps 2.5",
        "",
        "\"2.5\" is not a whole number",
    ),
    (
        "run {scene} --out {out} --time -5",
        "",
        "--time -5: must be a positive number",
    ),
    (
        "run {scene} --out {out} --checkpoint-every 0",
        "",
        "--checkpoint-every 0: must be a positive",
    ),
    (
        "run {scene} --out {out} --checkpoint-wall -1",
        "",
        "--checkpoint-wall -1: must be a number of seconds",
    ),
    (
        "run --out {out}",
        "",
        "required arguments were not provided",
    ),
    ("run --resume {out}", "", "no checkpoint"),
    ("run --resume {run}", "", "is complete"),
    (
        "run {scene} --resume {run} --steps 5 --out {out}",
        "[particles]\ncount = 40\n[box]\nwidth = 31.0\nheight = 24.0\n",
        "box.width: 24.0 in the checkpoint, 31.0 in the file",
    ),
    (
        "run --resume {run} --seed 3 --out {out}",
        "",
        "cannot be used with",
    ),
    // theory and experiment commands: sizes bounded, choices named
    (
        "steady --points 1e9 --out {out}",
        "",
        "at most 100000 (rows of steady.csv)",
    ),
    (
        "stability dispersion --points 1000000000 --out {out}",
        "",
        "at most 100000",
    ),
    ("stability map --nx 100000 --out {out}", "", "at most 4096"),
    ("collide --points 1e9 --out {out}", "", "at most 10000"),
    (
        "collide --steps-per-contact 1e9 --out {out}",
        "",
        "at most 100000",
    ),
    (
        "collide --scene {scene} --out {out}",
        "[contact]\nmu = -1.0\n",
        "contact.mu",
    ),
    (
        "collide --scene {scene} --out {out}",
        "[particles]\nmas = 1.0\n",
        "unknown field `mas`",
    ),
    ("relax --cells 1e9 --out {out}", "", "at most 100000"),
    ("ladder --seeds 0 --out {out}", "", "at least 1"),
    // checks made by the commands themselves, after parsing: still no folder
    (
        "collide --cot-min 5 --cot-max 1 --out {out}",
        "",
        "need 0 < --cot-min < --cot-max",
    ),
    (
        "stability dispersion --ky-min 2 --ky-max 1 --out {out}",
        "",
        "wavenumber range",
    ),
    (
        "stability map --e-min 2 --out {out}",
        "",
        "need finite min < max",
    ),
    (
        "steady --nu-bar -1 --out {out}",
        "",
        "mean area fraction must lie in (0, 0.9069)",
    ),
    ("relax --from {out}-nowhere --out {out}", "", "profiles.csv"),
    ("walled --run {out}-nowhere --out {out}", "", "scene.toml"),
    ("bench --model foo", "", "invalid value 'foo' for '--model"),
    (
        "bench --integrator rk4",
        "",
        "invalid value 'rk4' for '--integrator",
    ),
    ("bench --side 1e6", "", "at most 10000"),
];

const SMALL: &str =
    "[particles]\ncount = 40\n[box]\nwidth = 24.0\nheight = 24.0\n[time]\nsteps = 50\n";

fn granshear(args: &[String]) -> std::process::Output {
    Command::new(env!("CARGO_BIN_EXE_granshear"))
        .args(args)
        .output()
        .unwrap()
}

#[test]
fn every_bad_input_is_refused_with_its_reason_and_leaves_no_folder() {
    let base = std::env::temp_dir().join(format!("granshear-bad-{}", std::process::id()));
    let _ = std::fs::remove_dir_all(&base);
    std::fs::create_dir_all(&base).unwrap();
    let run_dir = base.join("small-run");
    let small = base.join("small.toml");
    std::fs::write(&small, SMALL).unwrap();
    let made = granshear(&[
        "run".into(),
        small.display().to_string(),
        "--out".into(),
        run_dir.display().to_string(),
        "--no-plots".into(),
    ]);
    assert!(
        made.status.success(),
        "{}",
        String::from_utf8_lossy(&made.stderr)
    );
    let mut failures = Vec::new();
    for (k, &(args, scene, expected)) in ROWS.iter().enumerate() {
        let scene_path = base.join(format!("row{k}.toml"));
        // a row's scene is the small scene with the row's keys (a row without keys: SMALL)
        std::fs::write(&scene_path, if scene.is_empty() { SMALL } else { scene }).unwrap();
        let out: PathBuf = base.join(format!("out{k}"));
        let argv: Vec<String> = args
            .split(' ')
            .map(|a| {
                a.replace("{scene}", &scene_path.display().to_string())
                    .replace("{out}", &out.display().to_string())
                    .replace("{run}", &run_dir.display().to_string())
            })
            .collect();
        let o = granshear(&argv);
        let err = String::from_utf8_lossy(&o.stderr);
        let left = Path::new(&out).exists();
        if o.status.success() || !err.contains(expected) || left {
            failures.push(format!(
                "row {k} `{args}`: status {:?}, folder left: {left}, expected {expected:?} in:\n{err}",
                o.status
            ));
        }
    }
    assert!(failures.is_empty(), "{}", failures.join("\n"));
    std::fs::remove_dir_all(&base).ok();
}

//! `granshear reproduce` on the two chapters that need no DEM run (ch. 3, restitution; sec. 9.1,
//! Bagnold): the report and the manifest are written and list only files that exist, a rerun
//! reuses every step, a step whose marker is gone (an interrupted step) is the only one redone,
//! and bad arguments or a folder that is not a reproduction's are refused.

use std::path::{Path, PathBuf};
use std::process::{Command, Output};

fn granshear(args: &[&str]) -> Output {
    Command::new(env!("CARGO_BIN_EXE_granshear"))
        .args(args)
        .output()
        .expect("granshear starts")
}

fn scratch(name: &str) -> PathBuf {
    let d = std::env::temp_dir().join(format!("gs-reproduce-{name}-{}", std::process::id()));
    let _ = std::fs::remove_dir_all(&d);
    d
}

fn summary(out: &Output) -> String {
    assert!(
        out.status.success(),
        "reproduce failed: {}",
        String::from_utf8_lossy(&out.stderr)
    );
    let stdout = String::from_utf8_lossy(&out.stdout).into_owned();
    stdout
        .lines()
        .find(|l| l.starts_with("reproduce:"))
        .unwrap_or_default()
        .to_string()
}

/// Every `path = "..."` of the manifest names a file of the folder, and every file is listed.
fn check_manifest(dir: &Path) {
    let text = std::fs::read_to_string(dir.join("manifest.toml")).unwrap();
    let manifest: toml::Value = toml::from_str(&text).unwrap();
    let files = manifest["file"].as_array().unwrap();
    for f in files {
        let p = f["path"].as_str().unwrap();
        assert!(
            dir.join(p).is_file(),
            "manifest lists {p}, which is missing"
        );
        assert_eq!(f["sha256"].as_str().unwrap().len(), 64);
    }
    for must in [
        "index.html",
        "REPORT.md",
        "ch3/collide/beta.svg",
        "ch9/bagnold/bagnold.csv",
    ] {
        assert!(
            files.iter().any(|f| f["path"].as_str() == Some(must)),
            "manifest lacks {must}"
        );
    }
}

#[test]
fn reproduce_reuses_finished_steps_and_redoes_interrupted_ones() {
    let dir = scratch("two-chapters");
    let d = dir.to_str().unwrap();
    let first = summary(&granshear(&[
        "reproduce",
        "--quick",
        "--only",
        "ch3,ch9",
        "--out",
        d,
    ]));
    assert!(first.contains("3 steps run, 0 reused"), "{first}");
    check_manifest(&dir);
    let html = std::fs::read_to_string(dir.join("index.html")).unwrap();
    assert!(html.contains("<img src=\"ch3/collide/beta.svg\""));
    // every image the page shows exists
    for part in html.split("src=\"").skip(1) {
        let src = &part[..part.find('"').unwrap()];
        assert!(
            dir.join(src).is_file(),
            "index.html shows {src}, which is missing"
        );
    }
    let again = summary(&granshear(&[
        "reproduce",
        "--quick",
        "--only",
        "ch3,ch9",
        "--out",
        d,
    ]));
    assert!(again.contains("0 steps run, 3 reused"), "{again}");
    // an interrupted step leaves no marker: only it is redone
    std::fs::remove_file(dir.join("ch3/collide/.reproduce-done")).unwrap();
    let resumed = summary(&granshear(&[
        "reproduce",
        "--quick",
        "--only",
        "ch3,ch9",
        "--out",
        d,
    ]));
    assert!(resumed.contains("1 steps run, 2 reused"), "{resumed}");
    std::fs::remove_dir_all(&dir).unwrap();
}

#[test]
fn reproduce_refuses_bad_chapters_and_foreign_folders() {
    let dir = scratch("refusals");
    let out = granshear(&[
        "reproduce",
        "--only",
        "ch42",
        "--out",
        dir.to_str().unwrap(),
    ]);
    assert!(!out.status.success());
    let err = String::from_utf8_lossy(&out.stderr);
    assert!(
        err.contains("no chapter 'ch42'") && err.contains("ch3"),
        "{err}"
    );
    assert!(!dir.exists(), "a refused reproduce created its folder");
    std::fs::create_dir_all(&dir).unwrap();
    std::fs::write(dir.join("notes.txt"), "mine").unwrap();
    let out = granshear(&[
        "reproduce",
        "--quick",
        "--only",
        "ch9",
        "--out",
        dir.to_str().unwrap(),
    ]);
    assert!(!out.status.success());
    assert!(String::from_utf8_lossy(&out.stderr).contains("no earlier reproduction"));
    assert_eq!(
        std::fs::read_to_string(dir.join("notes.txt")).unwrap(),
        "mine"
    );
    std::fs::remove_dir_all(&dir).unwrap();
}

//! `granshear ladder --quick` end to end (issue 10, section 3): the command writes every rung's
//! CSV, markdown table and plot, refuses to overwrite them without `--force`, and its
//! measurements satisfy bounds set by the statistics and the physics (not by numbers it
//! printed):
//!
//! - rung 1, Haff cooling at nu = 0.1, e = 0.9: the corrected chi0 (the 2D Enskog
//!   dissipation) within 3 standard errors + 10% of the DEM's, the printed one (half of it) off
//!   by more than 40%; at every point the printed chi0 off by more than 30% (even where the
//!   cooling state's correlations slow the DEM by up to 20%, half of the corrected stays far);
//! - rung 2, smooth shear at nu = 0.1, e = 0.9: theta and P_xy of the corrected theory at the
//!   measured shear rate within 3 SE + 15% (Navier-Stokes order at a shear rate per collision
//!   frequency of ~0.3 misses O(10%)), the printed theta (twice the corrected, chi being half)
//!   more than 60% high; and P_xx > P_yy by more than 3 SE everywhere (the normal-stress
//!   difference of a sheared granular gas, which Navier-Stokes order sets to zero);
//! - rung 3: friction only adds dissipation, so at every point the frictional DEM is colder at
//!   a given shear rate (theta / a^2) than the smooth DEM at the same e, and the e that
//!   reproduces it (if any) is below the contact's e.
//!
//! About 20 s in release; too slow for the debug test run, so:
//! `cargo test --release -p granshear --test ladder_quick -- --ignored` (in .ci/run).

use std::collections::HashMap;
use std::path::Path;
use std::process::Command;

/// A CSV written by the ladder: `# ` comment lines, a header, numeric rows.
struct Csv {
    comments: Vec<String>,
    rows: Vec<HashMap<String, f64>>,
}

fn read(path: &Path) -> Csv {
    let text = std::fs::read_to_string(path).unwrap_or_else(|e| panic!("{}: {e}", path.display()));
    let mut lines = text.lines();
    let mut comments = Vec::new();
    let header = loop {
        let l = lines.next().expect("a header line");
        match l.strip_prefix("# ") {
            Some(c) => comments.push(c.to_string()),
            None => break l,
        }
    };
    let names: Vec<&str> = header.split(',').collect();
    let rows = lines
        .map(|l| {
            names
                .iter()
                .zip(l.split(','))
                .map(|(n, v)| (n.to_string(), v.parse::<f64>().expect("a number")))
                .collect()
        })
        .collect();
    Csv { comments, rows }
}

fn row(csv: &Csv, nu: f64, e: f64) -> &HashMap<String, f64> {
    csv.rows
        .iter()
        .find(|r| (r["nu"] - nu).abs() < 0.005 && (r["e"] - e).abs() < 1e-9)
        .unwrap_or_else(|| panic!("no row nu = {nu}, e = {e}"))
}

#[test]
#[ignore = "the quick ladder, ~20 s in release: cargo test --release -p granshear --test ladder_quick -- --ignored"]
fn the_quick_ladder_bounds_the_theory() {
    let out = std::env::temp_dir().join(format!("granshear-ladder-quick-{}", std::process::id()));
    let _ = std::fs::remove_dir_all(&out);
    let run = |extra: &[&str]| {
        Command::new(env!("CARGO_BIN_EXE_granshear"))
            .args(["ladder", "--quick", "--out"])
            .arg(&out)
            .args(extra)
            .output()
            .expect("granshear runs")
    };
    let first = run(&[]);
    assert!(
        first.status.success(),
        "{}",
        String::from_utf8_lossy(&first.stderr)
    );
    for base in ["rung1-haff", "rung2-shear-smooth", "rung3-shear-frictional"] {
        for ext in ["csv", "md", "svg"] {
            let p = out.join(format!("{base}.{ext}"));
            assert!(
                std::fs::metadata(&p).map(|m| m.len() > 0).unwrap_or(false),
                "{}",
                p.display()
            );
        }
    }
    // Refuses to overwrite (and says how not to), before running anything.
    let again = run(&["--rungs", "1"]);
    assert!(!again.status.success());
    assert!(String::from_utf8_lossy(&again.stderr).contains("--force"));

    // Rung 1.
    let haff = read(&out.join("rung1-haff.csv"));
    assert!(
        haff.comments[0].starts_with("granshear ladder"),
        "{:?}",
        haff.comments
    );
    assert!(haff
        .comments
        .iter()
        .any(|c| c.contains("printed and corrected")));
    let r = row(&haff, 0.1, 0.9);
    let (dem, se) = (r["chi0_dem"], r["chi0_se"]);
    assert!(r["seeds"] >= 4.0);
    assert!(
        (r["chi0_corrected"] / dem - 1.0).abs() < 3.0 * se / dem + 0.10,
        "{r:?}"
    );
    assert!((r["chi0_printed"] / dem - 1.0).abs() > 0.4, "{r:?}");
    for r in &haff.rows {
        assert!(
            (r["chi0_printed"] / r["chi0_dem"] - 1.0).abs() > 0.3,
            "{r:?}"
        );
    }

    // Rung 2.
    let smooth = read(&out.join("rung2-shear-smooth.csv"));
    let r = row(&smooth, 0.1, 0.9);
    let close = |q: &str| {
        let (d, s, t) = (
            r[&format!("{q}_dem")],
            r[&format!("{q}_se")],
            r[&format!("{q}_corrected")],
        );
        assert!((t / d - 1.0).abs() < 3.0 * s / d.abs() + 0.15, "{q}: {r:?}");
    };
    close("theta");
    close("pxy");
    assert!(r["theta_printed"] / r["theta_dem"] > 1.6, "{r:?}");
    for r in &smooth.rows {
        assert!(r["n1_dem"] > 3.0 * r["n1_se"], "{r:?}");
    }

    // Rung 3 against rung 2.
    let fric = read(&out.join("rung3-shear-frictional.csv"));
    for f in &fric.rows {
        let s = row(&smooth, f["nu"], f["e"]);
        let reduced = |r: &HashMap<String, f64>| r["theta_dem"] / r["a_dem"].powi(2);
        assert!(reduced(f) < reduced(s), "frictional {f:?} smooth {s:?}");
        assert!(f["e_fit"].is_nan() || f["e_fit"] < f["e"], "{f:?}");
    }
    std::fs::remove_dir_all(&out).unwrap();
}

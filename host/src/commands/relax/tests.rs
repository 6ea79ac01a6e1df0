//! Tests of `granshear relax`.

use super::*;
use clap::Parser;

#[derive(Parser)]
struct Wrap {
    #[command(flatten)]
    a: RelaxArgs,
}

#[test]
fn a_short_run_writes_its_files_and_refuses_to_overwrite_them() {
    let out = std::env::temp_dir().join(format!("granshear-relax-{}", std::process::id()));
    let _ = std::fs::remove_dir_all(&out);
    let args = |extra: &[&str]| {
        let mut v = vec![
            "x",
            "--out",
            out.to_str().unwrap(),
            "--height",
            "20",
            "--cells",
            "20",
        ];
        v.extend_from_slice(&["--time", "20", "--every", "5"]);
        v.extend_from_slice(extra);
        Wrap::parse_from(v).a
    };
    run(&args(&[])).unwrap();
    let csv = std::fs::read_to_string(out.join("relax.csv")).unwrap();
    assert!(csv.starts_with("# granshear relax: full model, corrected coefficients"));
    // 5 output times (t = 0, 5, 10, 15, 20) of 20 cells, plus the header.
    let rows = csv.lines().filter(|l| !l.starts_with('#')).count();
    assert_eq!(rows, 1 + 5 * 20);
    for f in [
        "series.csv",
        "summary.txt",
        "spacetime-nu.svg",
        "spacetime-uy.svg",
    ] {
        assert!(out.join(f).exists(), "{f}");
    }
    let err = run(&args(&[])).unwrap_err().to_string();
    assert!(err.contains("--force"), "{err}");
    run(&args(&[
        "--force",
        "--model",
        "simplified",
        "--coefficients",
        "printed",
    ]))
    .unwrap();
    // A dt beyond RK4's limit is refused with the limit.
    let err = format!(
        "{:#}",
        run(&args(&["--force", "--integrator", "rk4", "--dt", "50"])).unwrap_err()
    );
    assert!(err.contains("stability limit"), "{err}");
    let _ = std::fs::remove_dir_all(&out);
}

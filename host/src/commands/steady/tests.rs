//! Tests of `granshear steady`: the existence map and the fit to a run.

use super::*;
use clap::Parser;

#[derive(Parser)]
struct Wrap {
    #[command(flatten)]
    a: SteadyArgs,
}

/// With the corrected set the thesis's fit (p 0.10, tau -0.0017) has no steady solution;
/// `--existence-map` says why and still writes the map, whose corrected upper edges lie
/// inside the extended eps scan.
#[test]
fn existence_map_is_written_when_the_single_solve_has_no_solution() {
    let out = std::env::temp_dir().join(format!("granshear-steady-map-{}", std::process::id()));
    let w = Wrap::parse_from(["x", "--existence-map", "--out", out.to_str().unwrap()]);
    super::run(&w.a).unwrap();
    assert!(!out.join("steady.csv").exists());
    let c = read_columns(&out.join("existence.csv"), &["e", "eps_max_nu0.12"]).unwrap();
    // The lowest e with a band (the bands narrow toward e = 0.5, where the scan's 0.0025
    // step no longer resolves them): its eps_max lies above the scan's former top 0.2
    // (where the map was cut off), and below the necessary bound max eps_c(nu0) over the
    // admissible centres.
    let row = (0..c.rows())
        .find(|&k| c.get("eps_max_nu0.12")[k].is_finite())
        .expect("some e has a band");
    let (e, top) = (c.get("e")[row], c.get("eps_max_nu0.12")[row]);
    let co = Coefficients::new(e, CoefficientSet::Corrected).unwrap();
    let bound = (12..=90)
        .map(|k| critical_eps(&co, 0.01 * k as f64))
        .fold(0.0, f64::max);
    assert!(e < 0.6 && top > 0.2 && top < bound, "e {e}: {top} {bound}");
    std::fs::remove_dir_all(&out).unwrap();
}

/// A synthetic run: the model's own profile at p = 0.1, tau = -0.0017 on 180 slabs, written
/// at 4 output times with a time-dependent +-1% wiggle that the window average removes.
#[test]
fn fit_reads_a_run_and_recovers_its_stresses() {
    let base = std::env::temp_dir().join(format!("granshear-steady-fit-{}", std::process::id()));
    let run = base.join("run");
    std::fs::create_dir_all(&run).unwrap();
    let c = Coefficients::new(0.798, CoefficientSet::Printed).unwrap();
    let prob = Couette::new(c, 0.1, -0.0017, 180.0).unwrap();
    let y: Vec<f64> = (0..180).map(|k| -89.5 + k as f64).collect();
    let (_, nu, th, ux) = solve_on_grid(&prob, 0.12, Method::Quadrature, &y).unwrap();
    let mut s = String::from("t,y,nu,ux,uy,theta,omega,theta_rot\n");
    for (ti, t) in [10.0, 20.0, 30.0, 40.0].iter().enumerate() {
        // Times 30 and 40 form the window (last half); their wiggles cancel.
        let w = if ti % 2 == 0 { 1.01 } else { 0.99 };
        for k in 0..180 {
            s += &format!(
                "{t},{},{},{},0,{},0,0\n",
                y[k],
                nu[k] * w,
                ux[k] * w,
                th[k] * w
            );
        }
    }
    std::fs::write(run.join("profiles.csv"), s).unwrap();
    // The DEM's own stresses: rho_p (0.1, -0.0017) in the bulk at times 30 and 40 (the fit
    // window), something else at t = 10 and in the wall layers (left out of the means).
    let mut st = String::from("t,y,pxx,pxy,pyx,pyy,pxx_kin,pxy_kin,pyy_kin\n");
    for t in [10.0, 30.0, 40.0] {
        for &yk in &y {
            let bulk = t > 20.0 && yk.abs() < 85.0;
            let (pyy, pxy) = if bulk {
                (0.1 * RHO_P, -0.0017 * RHO_P)
            } else {
                (7.0, 7.0)
            };
            st += &format!("{t},{yk},0,{pxy},0,{pyy},0,0,0\n");
        }
    }
    std::fs::write(run.join("stress.csv"), st).unwrap();
    let out = base.join("out");
    let w = Wrap::parse_from([
        "x",
        "--fit",
        run.to_str().unwrap(),
        "--nu-bar",
        "0.12",
        "--coefficients",
        "printed",
        "--out",
        out.to_str().unwrap(),
    ]);
    super::run(&w.a).unwrap();
    let fit = std::fs::read_to_string(out.join("fit.txt")).unwrap();
    let get = |key: &str| -> f64 {
        let line = fit.lines().find(|l| l.starts_with(key)).unwrap();
        line.split('=').nth(1).unwrap().trim().parse().unwrap()
    };
    // Exact data after averaging: the fit tolerance (1e-3, see the kernel's fit test).
    assert!((get("p ") / 0.1 - 1.0).abs() < 1e-3, "{fit}");
    assert!((get("tau ") / -0.0017 - 1.0).abs() < 1e-3, "{fit}");
    // The DEM stresses of the same window, beside the fit: equal here.
    let dem = fit.lines().find(|l| l.starts_with("DEM stress")).unwrap();
    assert!(
        dem.contains("p = 1.000000e-1") && dem.contains("tau = -1.700000e-3"),
        "{dem}"
    );
    assert!(dem.contains("fit / DEM: p 1.000, tau 1.000"), "{dem}");
    for f in [
        "steady.csv",
        "dem_window.csv",
        "nu.svg",
        "theta.svg",
        "ux.svg",
    ] {
        assert!(out.join(f).exists(), "{f}");
    }
    // A second run into the same folder refuses to overwrite.
    assert!(super::run(&w.a).is_err());
    // A broken file names its line and column.
    std::fs::write(
        run.join("profiles.csv"),
        "t,y,nu,ux,uy,theta,omega,theta_rot\n1,2,x,0,0,1,0,0\n",
    )
    .unwrap();
    let err = format!("{:#}", read_dem(&run, None).err().unwrap());
    assert!(err.contains("line 2") && err.contains("'nu'"), "{err}");
    std::fs::remove_dir_all(&base).unwrap();
}

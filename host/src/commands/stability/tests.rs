//! Tests of the stability subcommands: consistent CSVs and the Kelvin columns.

use super::kelvin::kelvin_column;
use super::*;

#[test]
fn kelvin_columns_match_cell_by_cell_integration() {
    let b = BaseState::new(0.12, 0.798, 1.0, CoefficientSet::Printed).unwrap();
    let c = Coefficients::new(&b, Variant::Derived);
    let times: Vec<f64> = [0.0, 1.0, 2.0, 4.0, 8.0].iter().map(|s| s / b.a).collect();
    // atol far below every G (>= 1e-9 here): relative comparison throughout.
    let opts = OdeOptions::new(1e-10, 1e-22);
    let ky0s: Vec<f64> = (0..9).map(|j| centre(-0.3, 0.3, 9, j)).collect();
    for kx0 in [0.005, 0.1, 0.3] {
        let col = kelvin_column(&c, kx0, &ky0s, &times, &opts).unwrap();
        for (j, &ky0) in ky0s.iter().enumerate() {
            let mut one = vec![KelvinSample::default(); times.len()];
            shearing_mode_real(&c, kx0, ky0, &times, &mut one, &opts).unwrap();
            for (x, y) in col[j].iter().zip(one.iter()) {
                let g = y.amplification;
                // Both at rtol 1e-10: global errors ~1e-9 relative each.
                assert!(
                    (x.amplification - g).abs() < 2e-8 * g,
                    "{kx0}, {ky0}, t = {}: {} vs {g}",
                    y.t,
                    x.amplification
                );
                assert!((x.density - y.density).abs() < 2e-8 * g);
                assert!((x.growth - y.growth).abs() < 1e-6 * (1.0 + y.growth.abs()));
                // The same frozen matrix at the same time: identical arithmetic.
                assert_eq!(x.frozen, y.frozen);
                assert_eq!((x.t, x.ky), (y.t, y.ky));
            }
        }
    }
    // No shear along the column: the caller integrates cell by cell.
    assert!(kelvin_column(&c, 0.0, &ky0s, &times, &opts).is_none());
}

#[test]
fn maps_are_bit_identical_for_any_thread_count() {
    let common = Common {
        theta0: 1.0,
        variant: VariantArg::Derived,
        coefficients: CoefficientsArg::Printed,
        out: PathBuf::from("unused"),
        threads: 1,
        force: true,
    };
    let (_, c) = base(0.3, 0.7, &common).unwrap();
    let cell = |i: usize| growth(&c, 0.01 * (i % 7) as f64, 0.002 + 0.01 * i as f64).unwrap();
    let one = par_map(101, 1, cell);
    for t in [2, 3, 8, 200] {
        let many = par_map(101, t, cell);
        assert!(one
            .iter()
            .zip(many.iter())
            .all(|(a, b)| a.to_bits() == b.to_bits()));
    }
}

fn tmp_common(tag: &str) -> Common {
    Common {
        theta0: 1.0,
        variant: VariantArg::Derived,
        coefficients: CoefficientsArg::Printed,
        out: std::env::temp_dir().join(format!("granshear-stab-{tag}-{}", std::process::id())),
        threads: 2,
        force: true,
    }
}

/// Every row of a CSV has as many fields as its header.
fn check_csv(path: &Path, columns: usize) -> usize {
    let mut r = csv::ReaderBuilder::new()
        .comment(Some(b'#'))
        .from_path(path)
        .unwrap();
    assert_eq!(r.headers().unwrap().len(), columns, "{}", path.display());
    r.records()
        .map(|rec| assert_eq!(rec.unwrap().len(), columns))
        .count()
}

#[test]
fn every_subcommand_writes_consistent_csvs_on_a_small_grid() {
    let common = tmp_common("all");
    let ky = KyGrid {
        ky_min: 1e-3,
        ky_max: 0.5,
        ny: 6,
    };
    let cmds = [
        StabilityCommand::Dispersion(DispersionArgs {
            nu0: 0.4,
            e: 0.798,
            kx: 0.0,
            ky_min: 1e-3,
            ky_max: 0.5,
            points: 20,
            common: common.clone(),
        }),
        StabilityCommand::BandE(BandEArgs {
            nu0: 0.4,
            e_min: 0.6,
            e_max: 0.9,
            nx: 5,
            ky: ky.clone(),
            common: common.clone(),
        }),
        StabilityCommand::BandNu(BandNuArgs {
            e: 0.798,
            nu_min: 0.1,
            nu_max: 0.5,
            nx: 5,
            ky: ky.clone(),
            common: common.clone(),
        }),
        StabilityCommand::Map(MapArgs {
            ky: 0.05,
            e_min: 0.6,
            e_max: 0.9,
            nu_min: 0.1,
            nu_max: 0.5,
            nx: 4,
            ny: 3,
            common: common.clone(),
        }),
        StabilityCommand::Kelvin(KelvinArgs {
            nu0: 0.12,
            e: 0.798,
            kx_max: 0.2,
            ky_max: 0.2,
            nx: 3,
            ny: 4,
            strains: vec![0.0, 1.0],
            rtol: 1e-6,
            method: KelvinMethod::Segments,
            common: common.clone(),
        }),
        StabilityCommand::Channel(ChannelArgs {
            nu0: vec![0.12, 0.4],
            e_min: 0.6,
            e_max: 0.9,
            points: 3,
            ky_max: 1.0,
            ky_points: 50,
            delta: 180.0,
            common: common.clone(),
        }),
    ];
    for command in cmds {
        run(StabilityArgs { command }).unwrap();
    }
    let d = &common.out;
    assert_eq!(check_csv(&d.join("dispersion.csv"), 10), 20);
    assert_eq!(check_csv(&d.join("band_e.csv"), 3), 30);
    assert_eq!(check_csv(&d.join("band_e_edges.csv"), 7), 5);
    assert_eq!(check_csv(&d.join("band_nu.csv"), 3), 30);
    assert_eq!(check_csv(&d.join("map_e_nu.csv"), 4), 12);
    assert_eq!(check_csv(&d.join("kelvin.csv"), 9), 24);
    assert_eq!(check_csv(&d.join("channel.csv"), 7), 6);
    assert!(d.join("kelvin_density_strain1.svg").exists());
    std::fs::remove_dir_all(d).unwrap();
}

#[test]
fn bad_user_input_is_an_error_not_a_panic() {
    let common = Common {
        theta0: -1.0,
        variant: VariantArg::Derived,
        coefficients: CoefficientsArg::Printed,
        out: PathBuf::from("unused"),
        threads: 1,
        force: true,
    };
    assert!(base(0.12, 0.798, &common)
        .unwrap_err()
        .to_string()
        .contains("theta0"));
    assert!(check_grid("e", 1.0, 0.5, 10).is_err());
}

#[test]
fn a_panicking_cell_stops_the_map_instead_of_leaving_a_default() {
    let caught = std::panic::catch_unwind(|| {
        par_map(101, 3, |i| {
            assert!(i != 50, "cell 50 fails");
            i as f64
        })
    });
    assert!(caught.is_err(), "the panic of a cell was swallowed");
}

//! Tests of the scene format: defaults, errors with their places, round trips.

use super::*;

fn resolve(text: &str) -> Result<Resolved> {
    from_text("test.toml", text, "test")
}

fn err(text: &str) -> String {
    format!("{:#}", resolve(text).unwrap_err())
}

#[test]
fn the_shipped_scenes_resolve() {
    for f in [
        "thesis-shear",
        "thesis-e085",
        "thesis-smooth",
        "thesis-dense",
        "thesis-lees-edwards",
        "hertz-shear",
    ] {
        let path = Path::new(env!("CARGO_MANIFEST_DIR"))
            .join("../scenes")
            .join(format!("{f}.toml"));
        let r = load(&path).unwrap_or_else(|e| panic!("{f}: {e:#}"));
        assert_eq!(r.name, f);
    }
}

#[test]
fn thesis_shear_is_the_thesis_scene() {
    let r = resolve(THESIS_SHEAR).unwrap();
    let t = Scene::<f64>::thesis();
    assert_eq!(r.scene, t);
    assert_eq!(r.model, ModelKind::Frictional);
    let p = r.pair_contact().unwrap();
    assert!((p.e - 0.8853567).abs() < 1e-7);
    assert!((r.wall_contact().unwrap().e - 0.9175).abs() < 1e-4);
}

#[test]
fn round_trip_through_the_resolved_writer() {
    for text in [
        THESIS_SHEAR,
        "model = \"smooth\"\n[contact]\ne = 0.85\n[time]\ndt_over_tc = 0.01\nsteps = 7\n[boundary]\nkind = \"lees-edwards\"\n",
    ] {
        let a = resolve(text).unwrap();
        let written = a.to_toml();
        let b = resolve(&written).unwrap_or_else(|e| panic!("{e:#}\n{written}"));
        assert_eq!(a, b, "{written}");
        assert_eq!(b.to_toml(), written);
    }
}

#[test]
fn a_hertz_scene_takes_its_defaults_its_contact_time_and_round_trips() {
    let r = resolve("[contact]\nlaw = \"hertz\"\nk_n = 1e5\n[time]\ndt_over_tc = 0.01\n").unwrap();
    let h = r.hertz_scene().unwrap();
    let p = h.contact;
    // LAMMPS's defaults for the tangential spring and dashpot.
    assert_eq!(
        (p.k_n, p.k_t, p.eta_t),
        (1e5, 1e5 * 2.0 / 7.0, p.eta_n / 2.0)
    );
    // dt from the Hertz contact time at the impact speed, not the linear law's.
    assert!((h.dt / h.contact_time() - 0.01).abs() < 1e-12);
    assert_eq!(r.pair_contact(), None);
    let written = r.to_toml();
    let back = resolve(&written).unwrap_or_else(|e| panic!("{e:#}\n{written}"));
    assert_eq!(r, back, "{written}");
    for (bad, key) in [
        ("[contact]\nlaw = \"hooke\"\n", "contact.law"),
        ("[contact]\nlaw = \"hertz\"\ne = 0.9\n", "contact.e"),
        (
            "[contact]\nlaw = \"hertz\"\nnormal_force = \"linear\"\n",
            "contact.normal_force",
        ),
        ("[contact]\nlaw = \"hertz\"\nk_t = 0.0\n", "contact.k_t"),
        ("[contact]\nimpact_speed = 2.0\n", "contact.impact_speed"),
    ] {
        let e = err(bad);
        assert!(e.contains(key), "{bad}: {e}");
    }
}

#[test]
fn a_target_restitution_derives_eta_n() {
    let r = resolve("[contact]\ne = 0.85\n").unwrap();
    let c = r.pair_contact().unwrap();
    assert!((c.e - 0.85).abs() < 1e-12, "{}", c.e);
    assert!(
        (r.scene.contact.eta_n - 4.0017).abs() < 1e-4,
        "{}",
        r.scene.contact.eta_n
    );
    assert_eq!(r.scene.contact.eta_t, r.scene.contact.eta_n / 2.0);
    // The thesis's printed eta_n = 3 gives back its e.
    let back: f64 = eta_n_for(0.8853567, 3000.0, 0.5, EndOfContact::OverlapZero).unwrap();
    assert!((back - 3.0).abs() < 1e-5);
}

#[test]
fn dt_as_a_fraction_of_the_contact_time() {
    let r = resolve("[time]\ndt_over_tc = 0.05\n").unwrap();
    let t_c = r.scene.contact_time();
    assert!((r.scene.dt - 0.05 * t_c).abs() < 1e-15);
}

#[test]
fn bad_scenes_name_key_line_and_what_is_valid() {
    // unknown key: toml names it, the line and the valid keys
    let e = err("[contact]\nk_n = 3000.0\nmuu = 0.2\n");
    assert!(
        e.contains("muu") && e.contains("line 3") && e.contains("mu"),
        "{e}"
    );
    // unknown table
    let e = err("seed = 2\n[contacts]\n");
    assert!(e.contains("contacts") && e.contains("line 2"), "{e}");
    // wrong type
    let e = err("[particles]\ncount = \"many\"\n");
    assert!(e.contains("line 2") && e.contains("count"), "{e}");
    // negative stiffness
    let e = err("[contact]\n\nk_n = -5.0\n");
    assert!(
        e.contains("line 3") && e.contains("contact.k_n") && e.contains("> 0"),
        "{e}"
    );
    // area fraction that cannot be placed
    let e = err("[particles]\ncount = 50000\n");
    assert!(
        e.contains("line 2") && e.contains("particles.count") && e.contains("0.5"),
        "{e}"
    );
    // dt too large
    let e = err("[time]\ndt = 0.01\n");
    assert!(
        e.contains("line 2") && e.contains("time.dt") && e.contains("t_c / 10"),
        "{e}"
    );
    let e = err("[time]\ndt_over_tc = 0.5\n");
    assert!(e.contains("time.dt_over_tc") && e.contains("<= 0.1"), "{e}");
    // capacity too small
    let e = err("[capacity]\nneighbours = 4\n");
    assert!(
        e.contains("line 2") && e.contains("capacity.neighbours") && e.contains("at least 10"),
        "{e}"
    );
    let e = err("[capacity]\ncells = 10\n");
    assert!(
        e.contains("line 2") && e.contains("capacity.cells") && e.contains("needs"),
        "{e}"
    );
    // unknown enumerated value lists the valid ones
    let e = err("\nmodel = \"rough\"\n");
    assert!(e.contains("line 2") && e.contains("\"smooth\""), "{e}");
    // both e and eta_n
    let e = err("[contact]\neta_n = 3.0\ne = 0.85\n");
    assert!(e.contains("line 3") && e.contains("not both"), "{e}");
    // restitution out of range
    let e = err("[contact]\ne = 1.5\n");
    assert!(e.contains("contact.e") && e.contains("(0, 1]"), "{e}");
    // overdamped
    let e = err("[contact]\neta_n = 200.0\n");
    assert!(e.contains("line 2") && e.contains("overdamped"), "{e}");
    // box too small for the cell list (kernel error, mapped to the key)
    let e = err("[particles]\ncount = 2\n[box]\nwidth = 3.0\n");
    assert!(e.contains("box.width") && e.contains("line 4"), "{e}");
    // walls-only keys with Lees-Edwards
    let e = err("[boundary]\nkind = \"lees-edwards\"\ngamma = 3.0\n");
    assert!(e.contains("line 3") && e.contains("boundary.gamma"), "{e}");
}

#[test]
fn neighbour_bound() {
    assert_eq!(max_neighbours(1.4, 1.0), 12);
}

/// The wall-speed limits from the thesis's contact (against a heavy wall disc the reduced mass
/// is ~m = 1, so t_c = pi / sqrt(k_n - (eta_n / 2)^2) = pi / sqrt(3000 - 2.25) = 0.0574): the bumps
/// pass a disc in sigma / U, so U = 17.4 is the last speed they resolve; an undamped impact at
/// U compresses a contact by U t_c / pi, a tenth of a diameter at U = 5.5.
#[test]
fn wall_speeds_beyond_the_contact_time_are_refused_and_deep_impacts_warned() {
    let at = |u: f64| resolve(&format!("[boundary]\nspeed = {u:?}\n")).map(|r| r.wall_speed());
    let t_c = resolve("").unwrap().wall_contact().unwrap().t_c;
    assert!((t_c - 0.0574).abs() < 1e-3, "{t_c}");
    assert_eq!(at(1.0).unwrap(), Ok(None));
    assert_eq!(at(0.0).unwrap(), Ok(None));
    let deep = 0.11 * std::f64::consts::PI / t_c;
    assert!(at(deep)
        .unwrap()
        .unwrap()
        .unwrap()
        .contains("compress a contact"));
    assert!(at(0.09 * std::f64::consts::PI / t_c).unwrap() == Ok(None));
    let e = format!("{:#}", at(1.01 / t_c).unwrap_err());
    assert!(
        e.contains("line 2: boundary.speed") && e.contains("less than the contact time"),
        "{e}"
    );
}

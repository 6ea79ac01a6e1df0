//! The committed seed cases and the known limitations, one case each.

use super::decode::next_up;
use super::*;

/// Hand-made edge cases, each with a file name, that `tests/fuzz_corpus.rs` keeps in
/// `fuzz/corpus/contact_law/` as `seed-<name>` (regenerate with `GRANSHEAR_WRITE_SEEDS=1`).
pub fn seed_cases() -> Vec<(&'static str, Case)> {
    let base = Case::thesis();
    let with = |f: &dyn Fn(&mut Case)| {
        let mut c = base;
        f(&mut c);
        c
    };
    let f32c = |c: Case| Case {
        precision: Precision::F32,
        ..c
    };
    let smooth = |c: Case| Case {
        model: ModelKind::Smooth,
        ..c
    };
    let repulsive = |mut c: Case| {
        c.params.normal_force = NormalForce::Repulsive;
        c
    };
    let b = safe_bound(Precision::F64);
    let approaching_first_touch = with(&|c| {
        c.kin = PairKinematics {
            dx: 1.0 - 1e-4,
            dy: 0.0,
            dvx: -1.0,
            dvy: 0.2,
            spin_sum: 0.0,
        };
        c.u_t = 0.0;
    });
    let receding_last_touch = with(&|c| {
        c.kin = PairKinematics {
            dx: 1.0 - 1e-5,
            dy: 0.0,
            dvx: 10.0,
            dvy: 0.0,
            spin_sum: 0.0,
        };
        c.dt = 1e-5;
    });
    let sliding = with(&|c| {
        c.kin = PairKinematics {
            dx: 0.0,
            dy: 0.99,
            dvx: 3.0,
            dvy: -0.1,
            spin_sum: -4.0,
        };
        c.u_t = 0.0;
    });
    let sticking_history = with(&|c| {
        c.kin = PairKinematics {
            dx: -0.7,
            dy: -0.7,
            dvx: 0.01,
            dvy: -0.01,
            spin_sum: 0.0,
        };
        c.u_t = 1e-3;
    });
    let all_huge = |v: f64| {
        let mut c = base;
        c.params.k_n = v;
        c.params.eta_n = v;
        c.params.k_t = v;
        c.params.eta_t = v;
        c.params.mu = v;
        c.params.diameter = v;
        c.kin = PairKinematics {
            dx: v / 2.0,
            dy: -v / 3.0,
            dvx: -v,
            dvy: v,
            spin_sum: v,
        };
        c.u_t = -v;
        c.dt = v;
        c
    };
    vec![
        (
            // Once a known bug: 1/k_t overflowed, and mu = 0 stored a NaN history.
            "subnormal-k-t-frictionless",
            with(&|c| {
                c.params.k_t = 1e-310;
                c.params.mu = 0.0;
                c.u_t = 0.0;
            }),
        ),
        ("thesis", base),
        ("thesis-f32", f32c(base)),
        ("thesis-smooth", smooth(base)),
        ("thesis-repulsive", repulsive(base)),
        (
            "coincident",
            with(&|c| {
                c.kin.dx = 0.0;
                c.kin.dy = 0.0;
            }),
        ),
        (
            "coincident-negative-zero",
            with(&|c| {
                c.kin.dx = -0.0;
                c.kin.dy = -0.0;
            }),
        ),
        (
            "coincident-smooth-f32",
            f32c(smooth(with(&|c| {
                c.kin.dx = 0.0;
                c.kin.dy = 0.0;
            }))),
        ),
        (
            "exactly-touching",
            with(&|c| {
                c.kin.dx = 1.0;
                c.kin.dy = 0.0;
            }),
        ),
        (
            "one-ulp-inside",
            with(&|c| {
                c.kin.dx = next_up(1.0, Precision::F64) - f64::EPSILON;
                c.kin.dy = 0.0;
            }),
        ),
        (
            "one-ulp-inside-f32",
            f32c(with(&|c| {
                c.kin.dx = f64::from(1.0f32 - f32::EPSILON / 2.0);
                c.kin.dy = 0.0;
            })),
        ),
        (
            "separated",
            with(&|c| {
                c.kin.dx = 3.0;
                c.kin.dy = -2.0;
            }),
        ),
        (
            "nearly-coincident",
            with(&|c| {
                c.kin.dx = 1e-12;
                c.kin.dy = -1e-13;
            }),
        ),
        (
            "huge-overlap-big-disc",
            with(&|c| {
                c.params.diameter = 1e6;
                c.kin.dx = 1.0;
            }),
        ),
        ("approaching-first-touch", approaching_first_touch),
        (
            "approaching-first-touch-smooth",
            smooth(approaching_first_touch),
        ),
        ("receding-last-touch", receding_last_touch),
        (
            "receding-last-touch-repulsive",
            repulsive(receding_last_touch),
        ),
        (
            "receding-last-touch-repulsive-f32",
            f32c(repulsive(receding_last_touch)),
        ),
        ("sliding-fresh", sliding),
        ("sliding-fresh-f32", f32c(sliding)),
        (
            "sliding-against-history",
            with(&|c| {
                c.kin = sliding.kin;
                c.u_t = 0.5;
            }),
        ),
        ("sticking-history", sticking_history),
        (
            "pure-spin",
            with(&|c| {
                c.kin.dvx = 0.0;
                c.kin.dvy = 0.0;
                c.kin.spin_sum = 10.0;
                c.u_t = 0.0;
            }),
        ),
        (
            "frictionless-elastic",
            with(&|c| {
                c.params.eta_n = 0.0;
                c.params.eta_t = 0.0;
                c.params.k_t = 0.0;
                c.params.mu = 0.0;
            }),
        ),
        (
            "zero-k-t-sliding",
            with(&|c| {
                c.params.k_t = 0.0;
                c.kin = sliding.kin;
            }),
        ),
        ("zero-dt", with(&|c| c.dt = 0.0)),
        ("subnormal-dt", with(&|c| c.dt = f64::from_bits(3))),
        (
            "subnormal-distance-normal-not-unit",
            with(&|c| {
                c.kin.dx = 2e-162;
                c.kin.dy = 0.0;
            }),
        ),
        (
            "subnormal-distance-normal-wrong-direction",
            with(&|c| {
                c.kin.dx = -1e-170;
                c.kin.dy = 0.0;
            }),
        ),
        ("negative-dt", with(&|c| c.dt = -THESIS_DT)),
        ("nan-dx", with(&|c| c.kin.dx = f64::NAN)),
        ("inf-dvy", with(&|c| c.kin.dvy = f64::INFINITY)),
        ("nan-spin", with(&|c| c.kin.spin_sum = f64::NAN)),
        ("neg-inf-history", with(&|c| c.u_t = f64::NEG_INFINITY)),
        ("nan-dt-f32", f32c(with(&|c| c.dt = f64::NAN))),
        ("invalid-k-n", with(&|c| c.params.k_n = -3000.0)),
        ("invalid-mu-nan", with(&|c| c.params.mu = f64::NAN)),
        ("invalid-diameter-zero", with(&|c| c.params.diameter = 0.0)),
        ("all-1e100-overflows", all_huge(1e100)),
        ("all-at-safe-bound", all_huge(b)),
        (
            "all-at-safe-bound-f32",
            f32c(all_huge(safe_bound(Precision::F32))),
        ),
        (
            "tiny-magnitudes",
            with(&|c| {
                c.params.k_n = 1e-300;
                c.params.eta_n = 1e-300;
                c.params.k_t = 1e-75;
                c.params.eta_t = 1e-300;
                c.kin.dvx = -1e-300;
                c.kin.dvy = 1e-300;
                c.kin.spin_sum = 1e-300;
                c.u_t = 1e-300;
                c.dt = 1e-300;
            }),
        ),
        (
            "huge-stiffness-fast",
            with(&|c| {
                c.params.k_n = 1e60;
                c.params.k_t = 1e60;
                c.kin.dvx = -1e30;
                c.kin.dvy = 1e30;
            }),
        ),
        (
            "strong-damping-pulls",
            with(&|c| {
                c.params.eta_n = 1e4;
                c.kin.dvx = 5.0;
            }),
        ),
        (
            "strong-damping-pulls-repulsive-smooth",
            repulsive(smooth(with(&|c| {
                c.params.eta_n = 1e4;
                c.kin.dvx = 5.0;
            }))),
        ),
        (
            "tiny-distance-at-normal-limit",
            with(&|c| {
                c.kin.dx = 2f64.powi(-511);
                c.kin.dy = -(2f64.powi(-511));
            }),
        ),
    ]
}

/// The known limitations (module docs), one case each, kept in `fuzz/known_bugs/contact_law/`:
/// they fail [`check_contact_case_strict`] and pass [`check_case`].
pub fn known_bug_cases() -> Vec<(&'static str, Case)> {
    let base = Case::thesis();
    let with = |f: &dyn Fn(&mut Case)| {
        let mut c = base;
        f(&mut c);
        c
    };
    vec![
        (
            "tiny-diameter-misses-overlap",
            with(&|c| {
                c.params.diameter = 1e-200;
                c.kin.dx = 5e-201;
                c.kin.dy = 0.0;
            }),
        ),
        (
            "huge-diameter-misses-overlap",
            with(&|c| {
                c.params.diameter = 1e200;
                c.kin.dx = 5e199;
                c.kin.dy = 0.0;
            }),
        ),
        (
            // The smooth model: a rotating one now reports this input as Overflow, because
            // the window's Coulomb limit overflows first (dem::friction); the normal force's
            // saturation itself is unchanged.
            "linear-law-saturates-overflowing-pull",
            with(&|c| {
                c.model = ModelKind::Smooth;
                c.params.eta_n = 1e300;
                c.kin.dvx = 1e10;
                c.dt = 1e-3;
            }),
        ),
    ]
}

//! `[time]` and `[output]`: the time step, the run's length and the output intervals.

use super::*;

/// `[time]`: dt (given, or a fraction of the contact time t_c; at most t_c / 10) into
/// `scene.dt`, and the run's length.
pub(super) fn resolve(t: &TimeFile, at: &Place<'_>, scene: &mut Scene<f64>) -> Result<Length> {
    let t_c = scene.contact_time();
    scene.dt = match (&t.dt, &t.dt_over_tc) {
        (Some(_), Some(_)) => bail!(at.err(
            "time.dt_over_tc",
            &t.dt_over_tc,
            "",
            "give either time.dt or time.dt_over_tc, not both"
        )),
        (Some(_), None) => at.positive("time.dt", &t.dt, 0.0)?,
        (None, _) => at.positive("time.dt_over_tc", &t.dt_over_tc, 0.02)? * t_c,
    };
    if scene.dt > t_c / 10.0 {
        let (key, v) = if t.dt.is_some() {
            ("time.dt", &t.dt)
        } else {
            ("time.dt_over_tc", &t.dt_over_tc)
        };
        bail!(at.err(
            key,
            v,
            "0.02",
            &format!(
                "dt = {:.4e} does not resolve the contact (t_c = {t_c:.4e}): it must be at most t_c / 10 = {:.4e} (time.dt_over_tc <= 0.1; 0.02 is usual)",
                scene.dt,
                t_c / 10.0
            )
        ));
    }
    let length = match (&t.duration, &t.steps) {
        (Some(_), Some(_)) => bail!(at.err(
            "time.steps",
            &t.steps,
            "",
            "give either time.duration or time.steps, not both"
        )),
        (_, Some(s)) => Length::Steps(*s.get_ref()),
        _ => Length::Time(at.positive("time.duration", &t.duration, 5000.0)?),
    };
    Ok(length)
}

/// `[output]`: the intervals (each at least one step `dt`) and the profile slabs.
pub(super) fn outputs(o: &OutputFile, at: &Place<'_>, dt: f64) -> Result<Outputs> {
    let outputs = Outputs {
        energy_interval: at.positive("output.energy_interval", &o.energy_interval, 1.0)?,
        profile_interval: at.positive("output.profile_interval", &o.profile_interval, 10.0)?,
        profile_sample_interval: at.positive(
            "output.profile_sample_interval",
            &o.profile_sample_interval,
            0.1,
        )?,
        slabs: val(&o.slabs).unwrap_or(180),
        dump_interval: at.positive("output.dump_interval", &o.dump_interval, 100.0)?,
    };
    if outputs.slabs == 0 || outputs.slabs > 100_000 {
        bail!(at.err(
            "output.slabs",
            &o.slabs,
            "180",
            "must be between 1 and 100000"
        ));
    }
    for (key, v, x) in [
        (
            "output.energy_interval",
            &o.energy_interval,
            outputs.energy_interval,
        ),
        (
            "output.profile_sample_interval",
            &o.profile_sample_interval,
            outputs.profile_sample_interval,
        ),
        (
            "output.dump_interval",
            &o.dump_interval,
            outputs.dump_interval,
        ),
    ] {
        if x < dt {
            bail!(at.err(
                key,
                v,
                "",
                &format!("must be at least one time step dt = {:.4e}", dt)
            ));
        }
    }
    if outputs.profile_interval < outputs.profile_sample_interval {
        bail!(at.err(
            "output.profile_interval",
            &o.profile_interval,
            "10",
            &format!(
                "must be at least output.profile_sample_interval = {}",
                outputs.profile_sample_interval
            )
        ));
    }

    Ok(outputs)
}

//! The rows a run writes: energy.csv, contacts.csv, and the dump frames.

use super::*;

/// Steps every this many steps, at least 1.
pub(super) fn every(interval: f64, dt: f64) -> u64 {
    ((interval / dt).round() as u64).max(1)
}

pub(super) fn row(w: &mut csv::Writer<std::fs::File>, name: &str, values: &[f64]) -> Result<()> {
    w.write_record(values.iter().map(|v| v.to_string()))
        .with_context(|| format!("cannot write {name}"))
}

/// The energy row of the current state.
pub(super) fn energy_row<M: Model>(sim: &Sim<'_, f64, M>) -> [f64; 6] {
    let e = energies(sim);
    let c = sim.clock();
    let (lo, hi) = match sim.scene().boundary {
        Boundary::Walls(_) => (c.walls[0].u, c.walls[1].u),
        Boundary::LeesEdwards { speed } => (-speed, speed),
    };
    [c.time, e.translational, e.rotational, e.total(), lo, hi]
}

/// Writes the contact statistics of the current state (counts; `in_contact` of the particles).
pub(super) fn contacts_row<M: Model>(
    w: &mut csv::Writer<std::fs::File>,
    sim: &Sim<'_, f64, M>,
    coordination: &mut [u32],
) -> Result<()> {
    let c = contact_stats(sim, coordination).map_err(|e| anyhow!("contact statistics: {e}"))?;
    let values = [c.pairs, c.wall_pairs, c.in_contact, c.binary, c.sliding].map(f64::from);
    let mut line = vec![sim.clock().time];
    line.extend(values);
    row(w, "contacts.csv", &line)?;
    w.flush().context("cannot write contacts.csv")
}

/// The dump frame of the current state: free discs by identity, then the wall discs.
pub(super) fn frame<M: Model>(sim: &Sim<'_, f64, M>) -> Frame {
    let s = sim.scene();
    let p = sim.particles();
    let c = sim.clock();
    let mut discs: Vec<Disc> = (0..p.id.len())
        .map(|i| Disc {
            id: p.id[i],
            kind: 1,
            pos: p.pos[i],
            vel: p.vel[i],
            omega: p.spin.get(i).copied().unwrap_or(0.0),
        })
        .collect();
    discs.sort_by_key(|d| d.id);
    let (wall_pos, wall_vel) = sim.wall_discs();
    for (k, (&pos, &vel)) in wall_pos.iter().zip(wall_vel).enumerate() {
        discs.push(Disc {
            id: (s.particles + k) as u32,
            kind: 2,
            pos,
            vel,
            omega: 0.0,
        });
    }
    Frame {
        time: c.time,
        step: c.steps,
        width: s.width,
        height: s.height,
        periodic_y: matches!(s.boundary, Boundary::LeesEdwards { .. }),
        diameter: s.contact.diameter,
        discs,
    }
}

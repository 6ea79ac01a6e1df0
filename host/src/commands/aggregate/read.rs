//! A sweep task's results read back as one run: the rows of its parts joined in time order.
//!
//! A finished task's run is the chain of parts that ends in its finished part ([`task::chain`]).
//! From each part but the last, the rows before the step at which the next part took over are
//! kept: energy and contact rows with t below the next part's start, profile and stress rows
//! whose averaging interval (t is its midpoint) ends by then. The next part starts with a row
//! at its start time, so nothing is counted twice.

use std::path::Path;

use anyhow::{bail, Context, Result};

use crate::commands::sweep::manifest::Entry;
use crate::commands::sweep::task::{self, part_dir, State};
use crate::output::columns::{CONTACT_COLUMNS, ENERGY_COLUMNS};
use crate::output::table::{read_columns, Columns};
use crate::scene::{self, Resolved};

/// The columns of profiles.csv read here.
pub const PROFILE_COLUMNS: [&str; 6] = ["t", "y", "nu", "ux", "theta", "omega"];
/// The columns of stress.csv read here.
pub const STRESS_COLUMNS: [&str; 5] = ["t", "y", "pxx", "pxy", "pyy"];

/// One finished task's files, joined over its parts.
#[derive(Debug, Clone)]
pub struct Run {
    /// The task's id.
    pub id: usize,
    /// Its scene.
    pub scene: Resolved,
    /// energy.csv ([`ENERGY_COLUMNS`]).
    pub energy: Columns,
    /// contacts.csv ([`CONTACT_COLUMNS`]).
    pub contacts: Columns,
    /// profiles.csv ([`PROFILE_COLUMNS`]).
    pub profiles: Columns,
    /// stress.csv ([`STRESS_COLUMNS`]).
    pub stress: Columns,
}

/// Reads task `entry` of the sweep in `dir`; `None` if the task has not finished.
pub fn run(dir: &Path, entry: &Entry) -> Result<Option<Run>> {
    let out = dir.join(&entry.out);
    let State::Finished { part } = task::state(&out, entry)? else {
        return Ok(None);
    };
    let scene = scene::load(&dir.join(&entry.scene))?;
    let half_block = 0.5 * scene.outputs.profile_interval;
    let chain = task::chain(&out, part)?;
    let mut files: [Option<Columns>; 4] = [None, None, None, None];
    let names: [(&str, &[&str]); 4] = [
        ("energy.csv", &ENERGY_COLUMNS),
        ("contacts.csv", &CONTACT_COLUMNS),
        ("profiles.csv", &PROFILE_COLUMNS),
        ("stress.csv", &STRESS_COLUMNS),
    ];
    for (i, &(k, until)) in chain.iter().enumerate() {
        let folder = part_dir(&out, k);
        // The time at which the next part took over: its first energy row.
        let t_next = match until {
            None => f64::INFINITY,
            Some(_) => {
                let (next, _) = chain[i + 1];
                let e = read_columns(&part_dir(&out, next).join("energy.csv"), &["t"])?;
                match e.get("t").first() {
                    Some(&t) => t,
                    None => bail!("{}: energy.csv has no rows", part_dir(&out, next).display()),
                }
            }
        };
        for (slot, (name, cols)) in files.iter_mut().zip(names) {
            let c = read_columns(&folder.join(name), cols)
                .with_context(|| format!("task {}", entry.id))?;
            // Rows at an energy interval (>= dt >> 1e-6) apart; interval ends to rounding.
            let rows_at_points = name == "energy.csv" || name == "contacts.csv";
            let keep: Vec<usize> = (0..c.rows())
                .filter(|&r| {
                    let t = c.get("t")[r];
                    if rows_at_points {
                        t < t_next - 1e-6
                    } else {
                        t + half_block <= t_next + 1e-6
                    }
                })
                .collect();
            append(slot, &c, &keep);
        }
    }
    let [Some(energy), Some(contacts), Some(profiles), Some(stress)] = files else {
        bail!("task {}: no parts to read", entry.id);
    };
    Ok(Some(Run {
        id: entry.id,
        scene,
        energy,
        contacts,
        profiles,
        stress,
    }))
}

fn append(slot: &mut Option<Columns>, c: &Columns, rows: &[usize]) {
    let acc = slot.get_or_insert_with(|| Columns {
        names: c.names.clone(),
        data: vec![Vec::new(); c.names.len()],
    });
    for (dst, src) in acc.data.iter_mut().zip(&c.data) {
        dst.extend(rows.iter().map(|&r| src[r]));
    }
}

//! What a run records after each step (energy and contact rows, profile and stress blocks,
//! dump frames), and where the recording stands at a checkpoint ([`RunMark`]), so that a
//! resumed run continues its files exactly where the checkpoint left them.

use std::fs::{File, OpenOptions};
use std::io::{Seek, SeekFrom};

use super::*;
use crate::output::checkpoint::{RunMark, Sums};
use crate::output::columns::{CONTACT_COLUMNS, ENERGY_COLUMNS, PROFILE_COLUMNS, STRESS_COLUMNS};

/// The data files of a run, in the order a [`RunMark`] lists them.
pub(super) const DATA: [&str; 5] = [
    "energy.csv",
    "profiles.csv",
    "stress.csv",
    "contacts.csv",
    "dump.lammpstrj",
];

type Csv = csv::Writer<File>;

/// The run's writers and the sums of the profile interval in progress.
pub(super) struct Recorder<'b> {
    energy: Csv,
    profiles: Csv,
    stress_csv: Csv,
    contacts: Csv,
    dump: DumpWriter,
    sums: ProfileSums<'b, f64>,
    stress: StressSums<'b, f64>,
    coordination: Vec<u32>,
    interval_start: f64,
    /// Steps between energy rows, profile blocks, profile samples, dump frames.
    every: [u64; 4],
    r: Resolved,
}

impl<'b> Recorder<'b> {
    /// New files (with their headers) in `dir`.
    pub(super) fn create(
        r: &Resolved,
        dir: &OutputDir,
        profile_buffer: &'b mut [f64],
        stress_buffer: &'b mut [f64],
    ) -> Result<Self> {
        let csv = |name: &str, header: &[&str]| -> Result<Csv> {
            let path = dir.file(name)?;
            let mut w = csv::Writer::from_path(&path)
                .with_context(|| format!("cannot create {}", path.display()))?;
            w.write_record(header)
                .with_context(|| format!("cannot write {}", path.display()))?;
            Ok(w)
        };
        Self::assemble(
            r,
            [
                csv("energy.csv", &ENERGY_COLUMNS)?,
                csv("profiles.csv", &PROFILE_COLUMNS)?,
                csv("stress.csv", &STRESS_COLUMNS)?,
                csv("contacts.csv", &CONTACT_COLUMNS)?,
            ],
            DumpWriter::create(&dir.file("dump.lammpstrj")?)?,
            profile_buffer,
            stress_buffer,
        )
    }

    /// The files of `dir` cut back to their lengths at the checkpoint `mark` and opened for
    /// appending; the sums of the interval in progress restored.
    pub(super) fn reopen(
        r: &Resolved,
        dir: &OutputDir,
        profile_buffer: &'b mut [f64],
        stress_buffer: &'b mut [f64],
        mark: &RunMark,
    ) -> Result<Self> {
        let [energy, profiles, stress, contacts, dump] =
            DATA.map(|name| cut_back(dir.path(), name, mark));
        let csv = |f: Result<File>| f.map(|f| csv::WriterBuilder::new().from_writer(f));
        let dump_path = dir.path().join("dump.lammpstrj");
        let mut rec = Self::assemble(
            r,
            [csv(energy)?, csv(profiles)?, csv(stress)?, csv(contacts)?],
            DumpWriter::from_file(dump?, &dump_path),
            profile_buffer,
            stress_buffer,
        )?;
        let what = "the checkpoint's profile sums";
        restore(&mut profile_parts(&mut rec.sums), &mark.profiles, what)?;
        rec.sums.snapshots = mark.profiles.snapshots;
        let what = "the checkpoint's stress sums";
        restore(&mut stress_parts(&mut rec.stress), &mark.stress, what)?;
        rec.stress.snapshots = mark.stress.snapshots;
        rec.interval_start = mark.interval_start;
        Ok(rec)
    }

    fn assemble(
        r: &Resolved,
        [energy, profiles, stress_csv, contacts]: [Csv; 4],
        dump: DumpWriter,
        profile_buffer: &'b mut [f64],
        stress_buffer: &'b mut [f64],
    ) -> Result<Self> {
        let (dt, o, slabs) = (r.scene.dt, &r.outputs, r.outputs.slabs);
        Ok(Self {
            energy,
            profiles,
            stress_csv,
            contacts,
            dump,
            sums: ProfileSums::from_buffer(profile_buffer, slabs)
                .ok_or_else(|| anyhow!("profile storage for {slabs} slabs"))?,
            stress: StressSums::from_buffer(stress_buffer, slabs)
                .ok_or_else(|| anyhow!("stress storage for {slabs} slabs"))?,
            coordination: vec![0u32; r.scene.discs()],
            interval_start: 0.0,
            every: [
                every(o.energy_interval, dt),
                every(o.profile_interval, dt),
                every(o.profile_sample_interval, dt),
                every(o.dump_interval, dt),
            ],
            r: r.clone(),
        })
    }

    /// The rows of the initial state (t = 0).
    pub(super) fn first_rows<M: Model>(&mut self, sim: &Sim<'_, f64, M>) -> Result<()> {
        row(&mut self.energy, "energy.csv", &energy_row(sim))?;
        self.energy.flush()?;
        contacts_row(&mut self.contacts, sim, &mut self.coordination)?;
        self.dump.write(&frame(sim))?;
        self.interval_start = sim.clock().time;
        Ok(())
    }

    /// Records what step `step` (of a run ending at `end`) is due to; the total energy if an
    /// energy row was written.
    pub(super) fn after_step<M: Model>(
        &mut self,
        sim: &Sim<'_, f64, M>,
        step: u64,
        end: u64,
    ) -> Result<Option<f64>> {
        let [e_every, p_every, s_every, d_every] = self.every;
        if step.is_multiple_of(s_every) {
            self.sums.accumulate(sim);
            self.stress.accumulate(sim);
        }
        let mut energy = None;
        if step.is_multiple_of(e_every) || step == end {
            let er = energy_row(sim);
            row(&mut self.energy, "energy.csv", &er)?;
            self.energy.flush()?;
            contacts_row(&mut self.contacts, sim, &mut self.coordination)?;
            energy = Some(er[3]);
        }
        if step.is_multiple_of(p_every) && self.sums.snapshots > 0 {
            self.profile_block(sim.clock().time)?;
        }
        if step.is_multiple_of(d_every) || step == end {
            self.dump.write(&frame(sim))?;
        }
        Ok(energy)
    }

    /// The rows of the profile interval that ends at `t_now`, then new sums.
    fn profile_block(&mut self, t_now: f64) -> Result<()> {
        let s = &self.r.scene;
        let i_over_m = s.inertia / s.mass;
        let t_mid = 0.5 * (self.interval_start + t_now);
        for k in 0..self.r.outputs.slabs {
            let sl = self
                .sums
                .slab(k, s.width, s.height, s.contact.diameter, i_over_m);
            let values = [
                t_mid,
                sl.y,
                sl.nu,
                sl.ux,
                sl.uy,
                sl.theta,
                sl.omega,
                sl.theta_rot,
            ];
            row(&mut self.profiles, "profiles.csv", &values)?;
        }
        self.profiles.flush()?;
        for k in 0..self.r.outputs.slabs {
            let p = self.stress.slab(k, s.width, s.height, s.mass);
            let values = [
                t_mid,
                p.y,
                p.xx,
                p.xy,
                p.yx,
                p.yy,
                p.kinetic[0],
                p.kinetic[1],
                p.kinetic[2],
            ];
            row(&mut self.stress_csv, "stress.csv", &values)?;
        }
        self.stress_csv.flush()?;
        self.sums.clear();
        self.stress.clear();
        self.interval_start = t_now;
        Ok(())
    }

    /// Flushes every file to the disk and says where the recording stands.
    pub(super) fn mark(&mut self, end_step: u64) -> Result<RunMark> {
        let mut files = Vec::with_capacity(DATA.len());
        for (name, w) in DATA.iter().zip([
            &mut self.energy,
            &mut self.profiles,
            &mut self.stress_csv,
            &mut self.contacts,
        ]) {
            w.flush().with_context(|| format!("cannot write {name}"))?;
            files.push((name.to_string(), synced_len(w.get_ref(), name)?));
        }
        let dump = self.dump.flushed_file()?;
        files.push((DATA[4].to_string(), synced_len(dump, DATA[4])?));
        Ok(RunMark {
            end_step,
            interval_start: self.interval_start,
            profiles: Sums {
                values: profile_parts(&mut self.sums)
                    .iter()
                    .flat_map(|p| p.iter().copied())
                    .collect(),
                snapshots: self.sums.snapshots,
            },
            stress: Sums {
                values: stress_parts(&mut self.stress)
                    .iter()
                    .flat_map(|p| p.iter().copied())
                    .collect(),
                snapshots: self.stress.snapshots,
            },
            files,
        })
    }
}

/// The file's contents made durable; its length.
fn synced_len(f: &File, name: &str) -> Result<u64> {
    f.sync_data()
        .and_then(|()| f.metadata())
        .map(|m| m.len())
        .with_context(|| format!("cannot write {name}"))
}

/// Opens `dir/name` for appending after cutting it back to its length in `mark`.
fn cut_back(dir: &Path, name: &str, mark: &RunMark) -> Result<File> {
    let path = dir.join(name);
    let Some(&(_, len)) = mark.files.iter().find(|(n, _)| n == name) else {
        bail!("the checkpoint does not record {name}");
    };
    let mut f = OpenOptions::new()
        .write(true)
        .open(&path)
        .with_context(|| format!("cannot open {} to continue it", path.display()))?;
    let now = f.metadata().map(|m| m.len()).unwrap_or(0);
    if now < len {
        bail!(
            "{} holds {now} bytes, fewer than the {len} it held at the checkpoint: it was changed after the run stopped",
            path.display()
        );
    }
    f.set_len(len)
        .and_then(|()| f.seek(SeekFrom::End(0)))
        .with_context(|| format!("cannot cut {} back to the checkpoint", path.display()))?;
    Ok(f)
}

/// The slices of profile sums, in field order.
fn profile_parts<'s>(p: &'s mut ProfileSums<'_, f64>) -> [&'s mut [f64]; 6] {
    [
        &mut *p.count,
        &mut *p.vx,
        &mut *p.vy,
        &mut *p.v2,
        &mut *p.spin,
        &mut *p.spin2,
    ]
}

/// The slices of stress sums, in field order.
fn stress_parts<'s>(p: &'s mut StressSums<'_, f64>) -> [&'s mut [f64]; 10] {
    [
        &mut *p.count,
        &mut *p.vx,
        &mut *p.vy,
        &mut *p.vxx,
        &mut *p.vxy,
        &mut *p.vyy,
        &mut *p.cxx,
        &mut *p.cxy,
        &mut *p.cyx,
        &mut *p.cyy,
    ]
}

/// Copies saved sums back into their slices (the lengths must agree).
fn restore(parts: &mut [&mut [f64]], saved: &Sums, name: &str) -> Result<()> {
    let total: usize = parts.iter().map(|p| p.len()).sum();
    if saved.values.len() != total {
        bail!(
            "{name}: {} values for {total} slots (a checkpoint of other output slabs)",
            saved.values.len()
        );
    }
    let mut rest = &saved.values[..];
    for p in parts.iter_mut() {
        let (head, tail) = rest.split_at(p.len());
        p.copy_from_slice(head);
        rest = tail;
    }
    Ok(())
}

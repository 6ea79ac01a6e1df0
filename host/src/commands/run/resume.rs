//! `granshear run --resume RUN`: a run continued from its checkpoint.
//!
//! Everything is checked before any file changes: the checkpoint (header, checksum, decoding),
//! its stored scene against its stored state, a scene file given beside it (every differing
//! field named), the kernel's validation of the state ([`Sim::resume`]: indices, and the
//! physical state: finite, inside the box, below the speed bound), and the output files'
//! lengths against the checkpoint's record. Then the run's files are cut back to their
//! lengths at the checkpoint (in its own folder) or copied up to there (into a new folder),
//! and the run continues.

use std::fs::File;
use std::io::Read;

use super::*;
use crate::output::checkpoint::Checkpoint;

/// Continues the run whose folder (or checkpoint file) is `from`.
pub(super) fn resume(from: &Path, args: &RunArgs, opts: &Options) -> Result<Summary> {
    let ck_path = if from.is_dir() {
        from.join("checkpoint.postcard")
    } else {
        from.to_path_buf()
    };
    if !ck_path.is_file() {
        bail!(
            "--resume {}: no checkpoint {} (a run writes it at its start; a folder without one holds no run, or a run stopped while starting: run it again with --force)",
            from.display(),
            ck_path.display()
        );
    }
    let run_dir = match ck_path.parent() {
        Some(p) if !p.as_os_str().is_empty() => p.to_path_buf(),
        _ => PathBuf::from("."),
    };
    let ck = Checkpoint::load(&ck_path)?;
    let name = ck_path.display().to_string();
    let mut r = scene::from_text(
        &format!("the scene stored in {name}"),
        &ck.scene_toml,
        "run",
    )?;
    let model = match r.model {
        ModelKind::Frictional => Frictional::NAME,
        ModelKind::Smooth => Smooth::NAME,
    };
    if r.scene != ck.scene || r.capacity != ck.capacity || ck.model != model {
        bail!("{name}: the stored scene file does not describe the stored state: the checkpoint is inconsistent");
    }
    if let Some(file) = &args.scene {
        let given = scene::load(file)?;
        let diffs = scene::differences(&r, &given);
        if !diffs.is_empty() {
            bail!(
                "{} is not the scene of {name}: {}; resume without a scene file (the checkpoint holds its scene), or start a new run",
                file.display(),
                diffs.join("; ")
            );
        }
    }
    match r.model {
        ModelKind::Frictional => check_state::<Frictional>(&r, &ck, &name)?,
        ModelKind::Smooth => check_state::<Smooth>(&r, &ck, &name)?,
    }
    let at = ck.clock.steps;
    let end = match length_override(args)? {
        Some(more) => at
            .checked_add(more.steps(r.scene.dt))
            .ok_or_else(|| anyhow!("--time/--steps: the run would end beyond step 2^64"))?,
        None => ck.run.end_step,
    };
    if end <= at {
        bail!(
            "the run of {name} is complete (step {at}, t = {:.4}): give --time T or --steps N to continue it for longer",
            ck.clock.time
        );
    }
    let extended = end != ck.run.end_step;
    if extended {
        r.length = Length::Steps(end);
    }
    for (file, len) in &ck.run.files {
        let path = run_dir.join(file);
        let now = std::fs::metadata(&path).map(|m| m.len()).ok();
        if now.is_none_or(|n| n < *len) {
            bail!(
                "{}: {} at the checkpoint, {} now: the run's files no longer match its checkpoint",
                path.display(),
                len,
                now.map_or("missing".to_string(), |n| format!("{n} bytes"))
            );
        }
    }

    let out = args.out.clone().unwrap_or_else(|| run_dir.clone());
    let own = same_folder(&out, &run_dir);
    let dir = if own {
        OutputDir::create(&out, true)?
    } else {
        let dir = OutputDir::prepare(&out, opts.force, &outputs())?;
        for (file, len) in &ck.run.files {
            copy_prefix(&run_dir.join(file), &dir.file(file)?, *len)?;
        }
        dir
    };
    if extended || !own {
        let path = out.join("scene.toml");
        std::fs::write(&path, r.to_toml())
            .with_context(|| format!("cannot write {}", path.display()))?;
    }
    eprintln!(
        "resuming {} at t = {:.4} (step {at}) to step {end} in {}",
        r.name,
        ck.clock.time,
        out.display()
    );
    let start = Some((ck, end));
    let summary = match r.model {
        ModelKind::Frictional => drive::simulate::<Frictional>(&r, &dir, opts, start)?,
        ModelKind::Smooth => drive::simulate::<Smooth>(&r, &dir, opts, start)?,
    };
    finish(&out, opts, summary)
}

/// The kernel's checks of the stored state (on copies: nothing is changed yet), and the
/// buffer sizes against the capacity.
fn check_state<M: Model>(r: &Resolved, ck: &Checkpoint, name: &str) -> Result<()> {
    let size = r.storage::<M>()?;
    if ck.reals.len() != size.reals || ck.indices.len() != size.indices {
        bail!(
            "{name}: buffers of {} reals and {} indices, but the capacity needs {} and {}",
            ck.reals.len(),
            ck.indices.len(),
            size.reals,
            size.indices
        );
    }
    let (mut reals, mut indices) = (ck.reals.clone(), ck.indices.clone());
    Sim::<f64, M>::resume(&r.scene, &r.capacity, &mut reals, &mut indices, ck.clock)
        .map(|_| ())
        .map_err(|e| anyhow!("{name}: {e}"))
}

/// Whether two paths name the same folder (both exist and resolve to one place).
fn same_folder(a: &Path, b: &Path) -> bool {
    match (a.canonicalize(), b.canonicalize()) {
        (Ok(a), Ok(b)) => a == b,
        _ => false,
    }
}

/// The first `len` bytes of `from` into a new file `to`.
fn copy_prefix(from: &Path, to: &Path, len: u64) -> Result<()> {
    let what = || format!("copying {} to {}", from.display(), to.display());
    let mut src = File::open(from).with_context(what)?.take(len);
    let mut dst = File::create(to).with_context(what)?;
    let copied = std::io::copy(&mut src, &mut dst).with_context(what)?;
    if copied != len {
        bail!("{}: {copied} of {len} bytes", what());
    }
    Ok(())
}

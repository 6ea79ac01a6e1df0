//! The run loop: the simulation stepped in segments that end at a checkpoint (when one is due,
//! on a signal, or at the run's end).
//!
//! Between segments the kernel's buffers are free (no `Sim` borrows them), so they are saved
//! as they are, and the next segment continues through [`Sim::resume`], exactly as a resumed
//! run would: a run that is interrupted and resumed takes the same path as one that is not.

use super::record::Recorder;
use super::*;
use crate::output::checkpoint::{Checkpoint, RunMark};

/// Where a run starts: fresh, or from a checkpoint with the step it now ends at.
pub(super) type Start = Option<(Checkpoint, u64)>;

/// Why a segment ended.
enum Stop {
    /// A checkpoint is due.
    Due,
    /// The run reached its last step.
    End,
    /// SIGINT or SIGTERM (its number).
    Signal(i32),
}

/// The run loop for model `M` and the kernel scene `s` of `r` (its contact law `L`): from a
/// fresh start or from a checkpoint, to the end step. Checkpoints are written for the linear
/// law only (their format holds its scene).
pub(super) fn simulate<M: Model, L: ContactLaw<f64>>(
    r: &Resolved,
    s: &Scene<f64, L>,
    dir: &OutputDir,
    opts: &Options,
    start: Start,
) -> Result<Summary> {
    let checkpoints = r.hertz_scene().is_none();
    let slabs = r.outputs.slabs;
    let mut profile_buffer = vec![0.0f64; ProfileSums::<f64>::buffer_len(slabs)];
    let mut stress_buffer = vec![0.0f64; StressSums::<f64>::buffer_len(slabs)];
    let ck_path = dir.path().join("checkpoint.postcard");
    let (mut reals, mut indices, mut clock, mut rec, end) = match start {
        Some((ck, end)) => {
            let rec = Recorder::reopen(r, dir, &mut profile_buffer, &mut stress_buffer, &ck.run)?;
            (ck.reals, ck.indices, ck.clock, rec, end)
        }
        None => {
            let size = r.storage::<M>()?;
            let (mut reals, mut indices) = (vec![0.0f64; size.reals], vec![0u32; size.indices]);
            let mut rec = Recorder::create(r, dir, &mut profile_buffer, &mut stress_buffer)?;
            let clock = {
                let mut sim = Sim::<f64, M, L>::new(s, &r.capacity, &mut reals, &mut indices)
                    .map_err(|e| anyhow!("scene {}: {e}", r.name))?;
                sim.randomize(&mut Rng::new(r.seed), r.temperature)
                    .map_err(|e| scene::init_error(&r.name, e))?;
                rec.first_rows(&sim)?;
                *sim.clock()
            };
            let end = r.length.steps(s.dt);
            if checkpoints {
                save::<M>(r, &ck_path, clock, &reals, &indices, rec.mark(end)?)?;
            }
            (reals, indices, clock, rec, end)
        }
    };

    let threads = match opts.threads {
        Some(t) => t,
        None => crate::threads::for_scene(s.particles)?,
    };
    let cross = Parallel::<f64>::room_for(s, threads);
    let parallel_size = Parallel::<f64>::storage(&r.capacity, cross);
    let (mut preals, mut pindices) = if threads > 1 {
        (
            vec![0.0f64; parallel_size.reals],
            vec![0u32; parallel_size.indices],
        )
    } else {
        (Vec::new(), Vec::new())
    };
    let mut parallel = if threads > 1 {
        let pool = Pool::new(threads).map_err(|e| anyhow!(e))?;
        let par = Parallel::new(&r.capacity, cross, &mut preals, &mut pindices, threads)
            .map_err(|e| anyhow!("parallel storage: {e}"))?;
        Some((pool, par))
    } else {
        None
    };

    let signals = interrupt::Guard::install()?;
    let first_step = clock.steps;
    let ck_steps = opts.checkpoints.every_time.map(|t| every(t, s.dt));
    let mut progress = Progress::new(end.saturating_sub(first_step), s.particles);
    let started = Instant::now();
    let mut last_checkpoint = Instant::now();
    loop {
        let stop = {
            let mut sim = Sim::<f64, M, L>::resume(s, &r.capacity, &mut reals, &mut indices, clock)
                .map_err(|e| anyhow!("checkpoint of scene {}: {e}", r.name))?;
            let stop = loop {
                if sim.clock().steps >= end {
                    break Stop::End;
                }
                let stepped = match &mut parallel {
                    Some((pool, par)) => sim.step_parallel(par, pool),
                    None => sim.step(),
                };
                stepped.map_err(|e| step_error(r, e, sim.clock().time))?;
                let step = sim.clock().steps;
                let energy = rec.after_step(&sim, step, end)?;
                let done = step - first_step;
                match energy {
                    Some(e) => progress.update(done, sim.clock().time, Some(e)),
                    None if step.is_multiple_of(2048) => {
                        progress.update(done, sim.clock().time, None)
                    }
                    None => {}
                }
                if step >= end {
                    break Stop::End;
                }
                if let Some(sig) = signals.raised() {
                    break Stop::Signal(sig);
                }
                let due_time = ck_steps.is_some_and(|k| step.is_multiple_of(k));
                let due_wall = opts
                    .checkpoints
                    .every_wall
                    .is_some_and(|w| last_checkpoint.elapsed() >= w);
                if due_time || due_wall {
                    break Stop::Due;
                }
            };
            clock = *sim.clock();
            stop
        };
        if checkpoints {
            save::<M>(r, &ck_path, clock, &reals, &indices, rec.mark(end)?)?;
        }
        last_checkpoint = Instant::now();
        match stop {
            Stop::Due => {}
            Stop::End => break,
            Stop::Signal(signal) => {
                progress.finish();
                return Err(Interrupted {
                    signal,
                    time: clock.time,
                    step: clock.steps,
                    end,
                    dir: dir.path().to_path_buf(),
                }
                .into());
            }
        }
    }
    drop(signals);
    progress.finish();
    let seconds = started.elapsed().as_secs_f64();
    let steps = clock.steps - first_step;
    Ok(Summary {
        steps,
        time: clock.time,
        seconds,
        particle_steps_per_second: s.particles as f64 * steps as f64 / seconds.max(1e-9),
    })
}

/// Saves the state between two steps (the buffers no `Sim` borrows) with the run's mark.
fn save<M: Model>(
    r: &Resolved,
    path: &Path,
    clock: granshear_kernel::dem::sim::Clock<f64>,
    reals: &[f64],
    indices: &[u32],
    run: RunMark,
) -> Result<()> {
    Checkpoint::of::<M>(r, clock, reals.to_vec(), indices.to_vec(), run).save(path)
}

//! SIGINT and SIGTERM during a run: the step in progress finishes, a checkpoint is written, the
//! files are flushed, and the run ends with [`Interrupted`] (exit status 128 + the signal's
//! number, and a message saying how to resume). A second signal while that happens ends the
//! process at once (the previous checkpoint stays valid: checkpoints are replaced atomically).

use std::sync::atomic::{AtomicBool, AtomicUsize, Ordering};
use std::sync::Arc;

use signal_hook::consts::{SIGINT, SIGTERM};
use signal_hook::SigId;

use super::*;

/// The handlers of one run, removed again when it ends (a signal after the run, during the
/// plots, has its default effect).
pub(super) struct Guard {
    raised: Arc<AtomicUsize>,
    ids: Vec<SigId>,
}

impl Guard {
    /// Installs the handlers.
    pub(super) fn install() -> Result<Self> {
        let raised = Arc::new(AtomicUsize::new(0));
        let again = Arc::new(AtomicBool::new(false));
        let mut ids = Vec::new();
        for sig in [SIGINT, SIGTERM] {
            let code = 128 + sig as u32;
            // The first handler ends the process if the flag set by the second is already up.
            ids.push(signal_hook::flag::register_conditional_shutdown(
                sig,
                code as i32,
                Arc::clone(&again),
            )?);
            ids.push(signal_hook::flag::register(sig, Arc::clone(&again))?);
            ids.push(signal_hook::flag::register_usize(
                sig,
                Arc::clone(&raised),
                sig as usize,
            )?);
        }
        Ok(Self { raised, ids })
    }

    /// The signal received, if any.
    pub(super) fn raised(&self) -> Option<i32> {
        match self.raised.load(Ordering::Relaxed) {
            0 => None,
            s => Some(s as i32),
        }
    }
}

impl Drop for Guard {
    fn drop(&mut self) {
        for id in self.ids.drain(..) {
            signal_hook::low_level::unregister(id);
        }
    }
}

/// A run stopped by a signal after saving its checkpoint.
#[derive(Debug)]
pub struct Interrupted {
    /// The signal's number.
    pub signal: i32,
    /// Simulated time at the checkpoint.
    pub time: f64,
    /// Step at the checkpoint.
    pub step: u64,
    /// The step the run was to end at.
    pub end: u64,
    /// The run's folder.
    pub dir: PathBuf,
}

impl Interrupted {
    /// The process's exit status: 128 + the signal's number, as a shell reports it.
    pub fn exit_code(&self) -> u8 {
        (128 + self.signal).clamp(1, 255) as u8
    }
}

impl std::fmt::Display for Interrupted {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        let name = match self.signal {
            SIGINT => "SIGINT",
            SIGTERM => "SIGTERM",
            _ => "a signal",
        };
        write!(
            f,
            "interrupted by {name} at t = {:.4} (step {} of {}); the state is saved in {}: continue the run with `granshear run --resume {}`",
            self.time,
            self.step,
            self.end,
            self.dir.join("checkpoint.postcard").display(),
            self.dir.display()
        )
    }
}

impl std::error::Error for Interrupted {}

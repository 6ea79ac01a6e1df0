//! What the person running it sees: a progress bar on a terminal, log lines otherwise; and a
//! step error told with the run's time and the scene's terms.

use super::*;

/// What the person running it sees: a bar on a terminal, log lines otherwise.
pub(super) struct Progress {
    pub(super) bar: Option<ProgressBar>,
    pub(super) total: u64,
    pub(super) start: Instant,
    pub(super) last_log: Instant,
    pub(super) particles: f64,
    /// The last total energy seen (shown between energy rows).
    pub(super) energy: f64,
}

impl Progress {
    pub(super) fn new(total: u64, particles: usize) -> Self {
        let bar = std::io::stderr().is_terminal().then(|| {
            let b = ProgressBar::new(total);
            b.set_style(
                ProgressStyle::with_template("{bar:30} {pos}/{len} steps  {msg}  ETA {eta}")
                    .unwrap_or_else(|_| ProgressStyle::default_bar()),
            );
            b
        });
        let now = Instant::now();
        Self {
            bar,
            total,
            start: now,
            last_log: now,
            particles: particles as f64,
            energy: f64::NAN,
        }
    }

    pub(super) fn update(&mut self, step: u64, time: f64, e_total: Option<f64>) {
        if let Some(e) = e_total {
            self.energy = e;
        }
        let e_total = self.energy;
        let secs = self.start.elapsed().as_secs_f64().max(1e-9);
        let rate = self.particles * step as f64 / secs;
        match &self.bar {
            Some(b) => {
                b.set_position(step);
                b.set_message(format!(
                    "t = {time:.1}  E = {e_total:.4e}  {rate:.3e} particle-steps/s"
                ));
            }
            None => {
                if self.last_log.elapsed() >= Duration::from_secs(30) || step == self.total {
                    self.last_log = Instant::now();
                    let left = (self.total - step) as f64 * secs / step.max(1) as f64;
                    eprintln!(
                        "step {step}/{} ({:.1}%)  t = {time:.2}  E = {e_total:.5e}  {rate:.3e} particle-steps/s  ETA {:.0} s",
                        self.total,
                        100.0 * step as f64 / self.total.max(1) as f64,
                        left
                    );
                }
            }
        }
    }

    pub(super) fn finish(&self) {
        if let Some(b) = &self.bar {
            b.finish();
        }
    }
}

/// The step error as an actionable message.
pub(super) fn step_error(r: &Resolved, e: StepError, time: f64) -> anyhow::Error {
    let hint = match e {
        StepError::Capacity(CapacityError::Neighbours { .. }) => format!(
            "raise capacity.neighbours in the scene (now {})",
            r.capacity.neighbours
        ),
        StepError::NonFinite { .. } => "lower time.dt (or time.dt_over_tc)".to_string(),
        StepError::Escaped { .. } => {
            "a disc got through a wall: lower time.dt or check the wall parameters".to_string()
        }
        _ => String::new(),
    };
    anyhow!("the run stopped at t = {time:.4}: {e}; {hint}")
}

//! `granshear.Sim`: a running simulation that owns the kernel's storage.
//!
//! The kernel's `Sim` borrows its two buffers (the caller owns all storage). [`Owned`] keeps the
//! buffers and the `Sim` that borrows them in one struct (ouroboros, no unsafe code), so a step
//! from Python is a plain call into the kernel: no copy and no re-validation of the state.
//! Stepping releases the GIL (`Python::detach`) in chunks of about [`CHUNK_WORK`]
//! particle-steps, between which it checks for signals, so that Ctrl-C interrupts a long
//! `step(n)` and other Python threads run meanwhile.
//!
//! A new `Sim` is started exactly as `granshear run` starts a run (the scene's storage, the
//! kernel's `Sim::new`, `randomize` with the scene's seed and temperature), so equal scenes
//! give bit-identical states in Python and on the command line. Checkpoints are the host's
//! format (`granshear_io::output::checkpoint`): `Sim.resume` reads a `checkpoint.postcard` of a
//! `granshear run` as well as the bytes of `Sim.checkpoint()`.

use granshear_io::output::checkpoint::{Checkpoint, RunMark};
use granshear_io::scene::{self, ModelKind, Resolved};
use granshear_kernel::dem::error::{InitError, SetupError, StepError as KernelStepError};
use granshear_kernel::dem::observe::state_hash;
use granshear_kernel::dem::sim::Clock;
use granshear_kernel::dem::{Frictional, Model, Sim as KernelSim, Smooth};
use granshear_kernel::rng::Rng;
use ouroboros::self_referencing;
use pyo3::prelude::*;
use pyo3::types::{PyBytes, PyDict};

use crate::errors::{chain, shown, CapacityError, CheckpointError, SceneError, StepError};
use crate::observe;
use crate::scene::Scene;

/// Particle-steps per GIL release: a few milliseconds of stepping, so that Ctrl-C answers at
/// once while the release costs nothing measurable.
const CHUNK_WORK: u64 = 1 << 20;

/// A simulation of model `M` with the buffers it borrows.
#[self_referencing]
pub struct Owned<M: Model + 'static> {
    reals: Vec<f64>,
    indices: Vec<u32>,
    #[borrows(mut reals, mut indices)]
    #[not_covariant]
    sim: KernelSim<'this, f64, M>,
}

/// The simulation of one model.
pub enum Inner {
    Frictional(Owned<Frictional>),
    Smooth(Owned<Smooth>),
}

/// Runs `$body` with `$s` bound to `&KernelSim` (or `&mut` with `mut`), whatever the model.
macro_rules! with_sim {
    ($inner:expr, $s:ident => $body:expr) => {
        match $inner {
            Inner::Frictional(o) => o.with_sim(|$s| $body),
            Inner::Smooth(o) => o.with_sim(|$s| $body),
        }
    };
    ($inner:expr, mut $s:ident => $body:expr) => {
        match $inner {
            Inner::Frictional(o) => o.with_sim_mut(|$s| $body),
            Inner::Smooth(o) => o.with_sim_mut(|$s| $body),
        }
    };
}

fn setup_error(e: SetupError) -> PyErr {
    match e {
        SetupError::Capacity(_) => shown::<CapacityError>(e),
        _ => shown::<SceneError>(e),
    }
}

fn init_error(name: &str, e: InitError) -> PyErr {
    chain::<SceneError>(scene::init_error(name, e))
}

fn step_error(e: KernelStepError) -> PyErr {
    match e {
        KernelStepError::Capacity(_) => shown::<CapacityError>(e),
        _ => shown::<StepError>(e),
    }
}

/// Zeroed buffers for `r` with model `M`, or `CapacityError` if they would not fit.
fn buffers<M: Model>(r: &Resolved) -> PyResult<(Vec<f64>, Vec<u32>)> {
    let size = r.storage::<M>().map_err(chain::<CapacityError>)?;
    Ok((vec![0.0; size.reals], vec![0; size.indices]))
}

/// A fresh start of `r`: as `granshear run` starts a run.
fn start<M: Model>(r: &Resolved) -> PyResult<Owned<M>> {
    let (reals, indices) = buffers::<M>(r)?;
    OwnedTryBuilder {
        reals,
        indices,
        sim_builder: |reals: &mut Vec<f64>, indices: &mut Vec<u32>| {
            let mut sim = KernelSim::<f64, M>::new(&r.scene, &r.capacity, reals, indices)
                .map_err(setup_error)?;
            sim.randomize(&mut Rng::new(r.seed), r.temperature)
                .map_err(|e| init_error(&r.name, e))?;
            Ok(sim)
        },
    }
    .try_build()
}

/// The simulation of `r` continued from saved buffers and clock (validated by the kernel).
fn resume<M: Model>(
    r: &Resolved,
    reals: Vec<f64>,
    indices: Vec<u32>,
    clock: Clock<f64>,
) -> PyResult<Owned<M>> {
    OwnedTryBuilder {
        reals,
        indices,
        sim_builder: |reals: &mut Vec<f64>, indices: &mut Vec<u32>| {
            KernelSim::<f64, M>::resume(&r.scene, &r.capacity, reals, indices, clock)
                .map_err(|e| shown::<CheckpointError>(format!("the checkpoint's state: {e}")))
        },
    }
    .try_build()
}

/// The checkpoint bytes of `o`, and `o` rebuilt from the same buffers.
fn save<M: Model>(r: &Resolved, o: Owned<M>) -> PyResult<(Vec<u8>, Owned<M>)> {
    let clock = o.with_sim(|s| *s.clock());
    let heads = o.into_heads();
    let ck = Checkpoint::of::<M>(r, clock, heads.reals, heads.indices, RunMark::default());
    let bytes = ck.encode().map_err(chain::<CheckpointError>);
    let o = resume::<M>(r, ck.reals, ck.indices, clock)?;
    Ok((bytes?, o))
}

/// A simulation of a `Scene`: the kernel's state, stepped from Python.
///
/// Arrays (`positions`, `velocities`, `spins`, `ids`) are fresh numpy copies, one row per disc
/// in order of identity (row k is the disc created k-th), whatever the kernel's storage order.
#[pyclass(module = "granshear")]
pub struct Sim {
    scene: Scene,
    inner: Option<Inner>,
}

impl Sim {
    fn inner(&self) -> PyResult<&Inner> {
        self.inner.as_ref().ok_or_else(|| {
            shown::<CheckpointError>("this Sim lost its state in a failed checkpoint")
        })
    }

    fn inner_mut(&mut self) -> PyResult<&mut Inner> {
        self.inner.as_mut().ok_or_else(|| {
            shown::<CheckpointError>("this Sim lost its state in a failed checkpoint")
        })
    }

    fn clock(&self) -> PyResult<Clock<f64>> {
        Ok(with_sim!(self.inner()?, s => *s.clock()))
    }
}

#[pymethods]
impl Sim {
    /// Starts `scene` as `granshear run` does: its storage, random non-overlapping positions
    /// and Maxwellian velocities from its seed and temperature, time zero.
    #[new]
    fn new(scene: &Scene) -> PyResult<Self> {
        let r = &scene.resolved;
        let inner = match r.model {
            ModelKind::Frictional => Inner::Frictional(start::<Frictional>(r)?),
            ModelKind::Smooth => Inner::Smooth(start::<Smooth>(r)?),
        };
        Ok(Self {
            scene: scene.clone(),
            inner: Some(inner),
        })
    }

    /// Advances `n` steps of dt with the GIL released (other Python threads run meanwhile).
    /// Raises `StepError` if a disc leaves the box or becomes non-finite, `CapacityError` if
    /// a disc has more neighbours than the capacity; `KeyboardInterrupt` stops it between
    /// chunks of steps, with the state at a whole step.
    fn step(&mut self, py: Python<'_>, n: u64) -> PyResult<()> {
        let chunk = (CHUNK_WORK / self.scene.resolved.scene.particles.max(1) as u64).max(1);
        let mut left = n;
        while left > 0 {
            let k = left.min(chunk);
            let inner = self.inner_mut()?;
            py.detach(|| with_sim!(inner, mut s => s.run(k)))
                .map_err(step_error)?;
            left -= k;
            if left > 0 {
                py.check_signals()?;
            }
        }
        Ok(())
    }

    /// The scene it runs.
    #[getter]
    fn scene(&self) -> Scene {
        self.scene.clone()
    }

    /// Simulated time.
    #[getter]
    fn time(&self) -> PyResult<f64> {
        Ok(self.clock()?.time)
    }

    /// Steps taken since the start.
    #[getter]
    fn steps(&self) -> PyResult<u64> {
        Ok(self.clock()?.steps)
    }

    /// Neighbour-list rebuilds since the start.
    #[getter]
    fn rebuilds(&self) -> PyResult<u64> {
        Ok(self.clock()?.rebuilds)
    }

    /// Positions (N, 2): x in [0, W), y between the walls (or in the Lees-Edwards period).
    #[getter]
    fn positions<'py>(&self, py: Python<'py>) -> PyResult<Bound<'py, PyAny>> {
        with_sim!(self.inner()?, s => observe::by_identity(py, s, |p| p.pos))
    }

    /// Velocities (N, 2).
    #[getter]
    fn velocities<'py>(&self, py: Python<'py>) -> PyResult<Bound<'py, PyAny>> {
        with_sim!(self.inner()?, s => observe::by_identity(py, s, |p| p.vel))
    }

    /// Spins omega (N,); zeros for the smooth model (no rotation).
    #[getter]
    fn spins<'py>(&self, py: Python<'py>) -> PyResult<Bound<'py, PyAny>> {
        with_sim!(self.inner()?, s => observe::spins(py, s))
    }

    /// The identity of each row of the arrays: 0, 1, ..., N-1 (rows are ordered by identity).
    #[getter]
    fn ids<'py>(&self, py: Python<'py>) -> PyResult<Bound<'py, PyAny>> {
        with_sim!(self.inner()?, s => observe::ids(py, s))
    }

    /// Positions (M, 2) of the wall discs, the lower wall's then the upper's (empty for
    /// Lees-Edwards); their identities are N, N+1, ...
    #[getter]
    fn wall_positions<'py>(&self, py: Python<'py>) -> PyResult<Bound<'py, PyAny>> {
        with_sim!(self.inner()?, s => observe::walls(py, s))
    }

    /// Kinetic energies of the free discs and the elastic energy stored in the contacts:
    /// `{"translational", "rotational", "kinetic", "contact"}`.
    fn energy<'py>(&self, py: Python<'py>) -> PyResult<Bound<'py, PyDict>> {
        with_sim!(self.inner()?, s => observe::energy(py, s))
    }

    /// The y-profiles of the current state over `slabs` slabs of the box height: a dict of
    /// arrays `y` (slab centres), `nu`, `ux`, `uy`, `theta`, `omega`, `theta_rot` (one snapshot;
    /// the conventions of `profiles.csv`).
    fn profiles<'py>(&self, py: Python<'py>, slabs: usize) -> PyResult<Bound<'py, PyDict>> {
        with_sim!(self.inner()?, s => observe::profiles(py, s, slabs))
    }

    /// The pressure tensor of the current state over `slabs` slabs: arrays `y`, `xx`, `xy`,
    /// `yx`, `yy` (kinetic plus contact) and `kinetic` (slabs, 3: P_xx, P_xy, P_yy), in units
    /// of m / t^2 as `stress.csv`.
    fn stress<'py>(&self, py: Python<'py>, slabs: usize) -> PyResult<Bound<'py, PyDict>> {
        with_sim!(self.inner()?, s => observe::stress(py, s, slabs))
    }

    /// The touching pairs of the current state: arrays `i`, `j` (identities; j >= N is a wall
    /// disc), `branch` (M, 2) = x_i - x_j, `f_n`, `f_t`, `force` (M, 2) on i, `overlap` and the
    /// tangential history `u_t`. Empty before the first step.
    fn contacts<'py>(&self, py: Python<'py>) -> PyResult<Bound<'py, PyDict>> {
        with_sim!(self.inner()?, s => observe::contacts(py, s))
    }

    /// The FNV-1a hash of the state's bits that `tests/golden.rs` pins: equal hashes mean
    /// bit-identical states.
    fn state_hash(&self) -> PyResult<u64> {
        Ok(with_sim!(self.inner()?, s => state_hash(s)))
    }

    /// The complete state as bytes in granshear's checkpoint format (as `granshear run`
    /// writes `checkpoint.postcard`); `Sim.resume` continues it bit-identically.
    fn checkpoint<'py>(&mut self, py: Python<'py>) -> PyResult<Bound<'py, PyBytes>> {
        let r = self.scene.resolved.clone();
        let (bytes, inner) = match self.inner.take() {
            Some(Inner::Frictional(o)) => {
                let (b, o) = save(&r, o)?;
                (b, Inner::Frictional(o))
            }
            Some(Inner::Smooth(o)) => {
                let (b, o) = save(&r, o)?;
                (b, Inner::Smooth(o))
            }
            None => {
                return Err(self
                    .inner()
                    .err()
                    .unwrap_or_else(|| shown::<CheckpointError>("no state")))
            }
        };
        self.inner = Some(inner);
        Ok(PyBytes::new(py, &bytes))
    }

    /// Continues a simulation from checkpoint bytes (`Sim.checkpoint()`, or the
    /// `checkpoint.postcard` of a `granshear run`). Raises `CheckpointError` for anything that
    /// is not a valid checkpoint of this format version.
    #[staticmethod]
    fn resume(data: &[u8]) -> PyResult<Self> {
        let ck = Checkpoint::decode(data, "checkpoint").map_err(chain::<CheckpointError>)?;
        let r = scene::from_text("the scene stored in the checkpoint", &ck.scene_toml, "run")
            .map_err(chain::<CheckpointError>)?;
        let model = match r.model {
            ModelKind::Frictional => Frictional::NAME,
            ModelKind::Smooth => Smooth::NAME,
        };
        if r.scene != ck.scene || r.capacity != ck.capacity || ck.model != model {
            return Err(shown::<CheckpointError>(
                "the stored scene file does not describe the stored state: the checkpoint is inconsistent",
            ));
        }
        let inner = match r.model {
            ModelKind::Frictional => Inner::Frictional(resume(&r, ck.reals, ck.indices, ck.clock)?),
            ModelKind::Smooth => Inner::Smooth(resume(&r, ck.reals, ck.indices, ck.clock)?),
        };
        Ok(Self {
            scene: Scene::of(r, ck.scene_toml),
            inner: Some(inner),
        })
    }

    fn __repr__(&self) -> String {
        let (t, n) = self
            .clock()
            .map(|c| (c.time, c.steps))
            .unwrap_or((f64::NAN, 0));
        format!(
            "Sim(scene={:?}, time={t}, steps={n})",
            self.scene.resolved.name
        )
    }
}

"""Type stubs of granshear (the extension module granshear._granshear)."""

from os import PathLike
from typing import Any, Literal, Optional, Sequence, Union

import numpy as np
import numpy.typing as npt

FloatArray = npt.NDArray[np.float64]
Coefficients = Literal["corrected", "printed"]

class GranshearError(Exception):
    """Base class of every error granshear raises."""

class SceneError(GranshearError):
    """A scene (file, text or keyword override) was rejected."""

class CapacityError(GranshearError):
    """The storage is too small (neighbours per disc, or memory)."""

class StepError(GranshearError):
    """A step failed: a disc left the box or became non-finite."""

class CheckpointError(GranshearError):
    """Bytes that are not a valid granshear checkpoint."""

class TheoryError(GranshearError):
    """A kinetic-theory computation was refused or found no solution."""

class Scene:
    """A checked scene, read by the scene reader of the granshear command line.

    Keyword overrides name scene-file keys: name, model, integrator, seed, particles,
    diameter, mass, inertia, temperature, width, height, boundary, speed, gamma, mass_ratio,
    k_n, eta_n, e, k_t, eta_t, mu, normal_force, dt, dt_over_tc, duration, steps, slabs,
    neighbours, cells, energy_interval, profile_interval, profile_sample_interval,
    dump_interval, or any "section.key" (passed as **{"contact.k_n": 2000.0}).
    """

    @staticmethod
    def from_toml(path_or_text: Union[str, PathLike[str]], **overrides: Any) -> Scene:
        """Reads a scene file (a path) or TOML text (a str holding '=' or a line break)."""
    @staticmethod
    def thesis(**overrides: Any) -> Scene:
        """The thesis's shear cell (scenes/thesis-shear.toml), with overrides."""
    def replace(self, **overrides: Any) -> Scene:
        """This scene with keyword overrides."""
    def to_toml(self) -> str:
        """The resolved scene as TOML (every default filled in, plus [derived])."""
    @property
    def name(self) -> str: ...
    @property
    def model(self) -> Literal["frictional", "smooth"]: ...
    @property
    def integrator(self) -> Literal["adams-bashforth-2", "velocity-verlet"]: ...
    @property
    def boundary(self) -> Literal["walls", "lees-edwards"]: ...
    @property
    def speed(self) -> float: ...
    @property
    def particles(self) -> int: ...
    @property
    def width(self) -> float: ...
    @property
    def height(self) -> float: ...
    @property
    def dt(self) -> float: ...
    @property
    def contact_time(self) -> Optional[float]: ...
    @property
    def restitution(self) -> Optional[float]: ...
    @property
    def mu(self) -> float: ...
    @property
    def seed(self) -> int: ...
    @property
    def temperature(self) -> float: ...
    @property
    def steps(self) -> int: ...
    @property
    def slabs(self) -> int: ...
    @property
    def area_fraction(self) -> float: ...
    @property
    def neighbours(self) -> int: ...
    @property
    def cells(self) -> int: ...

class Sim:
    """A simulation of a Scene, started as `granshear run` starts a run.

    Per-disc arrays are fresh numpy copies with one row per disc in order of identity.
    """

    def __init__(self, scene: Scene) -> None: ...
    def step(self, n: int) -> None:
        """Advances n steps with the GIL released; raises StepError or CapacityError."""
    @property
    def scene(self) -> Scene: ...
    @property
    def time(self) -> float: ...
    @property
    def steps(self) -> int: ...
    @property
    def rebuilds(self) -> int: ...
    @property
    def positions(self) -> FloatArray:
        """(N, 2) positions, by identity."""
    @property
    def velocities(self) -> FloatArray:
        """(N, 2) velocities, by identity."""
    @property
    def spins(self) -> FloatArray:
        """(N,) spins (zeros for the smooth model)."""
    @property
    def ids(self) -> npt.NDArray[np.uint32]:
        """0..N-1: the identity of each row."""
    @property
    def wall_positions(self) -> FloatArray:
        """(M, 2) wall-disc positions, lower wall then upper (empty for Lees-Edwards)."""
    def energy(self) -> dict[str, float]:
        """translational, rotational, kinetic, contact."""
    def profiles(self, slabs: int) -> dict[str, FloatArray]:
        """y, nu, ux, uy, theta, omega, theta_rot of the current state."""
    def stress(self, slabs: int) -> dict[str, FloatArray]:
        """y, xx, xy, yx, yy and kinetic (slabs, 3) of the current state."""
    def contacts(self) -> dict[str, npt.NDArray[Any]]:
        """i, j (identities), branch, force, f_n, f_t, overlap, u_t of touching pairs."""
    def state_hash(self) -> int:
        """The golden hash (FNV-1a over the state's bits)."""
    def checkpoint(self) -> bytes:
        """The state in granshear's checkpoint format."""
    @staticmethod
    def resume(data: bytes) -> Sim:
        """Continues from checkpoint bytes (or a granshear run's checkpoint.postcard)."""

def e_eff(e: float, mu: float) -> float:
    """e - mu + 2 (1 + e) mu^2 (5.35)."""

def coefficients(
    nu: Union[float, Sequence[float], FloatArray], e: float, set: Coefficients = "corrected"
) -> dict[str, Any]:
    """g, p, dp, eta, mu, kappa, lambda, chi0, chi1 at nu (floats or arrays)."""

def uniform_shear(
    nu: float,
    e: float,
    *,
    shear_rate: Optional[float] = None,
    theta: Optional[float] = None,
    set: Coefficients = "corrected",
) -> dict[str, float]:
    """nu, shear_rate, theta, p_yy, tau, eps of the uniform shear state (7.1)."""

def steady(
    *,
    e: Optional[float] = None,
    p: float = 0.10,
    tau: float = -0.0017,
    nu_bar: float = 0.12,
    height: float = 180.0,
    points: int = 181,
    y: Optional[Union[Sequence[float], FloatArray]] = None,
    set: Coefficients = "corrected",
    method: Literal["quadrature", "shooting"] = "quadrature",
) -> dict[str, Any]:
    """The steady Couette solution (ch. 6): y, nu, theta, ux and the solver's status."""

def dispersion(
    nu0: float,
    e: float,
    *,
    theta0: float = 1.0,
    kx: float = 0.0,
    ky_min: float = 1e-3,
    ky_max: float = 2.0,
    points: int = 400,
    set: Coefficients = "corrected",
    variant: Literal["derived", "printed"] = "derived",
) -> dict[str, Any]:
    """Eigenvalues of L(kx, ky) over ky (sec. 7.3.2): ky, sigma (points, 4), peak, bands."""

def relax(
    nu: Union[Sequence[float], FloatArray],
    ux: Union[Sequence[float], FloatArray],
    theta: Union[Sequence[float], FloatArray],
    *,
    time: float,
    uy: Optional[Union[Sequence[float], FloatArray]] = None,
    every: Optional[float] = None,
    dt: Optional[float] = None,
    height: float = 180.0,
    e: Optional[float] = None,
    set: Coefficients = "corrected",
    walls: Literal["johnson-jackson", "no-slip"] = "johnson-jackson",
    phi: float = 0.20,
    big_phi: float = 0.24,
    wall_speed: float = 1.0,
    model: Literal["full", "simplified"] = "full",
    integrator: Literal["rkc", "rk4"] = "rkc",
) -> dict[str, Any]:
    """The relaxation PDE (ch. 8) from cell profiles: t, y, nu, ux, uy, theta (T, cells)."""

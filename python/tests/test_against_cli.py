"""Python against the `granshear` command line on the same inputs: the kernel's state after a
run (the dump's text, written by the Rust host, parsed here) equals the Python Sim's by
identity, bit for bit; `Sim.resume` reads the run's checkpoint to the same state; and
`granshear steady`'s CSV equals `granshear.steady` (the CSV prints each value in Rust's
shortest round-trip form, so equality is exact)."""

import csv
import subprocess
from pathlib import Path

import granshear as gs
import numpy as np
import pytest

from conftest import run

SCENE = """
name = "small"
seed = 7
[particles]
count = 200
temperature = 1.0
[box]
width = 40.0
height = 40.0
[time]
steps = 600
[output]
energy_interval = 1000.0
profile_interval = 1000.0
profile_sample_interval = 1000.0
slabs = 10
dump_interval = 1000.0
"""


def last_frame(path: Path):
    """(step, rows) of the last frame of a LAMMPS text dump: rows of id, type, x, y, z, vx,
    vy, omegaz, radius."""
    lines = path.read_text().splitlines()
    start = max(i for i, l in enumerate(lines) if l == "ITEM: TIMESTEP")
    step = int(lines[start + 1])
    n = int(lines[start + 3])
    atoms = lines.index("ITEM: ATOMS id type x y z vx vy omegaz radius", start)
    rows = [l.split() for l in lines[atoms + 1 : atoms + 1 + n]]
    return step, rows


@pytest.mark.parametrize("model", ["frictional", "smooth"])
def test_positions_by_identity_equal_the_cli_run(cli, tmp_path, model):
    scene_file = tmp_path / "small.toml"
    text = SCENE.replace('name = "small"', f'name = "small"\nmodel = "{model}"')
    scene_file.write_text(text)
    out = tmp_path / "run"
    run(cli, "run", scene_file, "--out", out)
    step, rows = last_frame(out / "dump.lammpstrj")

    scene = gs.Scene.from_toml(scene_file)
    sim = gs.Sim(scene)
    sim.step(scene.steps)
    assert step == sim.steps == 600

    free = [r for r in rows if r[1] == "1"]
    ids = np.array([int(r[0]) for r in free])
    order = np.argsort(ids)
    assert np.array_equal(ids[order], sim.ids)
    pos = np.array([[float(r[2]), float(r[3])] for r in free])[order]
    vel = np.array([[float(r[5]), float(r[6])] for r in free])[order]
    spin = np.array([float(r[7]) for r in free])[order]
    assert np.array_equal(pos, sim.positions)
    assert np.array_equal(vel, sim.velocities)
    assert np.array_equal(spin, sim.spins)
    walls = np.array([[float(r[2]), float(r[3])] for r in rows if r[1] == "2"])
    assert np.array_equal(walls, sim.wall_positions)

    # The run's own checkpoint, read by Sim.resume, is the same state.
    resumed = gs.Sim.resume((out / "checkpoint.postcard").read_bytes())
    assert resumed.steps == 600
    assert resumed.state_hash() == sim.state_hash()


def read_csv(path: Path):
    with open(path) as f:
        rows = [r for r in csv.reader(l for l in f if not l.startswith("#"))]
    head, body = rows[0], rows[1:]
    return {h: np.array([float(r[k]) for r in body]) for k, h in enumerate(head)}


@pytest.mark.parametrize(
    "args, kwargs",
    [
        (["--coefficients", "printed"], dict(set="printed")),
        (["--coefficients", "printed", "--e", "0.85"], dict(set="printed", e=0.85)),
        (
            ["--coefficients", "printed", "--method", "shooting", "--points", "91"],
            dict(set="printed", method="shooting", points=91),
        ),
        (
            ["--nu-bar", "0.24", "--e", "0.85", "--p", "3.0e-3", "--tau", "-8.0e-4", "--height", "100"],
            dict(nu_bar=0.24, e=0.85, p=3.0e-3, tau=-8.0e-4, height=100.0),
        ),
    ],
)
def test_steady_equals_the_cli_csv(cli, tmp_path, args, kwargs):
    run(cli, "steady", *args, "--out", tmp_path)
    want = read_csv(tmp_path / "steady.csv")
    got = gs.steady(**kwargs)
    for key in ("y", "nu", "theta", "ux"):
        assert np.array_equal(got[key], want[key]), key


def test_steady_refuses_as_the_cli_does(cli, tmp_path):
    """The defaults (p = 0.10, tau = -0.0017, nu_bar = 0.12 with the corrected set) have no
    solution below close packing; Python raises the command line's message."""
    p = subprocess.run([str(cli), "steady", "--out", str(tmp_path)], capture_output=True, text=True)
    assert p.returncode != 0
    with pytest.raises(gs.TheoryError) as e:
        gs.steady()
    assert str(e.value) in p.stderr

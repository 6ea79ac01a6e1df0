"""Bad inputs raise Python exceptions carrying the reader's or the kernel's message; none
crashes the interpreter."""

import granshear as gs
import numpy as np
import pytest

SMALL = dict(particles=100, width=30, height=30)


def test_errors_share_a_base_class():
    for e in (gs.SceneError, gs.CapacityError, gs.StepError, gs.CheckpointError, gs.TheoryError):
        assert issubclass(e, gs.GranshearError) and issubclass(e, Exception)


@pytest.mark.parametrize(
    "text, words",
    [
        ("[box]\nwidth = -3.0\n", ["box.width", "line 2", "> 0"]),
        ("[box]\nwidht = 3.0\n", ["widht"]),
        ('model = "sticky"\n', ["model", "frictional"]),
        ("[particles]\ncount = 100000\n[box]\nwidth = 20.0\nheight = 20.0\n", ["particles"]),
        ("[time]\ndt_over_tc = 0.5\n", ["time.dt_over_tc", "<= 0.1"]),
        ("[capacity]\nneighbours = 2\n", ["capacity.neighbours"]),
        ("[box\n", ["<scene text>"]),
    ],
)
def test_bad_scene_text_raises_scene_error(text, words):
    with pytest.raises(gs.SceneError) as e:
        gs.Scene.from_toml(text)
    for w in words:
        assert w in str(e.value), (w, str(e.value))


def test_bad_overrides():
    with pytest.raises(TypeError, match="unknown scene keyword"):
        gs.Scene.thesis(colour="red")
    with pytest.raises(TypeError, match="expected a number or a string"):
        gs.Scene.thesis(width=[1, 2])
    with pytest.raises(gs.SceneError, match="box.width"):
        gs.Scene.thesis(width=float("nan"))
    with pytest.raises(gs.SceneError, match="cannot read scene file"):
        gs.Scene.from_toml("no/such/scene.toml")


def test_a_scene_too_large_for_memory_raises_before_allocating():
    with pytest.raises(gs.SceneError, match="too large.*GiB"):
        gs.Scene.thesis(particles=10_000_000, width=1e5, height=1e5, neighbours=1000)


def test_bad_checkpoints_raise_checkpoint_error():
    sim = gs.Sim(gs.Scene.thesis(**SMALL))
    sim.step(10)
    good = sim.checkpoint()
    with pytest.raises(gs.CheckpointError, match="GRSHCKPT"):
        gs.Sim.resume(b"not a checkpoint")
    with pytest.raises(gs.CheckpointError, match="truncated"):
        gs.Sim.resume(good[:-5])
    flipped = bytearray(good)
    flipped[len(good) // 2] ^= 0x10
    with pytest.raises(gs.CheckpointError, match="checksum"):
        gs.Sim.resume(bytes(flipped))
    version = bytearray(good)
    version[8] = 99
    with pytest.raises(gs.CheckpointError, match="version"):
        gs.Sim.resume(bytes(version))
    # The Sim that wrote the checkpoint goes on.
    sim.step(1)
    assert sim.steps == 11


def test_bad_observable_arguments():
    sim = gs.Sim(gs.Scene.thesis(**SMALL))
    with pytest.raises(ValueError, match="slabs"):
        sim.profiles(0)
    with pytest.raises(ValueError, match="slabs"):
        sim.stress(0)
    with pytest.raises(OverflowError):
        sim.step(-1)


def test_bad_theory_inputs_raise():
    with pytest.raises(gs.TheoryError, match="area fraction"):
        gs.coefficients(0.95, 0.8)
    with pytest.raises(gs.TheoryError, match="restitution"):
        gs.coefficients(0.1, 1.5)
    with pytest.raises(ValueError, match="coefficient set"):
        gs.coefficients(0.1, 0.8, set="guessed")
    with pytest.raises(gs.TheoryError, match="shear stress"):
        gs.steady(tau=0.0)
    with pytest.raises(gs.TheoryError, match="grid"):
        gs.steady(set="printed", y=[0.0, 500.0])
    with pytest.raises(ValueError, match="wavenumber range"):
        gs.dispersion(0.12, 0.8, ky_min=1.0, ky_max=0.5)
    with pytest.raises(gs.TheoryError, match="nu0"):
        gs.dispersion(-0.1, 0.8)
    with pytest.raises(ValueError, match="one value per cell"):
        gs.relax([0.1] * 10, [0.0] * 9, [1.0] * 10, time=1.0)
    with pytest.raises(gs.TheoryError, match="physical range|nu"):
        gs.relax(np.full(10, -0.1), np.zeros(10), np.ones(10), time=1.0, height=10.0)
    with pytest.raises(gs.TheoryError, match="stability limit"):
        gs.relax(
            np.full(20, 0.1), np.zeros(20), np.ones(20), time=1.0, height=20.0, dt=1.0, integrator="rk4"
        )

"""Checkpoints continue bit-identically: a run interrupted by checkpoint() / Sim.resume()
ends in the state of the uninterrupted run (equal golden-style hashes), for both models and
both boundaries."""

import granshear as gs
import numpy as np
import pytest


@pytest.mark.parametrize(
    "overrides",
    [dict(), dict(model="smooth"), dict(boundary="lees-edwards", integrator="velocity-verlet")],
)
def test_resume_continues_bit_identically(overrides):
    scene = gs.Scene.thesis(particles=250, width=45, height=45, seed=3, **overrides)
    whole = gs.Sim(scene)
    whole.step(800)
    part = gs.Sim(scene)
    part.step(300)
    data = part.checkpoint()
    resumed = gs.Sim.resume(data)
    assert resumed.scene == scene
    assert resumed.steps == 300 and resumed.time == part.time
    part.step(500)
    resumed.step(500)
    assert part.state_hash() == resumed.state_hash() == whole.state_hash()
    assert np.array_equal(resumed.positions, whole.positions)

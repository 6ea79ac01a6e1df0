"""The golden hashes of tests/golden.rs, reproduced from Python: the same seeded scenes built
through the scene reader (tests/golden/scenes.rs builds them from `Scene::thesis()`: 300 discs
in a 50 x 50 cell, 16 list entries per disc, one cell per unit area, seed 2006, temperature
1, dt = t_c / 50, 2,000 steps). Equal hashes mean bit-identical states."""

import granshear as gs
import pytest

from conftest import golden_hash

GOLDEN = dict(particles=300, width=50, height=50, neighbours=16, cells=2500, seed=2006, temperature=1)

CASES = {
    "frictional_ab2_walls": dict(),
    "smooth_ab2_walls": dict(model="smooth"),
    "frictional_vv_lees_edwards": dict(integrator="velocity-verlet", boundary="lees-edwards", speed=1.0),
}


@pytest.mark.parametrize("name", sorted(CASES))
def test_golden_hash_equals_tests_golden_rs(name):
    scene = gs.Scene.thesis(**GOLDEN, **CASES[name])
    # The scene file's dt_over_tc = 0.02 must be the kernel's t_c / 50 to the bit.
    assert scene.dt == scene.contact_time / 50
    sim = gs.Sim(scene)
    sim.step(2000)
    assert sim.steps == 2000
    assert sim.state_hash() == golden_hash(name)


def test_steps_in_pieces_equal_one_call():
    """step(n) in pieces (one GIL release each) is the same computation as one call."""
    scene = gs.Scene.thesis(**GOLDEN)
    a, b = gs.Sim(scene), gs.Sim(scene)
    a.step(2000)
    for n in (1, 999, 1000):
        b.step(n)
    assert a.state_hash() == b.state_hash() == golden_hash("frictional_ab2_walls")

"""The observables against independent computations from the arrays themselves, and against
the physics: the kinetic energy is sum m v^2 / 2 of `velocities`; the profiles count every
disc (the mean of nu over slabs is the area fraction); the stress's kinetic part is the
velocity-fluctuation flux and central forces give a symmetric tensor; every contact obeys the Coulomb bound |F_t| <= mu F_n with a
positive overlap; the arrays are ordered by identity and unchanged by rebuilds of the
storage order."""

import math

import granshear as gs
import numpy as np

SCENE = dict(particles=400, width=40, height=40, seed=11, temperature=2.0)


def sim_after(steps=400, **kw):
    sim = gs.Sim(gs.Scene.thesis(**{**SCENE, **kw}))
    sim.step(steps)
    return sim


def test_energy_is_the_sum_over_the_arrays():
    sim = sim_after()
    scene_inertia = 0.125  # m sigma^2 / 8 with m = sigma = 1 (thesis-shear.toml)
    e = sim.energy()
    v, w = sim.velocities, sim.spins
    assert math.isclose(e["translational"], 0.5 * np.sum(v * v), rel_tol=1e-12)
    assert math.isclose(e["rotational"], 0.5 * scene_inertia * np.sum(w * w), rel_tol=1e-12)
    assert math.isclose(e["kinetic"], e["translational"] + e["rotational"], rel_tol=1e-15)
    assert e["contact"] >= 0.0


def test_profiles_count_every_disc():
    sim = sim_after()
    scene = sim.scene
    p = sim.profiles(8)
    assert p["y"].shape == (8,)
    h = scene.height / 8
    assert np.allclose(np.diff(p["y"]), h)
    # Mean nu over equal slabs = N (pi/4) / (W Delta): centre counting puts every disc in one slab.
    assert math.isclose(np.mean(p["nu"]), scene.area_fraction, rel_tol=1e-12)
    # theta of one slab from the arrays: <|c - u|^2> over the slab's discs.
    pos, vel = sim.positions, sim.velocities
    k = 4
    lo = -scene.height / 2 + k * h
    inside = (pos[:, 1] >= lo) & (pos[:, 1] < lo + h)
    c = vel[inside] - vel[inside].mean(axis=0)
    assert math.isclose(p["theta"][k], np.mean(np.sum(c * c, axis=1)), rel_tol=1e-10)
    assert math.isclose(p["ux"][k], vel[inside, 0].mean(), rel_tol=1e-10, abs_tol=1e-14)


def test_stress_kinetic_part_is_the_velocity_flux():
    sim = sim_after(boundary="lees-edwards")
    s = sim.stress(1)
    v = sim.velocities
    c = v - v.mean(axis=0)
    area = sim.scene.width * sim.scene.height
    # One slab over the whole Lees-Edwards period: P_kin,ab = sum m c_a c_b / area.
    want = np.array([np.sum(c[:, 0] ** 2), np.sum(c[:, 0] * c[:, 1]), np.sum(c[:, 1] ** 2)]) / area
    assert np.allclose(s["kinetic"][0], want, rtol=1e-10, atol=1e-15)


def test_stress_of_central_forces_is_symmetric():
    # Smooth discs feel only central forces, so P_xy = P_yx; frictional ones need not.
    s = sim_after(model="smooth", boundary="lees-edwards", particles=900).stress(4)
    assert np.allclose(s["xy"], s["yx"], rtol=1e-12, atol=1e-15)


def test_contacts_obey_coulomb_and_touch():
    sim = sim_after(particles=900, temperature=1.0)
    c = sim.contacts()
    assert len(c["i"]) > 0
    mu = sim.scene.mu
    assert np.all(c["overlap"] > 0)
    assert np.all(np.abs(c["f_t"]) <= mu * np.abs(c["f_n"]) * (1 + 1e-12) + 1e-300)
    n = sim.scene.particles
    free = c["j"] < n
    # |branch| = sigma - overlap for a free pair (sigma = 1).
    r = np.hypot(c["branch"][free, 0], c["branch"][free, 1])
    assert np.allclose(r, 1.0 - c["overlap"][free], atol=1e-12)
    # The branch is the minimum image of the positions' difference.
    p = sim.positions
    d = p[c["i"][free]] - p[c["j"][free]]
    d[:, 0] -= sim.scene.width * np.round(d[:, 0] / sim.scene.width)
    assert np.allclose(d, c["branch"][free], atol=1e-9)


def test_arrays_are_by_identity_across_rebuilds():
    sim = sim_after(steps=10)
    before = sim.positions
    sim.step(1)
    assert sim.rebuilds >= 1
    moved = np.hypot(*(sim.positions - before).T)
    # One step moves each disc by about |v| dt, far below a diameter: row k is the same disc.
    assert np.max(moved) < 0.05
    assert np.array_equal(sim.ids, np.arange(sim.scene.particles))

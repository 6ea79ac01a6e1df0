"""The theory functions against closed forms and conservation laws: e_eff (5.35), the dilute
limits of table 5.1, the uniform state's energy balance (7.1), the dispersion relation's
k = 0 spectrum (three conserved modes and the thermal mode alpha2 = -2 (1-e) eta0
theta0^(1/2) / nu0, the kernel's doctest value), and the relaxation PDE's mass conservation
and its energy loss between adiabatic no-slip walls at rest."""

import math

import granshear as gs
import numpy as np
import pytest


def test_e_eff_closed_form():
    assert math.isclose(gs.e_eff(0.85, 0.2), 0.85 - 0.2 + 2 * 1.85 * 0.04, rel_tol=1e-15)


@pytest.mark.parametrize("set", ["corrected", "printed"])
def test_coefficients_closed_forms(set):
    nu = np.array([0.05, 0.2, 0.4])
    c = gs.coefficients(nu, 0.8, set=set)
    g_henderson = (1 - 7 * nu / 16) / (1 - nu) ** 2  # (5.13)
    assert np.allclose(c["g"], g_henderson, rtol=1e-14)
    # p(nu) = nu (1 + (1 + e) nu g) / 2: P = p theta with theta the full 2D fluctuation.
    assert np.allclose(c["p"], nu * (1 + 1.8 * nu * g_henderson) / 2, rtol=1e-14)
    # A float gives floats, the same values.
    one = gs.coefficients(0.2, 0.8, set=set)
    assert one["p"] == c["p"][1]
    # dp/dnu against a central difference (error O(h^2) ~ 1e-10 here).
    h = 1e-5
    hi, lo = gs.coefficients(0.2 + h, 0.8, set=set), gs.coefficients(0.2 - h, 0.8, set=set)
    assert math.isclose(one["dp"], (hi["p"] - lo["p"]) / (2 * h), rel_tol=1e-8)


def test_uniform_shear_balances_heating_and_dissipation():
    e, nu = 0.798, 0.12
    u = gs.uniform_shear(nu, e, theta=0.5)
    c = gs.coefficients(nu, e)
    # -tau a = chi0 theta^(3/2) (div u = 0), and tau = -mu theta^(1/2) a / 2.
    assert math.isclose(-u["tau"] * u["shear_rate"], c["chi0"] * 0.5**1.5, rel_tol=1e-12)
    assert math.isclose(u["tau"], -c["mu"] * math.sqrt(0.5) * u["shear_rate"] / 2, rel_tol=1e-14)
    back = gs.uniform_shear(nu, e, shear_rate=u["shear_rate"])
    assert math.isclose(back["theta"], 0.5, rel_tol=1e-12)
    assert math.isclose(u["eps"], (u["tau"] / u["p_yy"]) ** 2, rel_tol=1e-12)


def test_dispersion_at_k_zero():
    d = gs.dispersion(0.12, 0.798, set="printed", ky_min=0.0, ky_max=0.5, points=11)
    s0 = d["sigma"][0]
    assert d["sigma"].shape == (11, 4) and d["sigma"].dtype == np.complex128
    alpha2 = -0.042_547_714_7  # -2 (1-e) eta0 theta0^(1/2) / nu0, the kernel's doctest
    assert abs(s0[3].real - alpha2) < 1e-9
    assert np.all(np.abs(s0[:3]) < 1e-12)
    assert math.isclose(d["shear_rate"], 0.133_252_196_5, rel_tol=1e-9)
    assert d["peak_growth"] >= np.max(d["sigma"][:, 0].real)


def test_relax_conserves_mass_and_relaxes_to_rest():
    n, height = 40, 40.0
    y = (np.arange(n) + 0.5) * height / n - height / 2
    nu = 0.2 + 0.05 * np.cos(2 * np.pi * y / height)
    r = gs.relax(
        nu, 0.1 * np.sin(np.pi * y / height), np.full(n, 0.5),
        time=200.0, every=50.0, height=height, walls="no-slip", wall_speed=0.0,
    )
    assert r["nu"].shape == (5, n) and np.allclose(r["t"], [0, 50, 100, 150, 200])
    assert abs(r["mass_drift"]) < 1e-12
    # Adiabatic walls at rest do no work and let no heat through, and collisions dissipate:
    # the channel's energy int nu (u^2 + theta) / 2 dy falls at every output, as |u_x| does.
    h = height / n
    energy = np.sum(r["nu"] * (r["ux"] ** 2 + r["uy"] ** 2 + r["theta"]) / 2, axis=1) * h
    assert np.all(np.diff(energy) < 0)
    assert np.all(np.diff(np.max(np.abs(r["ux"]), axis=1)) < 0)

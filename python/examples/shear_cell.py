"""A short shear cell from Python: 1,200 frictional discs between the thesis's bumpy walls
(area fraction 0.116, as the thesis's 5,000 in 180 x 180), sheared from a uniform hot start.
Prints the energies as it goes, then plots a snapshot of the discs (coloured by u_x) and the
area-fraction profile nu(y), averaged over snapshots every 250 steps in the second half of
the run, into a PNG.

    python python/examples/shear_cell.py [--steps N] [--out shear_cell.png]
"""

import argparse

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402
from matplotlib.collections import EllipseCollection  # noqa: E402

import granshear as gs  # noqa: E402


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--steps", type=int, default=60_000, help="steps of t_c / 50 (default 60,000: t = 49)")
    ap.add_argument("--slabs", type=int, default=18, help="slabs of the nu profile (default 18: 5 diameters each)")
    ap.add_argument("--out", default="shear_cell.png", help="PNG to write")
    a = ap.parse_args()

    scene = gs.Scene.thesis(particles=1200, width=90, height=90, seed=2006)
    sim = gs.Sim(scene)
    print(scene)
    sample, report = 250, max(a.steps // 10, 1)
    nu = []
    while sim.steps < a.steps:
        sim.step(min(sample, a.steps - sim.steps))
        if sim.steps % report < sample:
            e = sim.energy()
            print(f"t = {sim.time:8.3f}  E_kin = {e['kinetic']:10.4f}  E_rot = {e['rotational']:8.4f}")
        if sim.steps > a.steps // 2:
            nu.append(sim.profiles(a.slabs)["nu"])
    y = sim.profiles(a.slabs)["y"]
    nu_mean = np.mean(nu, axis=0)

    fig, (ax, ap_) = plt.subplots(1, 2, figsize=(10, 4.6), gridspec_kw={"width_ratios": [1.15, 1]})
    pos, vel, walls = sim.positions, sim.velocities, sim.wall_positions
    discs = EllipseCollection(
        np.ones(len(pos)), np.ones(len(pos)), np.zeros(len(pos)), units="xy",
        offsets=pos, offset_transform=ax.transData, cmap="coolwarm", edgecolors="none",
    )
    discs.set_array(vel[:, 0])
    discs.set_clim(-1.5, 1.5)
    ax.add_collection(discs)
    ax.add_collection(EllipseCollection(
        np.ones(len(walls)), np.ones(len(walls)), np.zeros(len(walls)), units="xy",
        offsets=walls, offset_transform=ax.transData, facecolors="0.45",
    ))
    ax.set_xlim(0, scene.width)
    ax.set_ylim(-scene.height / 2 - 1, scene.height / 2 + 1)
    ax.set_aspect("equal")
    ax.set_xlabel("x")
    ax.set_ylabel("y")
    ax.set_title(f"snapshot at t = {sim.time:.1f} (walls at -+{scene.speed:g})")
    fig.colorbar(discs, ax=ax, label="u_x", shrink=0.8)

    ap_.plot(nu_mean, y, "o-", ms=3)
    ap_.axvline(scene.area_fraction, color="0.6", ls="--", label=f"mean {scene.area_fraction:.3f}")
    ap_.set_xlabel("area fraction nu")
    ap_.set_ylabel("y")
    ap_.set_ylim(-scene.height / 2, scene.height / 2)
    ap_.set_title(f"nu(y), {len(nu)} snapshots of t in [{sim.time / 2:.0f}, {sim.time:.0f}]")
    ap_.legend(loc="lower right")
    fig.tight_layout()
    fig.savefig(a.out, dpi=110)
    print(f"wrote {a.out}")


if __name__ == "__main__":
    main()

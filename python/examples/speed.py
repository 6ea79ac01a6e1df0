"""The speed of `Sim.step` from Python on `granshear bench`'s scene (the thesis's 5,000 discs in
180 x 180, seed 1, theta = 1, 24 list entries per disc, (180 + 20)^2 cells), for comparison
with `granshear bench --model frictional --integrator ab2` (docs/PERFORMANCE.md, "Python").

    python python/examples/speed.py rate [--steps 20000]     # one step(n) call
    python python/examples/speed.py calls [--steps 20000]    # n calls of step(1)

Each prints the particle-steps per second and the state hash (the bench's line prints the same
hash for the same steps: the same computation).
"""

import argparse
import time

import granshear as gs


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("mode", choices=["rate", "calls"])
    ap.add_argument("--steps", type=int, default=20_000)
    ap.add_argument("--side", type=float, default=180.0, help="box side; discs scale with the area")
    a = ap.parse_args()
    particles = round(5000 * (a.side / 180.0) ** 2)
    cells = int((a.side + 20.0) ** 2)
    scene = gs.Scene.thesis(seed=1, particles=particles, width=a.side, height=a.side, neighbours=24, cells=cells)
    sim = gs.Sim(scene)
    t0 = time.perf_counter()
    if a.mode == "rate":
        sim.step(a.steps)
    else:
        step = sim.step
        for _ in range(a.steps):
            step(1)
    secs = time.perf_counter() - t0
    rate = particles * a.steps / secs if secs > 0 else float("nan")
    print(
        f"python {a.mode}: particle-steps/s: {rate:.4e}  ({a.steps} steps in {secs:.3f} s, "
        f"{sim.rebuilds} rebuilds, hash {sim.state_hash():#018x})"
    )


if __name__ == "__main__":
    main()

#!/usr/bin/env python3
"""Steady-state statistics of shear-cell ensembles, granshear and LAMMPS side by side.

    bench/shear_compare.py --granshear NAME=SWEEP_DIR ... --lammps NAME=DIR ... [--from 1500]

SWEEP_DIR is a `granshear sweep` folder (its runs/NNNN/part-*/ hold energy.csv, profiles.csv,
stress.csv); a LAMMPS DIR holds one folder per seed, each with the energy.txt and slabs.txt of
bench/lammps/in.shear-physics. For every run, the means over t >= FROM of

    E        total kinetic energy (translation + rotation)
    E_rot    rotational kinetic energy
    u_wall   the mean x velocity of the first layer of discs at each wall, the second slab of
             height 1 from the wall line (centres 1-2 diameters from it), as
             (u_x(top) - u_x(bottom))/2 (1 would be no slip: the walls move at -+1). The first
             slab holds only discs sunk into a gap between two wall bumps (0.1 of a disc on
             average), whose mean is noise in one code and, with LAMMPS's per-sample averaging
             of empty bins as zero, biased to 0 in the other
    P_xy, P_yy   slab-averaged stresses (granshear only: LAMMPS's per-atom virial is not
             reduced here)

and then, over the runs of an ensemble, the mean, its standard error (SD / sqrt(n)) and the
number of runs. Prints a markdown table.
"""

import argparse
import csv
import glob
import math
import os
import sys


def mean_se(values):
    n = len(values)
    if n == 0:
        return float("nan"), float("nan"), 0
    m = sum(values) / n
    if n < 2:
        return m, float("nan"), n
    var = sum((v - m) ** 2 for v in values) / (n - 1)
    return m, math.sqrt(var / n), n


def read_csv(path):
    with open(path) as f:
        rows = [r for r in csv.reader(line for line in f if not line.startswith("#"))]
    header, body = rows[0], rows[1:]
    return [dict(zip(header, map(float, r))) for r in body if r]


def granshear_run(folder, t_from):
    energy = [r for r in read_csv(os.path.join(folder, "energy.csv")) if r["t"] >= t_from]
    prof = [r for r in read_csv(os.path.join(folder, "profiles.csv")) if r["t"] >= t_from]
    stress = [r for r in read_csv(os.path.join(folder, "stress.csv")) if r["t"] >= t_from]
    if not energy or not prof:
        raise ValueError(f"{folder}: no rows at t >= {t_from}")
    ys = sorted({r["y"] for r in prof})
    y_lo, y_hi = ys[1], ys[-2]
    lo = [r["ux"] for r in prof if r["y"] == y_lo]
    hi = [r["ux"] for r in prof if r["y"] == y_hi]
    out = {
        "E": sum(r["e_total"] for r in energy) / len(energy),
        "E_rot": sum(r["e_rot"] for r in energy) / len(energy),
        "u_wall": (sum(hi) / len(hi) - sum(lo) / len(lo)) / 2,
    }
    if stress:
        out["P_xy"] = sum(r["pxy"] for r in stress) / len(stress)
        out["P_yy"] = sum(r["pyy"] for r in stress) / len(stress)
    return out


def granshear_ensemble(sweep, t_from):
    runs = []
    for task in sorted(glob.glob(os.path.join(sweep, "runs", "*"))):
        parts = sorted(glob.glob(os.path.join(task, "part-*")))
        parts = [p for p in parts if os.path.isdir(p)]
        if parts and os.path.exists(os.path.join(parts[-1], "energy.csv")):
            try:
                runs.append(granshear_run(parts[-1], t_from))
            except (ValueError, KeyError) as e:
                print(f"skipped: {e}", file=sys.stderr)
    return runs


def lammps_run(folder, t_from, dt):
    energy = []
    with open(os.path.join(folder, "energy.txt")) as f:
        for line in f:
            if line.startswith("#"):
                continue
            t, ket, ker = map(float, line.split())
            if t >= t_from:
                energy.append((ket, ker))
    lo, hi = [], []
    with open(os.path.join(folder, "slabs.txt")) as f:
        lines = [l for l in f if not l.startswith("#")]
    i = 0
    while i < len(lines):
        step, n, _ = lines[i].split()
        block = [l.split() for l in lines[i + 1:i + 1 + int(n)]]
        i += 1 + int(n)
        if int(step) * dt >= t_from and len(block) > 3:
            lo.append(float(block[1][3]))
            hi.append(float(block[-2][3]))
    if not energy or not lo:
        raise ValueError(f"{folder}: no rows at t >= {t_from}")
    return {
        "E": sum(a + b for a, b in energy) / len(energy),
        "E_rot": sum(b for _, b in energy) / len(energy),
        "u_wall": (sum(hi) / len(hi) - sum(lo) / len(lo)) / 2,
    }


def lammps_ensemble(folder, t_from):
    dt = math.pi / math.sqrt(6000.0 - 9.0) / 50.0
    runs = []
    for seed in sorted(glob.glob(os.path.join(folder, "*"))):
        if os.path.exists(os.path.join(seed, "slabs.txt")):
            try:
                runs.append(lammps_run(seed, t_from, dt))
            except ValueError as e:
                print(f"skipped: {e}", file=sys.stderr)
    return runs


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("--granshear", action="append", default=[], metavar="NAME=SWEEP_DIR")
    ap.add_argument("--lammps", action="append", default=[], metavar="NAME=DIR")
    ap.add_argument("--from", dest="t_from", type=float, default=1500.0)
    a = ap.parse_args()
    ensembles = []
    for spec in a.granshear:
        name, path = spec.split("=", 1)
        ensembles.append((name, granshear_ensemble(path, a.t_from)))
    for spec in a.lammps:
        name, path = spec.split("=", 1)
        ensembles.append((name, lammps_ensemble(path, a.t_from)))
    keys = ["E", "E_rot", "u_wall", "P_xy", "P_yy"]
    print(f"steady window t >= {a.t_from:g}; mean +- SE over runs (n)\n")
    print("| ensemble | n | " + " | ".join(keys) + " |")
    print("|---|---|" + "---|" * len(keys))
    for name, runs in ensembles:
        cells = []
        for k in keys:
            m, se, n = mean_se([r[k] for r in runs if k in r])
            cells.append("-" if n == 0 else (f"{m:.4g} +- {se:.2g}" if n > 1 else f"{m:.4g}"))
        print(f"| {name} | {len(runs)} | " + " | ".join(cells) + " |")


if __name__ == "__main__":
    main()

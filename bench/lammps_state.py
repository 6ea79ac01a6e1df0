#!/usr/bin/env python3
"""A granshear dump frame as a LAMMPS data file, to start LAMMPS from granshear's state.

    bench/lammps_state.py DUMP DATA [--time T]

DUMP is a run's dump.lammpstrj (host/src/output/dump.rs: per frame `ITEM: TIME`, `ITEM:
TIMESTEP`, ..., then `ITEM: ATOMS id type x y z vx vy omegaz radius`, the free discs (type 1,
ids 0..N-1) followed by the wall discs (type 2, ids N, N+1, ...)). The frame taken is the last
one, or with --time T the one whose time is nearest T. DATA receives a `read_data` file for
`atom_style sphere` (bench/lammps/in.shear-resume reads it):

- Atoms (`id type diameter density x y z`): LAMMPS id = granshear id + 1; type 1 for the free
  discs, 2 for the wall discs at y < 0 (the bottom wall, which in.shear moves at -1) and 3 for
  those at y > 0 (the top wall, +1), as in bench/lammps/in.shear. The density is 6/pi (mass 1
  by LAMMPS's sphere volume); the input then sets `density/disc` as in.shear does.
- Velocities (`id vx vy vz wx wy wz`): vx, vy and the spin omegaz as wz. granshear's spin is
  the z component of the angular velocity, counter-clockwise positive (the contact-point
  velocity of disc i is v_i + omega_i z x (x_c - x_i), kernel/src/dem/contact.rs), which is
  LAMMPS's omega.
- The box: x as in the dump (0 to W, periodic), y from -H/2 - 1 to H/2 + 1 (in.shear's margin of
  one diameter beyond the wall lines, so that the wall discs at +-H/2 lie inside the fixed
  boundary), z from -0.5 to 0.5.

Not carried over (a dump does not hold it, and a LAMMPS data file has no place for it): the
tangential spring stretch of each contact, which granshear keeps in its checkpoint
(checkpoint.postcard, postcard binary). LAMMPS starts every existing contact with a zero spring
and builds it up again within one contact time (t_c ~ 0.04). The wall velocities are not taken
either: in.shear-resume moves the walls at exactly -+1 (`fix move`), like in.shear, and this
script prints the dump's wall velocities to show how close granshear's walls are to that.
"""

import argparse
import math
import sys


def frames(path):
    """Yields (time, step, width, height, periodic_y, rows) for each frame of the dump."""
    with open(path) as f:
        lines = iter(f)

        def expect(item):
            line = next(lines).rstrip("\n")
            if not line.startswith(item):
                raise ValueError(f"{path}: expected '{item}', found '{line[:60]}'")
            return line

        for line in lines:
            if not line.strip():
                continue
            if line.rstrip("\n") != "ITEM: TIME":
                raise ValueError(f"{path}: expected 'ITEM: TIME', found '{line[:60].rstrip()}'")
            time = float(next(lines))
            expect("ITEM: TIMESTEP")
            step = int(next(lines))
            expect("ITEM: NUMBER OF ATOMS")
            n = int(next(lines))
            bounds = expect("ITEM: BOX BOUNDS").split()
            periodic_y = bounds[4] == "pp"
            width = float(next(lines).split()[1])
            height = 2.0 * float(next(lines).split()[1])
            next(lines)
            header = expect("ITEM: ATOMS").split()[2:]
            want = ["id", "type", "x", "y", "z", "vx", "vy", "omegaz", "radius"]
            if header != want:
                raise ValueError(f"{path}: columns {' '.join(header)}, expected {' '.join(want)}")
            rows = [next(lines).split() for _ in range(n)]
            yield time, step, width, height, periodic_y, rows


def pick(path, time):
    """The last frame, or the one nearest `time`."""
    best = None
    for fr in frames(path):
        if best is None or time is None or abs(fr[0] - time) <= abs(best[0] - time):
            best = fr
    if best is None:
        raise ValueError(f"{path}: no frame")
    return best


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("dump", help="a granshear run's dump.lammpstrj")
    ap.add_argument("data", help="the LAMMPS data file to write")
    ap.add_argument("--time", type=float, help="take the frame nearest this time (default: last)")
    a = ap.parse_args()
    try:
        time, step, width, height, periodic_y, rows = pick(a.dump, a.time)
    except (OSError, ValueError, StopIteration, IndexError) as e:
        sys.exit(f"lammps_state.py: {e if str(e) else 'truncated dump'}")
    if periodic_y:
        sys.exit("lammps_state.py: a Lees-Edwards frame (y periodic); in.shear-resume needs walls")
    density = 6.0 / math.pi
    atoms, vels = [], []
    counts = {1: 0, 2: 0, 3: 0}
    wall_u = {2: [], 3: []}
    for r in rows:
        gid, kind = int(r[0]), int(r[1])
        x, y, vx, vy, w, rad = (float(r[i]) for i in (2, 3, 5, 6, 7, 8))
        t = 1 if kind == 1 else (2 if y < 0.0 else 3)
        counts[t] += 1
        if t != 1:
            wall_u[t].append(vx)
        # repr() round-trips every double, so LAMMPS starts from granshear's exact state.
        atoms.append(f"{gid + 1} {t} {repr(2.0 * rad)} {repr(density)} {repr(x)} {repr(y)} 0.0")
        vels.append(f"{gid + 1} {repr(vx)} {repr(vy)} 0.0 0.0 0.0 {repr(w)}")
    if counts[2] == 0 or counts[3] == 0:
        sys.exit("lammps_state.py: the frame has no wall discs on one side")
    with open(a.data, "w") as f:
        f.write(f"granshear {a.dump} frame t = {time!r}, step {step} (bench/lammps_state.py)\n\n")
        f.write(f"{len(rows)} atoms\n3 atom types\n\n")
        f.write(f"0.0 {width!r} xlo xhi\n")
        f.write(f"{-0.5 * height - 1.0!r} {0.5 * height + 1.0!r} ylo yhi\n")
        f.write("-0.5 0.5 zlo zhi\n\nAtoms # sphere\n\n")
        f.write("\n".join(atoms))
        f.write("\n\nVelocities\n\n")
        f.write("\n".join(vels))
        f.write("\n")
    mean = {t: sum(u) / len(u) for t, u in wall_u.items()}
    print(
        f"lammps_state.py: t = {time}, step {step}: {counts[1]} discs, {counts[2]} + {counts[3]}"
        f" wall discs (wall velocities {mean[2]:.6f}, {mean[3]:.6f}; LAMMPS moves them at -1, +1)"
        f" -> {a.data}"
    )


if __name__ == "__main__":
    main()

#!/usr/bin/env bash
# bench/compare.sh [STEPS]: granshear against LAMMPS on the thesis shear cell, on 1 and 2 cores.
#
# Runs bench/lammps/in.shear (5000 discs + 360 wall discs, gran/hooke/history, nve/sphere disc,
# skin 0.4, dt = t_c/50) for STEPS steps (default 20000) on one rank and on 2 MPI ranks
# (`mpirun -np 2`; in.shear splits the box in x, `processors * 1 1`: see its comment), then
# `granshear bench --steps STEPS --threads 2`, and prints the rates in particle-steps/s
# (5000 * steps / loop time) of the `frictional ab2` configuration:
#   1 core:  granshear serial / LAMMPS 1 rank
#   2 cores: granshear 2 threads / LAMMPS 2 ranks
#   and each code's own speed-up, 2 cores / 1 core.
# `bench --threads 2` prints the serial line (`frictional ab2: ...`) and then the 2-thread line
# (`frictional ab2 (2 threads): ...`) of each configuration; a granshear that prints only the
# 2-thread line is run a second time without --threads for the serial rates.
#
# Environment: GRANSHEAR, LMP (LMP=none skips LAMMPS), MPIRUN (MPIRUN=none skips the 2-rank run;
# without mpirun that part is skipped too): see bench/lib.sh.
# The machine is shared: the script prints the load and LAMMPS's "% CPU use" next to the wall
# clock rate, and the CPU-time rate (wall rate / CPU share) as a second reading. Run it on an
# idle machine for a number to record.
set -euo pipefail

usage() {
    echo "usage: bench/compare.sh [STEPS]   (STEPS: a positive integer, default 20000)" >&2
    exit 2
}
[ $# -le 1 ] || usage
steps="${1:-20000}"
# shellcheck source=bench/lib.sh
. "$(dirname "${BASH_SOURCE[0]}")/lib.sh"
bench_is_count "$steps" || usage

bench_machine
bench_granshear_init
bench_lammps_init

# --- LAMMPS -------------------------------------------------------------------------------
lammps1="" lammps2=""
if [ -n "$lmp" ]; then
    echo "LAMMPS: $steps steps of bench/lammps/in.shear"
    bench_lammps 1 lammps-1 "$steps" "$here/lammps/in.shear"
    lammps1="$lammps_rate"
    echo "LAMMPS 1 rank per CPU second: $(awk -v r="$lammps1" -v c="$lammps_cpu" \
        'BEGIN {printf "%.4e", r * 100 / c}')"
    if [ ${#mpirun[@]} -gt 0 ]; then
        bench_lammps 2 lammps-2 "$steps" "$here/lammps/in.shear"
        lammps2="$lammps_rate"
    fi
fi

# --- granshear ----------------------------------------------------------------------------
serial='^frictional ab2:'
threaded='^frictional ab2 \(2 threads\):'
if ! "$gs" bench --steps "$steps" --threads 2 >"$work/granshear-2.out" 2>"$work/granshear-2.err"; then
    echo "granshear: \`$gs bench --steps $steps --threads 2\` failed:"
    tail -3 "$work/granshear-2.err" | sed 's/^/  /'
    exit 1
fi
sed 's/^/granshear /' "$work/granshear-2.out"
granshear1="$(bench_rate "$work/granshear-2.out" "$serial")"
granshear2="$(bench_rate "$work/granshear-2.out" "$threaded")"
if [ -z "$granshear1" ]; then
    # A granshear whose --threads 2 prints only the 2-thread lines: the serial bench apart.
    "$gs" bench --steps "$steps" >"$work/granshear-1.out" 2>"$work/granshear-1.err" || {
        echo "granshear: \`$gs bench --steps $steps\` failed:"
        tail -3 "$work/granshear-1.err" | sed 's/^/  /'
        exit 1
    }
    sed 's/^/granshear /' "$work/granshear-1.out"
    granshear1="$(bench_rate "$work/granshear-1.out" "$serial")"
fi
[ -n "$granshear1" ] || echo "granshear: no 'frictional ab2: particle-steps/s: <number>' line"
[ -n "$granshear2" ] ||
    echo "granshear: no 'frictional ab2 (2 threads): particle-steps/s: <number>' line"

# --- ratios -------------------------------------------------------------------------------
bench_ratio "1 core, granshear serial / LAMMPS 1 rank" "$granshear1" "$lammps1"
bench_ratio "2 cores, granshear 2 threads / LAMMPS 2 ranks" "$granshear2" "$lammps2"
bench_ratio "granshear speed-up, 2 threads / serial" "$granshear2" "$granshear1"
bench_ratio "LAMMPS speed-up, 2 ranks / 1 rank" "$lammps2" "$lammps1"

#!/usr/bin/env bash
# bench/thesis_run.sh [TIME]: the whole thesis shear run to t = TIME (default 1500, the plateau),
# granshear against LAMMPS on 2 cores and on 1.
#
# granshear: `granshear run scenes/thesis-shear.toml --time TIME --threads 2 --no-plots --out DIR`
# (the plots are drawn after the run and are not DEM work; `granshear plot DIR` makes them), and
# `--threads 1`. LAMMPS: `mpirun -np 2 lmp -in bench/lammps/in.shear -var steps S` and one rank,
# S = round(TIME/dt), dt = t_c/50, t_c = pi/sqrt(6000 - 9) (the scene's dt_over_tc = 0.02 and
# in.shear's timestep; the script checks S against the steps granshear reports and dt against
# LAMMPS's "Time step"). Each is timed as a whole process (wall) and by its own loop timer
# (granshear's closing line: the stepping loop with the output it writes; LAMMPS's "Loop time").
# Then the variant without output files, fairer against LAMMPS, which writes almost nothing:
# `granshear bench --steps S --threads 2 --model frictional --integrator ab2` (the same scene
# from the same kind of random start; its own loop timer). Prints a table of wall times and
# particle-steps/s (5000 * steps / seconds) and the ratios granshear / LAMMPS on 1 and 2 cores.
#
# Environment: GRANSHEAR, LMP, MPIRUN (see bench/lib.sh); ONE_CORE=0 skips the 1-core runs
# (granshear --threads 1, LAMMPS 1 rank; a granshear whose `bench --threads 2` prints the
# serial line too still runs it there); OUT=<dir> keeps granshear's run folders in <dir>
# (default: a temporary folder, removed).
# Long: TIME = 1500 is 1.85 M steps per run, six runs in a row. The machine must be otherwise
# idle for numbers to record; the script prints the load before and after.
set -euo pipefail

usage() {
    echo "usage: bench/thesis_run.sh [TIME]   (TIME: simulated time units, > 0; default 1500)" >&2
    exit 2
}
[ $# -le 1 ] || usage
time_units="${1:-1500}"
one_core="${ONE_CORE:-1}"
case "$one_core" in 0 | 1) ;; *) echo "ONE_CORE must be 0 or 1" >&2; exit 2 ;; esac
# shellcheck source=bench/lib.sh
. "$(dirname "${BASH_SOURCE[0]}")/lib.sh"
bench_is_time "$time_units" || usage
scene="$root/scenes/thesis-shear.toml"
steps="$(awk -v t="$time_units" -v dt="$dt" 'BEGIN {printf "%d", t / dt + 0.5}')"

bench_machine
bench_granshear_init
bench_lammps_init
echo "t = $time_units: $steps steps of dt = t_c/50 = $dt"

# --- granshear run ------------------------------------------------------------------------
declare -A wall=() rate_wall=() rate_loop=()
gs_run() { # THREADS
    bench_granshear_run "run-$1" "$scene" --time "$time_units" --threads "$1" --force \
        --out "$out/thesis-$1"
    if [ "$gs_steps" != "$steps" ]; then
        echo "granshear ran $gs_steps steps, not round(TIME/dt) = $steps: LAMMPS's runs" \
            "would not cover the same time" >&2
        exit 1
    fi
    echo "granshear ran round(TIME/dt) = $steps steps"
    wall[gs-$1]="$gs_wall" rate_wall[gs-$1]="$gs_wall_rate" rate_loop[gs-$1]="$gs_rate"
}
gs_run 2
[ "$one_core" = 0 ] || gs_run 1

# --- LAMMPS -------------------------------------------------------------------------------
lmp_run() { # RANKS
    bench_lammps "$1" "lammps-$1" "$steps" "$here/lammps/in.shear"
    local lmp_dt
    lmp_dt="$(grep -E '^ *Time step *:' "$work/lammps-$1/out" | tail -1 | awk '{print $NF}')"
    if ! awk -v a="$lmp_dt" -v b="$dt" 'BEGIN {exit !((a - b) ^ 2 < (1e-12 * b) ^ 2)}'; then
        echo "LAMMPS's time step $lmp_dt is not dt = $dt" >&2
        exit 1
    fi
    echo "LAMMPS's time step $lmp_dt = dt"
    wall[lmp-$1]="$lammps_wall"
    rate_wall[lmp-$1]="$(awk -v n="$particles" -v s="$steps" -v t="$lammps_wall" \
        'BEGIN {printf "%.4e", n * s / t}')"
    rate_loop[lmp-$1]="$lammps_rate"
}
if [ -n "$lmp" ]; then
    [ ${#mpirun[@]} -eq 0 ] || lmp_run 2
    [ "$one_core" = 0 ] || lmp_run 1
fi

# --- granshear bench (no output files) ----------------------------------------------------
bench_args=(bench --steps "$steps" --model frictional --integrator ab2)
"$gs" "${bench_args[@]}" --threads 2 >"$work/bench-2.out" 2>"$work/bench-2.err" || {
    echo "granshear: \`$gs ${bench_args[*]} --threads 2\` failed" >&2
    tail -3 "$work/bench-2.err" >&2
    exit 1
}
sed 's/^/granshear bench: /' "$work/bench-2.out"
rate_loop[bench-2]="$(bench_rate "$work/bench-2.out" '^frictional ab2 \(2 threads\):')"
rate_loop[bench-1]="$(bench_rate "$work/bench-2.out" '^frictional ab2:')"
if [ -z "${rate_loop[bench-1]}" ] && [ "$one_core" != 0 ]; then
    "$gs" "${bench_args[@]}" >"$work/bench-1.out" 2>"$work/bench-1.err" || {
        echo "granshear: \`$gs ${bench_args[*]}\` failed" >&2
        exit 1
    }
    sed 's/^/granshear bench: /' "$work/bench-1.out"
    rate_loop[bench-1]="$(bench_rate "$work/bench-1.out" '^frictional ab2:')"
fi

# --- table --------------------------------------------------------------------------------
echo
echo "thesis shear cell to t = $time_units ($steps steps, 5000 discs); load average now" \
    "$(cut -d' ' -f1-3 /proc/loadavg)"
bench_row "" steps "wall s" "p-steps/s (wall)" "(own loop timer)"
row() { # KEY NAME
    [ -n "${rate_loop[$1]:-}" ] || return 0
    bench_row "$2" "$steps" "${wall[$1]:--}" "${rate_wall[$1]:--}" "${rate_loop[$1]}"
}
row gs-1 "granshear run, 1 thread"
row gs-2 "granshear run, 2 threads"
row bench-1 "granshear bench (no output), serial"
row bench-2 "granshear bench (no output), 2 thr."
row lmp-1 "LAMMPS, 1 rank"
row lmp-2 "LAMMPS, 2 ranks"
echo
g() { echo "${rate_wall[$1]:-}"; }
l() { echo "${rate_loop[$1]:-}"; }
echo "whole runs (wall clock, granshear writing its output files):"
bench_ratio "  1 core, granshear run / LAMMPS 1 rank" "$(g gs-1)" "$(g lmp-1)"
bench_ratio "  2 cores, granshear run / LAMMPS 2 ranks" "$(g gs-2)" "$(g lmp-2)"
echo "loops only (granshear bench, no output; LAMMPS's Loop time):"
bench_ratio "  1 core, granshear bench / LAMMPS 1 rank" "$(l bench-1)" "$(l lmp-1)"
bench_ratio "  2 cores, granshear bench / LAMMPS 2 ranks" "$(l bench-2)" "$(l lmp-2)"
echo "speed-ups, 2 cores / 1 core:"
bench_ratio "  granshear run (wall)" "$(g gs-2)" "$(g gs-1)"
bench_ratio "  granshear bench" "$(l bench-2)" "$(l bench-1)"
bench_ratio "  LAMMPS (wall)" "$(g lmp-2)" "$(g lmp-1)"
bench_ratio "  LAMMPS (loop)" "$(l lmp-2)" "$(l lmp-1)"

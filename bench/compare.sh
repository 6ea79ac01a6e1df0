#!/usr/bin/env bash
# bench/compare.sh [STEPS]: granshear against LAMMPS on the thesis shear cell (issue 2).
#
# Runs bench/lammps/in.shear (5000 discs + 360 wall discs, gran/hooke/history, nve/sphere disc,
# skin 0.4, dt = t_c/50) for STEPS steps (default 20000) on one core, then
# `cargo run --release -p granshear -- bench --steps STEPS`, and prints both rates in
# particle-steps/s (5000 * steps / loop time) and their ratio for the `frictional ab2` line.
#
# Environment: LMP=<binary> picks the LAMMPS binary (default: lmp_serial, else lmp; LMP=none
# skips LAMMPS).
# The machine is shared: the script prints the load and LAMMPS's "% CPU use" next to the wall
# clock rate, and the CPU-time rate (wall rate / CPU share) as a second reading. Run it on an
# idle machine for a number to record.
set -euo pipefail

steps="${1:-20000}"
case "$steps" in
    '' | *[!0-9]*) echo "usage: bench/compare.sh [STEPS]" >&2; exit 2 ;;
esac
here="$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)"
root="$(cd "$here/.." && pwd)"
work="$(mktemp -d)"
trap 'rm -rf "$work"' EXIT
particles=5000

echo "machine: $(lscpu | sed -n 's/^Model name: *//p' | head -1), $(nproc) cores;" \
    "load average $(cut -d' ' -f1-3 /proc/loadavg)"

# --- LAMMPS -------------------------------------------------------------------------------
lmp="${LMP:-}"
if [ -z "$lmp" ]; then
    lmp="$(command -v lmp_serial || command -v lmp || true)"
elif ! command -v "$lmp" >/dev/null 2>&1; then
    lmp=""
fi
lammps_rate=""
if [ -z "$lmp" ]; then
    echo "LAMMPS: not found (apt-get install -y lammps, or set LMP=<binary>); skipped"
else
    echo "LAMMPS: $("$lmp" -h | sed -n 's/^Large-scale[^-]* - //p' | head -1) ($lmp)," \
        "$steps steps of bench/lammps/in.shear"
    (cd "$work" && OMP_NUM_THREADS=1 "$lmp" -in "$here/lammps/in.shear" -var steps "$steps" \
        -log "$work/log.lammps" >"$work/lammps.out" 2>&1) || {
        echo "LAMMPS failed:" >&2
        tail -5 "$work/lammps.out" >&2
        exit 1
    }
    # The last "Loop time" is the production run (the placement loop prints its own).
    loop="$(grep -E "^Loop time of .* for $steps steps" "$work/lammps.out" | tail -1 |
        awk '{print $4}')"
    cpu="$(grep -E '% CPU use' "$work/lammps.out" | tail -1 | awk '{sub("%", "", $1); print $1}')"
    builds="$(grep -E '^Neighbor list builds' "$work/lammps.out" | tail -1 | awk '{print $NF}')"
    lammps_rate="$(awk -v n="$particles" -v s="$steps" -v t="$loop" 'BEGIN {printf "%.4e", n * s / t}')"
    lammps_cpu_rate="$(awk -v r="$lammps_rate" -v c="$cpu" 'BEGIN {printf "%.4e", r * 100 / c}')"
    echo "LAMMPS particle-steps/s: $lammps_rate  (loop time $loop s, $cpu% CPU use," \
        "$builds neighbour-list builds; per CPU second: $lammps_cpu_rate)"
fi

# --- granshear ----------------------------------------------------------------------------
granshear_rate=""
if (cd "$root" && cargo run --release -q -p granshear -- bench --steps "$steps") \
    >"$work/granshear.out" 2>"$work/granshear.err"; then
    sed 's/^/granshear /' "$work/granshear.out"
    granshear_rate="$(grep -E 'frictional' "$work/granshear.out" | grep -E 'ab2' |
        grep -Eo 'particle-steps/s: *[0-9.eE+-]+' | head -1 | awk '{print $2}')"
    if [ -z "$granshear_rate" ]; then
        echo "granshear: no 'frictional ab2 ... particle-steps/s: <number>' line in its output"
    fi
else
    echo "granshear: \`cargo run --release -p granshear -- bench --steps $steps\` is not" \
        "available on this checkout or failed:"
    tail -3 "$work/granshear.err" | sed 's/^/  /'
fi

# --- ratio --------------------------------------------------------------------------------
if [ -n "$lammps_rate" ] && [ -n "$granshear_rate" ]; then
    awk -v g="$granshear_rate" -v l="$lammps_rate" 'BEGIN {
        printf "ratio granshear (frictional ab2) / LAMMPS: %.2fx  (%.4e / %.4e; issue 2 asks >= 3x)\n",
            g / l, g, l }'
else
    echo "ratio: not available (needs both rates)"
fi

#!/usr/bin/env bash
# bench/clustered.sh [CLUSTER_TIME [STEPS]]: granshear against LAMMPS from the clustered state of
# the thesis shear cell, on 1 core and on 2.
#
# 1. granshear runs scenes/thesis-shear.toml to t = CLUSTER_TIME (default 3000: the dense central
#    plug after the two wall clusters merged) with 2 threads (the results do not depend on the
#    thread count); its end state is in the run's checkpoint.postcard and the last frame of its
#    dump.lammpstrj.
# 2. granshear continues that run for STEPS steps (default 20000) serially and with --threads 2
#    (`granshear run --resume RUN --steps STEPS --out NEW`); rate: its closing line (the stepping
#    loop with the output files it writes, without the setup). The two continuations must be
#    bit-identical; the script compares their energy.csv.
# 3. bench/lammps_state.py turns the last dump frame into a LAMMPS data file, and LAMMPS runs
#    bench/lammps/in.shear-resume from it for STEPS steps on 1 rank and on 2 (`mpirun -np 2`);
#    rate: 5000 * STEPS / "Loop time". The tangential springs of the contacts are not carried over
#    (see lammps_state.py); everything else starts where granshear's continuations start.
# Prints the rates and the ratios granshear / LAMMPS on 1 core (serial / 1 rank) and 2 cores
# (2 threads / 2 ranks), and each code's speed-up.
#
# Environment: GRANSHEAR, LMP, MPIRUN (see bench/lib.sh); CLUSTER_RUN=<dir> takes the state from
# a finished granshear thesis-shear run folder instead of step 1 (CLUSTER_TIME is then not used);
# OUT=<dir> keeps the runs (default: a temporary folder, removed).
# Step 1 to t = 3000 is 3.7 M steps, 185 times each measured run of 20,000; test with a small
# CLUSTER_TIME such as 5.
set -euo pipefail

usage() {
    echo "usage: bench/clustered.sh [CLUSTER_TIME [STEPS]]   (CLUSTER_TIME > 0, default 3000;" \
        "STEPS a positive integer, default 20000)" >&2
    exit 2
}
[ $# -le 2 ] || usage
cluster_time="${1:-3000}"
steps="${2:-20000}"
# shellcheck source=bench/lib.sh
. "$(dirname "${BASH_SOURCE[0]}")/lib.sh"
bench_is_time "$cluster_time" && bench_is_count "$steps" || usage

bench_machine
bench_granshear_init
bench_lammps_init

# --- 1. the clustered state ---------------------------------------------------------------
if [ -n "${CLUSTER_RUN:-}" ]; then
    cluster="$CLUSTER_RUN"
    for f in checkpoint.postcard dump.lammpstrj; do
        [ -f "$cluster/$f" ] || { echo "CLUSTER_RUN=$cluster has no $f" >&2; exit 1; }
    done
    echo "clustered state: the run in $cluster"
else
    cluster="$out/cluster"
    echo "clustered state: granshear run to t = $cluster_time"
    bench_granshear_run cluster "$root/scenes/thesis-shear.toml" --time "$cluster_time" \
        --threads 2 --force --out "$cluster"
fi

# --- 2. granshear from it -----------------------------------------------------------------
declare -A rate=()
for threads in 1 2; do
    bench_granshear_run "resume-$threads" --resume "$cluster" --steps "$steps" \
        --threads "$threads" --force --out "$out/resume-$threads"
    rate[gs-$threads]="$gs_rate"
done
if cmp -s "$out/resume-1/energy.csv" "$out/resume-2/energy.csv"; then
    echo "granshear: the serial and 2-thread continuations' energy.csv are identical"
else
    echo "granshear: the serial and 2-thread continuations differ (energy.csv)" >&2
    exit 1
fi

# --- 3. LAMMPS from the same state --------------------------------------------------------
if [ -n "$lmp" ]; then
    python3 "$here/lammps_state.py" "$cluster/dump.lammpstrj" "$work/state.data" |
        tee "$work/state.txt"
    frame_step="$(grep -Eo 'step [0-9]+' "$work/state.txt" | head -1 | awk '{print $2}')"
    if [ "$frame_step" != "$gs_start" ]; then
        echo "the dump's last frame (step $frame_step) is not the checkpoint granshear resumed" \
            "from (step $gs_start): not the same state" >&2
        exit 1
    fi
    echo "LAMMPS and granshear both start from step $gs_start"
    bench_lammps 1 lammps-1 "$steps" "$here/lammps/in.shear-resume" -var data "$work/state.data"
    rate[lmp-1]="$lammps_rate"
    if [ ${#mpirun[@]} -gt 0 ]; then
        bench_lammps 2 lammps-2 "$steps" "$here/lammps/in.shear-resume" \
            -var data "$work/state.data"
        rate[lmp-2]="$lammps_rate"
    fi
fi

# --- rates and ratios ---------------------------------------------------------------------
echo
echo "$steps steps from step $gs_start of the thesis shear cell (5000 discs); load average now" \
    "$(cut -d' ' -f1-3 /proc/loadavg)"
r() { echo "${rate[$1]:-}"; }
bench_ratio "1 core, granshear serial / LAMMPS 1 rank" "$(r gs-1)" "$(r lmp-1)"
bench_ratio "2 cores, granshear 2 threads / LAMMPS 2 ranks" "$(r gs-2)" "$(r lmp-2)"
bench_ratio "granshear speed-up, 2 threads / serial" "$(r gs-2)" "$(r gs-1)"
bench_ratio "LAMMPS speed-up, 2 ranks / 1 rank" "$(r lmp-2)" "$(r lmp-1)"

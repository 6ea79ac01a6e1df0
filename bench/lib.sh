# bench/lib.sh: what bench/compare.sh, bench/thesis_run.sh and bench/clustered.sh share. Sourced,
# not run: sets `here` (bench/), `root` (the repository), `work` (a temporary folder, removed
# when the script exits) and `out` (OUT=<dir>, else $work/runs: the run folders a script keeps).
#
# Environment read here:
#   OUT=<dir>           keep the run folders there (see above)
#   GRANSHEAR=<binary>  the granshear to time (default: the workspace's release build, built
#                       first with `cargo build --release -q -p granshear` so that no timing
#                       includes compiling)
#   LMP=<binary>        LAMMPS (default: lmp, else lmp_serial; LMP=none skips LAMMPS)
#   MPIRUN=<launcher>   for LAMMPS on 2 ranks (default: mpirun; MPIRUN=none skips those runs).
#                       Open MPI gets --oversubscribe (it may count fewer slots than cores in a
#                       container) and, as root, --allow-run-as-root.

here="$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)"
root="$(cd "$here/.." && pwd)"
work="$(mktemp -d)"
trap 'rm -rf "$work"' EXIT
out="${OUT:-$work/runs}"
mkdir -p "$out"
particles=5000

# bench_is_time X: X is a positive decimal number. bench_is_count X: a positive integer.
bench_is_time() {
    [[ "$1" =~ ^[0-9]+(\.[0-9]+)?$ ]] && awk -v t="$1" 'BEGIN {exit !(t > 0)}'
}
bench_is_count() {
    [[ "$1" =~ ^[0-9]+$ ]] && [ "$1" -gt 0 ]
}

# dt = t_c/50 with t_c = pi/sqrt(k_n/m_eff - (eta_n/(2 m_eff))^2) = pi/sqrt(6000 - 9), m_eff = 1/2:
# the scene's dt_over_tc = 0.02 and in.shear's `timestep $(v_tc/50.0)`.
dt="$(awk 'BEGIN {printf "%.17g", atan2(0, -1) / sqrt(6000 - 9) / 50}')"

# The machine, first in every script's output.
bench_machine() {
    echo "machine: $(lscpu | sed -n 's/^Model name: *//p' | head -1), $(nproc) cores;" \
        "load average $(cut -d' ' -f1-3 /proc/loadavg)"
}

# Sets `gs` to the granshear binary (see GRANSHEAR above) and prints its version.
bench_granshear_init() {
    if [ -n "${GRANSHEAR:-}" ]; then
        gs="$GRANSHEAR"
    else
        (cd "$root" && cargo build --release -q -p granshear) || {
            echo "granshear: \`cargo build --release -p granshear\` failed" >&2
            exit 1
        }
        gs="$(cd "$root" && cargo metadata --format-version 1 --no-deps |
            python3 -c 'import json, sys; print(json.load(sys.stdin)["target_directory"])')/release/granshear"
    fi
    if ! [ -x "$gs" ] && ! command -v "$gs" >/dev/null 2>&1; then
        echo "granshear: $gs is not an executable (GRANSHEAR=<binary>)" >&2
        exit 1
    fi
    echo "granshear: $("$gs" --version) ($gs)"
}

# Sets `lmp` (empty: no LAMMPS) and `mpirun` (an array; empty: no 2-rank runs) and says which.
bench_lammps_init() {
    lmp="${LMP:-}"
    mpirun=()
    if [ "$lmp" = none ]; then
        lmp=""
        echo "LAMMPS: LMP=none; skipped"
        return
    elif [ -z "$lmp" ]; then
        lmp="$(command -v lmp || command -v lmp_serial || true)"
    elif ! command -v "$lmp" >/dev/null 2>&1; then
        echo "LAMMPS: $lmp not found"
        lmp=""
    fi
    if [ -z "$lmp" ]; then
        echo "LAMMPS: not found (apt-get install -y lammps, or set LMP=<binary>); skipped"
        return
    fi
    local help
    help="$("$lmp" -h)"
    echo "LAMMPS: $(sed -n 's/^Large-scale[^-]* - //p' <<<"$help" | head -1) ($lmp)"
    local m="${MPIRUN:-mpirun}"
    if [ "$m" = none ]; then
        echo "LAMMPS on 2 ranks: MPIRUN=none; skipped"
    elif ! command -v "$m" >/dev/null 2>&1; then
        echo "LAMMPS on 2 ranks: $m not found (apt-get install -y openmpi-bin, or set" \
            "MPIRUN=<launcher>); skipped"
    elif grep -q 'MPI STUBS' <<<"$help"; then
        echo "LAMMPS on 2 ranks: $lmp is a serial build (MPI STUBS); skipped (LMP=lmp)"
    else
        mpirun=("$m")
        if "$m" --version 2>/dev/null | grep -q 'Open MPI'; then
            mpirun+=(--oversubscribe)
            [ "$(id -u)" = 0 ] && mpirun+=(--allow-run-as-root)
        fi
        echo "LAMMPS on 2 ranks: ${mpirun[*]} -np 2 $lmp"
    fi
}

# bench_lammps RANKS LABEL STEPS INPUT [LAMMPS ARGUMENTS...]: runs INPUT for STEPS steps on
# RANKS ranks in $work/LABEL and prints one line. Sets lammps_rate (5000 * STEPS / the last
# "Loop time", the production run's), lammps_loop (s), lammps_cpu (LAMMPS's "% CPU use") and
# lammps_wall (the whole process, s).
bench_lammps() {
    local ranks="$1" label="$2" steps="$3" input="$4"
    shift 4
    local dir="$work/$label" cmd=("$lmp")
    [ "$ranks" = 1 ] || cmd=("${mpirun[@]}" -np "$ranks" "$lmp")
    mkdir -p "$dir"
    local t0 t1
    t0="$(date +%s.%N)"
    (cd "$dir" && OMP_NUM_THREADS=1 "${cmd[@]}" -in "$input" -var steps "$steps" "$@" \
        -log "$dir/log.lammps" >"$dir/out" 2>&1) || {
        echo "LAMMPS ($label) failed: ${cmd[*]} -in $input -var steps $steps $*" >&2
        tail -5 "$dir/out" >&2
        exit 1
    }
    t1="$(date +%s.%N)"
    lammps_wall="$(awk -v a="$t0" -v b="$t1" 'BEGIN {printf "%.3f", b - a}')"
    local last
    last="$(grep -E "^Loop time of .* for $steps steps" "$dir/out" | tail -1)"
    if [ -z "$last" ]; then
        echo "LAMMPS ($label): no 'Loop time ... for $steps steps' line in its output" >&2
        exit 1
    fi
    lammps_loop="$(awk '{print $4}' <<<"$last")"
    local builds grid ghosts
    lammps_cpu="$(grep -E '% CPU use' "$dir/out" | tail -1 | awk '{sub("%", "", $1); print $1}')"
    builds="$(grep -E '^Neighbor list builds' "$dir/out" | tail -1 | awk '{print $NF}')"
    grid="$(grep -E 'MPI processor grid' "$dir/out" | tail -1 | sed 's/^ *//; s/ MPI processor grid//')"
    ghosts="$(grep -E '^Nghost:' "$dir/out" | tail -1 | awk '{printf "%.0f", $2}')"
    lammps_rate="$(awk -v n="$particles" -v s="$steps" -v t="$lammps_loop" \
        'BEGIN {printf "%.4e", n * s / t}')"
    local plural=s
    [ "$ranks" = 1 ] && plural=""
    echo "LAMMPS $ranks rank$plural ($label): particle-steps/s: $lammps_rate  (loop time" \
        "$lammps_loop s for $steps steps, wall $lammps_wall s, $lammps_cpu% CPU use, $builds" \
        "neighbour-list builds, grid $grid, $ghosts ghost discs per rank)"
}

# bench_rate FILE REGEX: the particle-steps/s of the first line of FILE that matches REGEX
# (granshear bench: `frictional ab2: particle-steps/s: X  (...)`); empty if none.
bench_rate() {
    grep -E "$2" "$1" | head -1 | grep -Eo 'particle-steps/s: *[0-9.eE+-]+' |
        awk '{print $2}' || true
}

# bench_ratio NAME A B [NOTE]: prints "NAME: A/B x  (A / B)", or that it is not available.
bench_ratio() {
    if [ -n "$2" ] && [ -n "$3" ]; then
        awk -v n="$1" -v a="$2" -v b="$3" -v note="${4:-}" \
            'BEGIN {printf "%s: %.2fx  (%.4e / %.4e%s)\n", n, a / b, a, b, note}'
    else
        echo "$1: not available (needs both rates)"
    fi
}

# bench_granshear_run LABEL [granshear run ARGUMENTS...]: `granshear run ARGUMENTS --no-plots`,
# its output in $work/LABEL.out, .err; prints its closing line. Sets gs_steps (steps run),
# gs_rate (the run's own particle-steps/s: its stepping loop with the output it writes, without
# the setup), gs_wall (the whole process, s), gs_wall_rate (5000 * gs_steps / gs_wall) and
# gs_start (the step it resumed from; 0 for a new run).
bench_granshear_run() {
    local label="$1"
    shift
    local t0 t1 done
    t0="$(date +%s.%N)"
    "$gs" run "$@" --no-plots >"$work/$label.out" 2>"$work/$label.err" || {
        echo "granshear ($label) failed: $gs run $* --no-plots" >&2
        tail -5 "$work/$label.err" >&2
        exit 1
    }
    t1="$(date +%s.%N)"
    gs_wall="$(awk -v a="$t0" -v b="$t1" 'BEGIN {printf "%.3f", b - a}')"
    done="$(grep -E '^done: [0-9]+ steps' "$work/$label.err" | tail -1)"
    if [ -z "$done" ]; then
        echo "granshear ($label): no 'done: N steps ... (R particle-steps/s)' line" >&2
        exit 1
    fi
    gs_steps="$(awk '{print $2}' <<<"$done")"
    gs_rate="$(grep -Eo '\([0-9.eE+-]+ particle-steps/s\)' <<<"$done" | tr -d '(' | awk '{print $1}')"
    gs_wall_rate="$(awk -v n="$particles" -v s="$gs_steps" -v t="$gs_wall" \
        'BEGIN {printf "%.4e", n * s / t}')"
    gs_start="$(grep -Eo '^resuming .*\(step [0-9]+\)' "$work/$label.err" |
        grep -Eo '[0-9]+\)$' | tr -d ')' || true)"
    gs_start="${gs_start:-0}"
    echo "granshear ($label): $done; wall $gs_wall s"
}

# bench_row NAME STEPS WALL RATE_WALL RATE_LOOP: one row of a results table ("-": none).
bench_row() {
    local r4 r5
    r4="$(awk -v r="$4" 'BEGIN {if (r + 0 > 0) printf "%.4e", r; else printf "%s", r}')"
    r5="$(awk -v r="$5" 'BEGIN {if (r + 0 > 0) printf "%.4e", r; else printf "%s", r}')"
    printf "%-36s %9s %10s %17s %17s\n" "$1" "$2" "$3" "$r4" "$r5"
}

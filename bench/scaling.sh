#!/usr/bin/env bash
# bench/scaling.sh [SIDES...]: how the step's cost grows with the system.
#
# Runs `granshear bench --model frictional --integrator ab2 --threads 2 --side S` for box sides
# S at the thesis's area fraction (default 180 250 360 570 805 1800 2546 8050: 5,000, 9,645,
# 20,000, 50,000, 100,000, 500,000, 1,000,000 and 10,000,000 discs), with about 5e8
# particle-steps per configuration (steps = 5e8 / discs, at least 100, at most 30,000), each
# line the serial step, the parallel step on 1 thread and on 2: particle-steps/s, the share of
# time in the steps that rebuilt the neighbour list, the buffers' bytes per disc and the
# process's resident bytes per disc. REPEAT=K (default 1) times each configuration K times and
# keeps the fastest (bench --repeat). The largest side allocates about 9 GB.
set -euo pipefail

usage() {
    echo "usage: bench/scaling.sh [SIDE ...]   (box sides in sigma, 1 to 10000)" >&2
    exit 2
}
# shellcheck source=bench/lib.sh
. "$(dirname "${BASH_SOURCE[0]}")/lib.sh"
sides=("$@")
[ ${#sides[@]} -gt 0 ] || sides=(180 250 360 570 805 1800 2546 8050)
for s in "${sides[@]}"; do
    bench_is_count "$s" || usage
done
repeat="${REPEAT:-1}"
bench_is_count "$repeat" || usage

bench_machine
bench_granshear_init
for s in "${sides[@]}"; do
    discs="$(awk -v s="$s" 'BEGIN {printf "%d", 5000 * (s / 180) ^ 2 + 0.5}')"
    steps="$(awk -v n="$discs" 'BEGIN {k = int(5e8 / n); if (k < 100) k = 100;
        if (k > 30000) k = 30000; print k}')"
    echo "--- side $s: about $discs discs, $steps steps"
    "$gs" bench --model frictional --integrator ab2 --threads 2 --side "$s" --steps "$steps" \
        --repeat "$repeat"
done
echo "load average after: $(cut -d' ' -f1-3 /proc/loadavg)"

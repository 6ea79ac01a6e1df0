#!/usr/bin/env bash
# Fuzz one target for a bounded time (default 60 s), usable from CI.
#
#   fuzz/run.sh [SECONDS]            fuzz; new inputs go to a scratch corpus, not the committed one
#   FUZZ_TARGET=T fuzz/run.sh [SECS] the target T: contact_law (default), scene_reader,
#                                    checkpoint_resume or capi_calls
#   FUZZ_MERGE=1 fuzz/run.sh [SECS]  afterwards merge the inputs that add coverage into
#                                    fuzz/corpus/contact_law/ (to commit them)
#   FUZZ_SEED=S FUZZ_RUNS=N fuzz/run.sh [SECS]
#                                    a reproducible run: libFuzzer's seed S, at most N inputs
#                                    (CI uses this, so that a pass here is a pass there)
#
# The committed corpus fuzz/corpus/contact_law/ seeds the run (read-only). A violated invariant
# or a panic stops the run with a non-zero exit, the crashing input saved under
# fuzz/artifacts/contact_law/; replay it with
#   cargo +nightly fuzz run contact_law fuzz/artifacts/contact_law/<file>
# or through the stable checker by copying it into the corpus and running
#   cargo test --test fuzz_corpus
# Needs the nightly toolchain and cargo-fuzz (installed here if missing).
set -euo pipefail

seconds="${1:-60}"
case "$seconds" in
    '' | *[!0-9]*) echo "usage: fuzz/run.sh [SECONDS]" >&2; exit 2 ;;
esac
here="$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)"
cd "$here"
target="${FUZZ_TARGET:-contact_law}"
case "$target" in
    contact_law) max_len=256 ;;
    scene_reader) max_len=4096 ;;
    checkpoint_resume) max_len=32768 ;;
    capi_calls) max_len=128 ;;
    *) echo "fuzz/run.sh: unknown FUZZ_TARGET $target" >&2; exit 2 ;;
esac

if ! rustup run nightly rustc --version >/dev/null 2>&1; then
    echo "fuzz/run.sh: the nightly toolchain is missing (rustup toolchain install nightly)" >&2
    exit 1
fi
if ! cargo +nightly fuzz --version >/dev/null 2>&1; then
    echo "fuzz/run.sh: installing cargo-fuzz" >&2
    cargo +nightly install --locked cargo-fuzz
fi

scratch="$here/target/scratch-corpus/$target"
rm -rf "$scratch"
mkdir -p "$scratch" "$here/artifacts/$target"
log="$here/target/fuzz-$target.log"

echo "fuzzing $target for ${seconds} s (seed corpus: $(ls "corpus/$target" | wc -l) files)"
extra=()
if [ -n "${FUZZ_SEED:-}" ]; then extra+=("-seed=$FUZZ_SEED"); fi
if [ -n "${FUZZ_RUNS:-}" ]; then extra+=("-runs=$FUZZ_RUNS"); fi
set +e
cargo +nightly fuzz run "$target" "$scratch" "corpus/$target" -- \
    -max_total_time="$seconds" -max_len="$max_len" -print_final_stats=1 "${extra[@]}" >"$log" 2>&1
status=$?
set -e
grep -E '^INFO: seed corpus|^#[0-9]+ +(INITED|DONE)|^Done |^stat::|panicked|violated|SUMMARY|Test unit' \
    "$log" || true

runs="$(grep -Eo '^Done [0-9]+ runs' "$log" | grep -Eo '[0-9]+' || true)"
if [ "$status" -ne 0 ]; then
    echo "$target: FAILED (exit $status), see $log and fuzz/artifacts/$target/" >&2
    exit "$status"
fi
echo "$target: ok, ${runs:-?} executions in ${seconds} s, $(ls "$scratch" | wc -l) new inputs"

if [ "${FUZZ_MERGE:-0}" = 1 ]; then
    before="$(ls "corpus/$target" | wc -l)"
    cargo +nightly fuzz run "$target" "corpus/$target" "$scratch" -- -merge=1 -max_len="$max_len" \
        >>"$log" 2>&1
    echo "merged: corpus/$target has $(ls "corpus/$target" | wc -l) files (was $before)"
fi

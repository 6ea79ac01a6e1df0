#!/usr/bin/env bash
# Builds the firmware (f64 and f32; then with the kernel's `micromath` feature, which adds the
# F32Fast checks), runs each build on QEMU's mps2-an386 (an emulated Cortex-M4F) and fails unless
# every hash it prints equals the desktop's pinned one in src/scene.rs (which
# tests/qemu_scene.rs asserts natively) and the single-precision contact-law values stay within
# their tolerance of the f64 ones. See docs/embedded.md.
#
# Usage: embedded/run.sh [TIMEOUT_SECONDS per QEMU run, default 300]
set -euo pipefail
cd "$(dirname "$0")"
limit="${1:-300}"

command -v qemu-system-arm >/dev/null 2>&1 || {
  echo "embedded/run.sh: qemu-system-arm not found (apt-get install -y qemu-system-arm)" >&2
  exit 2
}
rustup target list --installed 2>/dev/null | grep -qx thumbv7em-none-eabihf || rustup target add thumbv7em-none-eabihf

# The pinned hashes, as written in the shared scene file (underscores dropped).
pinned="$(sed -n 's/^ *\(0x[0-9a-f_]*\),$/\1/p' src/scene.rs | tr -d _ | sort -u)"
test -n "$pinned" || { echo "embedded/run.sh: no pinned hashes found in src/scene.rs" >&2; exit 2; }

log_dir="$(mktemp -d)"
trap 'rm -rf "$log_dir"' EXIT
status=0
fail() { echo "EMBEDDED FAILURE ($build): $*" >&2; status=1; }
for build in libm micromath; do
  features=()
  [ "$build" = micromath ] && features=(--features micromath)
  cargo build --release --locked "${features[@]}"
  elf=target/thumbv7em-none-eabihf/release/granshear-embedded
  log="$log_dir/$build.log"
  echo "--- QEMU mps2-an386, $build build (timeout ${limit}s)"
  start=$(date +%s%N)
  set +e
  timeout "$limit" qemu-system-arm -machine mps2-an386 -cpu cortex-m4 -nographic \
    -semihosting-config enable=on,target=native -kernel "$elf" </dev/null >"$log" 2>&1
  rc=$?
  set -e
  ms=$((($(date +%s%N) - start) / 1000000))
  cat "$log"
  printf -- '--- %s build: QEMU exit %d after %d.%03d s\n' "$build" "$rc" $((ms / 1000)) $((ms % 1000))
  [ "$rc" -eq 124 ] && fail "QEMU did not finish within ${limit}s"
  [ "$rc" -ne 0 ] && [ "$rc" -ne 124 ] && fail "the firmware exited with $rc (a mismatch, a failed run or a panic)"
  # The checks: 2 DEM cases and the contact law, each in f64 and f32, and the f32 contact law's
  # deviation from f64; the micromath build adds the same three in F32Fast (whose f32 lines
  # must still match the libm pins: the feature only adds a type).
  want_hash=6 want_dev=1
  [ "$build" = micromath ] && want_hash=9 want_dev=2
  n_hash=$(grep -c '^HASH .* MATCH$' "$log" || true)
  [ "$n_hash" -eq "$want_hash" ] || fail "expected $want_hash HASH lines ending in MATCH, got $n_hash"
  n_dev=$(grep -c '^DEVIATION .* WITHIN$' "$log" || true)
  [ "$n_dev" -eq "$want_dev" ] || fail "expected $want_dev contact-law deviations WITHIN their tolerance, got $n_dev"
  grep -q 'MISMATCH\|EXCEEDED\|FAILED\|panicked' "$log" && fail "the output reports a mismatch or a failure"
  # Independently of the firmware's own comparison: each printed hash equals its pinned value
  # and is one of the constants in src/scene.rs.
  while read -r got want; do
    [ "$got" = "$want" ] || fail "hash $got printed against pinned $want"
    grep -qx "$got" <<<"$pinned" || fail "hash $got is not among the pinned constants of src/scene.rs"
  done < <(sed -n 's/^HASH .* hash=\(0x[0-9a-f]*\) pinned=\(0x[0-9a-f]*\) .*/\1 \2/p' "$log")
done
if [ "$status" -eq 0 ]; then
  echo "embedded: all hashes on the emulated Cortex-M4F equal the desktop's"
fi
exit "$status"

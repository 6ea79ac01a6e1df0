#!/bin/bash
# bench/pingpong.sh [ROUND_TRIPS] [REPEATS]: the round trip of a cache line between two
# threads (bench/pingpong/pingpong.rs, std only), the floor under every hand-out of the
# parallel step (two per step; docs/threads.md). Builds it with rustc -O into a temporary folder.
set -euo pipefail
here="$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)"
work="$(mktemp -d)"
trap 'rm -rf "$work"' EXIT
rustc -O --edition 2021 -o "$work/pingpong" "$here/pingpong/pingpong.rs"
"$work/pingpong" "$@"

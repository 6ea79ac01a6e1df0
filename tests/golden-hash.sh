#!/usr/bin/env bash
# Prints the hash tests/golden.rs pins for the test NAME (the first 0x literal after
# `fn NAME(`, underscores dropped), so that scripts compare against the pinned value itself
# rather than a copy. Fails if there is none.
#
# Usage: tests/golden-hash.sh NAME   (e.g. frictional_ab2_walls)
set -euo pipefail
name="${1:?usage: tests/golden-hash.sh TEST_NAME}"
file="$(dirname "$0")/golden.rs"
hash="$(awk -v name="$name" 'index($0, "fn " name "(") {f = 1} f && /0x[0-9a-f_]+/ {
  match($0, /0x[0-9a-f_]+/); s = substr($0, RSTART, RLENGTH); gsub(/_/, "", s); print s; exit }' \
  "$file")"
[ -n "$hash" ] || { echo "tests/golden-hash.sh: no pinned hash for $name in $file" >&2; exit 1; }
echo "$hash"

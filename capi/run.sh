#!/usr/bin/env bash
# Builds the C API's libraries (release), compiles capi/examples/golden.c with gcc against the
# static one and against the shared one, runs both, and fails unless each state hash equals the
# one tests/golden.rs pins for frictional_ab2_walls (read from that file, so the two cannot
# drift apart).
set -euo pipefail
cd "$(dirname "$0")/.."

want="$(tests/golden-hash.sh frictional_ab2_walls)"

cargo build --release -p granshear-capi
target_dir="$(cargo metadata --format-version 1 --no-deps | sed -n 's/.*"target_directory":"\([^"]*\)".*/\1/p')"
lib="$target_dir/release/libgranshear_capi.a"
out="$(mktemp -d)"
trap 'rm -rf "$out"' EXIT
gcc -std=c11 -O2 -Wall -Wextra -Werror -Icapi/include capi/examples/golden.c "$lib" \
  -lpthread -ldl -lm -o "$out/golden"
start="$(date +%s.%N)"
"$out/golden" | tee "$out/stdout"
end="$(date +%s.%N)"
got="$(sed -n 's/^state hash \(0x[0-9a-f]*\)$/\1/p' "$out/stdout")"
awk -v a="$start" -v b="$end" 'BEGIN { printf "C program: %.2f s\n", b - a }'
if [ "$got" != "$want" ]; then
  echo "capi/run.sh: the C program's hash ${got:-(none)} differs from tests/golden.rs's $want"
  exit 1
fi
gcc -std=c11 -O2 -Wall -Wextra -Werror -Icapi/include capi/examples/golden.c \
  -L"$target_dir/release" -lgranshear_capi -o "$out/golden-shared"
shared="$(LD_LIBRARY_PATH="$target_dir/release" "$out/golden-shared" |
  sed -n 's/^state hash \(0x[0-9a-f]*\)$/\1/p')"
if [ "$shared" != "$want" ]; then
  echo "capi/run.sh: linked against the shared library the hash is ${shared:-(none)}, not $want"
  exit 1
fi
echo "capi/run.sh: the C program's hash equals tests/golden.rs's ($want), static and shared"

#!/usr/bin/env bash
# Particle-steps per second of the page's golden scene (frictional_ab2_walls: 300 discs, 2,000
# steps, the same Rust code everywhere): native (x86-64 release, examples/speed.rs), wasm32 in
# Node, and wasm32 in headless Chromium (the page's ?bench, read over the DevTools protocol by
# cdp.js). ROUNDS rounds alternate the three so that a change in the machine's load hits all
# of them; each number is the best of REPEATS runs. See docs/platforms.md.
#
# Usage: web/speed.sh [ROUNDS, default 3] [REPEATS, default 20]
set -euo pipefail
cd "$(dirname "$0")"
rounds="${1:-3}"
repeats="${2:-20}"
. ./common.sh
find_browser
./build.sh >/dev/null 2>&1
cargo build --release --locked --example speed 2>/dev/null
serve_www
rate() { sed -n 's/.* \([0-9.e+]*\) particle-steps\/s.*/\1/p' | head -1; }
printf '%-6s %-22s %-22s %-22s %s\n' round native node chromium "native/chromium"
for r in $(seq "$rounds"); do
  native="$(target/release/examples/speed "$repeats" | rate)"
  node="$(node golden.js www/granshear.wasm "$repeats" | rate)"
  chrome="$(node cdp.js "$browser" "http://127.0.0.1:$port/?bench=$repeats" bench "$tmp/profile-$r" | rate)"
  ratio="$(awk -v a="$native" -v b="$chrome" 'BEGIN { printf "%.2f", a / b }')"
  printf '%-6s %-22s %-22s %-22s %s\n' "$r" "$native" "$node" "$chrome" "$ratio"
done
echo "(particle-steps/s, best of $repeats runs each; $(nproc) cores, $(uname -m), $("$browser" --version 2>/dev/null | head -1), node $(node --version))"

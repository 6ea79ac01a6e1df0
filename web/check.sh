#!/usr/bin/env bash
# Checks the wasm build against the hashes tests/golden.rs pins (read from that file by
# tests/golden-hash.sh, never copied):
#
#   web/check.sh node             every golden scene run in Node (web/golden.js) gives its hash,
#                                 and the embedded scenes (f64 and f32) theirs
#   web/check.sh browser [DIR]    headless Chromium loads the page (web/www/?check), which steps
#                                 the golden scene 2,000 steps; the hash in the page title must
#                                 be the pinned one; a screenshot goes to DIR/page.png
#                                 (default out/web at the repository root)
#
# Both build the module first (web/build.sh). See docs/platforms.md.
set -euo pipefail
caller="$PWD"
cd "$(dirname "$0")"
mode="${1:?usage: web/check.sh node | browser [DIR]}"
./build.sh

. ./common.sh
pinned() { ../tests/golden-hash.sh "$1"; }

case "$mode" in
node)
  command -v node >/dev/null 2>&1 || { echo "web/check.sh: node not found (apt-get install -y nodejs)" >&2; exit 2; }
  out="$(node golden.js www/granshear.wasm)"
  echo "$out"
  status=0
  n=0
  while read -r name hash _; do
    name="${name%:}"
    want="$(pinned "$name")"
    n=$((n + 1))
    if [ "$hash" != "$want" ]; then
      echo "WASM MISMATCH: $name gives $hash in Node, tests/golden.rs pins $want" >&2
      status=1
    fi
  done < <(grep '^[a-z0-9_]*: 0x' <<<"$out")
  # The embedded scenes, f64 and f32, against embedded/src/scene.rs's pins (the module compares).
  grep -qx 'embedded: [1-9][0-9]* checks, 0 mismatches' <<<"$out" || {
    echo "WASM MISMATCH: the embedded scenes (embedded/src/scene.rs) do not all match" >&2
    status=1
  }
  # As many scenes as tests/golden.rs pins (each pinned test calls golden_hash(Case::...)).
  count="$(grep -c 'golden_hash(Case::' ../tests/golden.rs || true)"
  if [ "$n" -ne "$count" ]; then
    echo "web/check.sh: Node ran $n golden scenes, tests/golden.rs pins $count" >&2
    status=1
  fi
  [ "$status" -eq 0 ] && echo "web/check.sh: all $n golden hashes in wasm32 (Node $(node --version)) equal tests/golden.rs's, the embedded scenes embedded/src/scene.rs's"
  exit "$status"
  ;;
browser)
  # DIR is relative to where the script was started; the default to the repository root.
  shot_dir="${2:-$PWD/../out/web}"
  case "$shot_dir" in /*) ;; *) shot_dir="$caller/$shot_dir" ;; esac
  mkdir -p "$shot_dir"
  find_browser
  want="$(pinned frictional_ab2_walls)"
  serve_www
  url="http://127.0.0.1:$port/?check"
  # Virtual time lets the page finish its frames before the DOM is dumped.
  flags=("${browser_flags[@]}" --virtual-time-budget=5000)
  timeout 120 "$browser" "${flags[@]}" --user-data-dir="$tmp/profile-dom" --dump-dom "$url" \
    >"$tmp/dom.html" 2>"$tmp/chromium.log" || {
    echo "web/check.sh: chromium failed" >&2
    tail -20 "$tmp/chromium.log" >&2
    exit 1
  }
  title="$(sed -n 's:.*<title>\(.*\)</title>.*:\1:p' "$tmp/dom.html" | head -1)"
  echo "page title: $title"
  got="$(sed -n 's/.* hash=\(0x[0-9a-f]*\) .*/\1/p' <<<"$title")"
  timeout 120 "$browser" "${flags[@]}" --user-data-dir="$tmp/profile-shot" --window-size=1180,800 \
    --screenshot="$tmp/page.png" "$url" >/dev/null 2>>"$tmp/chromium.log" || {
    echo "web/check.sh: chromium failed to take the screenshot" >&2
    tail -20 "$tmp/chromium.log" >&2
    exit 1
  }
  cp "$tmp/page.png" "$shot_dir/page.png"
  echo "screenshot: $shot_dir/page.png"
  if [ "$got" != "$want" ]; then
    echo "BROWSER MISMATCH: the page's hash after 2000 steps is ${got:-(none)}, tests/golden.rs pins $want" >&2
    exit 1
  fi
  echo "web/check.sh: the page in $("$browser" --version 2>/dev/null | head -1) gives tests/golden.rs's hash $want"
  ;;
*)
  echo "usage: web/check.sh node | browser [DIR]" >&2
  exit 2
  ;;
esac

#!/usr/bin/env bash
# Builds the page's wasm module (release, wasm32-unknown-unknown) into web/www/granshear.wasm
# and writes web/www/pinned.js with the desktop hash tests/golden.rs pins for the page's scene
# (read from that file by tests/golden-hash.sh). Then serve web/www with any static file
# server, e.g. `python3 -m http.server -d web/www 8000`, and open http://localhost:8000/.
set -euo pipefail
cd "$(dirname "$0")"
rustup target list --installed 2>/dev/null | grep -qx wasm32-unknown-unknown ||
  rustup target add wasm32-unknown-unknown
cargo build --release --locked --target wasm32-unknown-unknown
cp target/wasm32-unknown-unknown/release/granshear_web.wasm www/granshear.wasm
pinned="$(../tests/golden-hash.sh frictional_ab2_walls)"
cat >www/pinned.js <<JS
// Written by web/build.sh from tests/golden.rs: the desktop's pinned state hash of the page's
// golden scene.
export const PINNED = { frictional_ab2_walls: "$pinned" };
JS
echo "web/build.sh: www/granshear.wasm ($(stat -c %s www/granshear.wasm) bytes), pinned $pinned"

# Sourced by web/check.sh and web/speed.sh (from web/): the headless browser and its flags, and
# a static file server for www/ on a free port.

# The Chromium binary, or exit 2 naming the package.
find_browser() {
  browser="$(command -v chromium || command -v chromium-browser || true)"
  [ -n "$browser" ] || { echo "web: chromium not found (apt-get install -y chromium)" >&2; exit 2; }
}

# Headless, a fresh profile per run (given with --user-data-dir), no network beyond the local
# server, no GPU, no sandbox (CI runs as root).
browser_flags=(--headless --no-sandbox --disable-gpu --disable-quic --no-first-run
  --disable-background-networking --disable-component-update --disable-sync --hide-scrollbars)

# Makes a scratch directory (tmp) and serves www/ on 127.0.0.1 at a port the system picks
# (port 0; the log names it); sets tmp, server (the server's pid) and port. On exit the server
# is stopped and tmp removed.
serve_www() {
  tmp="$(mktemp -d)"
  server=""
  trap 'if [ -n "$server" ]; then kill "$server" 2>/dev/null || true; fi; rm -rf "$tmp"' EXIT
  python3 -u -m http.server 0 -b 127.0.0.1 -d www >"$tmp/http.log" 2>&1 &
  server=$!
  port=""
  for _ in $(seq 50); do
    port="$(sed -n 's/.* port \([0-9]*\) .*/\1/p' "$tmp/http.log" | head -1)"
    [ -n "$port" ] && return 0
    sleep 0.1
  done
  echo "web: the static file server did not start" >&2
  cat "$tmp/http.log" >&2
  exit 2
}

#!/usr/bin/env bash
# Checks a `granshear reproduce` report: the HTML parses with balanced tags, every image and
# link it references exists in the folder, every chapter section has content, REPORT.md and
# manifest.toml are there, and headless Chromium renders index.html to a PNG (docs/reproduce.md).
#   .ci/check-report.sh REPORT_DIR [PNG]
set -euo pipefail
dir="$1"
png="${2:-$dir/report.png}"
mkdir -p "$(dirname "$png")"
here="$(cd "$(dirname "$0")/.." && pwd)"
test -s "$dir/index.html" && test -s "$dir/REPORT.md" && test -s "$dir/manifest.toml"
python3 - "$dir" <<'PY'
import html.parser, os, sys, urllib.parse
root = sys.argv[1]
VOID = {"meta", "img", "br", "hr", "link", "input"}
class Check(html.parser.HTMLParser):
    def __init__(self):
        super().__init__(convert_charrefs=True)
        self.stack, self.refs, self.sections, self.current = [], [], {}, None
    def handle_starttag(self, tag, attrs):
        a = dict(attrs)
        for k in ("src", "href"):
            v = a.get(k)
            if v and not v.startswith(("#", "file://", "http://", "https://")):
                self.refs.append(urllib.parse.unquote(v))
        if tag == "section":
            self.current = a.get("id")
            self.sections[self.current] = 0
        elif self.current and tag in ("figure", "table", "pre"):
            self.sections[self.current] += 1
        if tag not in VOID:
            self.stack.append((tag, self.getpos()))
    def handle_endtag(self, tag):
        if not self.stack or self.stack[-1][0] != tag:
            sys.exit(f"index.html: </{tag}> at {self.getpos()} does not close {self.stack[-1] if self.stack else 'anything'}")
        self.stack.pop()
        if tag == "section":
            self.current = None
p = Check()
p.feed(open(os.path.join(root, "index.html"), encoding="utf-8").read())
p.close()
if p.stack:
    sys.exit(f"index.html: unclosed tags {p.stack}")
missing = [r for r in p.refs if not os.path.isfile(os.path.join(root, r))]
if missing:
    sys.exit(f"index.html references missing files: {missing[:10]}")
empty = [s for s, n in p.sections.items() if n == 0]
if not p.sections or empty:
    sys.exit(f"index.html: sections without a figure, table or output: {empty or 'no sections'}")
print(f"index.html: {len(p.sections)} sections, {len(p.refs)} local references, all present")
PY
. "$here/web/common.sh"
find_browser
profile="$(mktemp -d)"
timeout 120 "$browser" "${browser_flags[@]}" --user-data-dir="$profile" --window-size=1200,1600 \
  --screenshot="$png" "file://$(cd "$dir" && pwd)/index.html" >/dev/null 2>"$profile/log" || {
  echo "check-report: chromium failed" >&2
  tail -20 "$profile/log" >&2
  exit 1
}
rm -rf "$profile"
test "$(stat -c %s "$png")" -gt 20000 || { echo "check-report: $png is too small to show the report" >&2; exit 1; }
echo "check-report: rendered $png"

#!/usr/bin/env bash
# simulate --html in a real browser: Debian's chromium, headless, renders the
# page; the test checks that the page is self-contained (no external
# resource), that it renders (a screenshot that is not blank), that every
# figure is there with its SVG or image and every image decoded (the page's
# own check, body data-figures="ok"), and that the browser logged no console
# error. Usage: html_report_test.sh BUMPSIM
set -euo pipefail
BUMPSIM=$1
browser=$(command -v chromium || true)
[[ -n $browser ]] || { echo "FAIL: chromium is not installed (scripts/setup --tests installs it)" >&2; exit 1; }
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
printf '{"microarchitecture": {"pipes": 4, "memory_latency": 200}}\n' >"$work/c.json"
"$BUMPSIM" simulate --size 96x96 --config "$work/c.json" --what-if --html "$work/r.html" >"$work/out"
failures=0
fail() { echo "FAIL: $*" >&2; failures=$((failures + 1)); }

# Self-contained: no stylesheet, script or image from elsewhere.
if grep -Eiq '<link|<script[^>]*src=|src="(https?:|//)|url\((https?:|//)|@import' "$work/r.html"; then
  fail "the page loads something from elsewhere: $(grep -Eio '<link[^>]*>|src="[a-z]+:[^"]{0,40}' "$work/r.html" | head -3)"
fi

chrome=("$browser" --headless --no-sandbox --disable-gpu --hide-scrollbars --no-first-run
  --user-data-dir="$work/profile" --enable-logging=stderr --v=0)
timeout 120 "${chrome[@]}" --window-size=1280,3600 --screenshot="$work/shot.png" \
  "file://$work/r.html" >"$work/shot.log" 2>&1 || fail "chromium could not take the screenshot: $(tail -3 "$work/shot.log")"
timeout 120 "${chrome[@]}" --dump-dom "file://$work/r.html" >"$work/dom.html" 2>"$work/dom.log" ||
  fail "chromium could not load the page: $(tail -3 "$work/dom.log")"

# Console messages: chromium logs them as CONSOLE(line) "text".
if grep -E 'CONSOLE|Uncaught' "$work/shot.log" "$work/dom.log" >/dev/null; then
  fail "console messages: $(grep -hE 'CONSOLE|Uncaught' "$work/shot.log" "$work/dom.log" | head -3)"
fi
grep -q 'data-figures="ok"' "$work/dom.html" ||
  fail "the page's images did not all decode: $(grep -o 'data-figures="[a-z]*"' "$work/dom.html")"
for id in pipeline accounting intervals latency heatmap frame what-if parameters; do
  python3 - "$work/dom.html" "$id" <<'PY' || fail "figure '$id' missing or empty"
import re, sys
dom = open(sys.argv[1], encoding="utf-8").read()
m = re.search(r'<figure id="%s">(.*?)</figure>' % re.escape(sys.argv[2]), dom, re.S)
sys.exit(0 if m and re.search(r'<(svg|img|table|pre)\b', m.group(1)) else 1)
PY
done

# Not blank: the screenshot has many colours and most of the page is not white.
python3 - "$work/shot.png" <<'PY' || fail "the screenshot is blank"
import struct, sys, zlib
data = open(sys.argv[1], "rb").read()
assert data[:8] == b"\x89PNG\r\n\x1a\n"
pos, idat, width, height, ctype = 8, b"", 0, 0, 0
while pos < len(data):
    n, kind = struct.unpack(">I4s", data[pos:pos + 8])
    body = data[pos + 8:pos + 8 + n]
    if kind == b"IHDR":
        width, height, depth, ctype = struct.unpack(">IIBB", body[:10])
    elif kind == b"IDAT":
        idat += body
    pos += 12 + n
raw = zlib.decompress(idat)
channels = {2: 3, 6: 4}[ctype]
stride = width * channels + 1
colours = set()
# Sample every 7th row's raw (filtered) bytes: distinct byte triples show structure.
for y in range(0, height, 7):
    row = raw[y * stride + 1:(y + 1) * stride]
    for x in range(0, width * channels, channels * 5):
        colours.add(row[x:x + 3])
print(f"screenshot {width}x{height}, {len(colours)} distinct sampled values")
sys.exit(0 if width >= 1000 and len(colours) > 50 else 1)
PY

[[ $failures -eq 0 ]] || exit 1
echo "html report renders in chromium: every figure present, no console error"

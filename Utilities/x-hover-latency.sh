#!/bin/bash
# The Modeler window's hover latency under a real X server (RESULTS.md, measured, not asserted):
#   cc -O2 -o build/x-hover-latency Utilities/x-hover-latency.c -lX11
#   xvfb-run -a -s "-screen 0 1280x1024x24" Utilities/x-hover-latency.sh
# opens the bundled coffee scene (a copy) at 1200 × 500 and moves the pointer 40 times.
set -e
ROOT="$(cd "$(dirname "$0")/.." && pwd)"
WORK="${WORK:-/tmp/monocle-x-hover}"
rm -rf "$WORK" && mkdir -p "$WORK" && cp "$ROOT"/Examples/Data/coffee.png "$ROOT"/Examples/Data/coffee.monocle.json "$WORK"
cd "$WORK"
"$ROOT"/build/bin/monocle-modeler coffee.monocle.json --size 1200x500 > modeler.log 2>&1 &
PID=$!
for i in $(seq 50); do W=$(xdotool search --name "Monocle Modeler" 2>/dev/null | head -1 || true); [ -n "$W" ] && break; sleep 0.2; done
sleep 2
echo "photo view:";   "$ROOT"/build/x-hover-latency "$W" 40 0 0 600 500
echo "whole window:"; "$ROOT"/build/x-hover-latency "$W" 40 0 0 1200 500
kill $PID

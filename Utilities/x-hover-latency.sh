#!/bin/bash
# The Modeler window's hover latency under a real X server (RESULTS.md, measured, not asserted):
#   cc -O2 -o build/x-hover-latency Utilities/x-hover-latency.c -lX11
#   xvfb-run -a -s "-screen 0 1280x1024x24" Utilities/x-hover-latency.sh
# opens the bundled coffee scene (a copy) at 1200 × 500 and moves the pointer 40 times, twice:
# the window as built and the reference with every frame copied whole.
set -e
ROOT="$(cd "$(dirname "$0")/.." && pwd)"
WORK="${WORK:-/tmp/monocle-x-hover}"
rm -rf "$WORK" && mkdir -p "$WORK" && cp "$ROOT"/Examples/Data/coffee.png "$ROOT"/Examples/Data/coffee.monocle.json "$WORK"
cd "$WORK"
# the window as built, then the reference in the same run: every frame copied whole (VTK's frame)
for MODE in 0 1; do
  MONOCLE_MODELER_COPY_WHOLE=$MODE "$ROOT"/build/bin/monocle-modeler coffee.monocle.json --size 1200x500 > modeler.log 2>&1 &
  PID=$!
  W=""
  for i in $(seq 50); do W=$(xdotool search --name "Monocle Modeler" 2>/dev/null | head -1 || true); [ -n "$W" ] && break; sleep 0.2; done
  sleep 2
  [ "$MODE" = 1 ] && echo "-- reference: MONOCLE_MODELER_COPY_WHOLE=1 (every frame copies the whole window)"
  echo "photo view:";   "$ROOT"/build/x-hover-latency "$W" 40 0 0 600 500
  echo "whole window:"; "$ROOT"/build/x-hover-latency "$W" 40 0 0 1200 500
  kill $PID; wait $PID 2>/dev/null || true
  sleep 0.5
done

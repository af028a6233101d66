#!/usr/bin/env bash
# The whole test suite, from a fresh Debian 12 machine: installs what is missing (as root),
# builds Monocle against the system VTK and, as the ParaView plug-in, against ParaView's VTK,
# and runs every test of both (rendering tests under xvfb-run), then a one-minute libFuzzer smoke
# run of each fuzz target (clang, ASan + UBSan; MONOCLE_FUZZ_SECONDS to change), and Core,
# Filters, Widgets and their tests once more under AddressSanitizer (with LeakSanitizer) and
# UndefinedBehaviorSanitizer, where any report fails the run. Exit status 0 only if all pass.
#
#   bash Utilities/run-tests.sh          (MONOCLE_JOBS=N to change the build's parallelism)
set -euo pipefail
root=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
jobs=${MONOCLE_JOBS:-2}
build=$root/build
pvbuild=$root/build-paraview
fuzzbuild=$root/build-fuzz
asanbuild=$root/build-asan
log=$(mktemp)
trap 'rm -f "$log"' EXIT

bash "$root/Utilities/setup-debian.sh"

echo "== configure and build against the system VTK ($build)"
cmake -S "$root" -B "$build" -DCMAKE_BUILD_TYPE=Release -DPython3_EXECUTABLE=/usr/bin/python3 \
  -DMONOCLE_WARNINGS_AS_ERRORS=ON
cmake --build "$build" -j "$jobs"

echo "== configure and build the ParaView plug-in ($pvbuild)"
pvdir=$(bash "$root/Utilities/paraview-sdk.sh" "$root/build-paraview-sdk")
cmake -S "$root" -B "$pvbuild" -DCMAKE_BUILD_TYPE=Release -DMONOCLE_USE_PARAVIEW=ON \
  -DParaView_DIR="$pvdir" -DPython3_EXECUTABLE=/usr/bin/python3 -DMONOCLE_WARNINGS_AS_ERRORS=ON
cmake --build "$pvbuild" -j "$jobs"

echo "== configure and build the fuzz targets (clang, ASan + UBSan, $fuzzbuild)"
CC=clang CXX=clang++ cmake -S "$root/Testing/Fuzz" -B "$fuzzbuild" -DCMAKE_BUILD_TYPE=RelWithDebInfo \
  -DMONOCLE_FUZZ_SECONDS="${MONOCLE_FUZZ_SECONDS:-60}"
cmake --build "$fuzzbuild" -j "$jobs"

echo "== configure and build Core, Filters, Widgets and their tests with ASan + UBSan ($asanbuild)"
cmake -S "$root" -B "$asanbuild" -DCMAKE_BUILD_TYPE=Debug -DCMAKE_CXX_FLAGS_DEBUG="-g -O1" \
  -DMONOCLE_SANITIZE=ON -DMONOCLE_BUILD_BENCHMARKS=OFF -DPython3_EXECUTABLE=/usr/bin/python3 \
  -DMONOCLE_WARNINGS_AS_ERRORS=ON
cmake --build "$asanbuild" -j "$jobs" --target MonocleCoreTests MonocleFilterTests TestTraceWidget

# Rendering needs an X server; both Debian VTK builds are X-only, so use a virtual one.
xvfb=(xvfb-run -a -s "-screen 0 1280x1024x24")
status=0
echo "== tests of the system-VTK build"
(cd "$build" && "${xvfb[@]}" ctest --output-on-failure --no-tests=error -j "$jobs" --timeout 900) 2>&1 | tee -a "$log" || status=1
echo "== tests of the ParaView plug-in build"
(cd "$pvbuild" && "${xvfb[@]}" ctest --output-on-failure --no-tests=error --timeout 900) 2>&1 | tee -a "$log" || status=1
echo "== Core, Filters and Widgets tests under ASan + LSan + UBSan"
# no suppressions: a leak anywhere (Monocle, VTK, the OpenGL context) fails its test
(cd "$asanbuild" && ASAN_OPTIONS=detect_leaks=1:abort_on_error=1:detect_stack_use_after_return=1 \
  UBSAN_OPTIONS=print_stacktrace=1:halt_on_error=1 "${xvfb[@]}" \
  ctest --output-on-failure --no-tests=error -j "$jobs" --timeout 900 \
    -R '^(Core|Filters)[.]|^Rendering[.]TraceWidget$' -E 'SaliencyMemoryAtThePixelCap') 2>&1 | tee -a "$log" || status=1
echo "== fuzz smoke runs (${MONOCLE_FUZZ_SECONDS:-60} s per target)"
(cd "$fuzzbuild" && ctest --output-on-failure --no-tests=error -j "$jobs" --timeout 900) 2>&1 | tee -a "$log" || status=1

# One closing line for both ctest runs.
passed=0
failed=0
while read -r total fails; do
  passed=$((passed + total - fails))
  failed=$((failed + fails))
done < <(sed -n 's/.*tests passed, \([0-9]*\) tests failed out of \([0-9]*\).*/\2 \1/p' "$log")
if [ "$((passed + failed))" -eq 0 ]; then
  echo "monocle: no test ran" >&2
  exit 1
fi
[ "$failed" -eq 0 ] || status=1
echo "monocle: $passed passed, $failed failed"
exit $status

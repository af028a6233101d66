#!/usr/bin/env bash
# The whole test suite, from a fresh Debian 12 machine: installs what is missing (as root),
# builds Monocle against the system VTK and, as the ParaView plug-in, against ParaView's VTK,
# and runs every test of both (rendering tests under xvfb-run), then a one-minute libFuzzer smoke
# run of each fuzz target (clang, ASan + UBSan; MONOCLE_FUZZ_SECONDS to change), and Core,
# Filters, Widgets and their tests once more under AddressSanitizer (with LeakSanitizer) and
# UndefinedBehaviorSanitizer, where any report fails the run. The system-VTK build's tests run a
# second time without the shared photo folder (MONOCLE_SHARED_DATA_DIR pointed at an empty one), as
# on a plain clone: the tests of the research sets must skip there, and none may fail. The closing
# line counts passed, failed and skipped tests (with the reasons of the skips), each run's above it.
# Exit status 0 only if all pass.
#
#   bash Utilities/run-tests.sh          (MONOCLE_JOBS=N to change the build's parallelism)
set -euo pipefail
root=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
jobs=${MONOCLE_JOBS:-2}
build=$root/build
pvbuild=$root/build-paraview
fuzzbuild=$root/build-fuzz
asanbuild=$root/build-asan
logs=$(mktemp -d)
noshared=$(mktemp -d) # an empty folder: "no shared data"
trap 'rm -rf "$logs" "$noshared"' EXIT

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
# -noreset: by default Xvfb resets when its last client disconnects, and a client that connects
# during the reset gets no display (XOpenDisplay returns NULL: VTK's "bad X server connection").
# The ParaView tests, one pvbatch after another, hit that race in CI.
xvfb=(xvfb-run -a -s "-screen 0 1280x1024x24 -noreset")
status=0
runs=() # one "LOG|label" per ctest run
# run_ctest LABEL HEADING BUILD_DIR [VAR=VALUE ...] -- CTEST_COMMAND...: the run's output to the
# terminal and to its own log, its test log (each test's output: the skip reasons) beside it.
run_ctest() {
  local label=$1 heading=$2 dir=$3 out
  shift 3
  local vars=()
  while [ "$1" != "--" ]; do
    vars+=("$1")
    shift
  done
  shift
  out=$logs/${#runs[@]}.log
  echo "== $heading"
  (cd "$dir" && env "${vars[@]}" "$@") 2>&1 | tee "$out" || status=1
  cp "$dir/Testing/Temporary/LastTest.log" "$out.tests" 2>/dev/null || : >"$out.tests"
  runs+=("$out|$label")
}
run_ctest "system VTK" "tests of the system-VTK build" "$build" -- \
  "${xvfb[@]}" ctest --output-on-failure --no-tests=error -j "$jobs" --timeout 900
run_ctest "ParaView plug-in" "tests of the ParaView plug-in build" "$pvbuild" -- \
  "${xvfb[@]}" ctest --output-on-failure --no-tests=error --timeout 900
# no suppressions: a leak anywhere (Monocle, VTK, the OpenGL context) fails its test
run_ctest "ASan + UBSan" "Core, Filters and Widgets tests under ASan + LSan + UBSan" "$asanbuild" \
  ASAN_OPTIONS=detect_leaks=1:abort_on_error=1:detect_stack_use_after_return=1 \
  UBSAN_OPTIONS=print_stacktrace=1:halt_on_error=1 -- \
  "${xvfb[@]}" ctest --output-on-failure --no-tests=error -j "$jobs" --timeout 900 \
    -R '^(Core|Filters)[.]|^Rendering[.]TraceWidget$' -E 'SaliencyMemoryAtThePixelCap'
run_ctest "fuzz" "fuzz smoke runs (${MONOCLE_FUZZ_SECONDS:-60} s per target)" "$fuzzbuild" -- \
  ctest --output-on-failure --no-tests=error -j "$jobs" --timeout 900
# A plain clone has no ../shared/data: all the system-VTK tests once more without it (the tests
# read MONOCLE_SHARED_DATA_DIR from the environment at run time; about 35 s on 2 cores). The
# research-set tests must skip there, and any failure fails the run.
run_ctest "system VTK, no shared data" \
  "tests of the system-VTK build without the shared data (MONOCLE_SHARED_DATA_DIR=$noshared, empty)" \
  "$build" MONOCLE_SHARED_DATA_DIR="$noshared" -- \
  "${xvfb[@]}" ctest --output-on-failure --no-tests=error -j "$jobs" --timeout 900
noshared_run=$((${#runs[@]} - 1))

# The tests a run skipped ("The following tests did not run:", one "N - NAME (Skipped)" a line).
skipped_tests() {
  sed -n '/^The following tests did not run:/,/^$/s/^[[:space:]]*[0-9]* - \(.*\) ([A-Za-z ]*)$/\1/p' "$1"
}
# Why: "NAME<tab>SET" for each skipped test whose output names the research set it lacks (the
# wording of Testing/Core/SharedData.h, "the research photo set SET is absent"), else
# "NAME<tab>other".
skip_reasons() {
  awk -v list="$2" '
    BEGIN { while ((getline n < list) > 0) want[n] = 1 }
    /^[0-9]+\/[0-9]+ Test: / { name = substr($0, index($0, " Test: ") + 7); inside = 0; next }
    /^Output:$/ { inside = 1; next }
    /^<end of output>$/ { inside = 0; next }
    inside && (name in want) && !(name in why) && match($0, /the research photo set [^ ]+ is absent/) {
      why[name] = substr($0, RSTART + 23, RLENGTH - 33)
    }
    END { for (n in want) print n "\t" (n in why ? why[n] : "other") }' "$1" | sort
}

# One line per run, and the closing line for all of them.
passed=0
failed=0
skipped=0
all_reasons=""
for i in "${!runs[@]}"; do
  out=${runs[$i]%%|*}
  label=${runs[$i]#*|}
  read -r run_failed run_total < <(sed -n \
    's/.*tests passed, \([0-9]*\) tests failed out of \([0-9]*\).*/\1 \2/p' "$out" | tail -n 1) ||
    { run_failed=0; run_total=0; }
  skipped_tests "$out" >"$out.skipped"
  run_skipped=$(wc -l <"$out.skipped")
  # ctest counts a skipped test among the passed ones
  run_passed=$((run_total - run_failed - run_skipped))
  passed=$((passed + run_passed))
  failed=$((failed + run_failed))
  skipped=$((skipped + run_skipped))
  why=""
  if [ "$run_skipped" -gt 0 ]; then
    skip_reasons "$out.tests" "$out.skipped" >"$out.why"
    research=$(awk -F'\t' '$2 != "other"' "$out.why" | wc -l)
    sets=$(awk -F'\t' '$2 != "other" { print $2 }' "$out.why" | sort -u | paste -sd, - | sed 's/,/, /g')
    others=$(awk -F'\t' '$2 == "other" { print $1 }' "$out.why" | paste -sd' ' -)
    [ "$research" -eq 0 ] ||
      why="$research because the research photo sets of ../shared/data are absent: $sets"
    [ -z "$others" ] || why="${why:+$why; }$((run_skipped - research)) for other reasons: $others"
    all_reasons="${all_reasons:+$all_reasons | }$label: $why"
  fi
  echo "monocle: $label: $run_passed passed, $run_failed failed, $run_skipped skipped${why:+ ($why)}"
  if [ "$run_total" -eq 0 ]; then
    echo "monocle: $label: no test ran" >&2
    status=1
  fi
  if [ "$i" -eq "$noshared_run" ] && [ "$run_skipped" -eq 0 ]; then
    echo "monocle: $label: nothing skipped, so MONOCLE_SHARED_DATA_DIR was not honoured" >&2
    status=1
  fi
done
[ "$failed" -eq 0 ] || status=1
echo "monocle: $passed passed, $failed failed, $skipped skipped${all_reasons:+ ($all_reasons)}"
exit $status

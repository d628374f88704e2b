#!/usr/bin/env bash
# The GoogleTest unit tests of the core layers under AddressSanitizer + UndefinedBehaviorSanitizer:
#   bash scripts/sanitize.sh [TEST...]      (default: every core test, e.g. test_csv_table)
# Builds the core libraries, tools and tests in .ws_sanitize/ (scripts/sanitizer_build.sh: plain
# CMake, no catkin or ROS; clang, -O1 -g, ASan + UBSan), runs every test program there with
# ASAN_OPTIONS / UBSAN_OPTIONS that stop at the first finding, then
# prints per program "ok" or what failed, and one closing line
#   "sanitize: N test programs clean (N tests passed) in N s"  or
#   "sanitize: FAILED: N of N test programs (names); logs in .ws_sanitize/test_logs/"
# Exit status 1 on any sanitizer finding, failed test or build failure. Each program's output is
# in .ws_sanitize/test_logs/<test>.log, its GoogleTest XML in .ws_sanitize/results/.
set -euo pipefail
root=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
build="$root/.ws_sanitize"
start=$SECONDS
bash "$root/scripts/sanitizer_build.sh" vp_core_tests || {
  echo "sanitize: FAILED: the build failed (log: $build/build.log)"
  exit 1
}
echo "sanitize: built in $((SECONDS - start)) s (log: $build/build.log)"

if (($#)); then
  tests=("$@")
else
  mapfile -t tests < <(find "$build/bin" -maxdepth 1 -name 'test_*' -type f -executable \
    -printf '%f\n' | sort)
fi
((${#tests[@]})) || {
  echo "sanitize: FAILED: no test programs in $build/bin"
  exit 1
}

# halt_on_error: the first finding ends the program with a non-zero status; the stack traces go to
# its log. detect_leaks: LeakSanitizer at exit.
export ASAN_OPTIONS="detect_leaks=1:check_initialization_order=1:strict_init_order=1:halt_on_error=1"
export UBSAN_OPTIONS="halt_on_error=1:print_stacktrace=1"
# The tests run in .ws_sanitize/run/, which keeps the soil beds that they cache in output/beds/
# (soil_bed.hpp: keyed by everything that shapes a bed) from one run to the next.
rm -rf "$build/test_logs" "$build/results"
mkdir -p "$build/test_logs" "$build/results" "$build/run"
# Left out, with the reason: PlanterUrdf.CommittedFilesAreWhatTheGeneratorMakesOfTheConfig
# compares urdf/planter.urdf byte for byte with a fresh generation. The committed file comes from
# the Release build (gcc, -march=native, fused multiply-add); this clang build without it rounds
# a few near-zero inertia terms differently in the ninth digit (iyz -5.9385212e-13 against
# -5.93851836e-13). The generator's code runs here in the other cases of test_planter_urdf.
filter="-PlanterUrdf.CommittedFilesAreWhatTheGeneratorMakesOfTheConfig"
failed=()
passed_cases=0
for t in "${tests[@]}"; do
  exe="$build/bin/$t"
  log="$build/test_logs/$t.log"
  if [[ ! -x "$exe" ]]; then
    echo "  $t: FAILED (no such test program in $build/bin)"
    failed+=("$t")
    continue
  fi
  t0=$SECONDS
  status=0
  (cd "$build/run" && "$exe" --gtest_filter="$filter" --gtest_output="xml:$build/results/$t.xml") > "$log" 2>&1 ||
    status=$?
  cases=$(grep -c '^\[       OK \]' "$log" || true)
  finding=$(grep -m 1 -E 'ERROR: (AddressSanitizer|LeakSanitizer)|runtime error:' "$log" || true)
  if ((status != 0)) || [[ -n "$finding" ]]; then
    why=${finding:-$(grep -m 1 '^\[  FAILED  \]' "$log" || echo "exit status $status")}
    echo "  $t: FAILED ($why; log: $log)"
    failed+=("$t")
  else
    echo "  $t: ok ($cases tests, $((SECONDS - t0)) s)"
    passed_cases=$((passed_cases + cases))
  fi
done
if ((${#failed[@]})); then
  echo "sanitize: FAILED: ${#failed[@]} of ${#tests[@]} test programs (${failed[*]}); logs in" \
    "$build/test_logs/"
  exit 1
fi
echo "sanitize: ${#tests[@]} test programs clean ($passed_cases tests passed) in" \
  "$((SECONDS - start)) s"

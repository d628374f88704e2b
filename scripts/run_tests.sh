#!/usr/bin/env bash
# Builds and runs every GoogleTest and rostest of the package in the workspace that
# scripts/setup.sh made, fuzzes every reader with 2000 inputs from a fixed seed (scripts/fuzz.sh
# --runs 2000, one JUnit suite per fuzzer beside the others; log .ws/fuzz.log), then prints one
# closing line "N passed, N failed[, N skipped]" counted from the result files. Exit status 1
# when the build fails, any test fails or none ran.
# One test only: bash scripts/run_tests.sh test_config_node   (a test target name)
set -euo pipefail
root=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
ws="$root/.ws"
results="$ws/build/test_results/virtual_planter"
target=${1:-tests}
make -C "$ws/build" "$target" -j"$(nproc)" > "$ws/test_build.log" 2>&1 || {
  tail -n 60 "$ws/test_build.log"
  echo "run_tests: building the tests failed (full log: $ws/test_build.log)" >&2
  exit 1
}
rm -rf "$results"
if [[ "$target" == tests ]]; then
  run=run_tests
else
  run=$(make -C "$ws/build" help | grep -o "run_tests_virtual_planter_[a-z]*_$target\b" | head -n 1)
fi
# catkin's run_tests exits 0 even when tests fail: the result files decide.
make -C "$ws/build" "$run" 2>&1 | tee "$ws/test.log" |
  grep -E "^\[( RUN|  FAILED|==========)|\[ROSTEST\]|FAILURE" || true
if [[ "$target" == tests ]]; then
  bash "$root/scripts/fuzz.sh" --runs 2000 --junit "$results" 2>&1 | tee "$ws/fuzz.log" || true
fi
/usr/bin/python3 "$root/scripts/count_test_results.py" "$results"

#!/usr/bin/env bash
# The sanitizer build that scripts/sanitize.sh and scripts/fuzz.sh share:
#   bash scripts/sanitizer_build.sh TARGET...
# Configures .ws_sanitize/ (hidden and git-ignored, like .ws/: roslaunch and rostest skip
# dot-folders) with plain CMake: VP_CORE_ONLY (the core layers, tools and GoogleTest tests; no
# catkin, no ROS workspace) and VP_FUZZ (the libFuzzer targets of test/fuzz/), clang, -O1 -g,
# AddressSanitizer + UndefinedBehaviorSanitizer (stopping at the first finding) and libFuzzer's
# coverage counters (-fsanitize=fuzzer-no-link: one build of the libraries serves the unit tests
# and the fuzzers), VP_NATIVE off; then builds TARGET... (all cores). Programs land in
# .ws_sanitize/bin/, the log in .ws_sanitize/build.log. Exit status 1 when the build fails
# (the log's tail is printed).
set -euo pipefail
root=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
build="$root/.ws_sanitize"
flags="-O1 -g -fno-omit-frame-pointer -fsanitize=address,undefined,fuzzer-no-link"
flags+=" -fno-sanitize-recover=undefined -Wno-unknown-warning-option"
mkdir -p "$build"
{
  CC=clang CXX=clang++ cmake -S "$root" -B "$build" -DVP_CORE_ONLY=ON -DVP_FUZZ=ON \
    -DVP_NATIVE=OFF -DCMAKE_BUILD_TYPE=None -DCMAKE_CXX_FLAGS="$flags" \
    -DCMAKE_EXE_LINKER_FLAGS="-fsanitize=address,undefined" \
    -DCMAKE_RUNTIME_OUTPUT_DIRECTORY="$build/bin" &&
    cmake --build "$build" -j"$(nproc)" --target "$@"
} > "$build/build.log" 2>&1 || {
  tail -n 40 "$build/build.log"
  echo "sanitizer_build: building ${*} failed (full log: $build/build.log)" >&2
  exit 1
}

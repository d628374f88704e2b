#!/usr/bin/env bash
# Fuzzes the project's readers with libFuzzer (clang, -fsanitize=fuzzer,address,undefined):
#   bash scripts/fuzz.sh [SECONDS | --runs N] [--junit DIR]     (default 60 s per fuzzer)
# Fuzzers (test/fuzz/): fuzz_stl (STL, binary and ASCII), fuzz_yaml (the YAML loaders), fuzz_checkpoint
# and fuzz_bed (DEM checkpoints and bed files), fuzz_csv (numeric CSV tables), fuzz_coupling_msg
# (BodyStates / BodyWrenches deserialized and converted).
# Builds them in .ws_sanitize/ (scripts/sanitizer_build.sh, shared with scripts/sanitize.sh; no
# catkin workspace needed), then for each fuzzer: runs every input kept in test/fuzz/regressions/<fuzzer>/
# once (inputs of crashes found and fixed), then fuzzes for SECONDS (-max_total_time) from its
# working corpus .ws_sanitize/corpus/<fuzzer>/ (kept between runs) and the seeds: the hand-made ones
# in test/fuzz/corpus/<fuzzer>/, the repository's own files (urdf/meshes/*.stl, the YAML files of
# config/ and test/ros/, docs/results/**/*.csv) and the binary seeds that fuzz_make_seeds writes
# with the current file formats. --runs N instead fuzzes N inputs per fuzzer from the random seed 1
# and a fresh working corpus: the same inputs on every run of the same code, so that a CI result
# does not depend on luck or on the machine's speed (scripts/run_tests.sh). Prints per fuzzer its
# number of executions or what it found, and
# one closing line
#   "fuzz: N fuzzers clean, N s each (fuzz_stl N executions, ...)" (--runs: "N inputs each") or
#   "fuzz: FAILED: ...; crash inputs in .ws_sanitize/crashes/<fuzzer>/"
# Exit status 1 on any crash, sanitizer finding, timeout, out-of-memory, regression failure or
# build failure. A crash input: fix the code, then keep the input in test/fuzz/regressions/<fuzzer>/.
# --junit DIR: also writes DIR/fuzz-<fuzzer>.xml (a JUnit suite per fuzzer: its regression inputs
# and its fuzzing run as two cases) and DIR/fuzz-fuzz_sh.xml (one case: the script reached its
# end), which scripts/count_test_results.py counts.
set -euo pipefail
root=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
build="$root/.ws_sanitize"
seconds=60
runs_each=""
junit=""
while (($#)); do
  case "$1" in
    --runs)
      runs_each=${2:?--runs needs a number}
      [[ "$runs_each" =~ ^[1-9][0-9]*$ ]] || {
        echo "fuzz.sh: --runs $runs_each: a whole number of inputs >= 1" >&2
        exit 2
      }
      shift 2
      ;;
    --junit)
      junit=${2:?--junit needs a folder}
      shift 2
      ;;
    *[!0-9]* | "")
      echo "usage: $0 [SECONDS | --runs N] [--junit DIR]" >&2
      exit 2
      ;;
    *)
      seconds=$1
      shift
      ;;
  esac
done
fuzzers=(fuzz_stl fuzz_yaml fuzz_checkpoint fuzz_bed fuzz_csv fuzz_coupling_msg)
start=$SECONDS

xml_escape() {
  sed -e 's/&/\&amp;/g' -e 's/</\&lt;/g' -e 's/>/\&gt;/g' -e 's/"/\&quot;/g' <<< "$1"
}

# One JUnit file: suite $1, then pairs of case name and failure message ("" = passed).
write_junit() {
  [[ -n "$junit" ]] || return 0
  local suite=$1 failures=0 cases=""
  shift
  while (($#)); do
    local name=$1 message=$2
    shift 2
    if [[ -n "$message" ]]; then
      failures=$((failures + 1))
      cases+="  <testcase classname=\"$suite\" name=\"$name\"><failure message=\"$(xml_escape \
"$message")\"/></testcase>"$'\n'
    else
      cases+="  <testcase classname=\"$suite\" name=\"$name\"/>"$'\n'
    fi
  done
  mkdir -p "$junit"
  printf '<?xml version="1.0" encoding="UTF-8"?>\n<testsuite name="%s" tests="%d" failures="%d" errors="0">\n%s</testsuite>\n' \
    "$suite" "$(grep -c '<testcase' <<< "$cases")" "$failures" "$cases" > "$junit/fuzz-$suite.xml"
}

# Until the end is reached, the results say that this script stopped early (a failed build, a
# seed that cannot be written, a signal).
write_junit fuzz_sh finished "scripts/fuzz.sh stopped before its end (its output says why)"

# 1. Build (the sanitizer build that scripts/sanitize.sh uses too, with libFuzzer's coverage).
bash "$root/scripts/sanitizer_build.sh" "${fuzzers[@]}" fuzz_make_seeds || {
  write_junit fuzz_sh finished "building the fuzzers failed (log: $build/build.log)"
  echo "fuzz: FAILED: the build failed (log: $build/build.log)"
  exit 1
}
echo "fuzz: built in $((SECONDS - start)) s (log: $build/build.log)"

# 2. Seeds: the binary formats written by the current code, and the repository's own files.
seeds="$build/seeds"
rm -rf "$seeds"
"$build/bin/fuzz_make_seeds" "$seeds"
mkdir -p "$seeds/fuzz_stl" "$seeds/fuzz_yaml" "$seeds/fuzz_csv"
cp "$root"/urdf/meshes/*.stl "$seeds/fuzz_stl/"
for f in "$root"/config/*.yaml "$root"/config/*/*.yaml "$root"/test/ros/*.yaml; do
  cp "$f" "$seeds/fuzz_yaml/$(basename "$(dirname "$f")")_$(basename "$f")"
done
find "$root/docs" -name '*.csv' -size -16k -exec cp {} "$seeds/fuzz_csv/" \;

# 3. Each fuzzer: its regression inputs, then SECONDS of fuzzing.
export UBSAN_OPTIONS="halt_on_error=1:print_stacktrace=1"
export ASAN_OPTIONS="${ASAN_OPTIONS:-detect_leaks=1}"
mkdir -p "$build/fuzz_logs"
failed=()
report=()
for f in "${fuzzers[@]}"; do
  exe="$build/bin/$f"
  regression_problem=""
  regressions=()
  if [[ -d "$root/test/fuzz/regressions/$f" ]]; then
    mapfile -t regressions < <(find "$root/test/fuzz/regressions/$f" -type f | sort)
  fi
  if ((${#regressions[@]})); then
    if ! "$exe" "${regressions[@]}" > "$build/fuzz_logs/$f.regressions.log" 2>&1; then
      regression_problem="a kept crash input fails again (log: $build/fuzz_logs/$f.regressions.log)"
    fi
  fi

  work="$build/corpus/$f"
  limit=(-max_total_time="$seconds")
  if [[ -n "$runs_each" ]]; then
    work="$build/corpus_runs/$f"
    rm -rf "$work"
    limit=(-runs="$runs_each" -seed=1)
  fi
  crashes="$build/crashes/$f"
  mkdir -p "$work" "$crashes"
  dirs=()
  for d in "$root/test/fuzz/corpus/$f" "$seeds/$f"; do
    [[ -d "$d" ]] && dirs+=("$d")
  done
  log="$build/fuzz_logs/$f.log"
  status=0
  began=$SECONDS
  "$exe" "${limit[@]}" -timeout=10 -rss_limit_mb=2048 -print_final_stats=1 \
    -artifact_prefix="$crashes/" "$work" "${dirs[@]}" > "$log" 2>&1 || status=$?
  runs=$(grep -o 'stat::number_of_executed_units: [0-9]*' "$log" | grep -o '[0-9]*$' || true)
  fuzz_problem=""
  if ((status != 0)); then
    what=$(grep -m 1 -E '^==[0-9]+==ERROR|runtime error:|ERROR: libFuzzer|^==[0-9]+== ERROR' \
      "$log" || echo "exit status $status")
    kept=$(grep -o "Test unit written to [^ ]*" "$log" | tail -n 1 | sed 's/Test unit written to //')
    fuzz_problem="$what; input: ${kept:-none written}; log: $log"
  fi
  case_name="run_${seconds}s"
  [[ -n "$runs_each" ]] && case_name="run_${runs_each}_inputs"
  write_junit "$f" regressions "$regression_problem" "$case_name" "$fuzz_problem"
  if [[ -n "$regression_problem$fuzz_problem" ]]; then
    failed+=("$f")
    [[ -n "$regression_problem" ]] && echo "  $f: FAILED regressions: $regression_problem"
    [[ -n "$fuzz_problem" ]] && echo "  $f: FAILED after ${runs:-?} executions: $fuzz_problem"
  else
    echo "  $f: ok, ${runs:-?} executions${runs_each:+ from seed 1} in $((SECONDS - began)) s (${#regressions[@]} regression inputs)"
  fi
  report+=("$f ${runs:-?} executions")
done

write_junit fuzz_sh finished ""
if ((${#failed[@]})); then
  echo "fuzz: FAILED: ${failed[*]}; crash inputs in $build/crashes/<fuzzer>/, logs in $build/fuzz_logs/"
  exit 1
fi
summary=$(printf '%s, ' "${report[@]}")
each="$seconds s each"
[[ -n "$runs_each" ]] && each="$runs_each inputs each from seed 1"
echo "fuzz: ${#fuzzers[@]} fuzzers clean, $each (${summary%, }); total $((SECONDS - start)) s"

#!/usr/bin/env bash
# The planter in EEPA soil against the EEPA bench, in one run on this machine (issue 12: the
# planter-in-soil case must reach at least half the EEPA bench rate per particle-step):
#   1. vp_dem_bench --threads 2 --model eepa (the EEPA peer case, ../shared/bench/
#      liggghts_dense_bed_eepa.in, our side): particle-steps/s;
#   2. vp_couple config/cases/bench_planter.yaml (the seeding unit driven through a settled EEPA
#      bed of 50,061 spheres, 2 threads): particle-steps/s of the coupling loop (summary.json);
#   interleaved for ROUNDS rounds (a shared virtual machine's speed varies from minute to
#   minute), best of each kept, and their ratio printed.
# Before/after an engine change: VP_BENCH_BASELINE=/path/to/older/lib holds an older build's
# vp_couple and its libraries (libvp_*.so), run in every round too (LD_LIBRARY_PATH).
#   bash scripts/bench_planter.sh [ROUNDS]   (after bash scripts/setup.sh build; default 3)
# Run it on an idle machine; one round takes about 4 minutes on a 2-core VM.
set -euo pipefail
root=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
rounds=${1:-3}
[[ $rounds =~ ^[1-9][0-9]*$ ]] ||
  { echo "bench_planter: ROUNDS must be a positive integer, got '$rounds'" >&2; exit 2; }
lib="$root/.ws/devel/lib/virtual_planter"
[[ -x "$lib/vp_couple" && -x "$lib/vp_dem_bench" ]] ||
  { echo "bench_planter: build first (bash scripts/setup.sh build)" >&2; exit 1; }
base=${VP_BENCH_BASELINE:-}
[[ -z "$base" || -x "$base/vp_couple" ]] ||
  { echo "bench_planter: VP_BENCH_BASELINE=$base has no executable vp_couple" >&2; exit 2; }
case_file="$root/config/cases/bench_planter.yaml"
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
rate_of() { sed -n 's/.*"particle_steps_per_s": \([0-9.e+]*\).*/\1/p' "$1/summary.json"; }
couple() {  # couple NAME BINARY [LD_LIBRARY_PATH]
  local out="$work/$1"
  (cd "$root" && LD_LIBRARY_PATH=${3:-${LD_LIBRARY_PATH:-}} "$2" "$case_file" --output "$out" \
    --package-root "$root" > "$out.log" 2>&1) ||
    { tail -n 20 "$out.log"; echo "bench_planter: $2 failed" >&2; exit 1; }
  grep "coupled run: .* coupling loop" "$out.log"
  rate_of "$out" >> "$work/rate.$1"
}

echo "== machine: $(nproc) cores, $(grep -m1 'model name' /proc/cpuinfo | cut -d: -f2 | xargs)," \
  "SIMD: $(grep -ow 'avx512f\|avx2' /proc/cpuinfo | sort -u | paste -sd' ')"
for r in $(seq "$rounds"); do
  echo "== round $r of $rounds: vp_dem_bench --threads 2 --model eepa"
  "$lib/vp_dem_bench" --threads 2 --model eepa | tee "$work/bench.$r.txt"
  grep -E '^[0-9.e+]+ particle-steps/s$' "$work/bench.$r.txt" | awk '{print $1}' \
    >> "$work/rate.bench"
  echo "== round $r of $rounds: vp_couple config/cases/bench_planter.yaml"
  couple planter "$lib/vp_couple"
  if [[ -n "$base" ]]; then
    echo "== round $r of $rounds: baseline $base/vp_couple"
    couple baseline "$base/vp_couple" "$base"
  fi
done
best() { sort -g | tail -n 1; }
bench=$(best < "$work/rate.bench")
planter=$(best < "$work/rate.planter")
echo "== summary (best of $rounds rounds each)"
echo "rounds: EEPA bench $(paste -sd' ' "$work/rate.bench");" \
  "planter $(paste -sd' ' "$work/rate.planter")"
awk -v p="$planter" -v b="$bench" 'BEGIN{
  printf "planter in EEPA soil %.4g particle-steps/s, EEPA bench %.4g: ratio %.2f (required 0.5)\n",
    p, b, p / b}'
if [[ -n "$base" ]]; then
  old=$(best < "$work/rate.baseline")
  echo "rounds: baseline $(paste -sd' ' "$work/rate.baseline")"
  awk -v p="$planter" -v o="$old" -v b="$bench" 'BEGIN{
    printf "baseline %.4g particle-steps/s (ratio to the bench %.2f); new / baseline %.3f\n",
      o, o / b, p / o}'
  if cmp -s "$work/planter/coupling.csv" "$work/baseline/coupling.csv"; then
    echo "coupling.csv of the last round: identical to the baseline's"
  else
    echo "coupling.csv of the last round: differs from the baseline's (summation order)"
  fi
fi

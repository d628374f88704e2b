#!/usr/bin/env bash
# DEM core benchmark against the peer, in one run on this machine, for both contact models:
#   hm:   ../shared/bench/liggghts_dense_bed.in       (Hertz-Mindlin) and vp_dem_bench --model hm
#   eepa: ../shared/bench/liggghts_dense_bed_eepa.in  (LIGGGHTS `model edinburgh`) and
#         vp_dem_bench --model eepa
#   1. LIGGGHTS 3.8 on the peer case, 1 and 2 processes (../shared/bench/run_liggghts.sh);
#   2. vp_dem_bench (same case) on 1 and 2 threads;
#   3. LIGGGHTS once more on 2 processes for the end-of-run physics (mean height, contacts per
#      particle, translational kinetic energy).
# The throughput runs are interleaved and repeated (VP_BENCH_REPEATS, default 3) and the best
# of each is kept, since a shared virtual machine's speed varies from minute to minute.
# Prints every figure, the ratios to LIGGGHTS and our EEPA's cost per particle-step relative to
# our Hertz-Mindlin; docs/benchmarks.md records its output.
# Usage: bash scripts/bench_dem.sh [hm|eepa ...]   (after scripts/setup.sh build; default both)
# Before/after an engine change: VP_BENCH_BASELINE=/path/to/an/older/vp_dem_bench also runs that
# binary in every round (interleaved; Hertz-Mindlin only, older builds have no --model) and
# prints its figures and the ratio to it.
set -euo pipefail
root=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
shared=${VP_SHARED:-$root/../shared}
bench="$root/.ws/devel/lib/virtual_planter/vp_dem_bench"
[[ -x "$bench" ]] || { echo "bench_dem: build first (bash scripts/setup.sh build)" >&2; exit 1; }
models=("$@")
((${#models[@]})) || models=(hm eepa)
for m in "${models[@]}"; do
  [[ $m == hm || $m == eepa ]] || { echo "bench_dem: unknown model '$m' (hm or eepa)" >&2; exit 2; }
done
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
input() { [[ $1 == hm ]] && echo "$shared/bench/liggghts_dense_bed.in" || echo "$shared/bench/liggghts_dense_bed_eepa.in"; }

echo "== machine: $(nproc) cores, $(grep -m1 'model name' /proc/cpuinfo | cut -d: -f2 | xargs)"
repeats=${VP_BENCH_REPEATS:-3}
for rep in $(seq "$repeats"); do
  for m in "${models[@]}"; do
    echo "== round $rep of $repeats, $m: LIGGGHTS throughput"
    bash "$shared/bench/run_liggghts.sh" "$(input "$m")" | tee -a "$work/liggghts.$m.txt"
    for t in 1 2; do
      echo "== round $rep of $repeats, $m: vp_dem_bench --threads $t --model $m"
      /usr/bin/time -f "%M" -o "$work/rss.$m.$t" "$bench" --threads "$t" --model "$m" |
        tee "$work/vp.$m.$t.$rep.txt"
      grep -E '^[0-9.e+]+ particle-steps/s$' "$work/vp.$m.$t.$rep.txt" >> "$work/rate.$m.$t"
      if [[ $m == hm && -n "${VP_BENCH_BASELINE:-}" ]]; then
        echo "== round $rep of $repeats: baseline $VP_BENCH_BASELINE --threads $t"
        "$VP_BENCH_BASELINE" --threads "$t" | tee "$work/base$t.$rep.txt"
        grep -E '^[0-9.e+]+ particle-steps/s$' "$work/base$t.$rep.txt" >> "$work/baserate$t"
      fi
    done
  done
done

best() { sort -g | tail -n 1; }
rate() { awk '{print $1}' "$work/rate.$1.$2" | best; }
lrate() { grep "np=$2:" "$work/liggghts.$1.txt" | sed -E 's/.*: ([0-9.e+]+) particle-steps\/s.*/\1/' | best; }
# LIGGGHTS's memory: the smallest of the runs (the comparison that is hardest for us).
lrss() { grep "np=$2:" "$work/liggghts.$1.txt" | sed -E 's/.*peak RSS ([0-9]+) kB.*/\1/' | sort -g | head -n 1; }
for m in "${models[@]}"; do
  echo "== $m: LIGGGHTS physics at the end of the run (2 processes)"
  # Per-atom contacts summed, mean height and kinetic energy at the thermo steps.
  sed -e '/^compute /d' -e '/^thermo_style /d' -e '/^thermo_modify format/d' \
    -e 's/^thermo 1000$/compute cn all contact\/atom\ncompute cnsum all reduce sum c_cn\ncompute zave all reduce ave z\ncompute kes all ke\nthermo_style custom step atoms c_zave c_cnsum c_kes\nthermo_modify format float %.8g\nthermo 1000/' \
    "$(input "$m")" > "$work/phys.$m.in"
  (cd "$work" && mpirun --allow-run-as-root -np 2 liggghts -in "phys.$m.in" -echo none -log none > "phys.$m.out" 2>&1)
  read -r _ atoms lz lcn lke <<<"$(grep -E '^ +2100 +51450' "$work/phys.$m.out" | tail -n 1)"
  lcpp=$(awk -v c="$lcn" -v n="$atoms" 'BEGIN{printf "%.6g", c/n}')
  echo "LIGGGHTS $m: mean height $lz m, mean contacts per particle $lcpp, kinetic energy $lke J"
  vp="$work/vp.$m.2.1.txt"
  vz=$(grep '^mean height' "$vp" | awk '{print $3}')
  vcn=$(grep '^mean contacts per particle' "$vp" | awk '{print $5}')
  vke=$(grep '^translational kinetic energy' "$vp" | awk '{print $4}')
  echo "== $m summary (best of $repeats runs each)"
  for t in 1 2; do
    awk -v a="$(rate "$m" "$t")" -v b="$(lrate "$m" $t)" -v t="$t" -v mm="$(cat "$work/rss.$m.$t")" \
      -v lm="$(lrss "$m" $t)" -v n="$m" \
      'BEGIN{printf "%s, %d thread(s)/process(es): vp_dem %.4g, LIGGGHTS %.4g particle-steps/s, ratio %.2f; peak RSS vp_dem %d kB, LIGGGHTS %d kB\n", n, t, a, b, a/b, mm, lm}'
  done
  awk -v a="$vz" -v b="$lz" -v n="$m" 'BEGIN{printf "%s mean height: vp_dem %.8g m, LIGGGHTS %.8g m, difference %.3f %%\n", n, a, b, 100*(a-b)/b}'
  awk -v a="$vcn" -v b="$lcpp" -v n="$m" 'BEGIN{printf "%s mean contacts per particle: vp_dem %.6g, LIGGGHTS %.6g, difference %.2f %%\n", n, a, b, 100*(a-b)/b}'
  awk -v a="$vke" -v b="$lke" -v n="$m" 'BEGIN{printf "%s kinetic energy: vp_dem %.8g J, LIGGGHTS %.8g J, difference %.2f %%\n", n, a, b, 100*(a-b)/b}'
done
if [[ " ${models[*]} " == *" hm "* && " ${models[*]} " == *" eepa "* ]]; then
  for t in 1 2; do
    awk -v h="$(rate hm "$t")" -v e="$(rate eepa "$t")" -v lh="$(lrate hm $t)" -v le="$(lrate eepa $t)" -v t="$t" \
      'BEGIN{printf "cost of EEPA per particle-step relative to Hertz-Mindlin, %d thread(s)/process(es): vp_dem %.2f, LIGGGHTS %.2f\n", t, h/e, lh/le}'
  done
fi
if [[ -n "${VP_BENCH_BASELINE:-}" && " ${models[*]} " == *" hm "* ]]; then
  for t in 1 2; do
    base=$(awk '{print $1}' "$work/baserate$t" | best)
    awk -v a="$(rate hm "$t")" -v b="$base" -v l="$(lrate hm $t)" -v t="$t" \
      'BEGIN{printf "hm, %d thread(s): baseline %.4g particle-steps/s (ratio to LIGGGHTS %.2f); vp_dem / baseline %.3f\n", t, b, b/l, a/b}'
  done
  grep -E '^(mean height|mean contacts|translational kinetic)' "$work/base2.1.txt" | sed 's/^/baseline hm /'
fi

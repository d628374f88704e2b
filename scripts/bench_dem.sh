#!/usr/bin/env bash
# DEM core benchmark against the peer, in one run on this machine:
#   1. LIGGGHTS 3.8 on the peer case, 1 and 2 processes (../shared/bench/run_liggghts.sh);
#   2. LIGGGHTS on the same case with computes for the end-of-run physics
#      (compute reduce ave z, contact/atom summed, ke);
#   3. vp_dem_bench (same case) on 1 and 2 threads.
# The throughput runs are interleaved and repeated (VP_BENCH_REPEATS, default 3) and the best
# of each is kept, since a shared virtual machine's speed varies from minute to minute.
# Prints every figure and the ratios; docs/benchmarks.md records its output.
# Usage: bash scripts/bench_dem.sh   (after scripts/setup.sh build)
# Before/after an engine change: VP_BENCH_BASELINE=/path/to/an/older/vp_dem_bench also runs that
# binary in every round (interleaved) and prints its figures and the ratio to it.
set -euo pipefail
root=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
shared=${VP_SHARED:-$root/../shared}
bench="$root/.ws/devel/lib/virtual_planter/vp_dem_bench"
[[ -x "$bench" ]] || { echo "bench_dem: build first (bash scripts/setup.sh build)" >&2; exit 1; }
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT

echo "== machine: $(nproc) cores, $(grep -m1 'model name' /proc/cpuinfo | cut -d: -f2 | xargs)"
repeats=${VP_BENCH_REPEATS:-3}
for rep in $(seq "$repeats"); do
  echo "== round $rep of $repeats: LIGGGHTS throughput"
  bash "$shared/bench/run_liggghts.sh" | tee -a "$work/liggghts.txt"
  for t in 1 2; do
    echo "== round $rep of $repeats: vp_dem_bench --threads $t"
    /usr/bin/time -f "%M" -o "$work/rss$t" "$bench" --threads "$t" | tee "$work/vp$t.$rep.txt"
    grep -E '^[0-9.e+]+ particle-steps/s$' "$work/vp$t.$rep.txt" >> "$work/rate$t"
    if [[ -n "${VP_BENCH_BASELINE:-}" ]]; then
      echo "== round $rep of $repeats: baseline $VP_BENCH_BASELINE --threads $t"
      "$VP_BENCH_BASELINE" --threads "$t" | tee "$work/base$t.$rep.txt"
      grep -E '^[0-9.e+]+ particle-steps/s$' "$work/base$t.$rep.txt" >> "$work/baserate$t"
    fi
  done
done

echo "== LIGGGHTS physics at the end of the run (2 processes)"
sed -e 's/^thermo 1000$/compute cn all contact\/atom\ncompute cnsum all reduce sum c_cn\ncompute zave all reduce ave z\ncompute kes all ke\nthermo_style custom step atoms c_zave c_cnsum c_kes\nthermo 1000/' \
  "$shared/bench/liggghts_dense_bed.in" > "$work/phys.in"
(cd "$work" && mpirun --allow-run-as-root -np 2 liggghts -in phys.in -echo none -log none > phys.out 2>&1)
last=$(grep -E '^ +2100 +51450' "$work/phys.out" | tail -n 1)
read -r _ atoms lz lcn lke <<<"$last"
lcpp=$(awk -v c="$lcn" -v n="$atoms" 'BEGIN{printf "%.6g", c/n}')
echo "LIGGGHTS: mean height $lz m, mean contacts per particle $lcpp, kinetic energy $lke J"

cp "$work/vp2.1.txt" "$work/vp2.txt"
best() { sort -g | tail -n 1; }
rate() { awk '{print $1}' "$work/rate$1" | best; }
lrate() { grep "np=$1:" "$work/liggghts.txt" | sed -E 's/.*: ([0-9.e+]+) particle-steps\/s.*/\1/' | best; }
# LIGGGHTS's memory: the smallest of the runs (the comparison that is hardest for us).
lrss() { grep "np=$1:" "$work/liggghts.txt" | sed -E 's/.*peak RSS ([0-9]+) kB.*/\1/' | sort -g | head -n 1; }
vz=$(grep '^mean height' "$work/vp2.txt" | awk '{print $3}')
vcn=$(grep '^mean contacts per particle' "$work/vp2.txt" | awk '{print $5}')
vke=$(grep '^translational kinetic energy' "$work/vp2.txt" | awk '{print $4}')
echo "== summary (best of $repeats runs each)"
for t in 1 2; do
  awk -v a="$(rate "$t")" -v b="$(lrate $t)" -v t="$t" -v m="$(cat "$work/rss$t")" -v lm="$(lrss $t)" \
    'BEGIN{printf "%d thread(s)/process(es): vp_dem %.4g, LIGGGHTS %.4g particle-steps/s, ratio %.2f; peak RSS vp_dem %d kB, LIGGGHTS %d kB\n", t, a, b, a/b, m, lm}'
done
if [[ -n "${VP_BENCH_BASELINE:-}" ]]; then
  for t in 1 2; do
    base=$(awk '{print $1}' "$work/baserate$t" | best)
    awk -v a="$(rate "$t")" -v b="$base" -v l="$(lrate $t)" -v t="$t" \
      'BEGIN{printf "%d thread(s): baseline %.4g particle-steps/s (ratio to LIGGGHTS %.2f); vp_dem / baseline %.3f\n", t, b, b/l, a/b}'
  done
  grep -E '^(mean height|mean contacts|translational kinetic)' "$work/base2.1.txt" | sed 's/^/baseline /'
fi
awk -v a="$vz" -v b="$lz" 'BEGIN{printf "mean height: vp_dem %.8g m, LIGGGHTS %.8g m, difference %.3f %%\n", a, b, 100*(a-b)/b}'
awk -v a="$vcn" -v b="$lcpp" 'BEGIN{printf "mean contacts per particle: vp_dem %.6g, LIGGGHTS %.6g, difference %.2f %%\n", a, b, 100*(a-b)/b}'
awk -v a="$vke" -v b="$lke" 'BEGIN{printf "kinetic energy: vp_dem %.8g J, LIGGGHTS %.8g J, difference %.2f %%\n", a, b, 100*(a-b)/b}'

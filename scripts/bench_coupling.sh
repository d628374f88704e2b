#!/usr/bin/env bash
# Coupling overhead: the same coupled case run over ROS topics (vp_launch coupled.launch:
# mbd_node + dem_node, lock-step) and in one process (vp_couple), best of N interleaved rounds.
# Reports the wall time of the coupling loop (first step to last; bed loading and node start-up
# excluded) of each and their ratio, ROS / in-process, and checks the two records are equal.
#   bash scripts/bench_coupling.sh [CASE] [ROUNDS]      CASE in config/cases/, default towed_wheel
# Needs a built workspace (bash scripts/setup.sh build); run it on an idle machine.
set -eo pipefail
root=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
case_name=${1:-towed_wheel}
rounds=${2:-3}
# shellcheck disable=SC1091
source "$root/.ws/devel/setup.bash"  # (not nounset-clean, hence no set -u)
out="$root/output/bench_coupling/$case_name"
mkdir -p "$out"
best() { sort -g | head -n 1; }
case_file="$root/config/cases/$case_name.yaml"
ros_times=() local_times=()
for ((r = 1; r <= rounds; r++)); do
  t=$("$root/.ws/devel/lib/virtual_planter/vp_couple" "$case_file" \
    --output "$out/in_process" | sed -n 's/.*coupling loop \([0-9.]*\) s.*/\1/p')
  local_times+=("$t")
  t=$(vp_launch coupled.launch case:="$case_name" output:="$out/ros" cache:="$root/output/beds" 2>&1 |
    sed -n 's/.*coupling loop \([0-9.]*\) s.*/\1/p')
  ros_times+=("$t")
  echo "round $r: in-process ${local_times[-1]} s, ROS ${ros_times[-1]} s"
done
local_best=$(printf '%s\n' "${local_times[@]}" | best)
ros_best=$(printf '%s\n' "${ros_times[@]}" | best)
if cmp -s "$out/in_process/coupling.csv" "$out/ros/coupling.csv"; then same=yes; else same=NO; fi
echo "case $case_name: in-process $local_best s, ROS $ros_best s (best of $rounds)," \
  "ratio ROS / in-process $(awk -v a="$ros_best" -v b="$local_best" 'BEGIN { printf "%.3f", a / b }')," \
  "records identical: $same"
[[ $same == yes ]]

#!/usr/bin/env bash
# Runs the default sowing scenario over ROS from the workspace that scripts/setup.sh built:
#   vp_launch sowing.launch scenario:=quick   (config/scenarios/quick.yaml, 1.11 m/s, horse_tooth)
# mbd_node (the planter, its springs, depth stop, drive and seed meter) and dem_node (the soil
# bin, the seeds) exchange body poses and contact forces over topics in lock-step; a master is
# started if none runs. Outputs: output/quick/1.11_horse_tooth/ (coupling.csv, seeds.csv,
# summary.json, inputs/); the settled bed is cached in output/beds/. Extra arguments go to the
# launch file (e.g. gui:=true, speed:=1.47, shape:=wedge). The last line says how it ended
# (vp_launch), the exit status is the run's.
set -uo pipefail
root=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
set +u  # catkin's setup.bash is not nounset-clean
# shellcheck disable=SC1091
source "$root/.ws/devel/setup.bash"
set -u
cd "$root" || exit 1
exec vp_launch sowing.launch scenario:=quick cache:="$root/output/beds" "$@"

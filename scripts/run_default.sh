#!/usr/bin/env bash
# Runs the default scenario from the workspace that scripts/setup.sh built.
# The coupled planter run does not exist yet (issues 5 and 6). Until it does, this checks the
# default scenario and its materials, then makes its settled soil bed (about a minute the first
# time; later runs load it from output/beds/, cached by its parameters) and writes it with a
# copy of the inputs to output/default/ (bed.vtp opens in ParaView).
set -uo pipefail
root=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
bin="$root/.ws/devel/lib/virtual_planter"
scenario=${1:-$root/config/scenario_default.yaml}
out="$root/output/default"
# The last line says how it ended, as every run does (README, vp_launch).
if "$bin/vp_check_config" "$scenario" &&
  "$bin/vp_make_bed" "$scenario" --output "$out" --cache "$root/output/beds"; then
  echo "run complete: outputs in $out"
else
  status=$?
  echo "run failed: exit status $status (the message is above)"
  exit "$status"
fi

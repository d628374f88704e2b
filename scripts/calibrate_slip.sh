#!/usr/bin/env bash
# End-to-end calibration of the soil-steel contact on the virtual slip test, the reference
# study's method (../shared/reference_study.md; docs/calibration.md has the results):
#   1. Plackett-Burman screening of the seven soil-steel factors (12 runs + a centre point);
#   2. a rotatable central composite design on static friction x surface energy, the study's
#      pair (axial points at the study's 0.05-0.5 and 0.5-2 J/m^2), quadratic fit, ANOVA;
#   3. the same on static friction x rolling friction, the pair our screening finds sensitive;
#   4. the optimiser: the levels that give a slip angle of 39 deg; 5. a fresh slip test there.
# Other factors stay at config/materials.yaml's calibrated set. Outputs in output/calib/ (each step's results.csv, ANOVA
# JSON, optimum JSON and rows/). Resumable: rows already done are skipped.
#   bash scripts/calibrate_slip.sh        (after bash scripts/setup.sh build; a few minutes)
set -euo pipefail
root=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
bin="$root/.ws/devel/lib/virtual_planter"
out="$root/output/calib"
config="$root/config/calib/slip_test.yaml"
mkdir -p "$out"
slip() { "$bin/vp_virtual_test" slip "$config" "$@"; }
t0=$SECONDS

"$bin/vp_doe" design pb --factors 7 --center 1 --output "$out/pb.csv"
slip --output "$out/pb_slip" --design "$out/pb.csv" --vary-seed \
  --factor X1=soil_steel.restitution:0.2:0.7 \
  --factor X2=soil_steel.static_friction:0.2:0.8 \
  --factor X3=soil_steel.rolling_friction:0.05:0.5 \
  --factor X4=soil_steel.surface_energy:0.5:2 \
  --factor X5=soil_steel.plasticity_ratio:0.3:0.7 \
  --factor X6=soil_steel.adhesion_exponent:1:5 \
  --factor X7=soil_steel.tangential_stiffness_multiplier:0.5:1 > /dev/null
"$bin/vp_doe" analyze --data "$out/pb_slip/results.csv" --response slip_angle_deg \
  --model linear | tee "$out/pb_slip/anova.json"
echo "screening: $((SECONDS - t0)) s"

# Coded +-1 is the centre +- half the axial span / sqrt(2): the axial points (+-1.414) fall on
# the study's limits 0.05 and 0.5 (and 0.5 and 2 J/m^2).
"$bin/vp_doe" design ccd --factors 2 --type rotatable --center 5 --output "$out/ccd.csv"
friction=soil_steel.static_friction:0.11590:0.43410
for second in surface_energy:0.71967:1.78033 rolling_friction:0.11590:0.43410; do
  name=${second%%:*}
  dir="$out/ccd_friction_$name"
  t1=$SECONDS
  slip --output "$dir" --design "$out/ccd.csv" --vary-seed --factor X1=$friction \
    --factor X2=soil_steel.$second > /dev/null
  "$bin/vp_doe" analyze --data "$dir/results.csv" --response slip_angle_deg \
    --model quadratic | tee "$dir/anova.json"
  "$bin/vp_doe" optimize --data "$dir/results.csv" --response slip_angle_deg \
    --model quadratic --target 39 --bound 1.4142 \
    --ranges "${friction},soil_steel.$second" | tee "$dir/optimum.json"
  echo "CCD static_friction x $name: $((SECONDS - t1)) s"
done

# Verification at the optimum of the pair that reaches 39 deg, with a seed no row used.
opt="$out/ccd_friction_rolling_friction/optimum.json"
mu=$(/usr/bin/python3 -c "import json; print(json.load(open('$opt'))['actual']['soil_steel.static_friction'])")
mur=$(/usr/bin/python3 -c "import json; print(json.load(open('$opt'))['actual']['soil_steel.rolling_friction'])")
slip --output "$out/verify" --set soil_steel.static_friction="$mu" \
  --set soil_steel.rolling_friction="$mur" | grep -E '"(reached|slip_angle_deg)"'
echo "calibration: $((SECONDS - t0)) s in all"
echo "run complete: outputs in $out"

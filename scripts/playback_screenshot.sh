#!/bin/bash
# Headless screenshot of a run's bag played into rviz (launch/playback.launch):
#   bash scripts/playback_screenshot.sh BAG OUT.png [RATE] [SETTLE_S] [RVIZ]
# Starts Xvfb on a free display, plays BAG at RATE (default 1) under vp_launch with rviz in
# software GL, waits until the bag has played (vp_launch's "run complete" line; rviz stays open)
# and SETTLE_S more seconds (default 5) for rviz to draw (RVIZ: the viewer's config, default
# playback.launch's), writes the screen to OUT.png (xwd,
# ImageMagick convert), then stops vp_launch and Xvfb by their process ids. Needs a built
# workspace (.ws) and a ROS master or none (vp_launch starts one). Exit non-zero when the bag
# does not play or no screenshot is made.
set -euo pipefail
bag=${1:?usage: playback_screenshot.sh BAG OUT.png [RATE] [SETTLE_S]}
out=${2:?usage: playback_screenshot.sh BAG OUT.png [RATE] [SETTLE_S]}
rate=${3:-1}
settle=${4:-5}
rviz=()
[ -n "${5:-}" ] && rviz=("rviz:=$5")
[ -f "$bag" ] || { echo "playback_screenshot: $bag: no such bag" >&2; exit 2; }
root=$(cd "$(dirname "$0")/.." && pwd)
set +u  # the ROS setup scripts read unset variables
# shellcheck disable=SC1091
source "$root/.ws/devel/setup.bash"
set -u
display=99
while [ -e /tmp/.X11-unix/X$display ] || [ -e /tmp/.X$display-lock ]; do display=$((display + 1)); done
Xvfb ":$display" -screen 0 1280x800x24 >/dev/null 2>&1 &
xvfb=$!
log=$(mktemp)
cleanup() {
  [ -n "${launch:-}" ] && kill -INT "$launch" 2>/dev/null && wait "$launch" 2>/dev/null || true
  kill "$xvfb" 2>/dev/null || true
  wait "$xvfb" 2>/dev/null || true
  rm -f "$log"
}
trap cleanup EXIT
DISPLAY=":$display" LIBGL_ALWAYS_SOFTWARE=1 vp_launch playback.launch "bag:=$bag" "rate:=$rate" "${rviz[@]}" \
  >"$log" 2>&1 &
launch=$!
for _ in $(seq 1 600); do
  grep -q "^run complete" "$log" && break
  if ! kill -0 "$launch" 2>/dev/null; then
    echo "playback_screenshot: vp_launch ended before the bag played:" >&2
    tail -5 "$log" >&2
    exit 1
  fi
  sleep 1
done
grep -q "^run complete" "$log" || { echo "playback_screenshot: the bag did not play in 600 s" >&2; exit 1; }
sleep "$settle"
DISPLAY=":$display" xwd -root -silent | convert xwd:- "$out"
echo "playback_screenshot: wrote $out"

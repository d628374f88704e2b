#!/usr/bin/env bash
# One entry point for a fresh Debian 12 machine, as root:
#   bash scripts/setup.sh run    install, build, then run the default scenario
#   bash scripts/setup.sh test   install, build, then run the whole test suite
#   bash scripts/setup.sh build  install and build only
# Safe to run again: packages already installed are not fetched again (apt is only called for
# missing ones), and catkin_make rebuilds only what changed. The workspace is .ws/ inside the
# checkout (git ignores it); .ws/src/virtual_planter links back to the checkout. It is a hidden
# folder because roslaunch and rostest search the package tree for files and skip only
# dot-folders: a visible workspace inside the checkout would be a symlink loop for them.
set -euo pipefail
root=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
mode=${1:-build}
case "$mode" in build | run | test) ;; *)
  echo "usage: $0 build|run|test" >&2
  exit 2
  ;;
esac

# 1. Debian packages: the list lives in scripts/debian_packages.txt and nowhere else.
mapfile -t packages < <(sed -e 's/#.*//' -e '/^[[:space:]]*$/d' "$root/scripts/debian_packages.txt")
missing=()
for p in "${packages[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "ok installed" || missing+=("$p")
done
if ((${#missing[@]})); then
  echo "setup: installing ${#missing[@]} Debian packages: ${missing[*]}"
  apt-get update -qq
  DEBIAN_FRONTEND=noninteractive apt-get install -y -q "${missing[@]}"
else
  echo "setup: all ${#packages[@]} Debian packages already installed"
fi

# 2. Build in the throw-away workspace (Release, both cores, Debian's python3).
ws="$root/.ws"
mkdir -p "$ws/src"
[[ -L "$ws/src/virtual_planter" ]] || ln -s "$root" "$ws/src/virtual_planter"
catkin_args=(-C "$ws" -DCMAKE_BUILD_TYPE=Release -DPYTHON_EXECUTABLE=/usr/bin/python3)
jobs="-j$(nproc)"
catkin_make "${catkin_args[@]}" "$jobs" > "$ws/build.log" 2>&1 || {
  tail -n 60 "$ws/build.log"
  echo "setup: build failed (full log: $ws/build.log)" >&2
  exit 1
}
# catkin caches the test environment (build/catkin_generated/setup_cached.sh) when it first
# configures, before devel/lib/python3/dist-packages exists: the rostests' Python would not see
# this package's messages. One more configure of a fresh workspace records it.
if ! grep -q "dist-packages" "$ws/build/catkin_generated/setup_cached.sh"; then
  cmake "$ws/build" >> "$ws/build.log" 2>&1 || {
    echo "setup: re-configuring $ws/build failed (log: $ws/build.log)" >&2
    exit 1
  }
fi
echo "setup: built in $ws (log: $ws/build.log)"

# 3. What was asked for.
case "$mode" in
  run) exec bash "$root/scripts/run_default.sh" ;;
  test) exec bash "$root/scripts/run_tests.sh" ;;
esac

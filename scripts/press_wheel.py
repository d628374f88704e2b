#!/usr/bin/python3
"""How the press wheel rolls in sowing runs: from --after seconds (default 0.4) after it first
touches the soil (its contact force F_z above 0 in coupling.csv) to the run's end, the mean and
SD of its load F_z (N), its draught -F_x (N), its spin omega_y (rad/s) and its rim speed over
its travel speed, omega_y r / v_x (1: rolling; below 1: skidding), with r the wheel's radius
from config/planter.yaml (--radius to override). test/ros/test_sowing.py checks the same ratio.
Then, from the run's soil surface maps (surface/, those at least --after seconds after the first
touch), the soil ahead of the wheel: how far up its front arc the soil reaches the rim, as the
angle theta from the lowest point (the highest cell under the wheel's width at each 1 mm of the
arc). A towed wheel has no net torque about its axle, so the rim's slip changes sign inside the
contact: on soil at rest omega r = v cos(theta_0) for some theta_0 within the arc, so omega r / v
is at least cos(theta) while the rear arc is no longer than the front one; below that, the soil
under the rim moves forward with it (bulldozing). Markdown on stdout.
    /usr/bin/python3 scripts/press_wheel.py [--after S] [--radius M] [--width M] NAME=RUN_DIR ..."""
import argparse
import csv
import glob
import math
import os
import re
import sys

from run_parts import on_the_soil, records, rim_speed_ratio, stats

RADIUS = 0.13  # m, config/planter.yaml: press_wheel.diameter 260 mm
WIDTH = 0.15  # m, config/planter.yaml: press_wheel.width


def front_contact(run, rows, since, radius, width):
    """[(time, lowest point below the original surface (m), front contact angle (rad), the soil's
    top 0.1 m ahead of the axle (m), the ridge's top 0.14-0.3 m ahead (m))] of the surface maps
    at or after `since`; heights above the original surface (z = 0)."""
    out = []
    for path in sorted(glob.glob(os.path.join(run, "surface", "surface_*s.csv"))):
        t = float(re.search(r"surface_([0-9.]+)s\.csv$", path).group(1))
        if t < since:
            continue
        w = min(rows, key=lambda r: abs(float(r["time"]) - t))
        xw, zw = float(w["x"]), float(w["z"])
        with open(path) as f:
            cells = [(float(r["x"]), float(r["y"]), float(r["height"])) for r in csv.DictReader(f)]
        xs = sorted({c[0] for c in cells})
        half_cell = 0.5 * (xs[1] - xs[0]) if len(xs) > 1 else 0.0
        strip = [(x, h) for x, y, h in cells if abs(y) < 0.5 * width and h == h]  # soil, not NaN

        def top(d0, d1):  # the highest cell under the wheel's width from d0 to d1 ahead
            soil = [h for x, h in strip if xw + d0 - half_cell <= x <= xw + d1 + half_cell]
            return max(soil) if soil else float("nan")

        theta = 0.0
        for mm in range(int(radius * 1000 * math.sin(math.radians(80)))):
            d = mm / 1000.0
            if not top(d, d) >= zw - math.sqrt(radius ** 2 - d ** 2):
                break
            theta = math.asin(d / radius)
        out.append((t, radius - zw, theta, top(0.1, 0.1), top(0.14, 0.3)))
    return out


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--after", type=float, default=0.4)
    ap.add_argument("--radius", type=float, default=RADIUS)
    ap.add_argument("--width", type=float, default=WIDTH)
    ap.add_argument("runs", nargs="+", metavar="NAME=RUN_DIR")
    a = ap.parse_args()
    print("| run | on the soil from (s) | load (N) | draught (N) | spin (rad/s) | omega r / v |")
    print("|---|---|---|---|---|---|")
    fronts = []
    for item in a.runs:
        name, _, run = item.partition("=")
        rows = records(run).get("press_wheel", [])
        touch, on = on_the_soil(rows, a.after)
        if not on:
            sys.exit("press_wheel.py: %s: the press wheel is not on the soil for %g s" %
                     (os.path.join(run, "coupling.csv"), a.after))
        cols = [stats([float(r["fz"]) for r in on]), stats([-float(r["fx"]) for r in on]),
                stats([float(r["wy"]) for r in on]),
                stats([rim_speed_ratio(r, a.radius) for r in on])]
        print("| %s | %.2f | %s |" % (name, touch, " | ".join(
            ("%.3f (SD %.3f)" if k == 3 else "%.1f (SD %.1f)") % c for k, c in enumerate(cols))))
        fronts.append((name, cols[3][0], front_contact(run, rows, touch + a.after, a.radius,
                                                      a.width)))
    print()
    print("| run | surface maps | lowest point, below (mm) | soil 0.1 m ahead (mm) |"
          " ridge 0.14-0.3 m ahead (mm) | front contact angle theta (deg) | cos theta |"
          " omega r / v |")
    print("|---|---|---|---|---|---|---|---|")
    for name, ratio, maps in fronts:
        if not maps:
            print("| %s | 0 | | | | | | %.3f |" % (name, ratio))
            continue
        cols = [stats([1000 * m[1] for m in maps]), stats([1000 * m[3] for m in maps]),
                stats([1000 * m[4] for m in maps]), stats([math.degrees(m[2]) for m in maps])]
        cos = stats([math.cos(m[2]) for m in maps])
        print("| %s | %d | %s | %.3f (SD %.3f) | %.3f |" % (name, len(maps), " | ".join(
            ("%.0f (SD %.0f)" if k == 3 else "%.1f (SD %.1f)") % c for k, c in enumerate(cols)),
            cos[0], cos[1], ratio))


if __name__ == "__main__":
    main()

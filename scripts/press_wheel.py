#!/usr/bin/python3
"""How the press wheel rolls in sowing runs: from --after seconds (default 0.4) after it first
touches the soil (its contact force F_z above 0 in coupling.csv) to the run's end, the mean and
SD of its load F_z (N), its draught -F_x (N), its spin omega_y (rad/s) and its rim speed over
its travel speed, omega_y r / v_x (1: rolling; below 1: skidding), with r the wheel's radius
from config/planter.yaml (--radius to override). test/ros/test_sowing.py checks the same ratio.
Markdown on stdout.
    /usr/bin/python3 scripts/press_wheel.py [--after S] [--radius M] NAME=RUN_DIR ..."""
import argparse
import csv
import math
import os
import sys

RADIUS = 0.13  # m, config/planter.yaml: press_wheel.diameter 260 mm


def stats(values):
    m = sum(values) / len(values)
    return m, math.sqrt(sum((v - m) ** 2 for v in values) / len(values))


def wheel_rows(run):
    with open(os.path.join(run, "coupling.csv")) as f:
        return [r for r in csv.DictReader(f) if r["body"] == "press_wheel"]


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--after", type=float, default=0.4)
    ap.add_argument("--radius", type=float, default=RADIUS)
    ap.add_argument("runs", nargs="+", metavar="NAME=RUN_DIR")
    a = ap.parse_args()
    print("| run | on the soil from (s) | load (N) | draught (N) | spin (rad/s) | omega r / v |")
    print("|---|---|---|---|---|---|")
    for item in a.runs:
        name, _, run = item.partition("=")
        rows = wheel_rows(run)
        touch = next((float(r["time"]) for r in rows if float(r["fz"]) > 0.0), None)
        on = [r for r in rows if touch is not None and float(r["time"]) >= touch + a.after]
        if not on:
            sys.exit("press_wheel.py: %s: the press wheel is not on the soil for %g s" %
                     (os.path.join(run, "coupling.csv"), a.after))
        cols = [stats([float(r["fz"]) for r in on]), stats([-float(r["fx"]) for r in on]),
                stats([float(r["wy"]) for r in on]),
                stats([float(r["wy"]) * a.radius / float(r["vx"]) for r in on])]
        print("| %s | %.2f | %s |" % (name, touch, " | ".join(
            ("%.3f (SD %.3f)" if k == 3 else "%.1f (SD %.1f)") % c for k, c in enumerate(cols))))


if __name__ == "__main__":
    main()

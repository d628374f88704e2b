#!/usr/bin/python3
"""Where the seeds land against the covering discs, from runs of a sowing scenario (coupling.csv,
seeds.csv and metrics.json of vp_couple or dem_node and metrics_node; docs/results/README.md,
"Covering displacement near zero"). Per seed: the time it first passes below the original
surface (z < 0, in the tube's last part), its ground speed along x then, how far behind the
share's tip (furrower frame) and how far ahead of the disc centres (the mean x of left_disc and
right_disc) it is then, and how far the disc centres are past it when its t1 (at rest on the
furrow floor, docs/metrics.md) is taken: positive means the discs were already over it. Then
per run the median and range of the last. Markdown on stdout.
    /usr/bin/python3 scripts/seed_landing.py NAME=RUN_DIR [NAME=RUN_DIR ...]"""
import bisect
import csv
import json
import os
import statistics
import sys


def parts(run):
    """Times and x of the share tip and of the disc centres, per MBD step."""
    rows = {}
    with open(os.path.join(run, "coupling.csv")) as f:
        for r in csv.DictReader(f):
            if r["body"] in ("furrower", "left_disc", "right_disc"):
                rows.setdefault(float(r["time"]), {})[r["body"]] = float(r["x"])
    times = sorted(t for t, b in rows.items() if len(b) == 3)
    tip = [rows[t]["furrower"] for t in times]
    discs = [0.5 * (rows[t]["left_disc"] + rows[t]["right_disc"]) for t in times]
    return times, tip, discs


def landing(run):
    times, tip, discs = parts(run)

    def at(t):
        i = min(bisect.bisect_left(times, t), len(times) - 1)
        return tip[i], discs[i]

    first = {}
    with open(os.path.join(run, "seeds.csv")) as f:
        for r in csv.DictReader(f):
            if r["seed"] not in first and float(r["z"]) < 0.0:
                first[r["seed"]] = (float(r["time"]), float(r["x"]), float(r["vx"]))
    with open(os.path.join(run, "metrics.json")) as f:
        events = {str(s["id"]): s for s in json.load(f)["seeds"]}
    out = []
    for seed, (t, x, vx) in sorted(first.items(), key=lambda kv: int(kv[0])):
        tip_x, disc_x = at(t)
        t1 = events.get(seed, {}).get("t1")
        past = at(t1["time"])[1] - t1["position"][0] if t1 else None
        out.append((seed, t, vx, tip_x - x, x - disc_x, past))
    return out


def main(argv):
    if not argv or not all("=" in a for a in argv):
        print(__doc__)
        return 2
    summary = []
    print("| run | seed | below the surface at (s) | its ground speed vx (m/s) | behind the share's "
          "tip (m) | ahead of the disc centres (m) | disc centres past it at t1 (m) |")
    print("|---|---|---|---|---|---|---|")
    for arg in argv:
        name, run = arg.split("=", 1)
        seeds = landing(run)
        for seed, t, vx, behind, ahead, past in seeds:
            print("| %s | %s | %.3f | %.2f | %.3f | %.3f | %s |" % (
                name, seed, t, vx, behind, ahead, "%.3f" % past if past is not None else "no t1"))
        pasts = [p for *_, p in seeds if p is not None]
        summary.append((name, len(seeds), pasts))
    print()
    print("| run | seeds | with t1 | disc centres past the seed at t1, median / range (m) |")
    print("|---|---|---|---|")
    for name, n, pasts in summary:
        print("| %s | %d | %d | %s |" % (
            name, n, len(pasts), "%.3f / %.3f to %.3f" % (statistics.median(pasts), min(pasts),
                                                          max(pasts)) if pasts else "-"))
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))

#!/usr/bin/python3
"""Compares the seeds of two runs of the same scenario (their seeds.csv, coupled_run.hpp):
for every seed both released, its final position in each run, the distance between them, and
its displacement in each run from where it first came to rest in the furrow (speed < 0.05 m/s
below z = 0) to its final position (what covering and compaction moved it). Prints a Markdown
table and the mean and largest differences (mm).
    /usr/bin/python3 scripts/compare_seed_runs.py RUN_A RUN_B [NAME_A NAME_B]"""
import csv
import math
import os
import sys


def seeds(run):
    rows = list(csv.DictReader(open(os.path.join(run, "seeds.csv"))))
    out = {}
    for r in rows:
        p = tuple(float(r[k]) for k in ("x", "y", "z"))
        speed = math.sqrt(sum(float(r[k]) ** 2 for k in ("vx", "vy", "vz")))
        s = out.setdefault(r["seed"], {"rest": None})
        if s["rest"] is None and speed < 0.05 and p[2] < 0.0:
            s["rest"] = p
        s["final"] = p
    return out


def mm(a, b):
    return 1e3 * math.dist(a, b) if a is not None and b is not None else float("nan")


def main(argv):
    if len(argv) < 2:
        print(__doc__)
        return 2
    names = argv[2:4] if len(argv) >= 4 else ["A", "B"]
    a, b = seeds(argv[0]), seeds(argv[1])
    common = sorted(set(a) & set(b), key=int)
    print("| seed | final %s (x, y, z mm) | final %s | apart (mm) | moved after rest %s / %s (mm) |"
          % (names[0], names[1], names[0], names[1]))
    print("|---|---|---|---|---|")
    apart = []
    for k in common:
        fa, fb = a[k]["final"], b[k]["final"]
        apart.append(mm(fa, fb))
        print("| %s | %.1f, %.1f, %.1f | %.1f, %.1f, %.1f | %.1f | %.1f / %.1f |" % (
            k, *(1e3 * v for v in fa), *(1e3 * v for v in fb), apart[-1],
            mm(a[k]["rest"], fa), mm(b[k]["rest"], fb)))
    if apart:
        print("\n%d seeds: final positions %.1f mm apart on average, %.1f mm at most"
              % (len(apart), sum(apart) / len(apart), max(apart)))
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))

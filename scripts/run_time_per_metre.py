#!/usr/bin/python3
"""Run time per metre of travel of sowing runs (their summary.json, coupled_run.hpp): for each
run directory, the bin's spheres, the most spheres the DEM held, the coupling loop's wall time per
metre over the whole run, and the DEM's wall time per metre after the entry (from the activity
rows [time, spheres, awake, wall]: wall time of the DEM from the first row at or after --from
seconds to the last). Markdown on stdout.
    /usr/bin/python3 scripts/run_time_per_metre.py [--speed V] [--from T] NAME=RUN_DIR ..."""
import json
import os
import sys


def main(argv):
    speed, start = 1.11, 0.2
    while argv[:1] in (["--speed"], ["--from"]):
        if argv[0] == "--speed":
            speed = float(argv[1])
        else:
            start = float(argv[1])
        argv = argv[2:]
    if not argv or not all("=" in a for a in argv):
        print(__doc__)
        return 2
    print("| run | bin spheres | most in the DEM | travel (m) | wall time (s) | per metre (s/m) | "
          "DEM per metre after %.2f s (s/m) |" % start)
    print("|---|---|---|---|---|---|---|")
    for arg in argv:
        name, run = arg.split("=", 1)
        s = json.load(open(os.path.join(run, "summary.json")))
        rows = s["activity"]
        travel = speed * s["sim_time"]
        first = next(r for r in rows if r[0] >= start)
        last = rows[-1]
        steady = (last[3] - first[3]) / (speed * (last[0] - first[0]))
        print("| %s | %d | %d | %.2f | %.0f | %.1f | %.1f |" % (
            name, s["bin_spheres"], max(r[1] for r in rows), travel, s["wall_time"],
            s["wall_time"] / travel, steady))
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))

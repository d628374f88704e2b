#!/usr/bin/python3
"""Runs of one sowing case side by side: plain runs that differ only in the bed's random seed
(their spread is what the case cannot resolve) and runs with cost control (dem.sleep, dem.stream;
dem_side.hpp). For each run directory (coupling.csv, seeds.csv, summary.json of vp_couple or
dem_node): the share's draught (mean and spread of -fx of the furrower after the entry, and the
standard error of that mean from means over 0.2 s blocks: the draught's slow swings make one
run's mean uncertain by more than its spread over the square root of the steps suggests), its
working depth (-z of the furrower frame, the share tip), the furrow the soil keeps (its floor's
depth below the original surface and its top width, from the height-map sections of
metrics.json, docs/metrics.md: the mean over the valid stations; "-" without, or for the depth
where metrics.json predates `floor_depth`), the press wheel's spin, the wall time and awake
particle-steps; then for each pair of runs: the differences in draught, share depth and furrow
depth and the final positions of the seeds both released (mean and largest distance). Markdown
on stdout.
With --summary, runs named KIND_BED (e.g. plain_bed3, streamed_bed3), the pairs are summed up
instead of listed: for each kind its pairs on different beds (the spread of the bed), and for
each two kinds their pairs on the same bed (what the kind changes): how many, the mean and
largest |difference| of the draught and the furrow floor depth, the seeds' final positions apart
(the mean over the pairs of each pair's mean, and the largest pair mean), for two kinds the
mean signed draught difference with its standard error over the pairs, and a pair's own
standard error of its draught difference (from the differences of 0.2 s block means, which the
slow swings common to both runs cancel from; the mean over the pairs).
    /usr/bin/python3 scripts/compare_cost_control.py [--entry T] [--summary] NAME=RUN_DIR ..."""
import csv
import itertools
import json
import math
import os
import sys


def stats(values):
    m = sum(values) / len(values)
    return m, math.sqrt(sum((v - m) ** 2 for v in values) / len(values))


def standard_error(values):
    """Standard error of the mean of `values`: sample SD / sqrt(n); NaN for fewer than two."""
    n = len(values)
    if n < 2:
        return float("nan")
    m = sum(values) / n
    return math.sqrt(sum((x - m) ** 2 for x in values) / (n - 1) / n)


def block_error(values, times, block=0.2):
    """Standard error of the mean of `values` (sampled at `times`, s) from the means of
    consecutive blocks `block` seconds long."""
    blocks = int((times[-1] - times[0]) / block) if values else 0
    if blocks < 2:
        return float("nan")
    per = len(values) // blocks
    return standard_error([sum(values[b * per:(b + 1) * per]) / per for b in range(blocks)])


def block_means(values, times, start, block=0.2):
    """Means of `values` over the whole blocks [start + k block, start + (k + 1) block)."""
    sums = {}
    for v, t in zip(values, times):
        k = int((t - start) / block)
        sums.setdefault(k, []).append(v)
    full = max(len(v) for v in sums.values()) if sums else 0
    return {k: sum(v) / len(v) for k, v in sums.items() if len(v) >= 0.9 * full}


def mm(value):
    return "%.1f" % (1e3 * value) if value is not None else "-"


def load(run, entry):
    share, wheel = [], []
    with open(os.path.join(run, "coupling.csv")) as f:
        for r in csv.DictReader(f):
            if float(r["time"]) < entry:
                continue
            if r["body"] == "furrower":
                share.append(r)
            elif r["body"] == "press_wheel":
                wheel.append(r)
    final = {}
    with open(os.path.join(run, "seeds.csv")) as f:
        for r in csv.DictReader(f):
            final[r["seed"]] = tuple(float(r[k]) for k in ("x", "y", "z"))
    summary = json.load(open(os.path.join(run, "summary.json")))
    metrics = os.path.join(run, "metrics.json")
    stations = [f for f in json.load(open(metrics))["furrow"] if f["valid"]] \
        if os.path.exists(metrics) else []
    draught = [-float(r["fx"]) for r in share]
    times = [float(r["time"]) for r in share]
    return {
        "furrow": stats([f["floor_depth"] for f in stations])[0]
        if stations and all("floor_depth" in f for f in stations) else None,
        "width": stats([f["top_width"] for f in stations])[0] if stations else None,
        "draught": stats(draught),
        "draught_error": block_error(draught, times),
        "blocks": block_means(draught, times, entry),
        "depth": stats([-float(r["z"]) for r in share])[0],
        "spin": stats([abs(float(r["wy"])) for r in wheel[len(wheel) // 2:]])[0] if wheel else 0.0,
        "seeds": final,
        "wall": summary["wall_time"],
        "awake": summary.get("awake_particle_steps", summary["particle_steps"]),
    }


def compare(a, b):
    """b - a: draught, share depth, floor depth (None where either lacks it), the seeds' final
    positions apart (mm, list), the paired standard error of the draught difference."""
    common = sorted(set(a["seeds"]) & set(b["seeds"]), key=int)
    keys = sorted(set(a["blocks"]) & set(b["blocks"]))
    return {
        "draught": b["draught"][0] - a["draught"][0],
        "depth": b["depth"] - a["depth"],
        "furrow": b["furrow"] - a["furrow"]
        if a["furrow"] is not None and b["furrow"] is not None else None,
        "apart": [1e3 * math.dist(a["seeds"][s], b["seeds"][s]) for s in common],
        "error": standard_error([b["blocks"][k] - a["blocks"][k] for k in keys]),
    }


def summary(runs):
    kind = {name: name.rsplit("_", 1) for name, _ in runs}
    if any(len(k) != 2 for k in kind.values()):
        print("compare_cost_control: --summary needs every run named KIND_BED", file=sys.stderr)
        return 2
    groups = {}
    for (na, a), (nb, b) in itertools.combinations(runs, 2):
        (ka, ba), (kb, bb) = kind[na], kind[nb]
        if ka == kb and ba != bb:
            groups.setdefault("%s, different beds" % ka, []).append(compare(a, b))
        elif ka != kb and ba == bb:
            groups.setdefault("%s - %s, same bed" % (ka, kb), []).append(compare(a, b))
    print("| pairs | n | draught \\|diff\\| mean / largest (N) | draught diff, mean (N) | "
          "a pair's draught SE (N) | floor depth \\|diff\\| mean / largest (mm) | "
          "seeds apart, mean / largest pair mean (mm) |")
    print("|---|---|---|---|---|---|---|")
    for name, pairs in groups.items():
        n = len(pairs)
        d = [p["draught"] for p in pairs]
        f = [1e3 * abs(p["furrow"]) for p in pairs if p["furrow"] is not None]
        apart = [sum(p["apart"]) / len(p["apart"]) for p in pairs if p["apart"]]
        signed = "%+.2f (SE %.2f)" % (sum(d) / n, standard_error(d)) \
            if name.endswith("same bed") else "-"
        print("| %s | %d | %.2f / %.2f | %s | %.2f | %s | %s |" % (
            name, n, sum(abs(x) for x in d) / n, max(abs(x) for x in d), signed,
            sum(p["error"] for p in pairs) / n,
            "%.1f / %.1f" % (sum(f) / len(f), max(f)) if f else "-",
            "%.1f / %.1f" % (sum(apart) / len(apart), max(apart)) if apart else "-"))
    return 0


def main(argv):
    entry = 0.3
    if argv[:1] == ["--entry"]:
        entry, argv = float(argv[1]), argv[2:]
    brief = argv[:1] == ["--summary"]
    if brief:
        argv = argv[1:]
    if len(argv) < 2 or not all("=" in a for a in argv):
        print(__doc__)
        return 2
    runs = [(a.split("=", 1)[0], load(a.split("=", 1)[1], entry)) for a in argv]
    if brief:
        return summary(runs)
    print("| run | draught mean (N) | spread (N) | mean's standard error (N) | share depth (mm) | "
          "furrow floor depth (mm) | furrow top width (mm) | "
          "press wheel spin, second half (rad/s) | seeds | wall time (s) | awake particle-steps |")
    print("|---|---|---|---|---|---|---|---|---|---|---|")
    for name, r in runs:
        print("| %s | %.1f | %.1f | %.1f | %.1f | %s | %s | %.2f | %d | %.0f | %.3g |" % (
            name, r["draught"][0], r["draught"][1], r["draught_error"], 1e3 * r["depth"],
            mm(r["furrow"]), mm(r["width"]), r["spin"], len(r["seeds"]), r["wall"], r["awake"]))
    print()
    print("| pair | draught (N) | share depth (mm) | furrow floor depth (mm) | seeds compared | "
          "seed final positions apart, mean (mm) | largest (mm) |")
    print("|---|---|---|---|---|---|---|")
    for (na, a), (nb, b) in itertools.combinations(runs, 2):
        c = compare(a, b)
        apart = c["apart"]
        print("| %s - %s | %+.1f | %+.2f | %s | %d | %.1f | %.1f |" % (
            na, nb, c["draught"], 1e3 * c["depth"],
            "%+.1f" % (1e3 * c["furrow"]) if c["furrow"] is not None else "-", len(apart),
            sum(apart) / len(apart) if apart else float("nan"),
            max(apart) if apart else float("nan")))
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))

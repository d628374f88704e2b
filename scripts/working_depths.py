#!/usr/bin/python3
"""How deep each contact body works in coupled runs: per step the lowest point of the body's
mesh (its STL vertices moved by the body's pose in coupling.csv; polygonal rims sit within a
chord's sagitta, under 0.2 mm for the planter's discs), reported as depth below the original
soil surface (z = 0), mean and spread over the steps in which the body has travelled at least
--entry metres (default 0.2; its lowest point's x) past the bin's front face (where the share tip started, plus the
20 mm lead of the sowing scenarios). With joints.csv (coupled_run.hpp) the largest gap of
every loop joint over the run. Markdown on stdout.
    /usr/bin/python3 scripts/working_depths.py [--entry M] [--package-root DIR] NAME=RUN_DIR ..."""
import csv
import os
import re
import struct
import sys

import numpy as np

LEAD = 0.02  # m, share tip before the bin's front face at the start (config/scenarios/*.yaml)


def stl_vertices(path):
    with open(path, "rb") as f:
        data = f.read()
    count = struct.unpack_from("<I", data, 80)[0]
    tris = np.frombuffer(data, dtype=np.dtype([("n", "<f4", 3), ("v", "<f4", (3, 3)),
                                               ("a", "<u2")]), count=count, offset=84)
    return np.unique(tris["v"].reshape(-1, 3).astype(float), axis=0)


def meshes(run, root):
    urdf = open(os.path.join(run, "inputs", "robot_description.urdf")).read()
    out = {}
    for name, body in re.findall(r'<link name="([^"]+)">(.*?)</link>', urdf, re.S):
        m = re.search(r'<visual>.*?<mesh filename="([^"]+)"', body, re.S)
        if m:
            out[name] = stl_vertices(m.group(1).replace("package://virtual_planter", root))
    return out


def rotation(w, x, y, z):
    return np.array([[1 - 2 * (y * y + z * z), 2 * (x * y - w * z), 2 * (x * z + w * y)],
                     [2 * (x * y + w * z), 1 - 2 * (x * x + z * z), 2 * (y * z - w * x)],
                     [2 * (x * z - w * y), 2 * (y * z + w * x), 1 - 2 * (x * x + y * y)]])


def load(run, root, entry):
    verts = meshes(run, root)
    depths = {}
    front = None
    with open(os.path.join(run, "coupling.csv")) as f:
        for r in csv.DictReader(f):
            body = r["body"]
            if body not in verts:
                continue
            p = np.array([float(r[k]) for k in ("x", "y", "z")])
            if front is None and body == "furrower":
                front = p[0] + LEAD  # the share tip (furrower origin) starts LEAD before it
            world = verts[body] @ rotation(*(float(r[k]) for k in ("qw", "qx", "qy", "qz"))).T + p
            low = world[:, 2].argmin()
            if front is None or world[low, 0] < front + entry:
                continue
            depths.setdefault(body, []).append(-world[low, 2])
    gaps = {}
    path = os.path.join(run, "joints.csv")
    if os.path.exists(path):
        with open(path) as f:
            for r in csv.DictReader(f):
                for k, v in r.items():
                    if k.endswith(".gap"):
                        gaps[k[:-4]] = max(gaps.get(k[:-4], 0.0), float(v))
    return depths, gaps


def main(argv):
    entry, root = 0.2, os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
    while argv[:1] and argv[0].startswith("--"):
        if argv[0] == "--entry":
            entry = float(argv[1])
        elif argv[0] == "--package-root":
            root = argv[1]
        else:
            print(__doc__)
            return 2
        argv = argv[2:]
    if not argv or not all("=" in a for a in argv):
        print(__doc__)
        return 2
    print("| run | body | steps | working depth, mean (mm) | spread (mm) |")
    print("|---|---|---|---|---|")
    loops = []
    for a in argv:
        name, run = a.split("=", 1)
        depths, gaps = load(run, root, entry)
        for body, d in depths.items():
            print("| %s | %s | %d | %.1f | %.1f |" % (name, body, len(d), 1e3 * np.mean(d),
                                                     1e3 * np.std(d)))
        loops += [(name, j, g) for j, g in gaps.items()]
    if loops:
        print()
        print("| run | loop joint | largest pin gap over the run (m) |")
        print("|---|---|---|")
        for name, j, g in loops:
            print("| %s | %s | %.2e |" % (name, j, g))
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))

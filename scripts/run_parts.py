"""The machine's parts in a sowing run folder (sowing.launch or vp_couple): what each contact body
did in the soil, from the coupling record (coupling.csv: every body's pose, velocity and DEM
wrench per coupling step, world frame) and the body's mesh (the STL that
inputs/robot_description.urdf names for the link's visual, in the link frame).

- Working depth: the body's lowest point (its mesh vertices moved by the pose) below the original
  soil surface z = 0, in m; polygonal rims sit within a chord's sagitta of it (under 0.2 mm for
  the planter's discs).
- In the soil: a body's steps count once its lowest point has passed `entry` metres (the
  reports' 0.2 m) beyond the bin's front face x = 0 (dem/soil_bed.hpp: the bin spans x from 0 to
  its length), so that each part is judged on its own travel through the bin, not the machine's.
- Load F_z (N, the soil pushing up) and draught -F_x (N, the soil pushing back) of those steps.
- Rolling: omega_y r / v_x, the rim speed over the travel speed (1: rolling; below 1: skidding),
  with r the wheel's largest vertex distance from its axle (the link's y axis), from
  `after` seconds past its first touch of the soil (F_z > 0; the spin-up) to the run's end.

Imported by vp_report, working_depths.py and press_wheel.py (scripts/ is not a package)."""
import csv
import math
import os
import re
import struct

import numpy as np


def stl_vertices(path):
    """The distinct vertices (n x 3, m) of a binary STL."""
    with open(path, "rb") as f:
        data = f.read()
    count = struct.unpack_from("<I", data, 80)[0]
    tris = np.frombuffer(data, dtype=np.dtype([("n", "<f4", 3), ("v", "<f4", (3, 3)),
                                               ("a", "<u2")]), count=count, offset=84)
    return np.unique(tris["v"].reshape(-1, 3).astype(float), axis=0)


def link_meshes(run, root):
    """{link: its mesh's vertices in the link frame} for every link of the run's URDF with a
    visual mesh; package://virtual_planter/ paths resolve under `root` (the package)."""
    with open(os.path.join(run, "inputs", "robot_description.urdf")) as f:
        urdf = f.read()
    out = {}
    for name, body in re.findall(r'<link name="([^"]+)">(.*?)</link>', urdf, re.S):
        m = re.search(r'<visual>.*?<mesh filename="([^"]+)"', body, re.S)
        if m:
            out[name] = stl_vertices(m.group(1).replace("package://virtual_planter", root))
    return out


def rotation(w, x, y, z):
    """The rotation matrix of the unit quaternion (w, x, y, z)."""
    return np.array([[1 - 2 * (y * y + z * z), 2 * (x * y - w * z), 2 * (x * z + w * y)],
                     [2 * (x * y + w * z), 1 - 2 * (x * x + z * z), 2 * (y * z - w * x)],
                     [2 * (x * z - w * y), 2 * (y * z + w * x), 1 - 2 * (x * x + y * y)]])


def wheel_radius(vertices):
    """A wheel's radius (m): its vertices' largest distance from the link's y axis."""
    return float(np.sqrt(vertices[:, 0] ** 2 + vertices[:, 2] ** 2).max())


def records(run):
    """{body: its rows of the run's coupling.csv (dicts of strings), in time order}, the bodies
    in the record's order."""
    out = {}
    with open(os.path.join(run, "coupling.csv")) as f:
        for r in csv.DictReader(f):
            out.setdefault(r["body"], []).append(r)
    return out


def in_the_soil(rows, meshes, entry):
    """{body: [(row, working depth (m))]} of the rows ({body: rows}, as records gives) in which
    the body's lowest point lies at least `entry` metres past the bin's front face."""
    out = {}
    for body, body_rows in rows.items():
        if body not in meshes:
            continue
        for r in body_rows:
            p = np.array([float(r[k]) for k in ("x", "y", "z")])
            q = (float(r[k]) for k in ("qw", "qx", "qy", "qz"))
            world = meshes[body] @ rotation(*q).T + p
            low = world[:, 2].argmin()
            if world[low, 0] >= entry:
                out.setdefault(body, []).append((r, -world[low, 2]))
    return out


def on_the_soil(rows, after):
    """(the time the wheel first touches the soil, None if never; its rows from `after` s later
    on)."""
    touch = next((float(r["time"]) for r in rows if float(r["fz"]) > 0.0), None)
    return touch, [r for r in rows if touch is not None and float(r["time"]) >= touch + after]


def rim_speed_ratio(row, radius):
    """omega_y r / v_x of a coupling.csv row (1: rolling; below 1: skidding)."""
    return float(row["wy"]) * radius / float(row["vx"])


def stats(values):
    """(mean, population SD) of a non-empty list."""
    m = sum(values) / len(values)
    return m, math.sqrt(sum((v - m) ** 2 for v in values) / len(values))

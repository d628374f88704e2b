#!/usr/bin/python3
"""rostest: vp_sweep on test/ros/sweep_tiny.yaml, speeds 1.11 and 1.47 m/s x shapes horse_tooth
and wedge: four run folders, comparison.csv with the design's header and four rows whose numbers
are those of each run's own metrics.json, comparison.json and the plots; started again after one
run's outputs are removed (as a run killed midway leaves no metrics.json), it runs only that one
and leaves the three complete runs untouched."""
import csv
import json
import math
import os
import subprocess
import tempfile
import unittest

import rospkg
import rostest
from vp_launch_support import workspace_program

PKG = rospkg.RosPack().get_path("virtual_planter")
HEADER = ("speed,shape,seeds,cover_dx,cover_dy,cover_dz,compact_dx,compact_dy,compact_dz,"
          "spacing_mean,spacing_sd,spacing_cv,multiples,misses,quality_of_feed,precision")
RUNS = ["1.11_horse_tooth", "1.11_wedge", "1.47_horse_tooth", "1.47_wedge"]


def sweep(out, cache):
    return subprocess.run(
        [workspace_program("vp_sweep"), os.path.join(PKG, "test", "ros", "sweep_tiny.yaml"),
         "--speeds", "1.11,1.47", "--shapes", "horse_tooth,wedge", "--output", out, "cache:=" + cache],
        stdout=subprocess.PIPE, stderr=subprocess.STDOUT, universal_newlines=True, timeout=800)


def close(a, b):
    if b is None:
        return a == ""
    return math.isclose(float(a), b, rel_tol=1e-8, abs_tol=1e-15)


class Sweep(unittest.TestCase):
    @classmethod
    def setUpClass(cls):
        cls.dir = tempfile.mkdtemp(prefix="vp_sweep_")
        cls.out = os.path.join(cls.dir, "sweep")
        cls.cache = os.path.join(cls.dir, "beds")
        cls.first = sweep(cls.out, cls.cache)
        cls.times = {r: os.path.getmtime(os.path.join(cls.out, r, "metrics.json"))
                     for r in RUNS if os.path.isfile(os.path.join(cls.out, r, "metrics.json"))}
        cls.rows_before = open(os.path.join(cls.out, "comparison.csv")).read()
        os.remove(os.path.join(cls.out, "1.47_wedge", "metrics.json"))
        cls.second = sweep(cls.out, cls.cache)

    def test_four_runs_and_a_comparison_equal_to_their_metrics(self):
        self.assertEqual(self.first.returncode, 0, self.first.stdout[-3000:])
        self.assertEqual(sorted(self.times), RUNS)
        with open(os.path.join(self.out, "comparison.csv")) as f:
            lines = f.read().splitlines()
        self.assertEqual(lines[0], HEADER)
        rows = list(csv.DictReader(lines))
        self.assertEqual([(r["speed"], r["shape"]) for r in rows],
                         [("1.11", "horse_tooth"), ("1.11", "wedge"), ("1.47", "horse_tooth"),
                          ("1.47", "wedge")])
        for r in rows:
            with open(os.path.join(self.out, "%s_%s" % (r["speed"], r["shape"]),
                                   "metrics.json")) as f:
                m = json.load(f)
            print("%s %s: %s" % (r["speed"], r["shape"], dict(r)))
            # Two seeds at rest and covered by the end: spacing and covering figures exist.
            for col in ("spacing_mean", "multiples", "quality_of_feed", "cover_dx", "cover_dz"):
                self.assertNotEqual(r[col], "", col)
            self.assertEqual(int(r["seeds"]), m["seeds_complete"])
            every = [d for d in m["displacements"] if d["shape"] == "all"][0]
            for k, col in enumerate(("cover_dx", "cover_dy", "cover_dz")):
                self.assertTrue(close(r[col], every["cover"]["mean_abs"][k]), col)
            for k, col in enumerate(("compact_dx", "compact_dy", "compact_dz")):
                self.assertTrue(close(r[col], every["compaction"]["mean_abs"][k]), col)
            s = m["final_spacing"]
            for col, key in (("spacing_mean", "mean"), ("spacing_sd", "sd"), ("spacing_cv", "cv"),
                             ("multiples", "multiples"), ("misses", "misses"),
                             ("quality_of_feed", "quality_of_feed"), ("precision", "precision")):
                self.assertTrue(close(r[col], s[key]), col)
        with open(os.path.join(self.out, "comparison.json")) as f:
            self.assertEqual(len(json.load(f)["rows"]), 4)
        self.assertTrue(os.path.isfile(os.path.join(self.out, "comparison_spacing_cv.png")))

    def test_a_second_start_runs_only_what_is_missing(self):
        self.assertEqual(self.second.returncode, 0, self.second.stdout[-3000:])
        self.assertEqual(self.second.stdout.count("complete, skipped"), 3, self.second.stdout)
        for r in ("1.11_horse_tooth", "1.11_wedge", "1.47_horse_tooth"):
            self.assertEqual(os.path.getmtime(os.path.join(self.out, r, "metrics.json")),
                             self.times[r], r)
        self.assertTrue(os.path.isfile(os.path.join(self.out, "1.47_wedge", "metrics.json")))
        # The rerun run is the same run (deterministic): the same comparison.
        self.assertEqual(open(os.path.join(self.out, "comparison.csv")).read(), self.rows_before)


if __name__ == "__main__":
    rostest.rosrun("virtual_planter", "sweep", Sweep)

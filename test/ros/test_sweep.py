#!/usr/bin/python3
"""rostest: vp_sweep on test/ros/sweep_tiny.yaml, speeds 1.11 and 1.47 m/s x shapes horse_tooth
and wedge. Stopped (SIGTERM, as a user's kill or Ctrl-C) during its second run, it exits 130
naming that run, which is left incomplete (no metrics.json) with no node left running; started
again, it skips the first run (untouched) and runs the other three: four run folders,
comparison.csv with the design's header and four rows whose numbers are those of each run's own
metrics.json, comparison.json and the plots. (That a sweep started again runs only what is
missing and gives the same runs, on the other backend too, is test/ros/test_slurm.py's.)"""
import csv
import json
import math
import os
import signal
import subprocess
import time
import unittest

import rosnode
import rospkg
import rostest
from vp_launch_support import temp_dir, workspace_program

PKG = rospkg.RosPack().get_path("virtual_planter")
HEADER = ("speed,shape,seeds,cover_dx,cover_dy,cover_dz,compact_dx,compact_dy,compact_dz,"
          "spacing_mean,spacing_sd,spacing_cv,multiples,misses,quality_of_feed,precision")
RUNS = ["1.11_horse_tooth", "1.11_wedge", "1.47_horse_tooth", "1.47_wedge"]


def sweep_command(out, cache):
    return [workspace_program("vp_sweep"), os.path.join(PKG, "test", "ros", "sweep_tiny.yaml"),
            "--speeds", "1.11,1.47", "--shapes", "horse_tooth,wedge", "--output", out,
            "cache:=" + cache]


def sweep(out, cache):
    return subprocess.run(sweep_command(out, cache), stdout=subprocess.PIPE,
                          stderr=subprocess.STDOUT, universal_newlines=True, timeout=1500)


def stopped_in_second_run(out, cache):
    """Starts a sweep and sends it SIGTERM once its second run is coupling (coupling.csv)."""
    p = subprocess.Popen(sweep_command(out, cache), stdout=subprocess.PIPE,
                         stderr=subprocess.STDOUT, universal_newlines=True)
    second = os.path.join(out, RUNS[1], "coupling.csv")
    deadline = time.time() + 600
    while not os.path.isfile(second) and p.poll() is None and time.time() < deadline:
        time.sleep(0.2)
    time.sleep(2.0)
    p.send_signal(signal.SIGTERM)
    text, _ = p.communicate(timeout=120)
    return p.returncode, text


def nodes_running():
    """The run's nodes still registered with the test's master and answering."""
    return [n for n in rosnode.get_node_names()
            if n in ("/mbd_node", "/dem_node", "/metrics_node", "/robot_state_publisher")
            and rosnode.rosnode_ping(n, max_count=1)]


def close(a, b):
    if b is None:
        return a == ""
    return math.isclose(float(a), b, rel_tol=1e-8, abs_tol=1e-15)


class Sweep(unittest.TestCase):
    @classmethod
    def setUpClass(cls):
        cls.dir = temp_dir(cls, "vp_sweep_")
        cls.out = os.path.join(cls.dir, "sweep")
        cls.cache = os.path.join(cls.dir, "beds")
        cls.stopped_rc, cls.stopped_text = stopped_in_second_run(cls.out, cls.cache)
        time.sleep(1.0)
        cls.left_running = nodes_running()
        first = os.path.join(cls.out, RUNS[0], "metrics.json")
        cls.first_time = os.path.getmtime(first) if os.path.isfile(first) else None
        cls.second_incomplete = not os.path.isfile(os.path.join(cls.out, RUNS[1], "metrics.json"))
        cls.compared_after_stop = os.path.isfile(os.path.join(cls.out, "comparison.csv"))
        cls.resumed = sweep(cls.out, cls.cache)
        cls.times = {r: os.path.getmtime(os.path.join(cls.out, r, "metrics.json"))
                     for r in RUNS if os.path.isfile(os.path.join(cls.out, r, "metrics.json"))}

    def test_stopped_during_a_run_it_names_it_and_leaves_nothing_running(self):
        self.assertEqual(self.stopped_rc, 130, self.stopped_text[-3000:])
        self.assertIn("vp_sweep: interrupted during run 2 of 4", self.stopped_text)
        self.assertIn("1 of 4 runs complete are kept", self.stopped_text)
        self.assertTrue(self.second_incomplete, "the stopped run has a metrics.json")
        self.assertFalse(self.compared_after_stop, "a comparison written from a stopped sweep")
        self.assertEqual(self.left_running, [], "nodes left running after the stop")

    def test_started_again_it_skips_the_complete_run(self):
        self.assertEqual(self.resumed.returncode, 0, self.resumed.stdout[-3000:])
        self.assertEqual(self.resumed.stdout.count("complete, skipped"), 1, self.resumed.stdout)
        self.assertIn("run 1 of 4, %s: complete, skipped" % os.path.join(self.out, RUNS[0]),
                      self.resumed.stdout)
        self.assertEqual(self.times[RUNS[0]], self.first_time)

    def test_four_runs_and_a_comparison_equal_to_their_metrics(self):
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


if __name__ == "__main__":
    rostest.rosrun("virtual_planter", "sweep", Sweep)

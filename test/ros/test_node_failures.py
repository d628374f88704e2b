#!/usr/bin/python3
"""rostest: killing either coupling node mid-run makes the other exit non-zero, with a message
naming the topic whose publisher is gone, within its timeout; bad parameters stop a node at
start with a message naming the parameter, metrics_node too when the case has no seed meter
(test/ros/node_failures.test loads the plate case,
lengthened so that the kill falls mid-run)."""
import os
import signal
import subprocess
import time
import unittest

import roslib.packages
import rosgraph_msgs.msg
import rospy
import rostest
from vp_launch_support import temp_dir

STEP_TIMEOUT = 20.0  # s, ~step_timeout of both nodes


class NodeFailures(unittest.TestCase):
    def start(self, node, log, *extra, name=None):
        exe = roslib.packages.find_node("virtual_planter", node)[0]
        return subprocess.Popen(
            [exe, "__name:=" + (name or node),
             "_step_timeout:=%g" % STEP_TIMEOUT, "_startup_timeout:=120",
             "_output_dir:=" + self.out] + list(extra),
            stdout=log, stderr=subprocess.STDOUT)

    def failed_start(self, node, *extra):
        # Under another name: private parameters given on the command line stay on the
        # parameter server and would reach the next node of the same name.
        self.out = temp_dir(self, "vp_bad_param_")
        with open(os.path.join(self.out, node + ".log"), "w+") as log:
            rc = self.start(node, log, *extra, name=node + "_bad").wait(timeout=30)
            log.seek(0)
            return rc, log.read()

    def coupled_run(self, victim):
        self.out = temp_dir(self, "vp_node_failures_")
        logs = {n: open(os.path.join(self.out, n + ".log"), "w+") for n in ("mbd_node", "dem_node")}
        procs = {n: self.start(n, logs[n]) for n in logs}
        clock = []
        sub = rospy.Subscriber("/clock", rosgraph_msgs.msg.Clock,
                               lambda m: clock.append(m.clock.to_sec()))
        try:
            deadline = time.time() + 120
            while not (clock and clock[-1] > 0.02) and time.time() < deadline:
                self.assertIsNone(procs["mbd_node"].poll(), "mbd_node stopped before the kill")
                self.assertIsNone(procs["dem_node"].poll(), "dem_node stopped before the kill")
                time.sleep(0.05)
            self.assertTrue(clock and clock[-1] > 0.02, "the coupled run did not start")
            procs[victim].send_signal(signal.SIGKILL)
            procs[victim].wait()
            survivor = "dem_node" if victim == "mbd_node" else "mbd_node"
            t0 = time.time()
            try:
                rc = procs[survivor].wait(timeout=STEP_TIMEOUT + 15)
            except subprocess.TimeoutExpired:
                procs[survivor].kill()
                self.fail(survivor + " did not stop within its timeout after " + victim + " died")
            logs[survivor].seek(0)
            text = logs[survivor].read()
            return survivor, rc, time.time() - t0, text
        finally:
            sub.unregister()
            for p in procs.values():
                if p.poll() is None:
                    p.kill()
                    p.wait()
            for log in logs.values():
                log.close()

    def check(self, victim, topic):
        survivor, rc, waited, text = self.coupled_run(victim)
        self.assertNotEqual(rc, 0, survivor + " exited 0 after its peer died:\n" + text)
        self.assertIn(topic + ": the publisher is gone", text)
        self.assertLess(waited, STEP_TIMEOUT + 15)

    def test_a_missing_case_stops_mbd_node(self):
        rc, text = self.failed_start("mbd_node", "_case:=/nowhere")
        self.assertEqual(rc, 1, text)
        self.assertIn("parameter /nowhere holds no case", text)

    def test_a_bad_timeout_stops_dem_node(self):
        rc, text = self.failed_start("dem_node", "_step_timeout:=-1")
        self.assertEqual(rc, 1, text)
        self.assertIn("/dem_node_bad/step_timeout = -1", text)
        self.assertIn("must be in (0, 1e6]", text)

    def test_metrics_node_without_a_seed_meter_stops(self):
        rc, text = self.failed_start("metrics_node")  # the plate case has no seeds
        self.assertEqual(rc, 1, text)
        self.assertIn("/coupling/mbd/seed_meter: the case has no seed meter", text)

    def test_killing_dem_node_stops_mbd_node(self):
        self.check("dem_node", "/coupling/body_wrenches")

    def test_killing_mbd_node_stops_dem_node(self):
        self.check("mbd_node", "/coupling/body_states")


if __name__ == "__main__":
    rospy.init_node("test_node_failures")
    rostest.rosrun("virtual_planter", "node_failures", NodeFailures)

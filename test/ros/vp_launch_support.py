"""Helpers of the rostests that start runs with scripts/vp_launch (test_launch_conventions.py,
test_sowing.py; imported from the tests' own folder)."""
import os
import subprocess


def vp_launch_program():
    """bin/vp_launch of the first workspace on CMAKE_PREFIX_PATH (devel/bin or install/bin)."""
    for prefix in os.environ.get("CMAKE_PREFIX_PATH", "").split(":"):
        if os.access(os.path.join(prefix, "bin", "vp_launch"), os.X_OK):
            return os.path.join(prefix, "bin", "vp_launch")
    raise RuntimeError("no bin/vp_launch on CMAKE_PREFIX_PATH")


def vp_launch(*args, timeout=300):
    """Runs vp_launch; returns (exit status, stdout + stderr)."""
    p = subprocess.run([vp_launch_program()] + list(args),
                       stdout=subprocess.PIPE, stderr=subprocess.STDOUT, timeout=timeout,
                       universal_newlines=True)
    return p.returncode, p.stdout


def last_line(text):
    """The last non-blank line of a run's output."""
    return [l for l in text.splitlines() if l.strip()][-1]

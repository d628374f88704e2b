"""Helpers of the rostests in test/ros (imported from the tests' own folder): the programs of the
workspace (scripts/vp_launch and the rest of its bin/, the compiled tools of lib/), and the
tests' temporary folders."""
import os
import shutil
import subprocess
import tempfile


def temp_dir(case, prefix):
    """A new folder <system temp>/<prefix>XXXXXXXX, removed with all in it once `case` is done:
    a test (a TestCase: when the test ends) or a test class (a TestCase class: after its last
    test, or when its setUpClass fails). A test's runs leave nothing behind in /tmp."""
    path = tempfile.mkdtemp(prefix=prefix)
    cleanup = case.addClassCleanup if isinstance(case, type) else case.addCleanup
    cleanup(shutil.rmtree, path, ignore_errors=True)
    return path


def workspace_program(name):
    """bin/<name> of the first workspace on CMAKE_PREFIX_PATH (devel/bin or install/bin):
    vp_launch, vp_sweep, vp_report."""
    for prefix in os.environ.get("CMAKE_PREFIX_PATH", "").split(":"):
        if os.access(os.path.join(prefix, "bin", name), os.X_OK):
            return os.path.join(prefix, "bin", name)
    raise RuntimeError("no bin/%s on CMAKE_PREFIX_PATH" % name)


def package_program(name):
    """lib/virtual_planter/<name> of the first workspace on CMAKE_PREFIX_PATH: the compiled
    programs (vp_virtual_test, vp_doe, ...)."""
    for prefix in os.environ.get("CMAKE_PREFIX_PATH", "").split(":"):
        path = os.path.join(prefix, "lib", "virtual_planter", name)
        if os.access(path, os.X_OK):
            return path
    raise RuntimeError("no lib/virtual_planter/%s on CMAKE_PREFIX_PATH" % name)


def vp_launch_program():
    return workspace_program("vp_launch")


def vp_launch(*args, timeout=300, cwd=None):
    """Runs vp_launch (in the folder cwd, default this process's); returns (exit status, stdout +
    stderr)."""
    p = subprocess.run([vp_launch_program()] + list(args),
                       stdout=subprocess.PIPE, stderr=subprocess.STDOUT, timeout=timeout,
                       universal_newlines=True, cwd=cwd)
    return p.returncode, p.stdout


def last_line(text):
    """The last non-blank line of a run's output."""
    return [l for l in text.splitlines() if l.strip()][-1]

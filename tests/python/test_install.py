# SPDX-License-Identifier: Apache-2.0
"""Installed, not only built (issue 25 item 10): `cmake --install` into a temporary prefix
and the pip-installed package (.venv, from the clay_module fixture) each give a clay that
runs the demo's steps from there — animate, bake with a USD stage (the external clay-usd),
info, render (the image plugin), tet (the viewer plugin), farm's help — with no file of the
build tree and none of the source tree opened or run. The build tree is not deleted (other
tests run from it); strace records every file each run opens and every program it runs,
which proves more: nothing at all is read from there, not only that nothing needed is."""
import os
import re
import shutil
import subprocess
import sys
import tempfile
import unittest

from clay_support import CLAY, EXAMPLES, SRC, run

BUILD = os.path.dirname(os.path.dirname(os.path.realpath(CLAY)))
ROOT = os.path.realpath(SRC)
VENV_BIN = os.path.dirname(sys.executable)
VENV = os.path.dirname(VENV_BIN)
# strace -ff lines: openat(AT_FDCWD, "PATH", FLAGS) = FD; execve("PATH", ...) = 0.
OPENED = re.compile(r'^(?:openat\(AT_FDCWD, |execve\()"([^"]+)".*= (\d+)', re.M)


def opened_paths(log_dir):
    """Every path a traced run opened or executed successfully (strace -ff logs)."""
    paths = set()
    for name in os.listdir(log_dir):
        with open(os.path.join(log_dir, name)) as f:
            for m in OPENED.finditer(f.read()):
                paths.add(m.group(1))
    return paths


class Installed(unittest.TestCase):
    @classmethod
    def setUpClass(cls):
        cls.dir = tempfile.mkdtemp(prefix="clay-install-")
        cls.prefix = os.path.join(cls.dir, "prefix")
        run("cmake", "--install", BUILD, "--prefix", cls.prefix, check=True)
        # The inputs away from the source tree, as a user's own would be.
        cls.work = os.path.join(cls.dir, "work")
        os.makedirs(cls.work)
        for name in ("dancer.model", "dancer-jump-hair.anim"):
            shutil.copy(os.path.join(EXAMPLES, name), cls.work)

    @classmethod
    def tearDownClass(cls):
        shutil.rmtree(cls.dir, ignore_errors=True)

    def env(self):
        # No variable pointing anywhere: the tools' environment on PATH, the system after.
        env = {k: v for k, v in os.environ.items() if not k.startswith("CLAY")}
        env["PATH"] = VENV_BIN + ":/usr/bin:/bin"
        return env

    def traced(self, clay, tag, *args):
        """clay ARGS... under strace; returns the paths it (and its children) opened."""
        logs = os.path.join(self.dir, "strace-" + tag)
        os.makedirs(logs)
        done = subprocess.run(["strace", "-f", "-ff", "-qq", "-e", "trace=openat,execve",
                               "-o", os.path.join(logs, "log"), clay, *args],
                              capture_output=True, text=True, cwd=self.work, env=self.env(),
                              timeout=600)
        self.assertEqual(done.returncode, 0, f"clay {' '.join(args)}: {done.stderr}")
        return opened_paths(logs)

    def assert_nothing_from_the_trees(self, paths):
        for p in paths:
            real = os.path.realpath(os.path.join(self.work, p))
            self.assertFalse(real.startswith(BUILD + os.sep), f"opened {p} in the build tree")
            if real.startswith(ROOT + os.sep):
                # The Python environment is the package's install, wherever it lives.
                self.assertTrue(real.startswith(os.path.realpath(VENV) + os.sep),
                                f"opened {p} in the source tree")

    def demo_steps(self, clay, tag):
        steps = [
            ("animate", "dancer.model", "dancer-jump-hair.anim", "--frames", "0-2",
             "-o", f"{tag}.jsonl", "-q"),
            ("bake", "dancer.model", "--motion", f"{tag}.jsonl", "--voxel", "0.3",
             "-o", f"{tag}/dancer.####.vdb", "--usd", f"{tag}/dancer.usda", "-q"),
            ("info", f"{tag}/dancer.0001.vdb"),
            ("render", f"{tag}/dancer.0001.vdb", "--width", "64", "--height", "48",
             "-o", f"{tag}.png", "-q"),
            ("tet", "dancer.model", "--voxel", "0.4", "-o", f"{tag}.vtu", "-q"),
            ("farm", "--help"),
        ]
        paths = set()
        for k, args in enumerate(steps):
            paths |= self.traced(clay, f"{tag}-{k}", *args)
        for out in (f"{tag}/dancer.0002.vdb", f"{tag}/dancer.usda", f"{tag}.png", f"{tag}.vtu"):
            self.assertTrue(os.path.isfile(os.path.join(self.work, out)), out)
        self.assert_nothing_from_the_trees(paths)
        return {os.path.realpath(os.path.join(self.work, p)) for p in paths}

    def test_cmake_install_runs_from_its_prefix(self):
        clay = os.path.join(self.prefix, "bin", "clay")
        self.assertTrue(os.access(clay, os.X_OK))
        paths = self.demo_steps(clay, "prefix")
        plugins = os.path.realpath(os.path.join(self.prefix, "lib", "clay"))
        for plugin in ("libclay_image.so", "libclay_viewer.so"):
            self.assertIn(os.path.join(plugins, plugin), paths)
        # bake --usd found the clay-usd of the Python environment on PATH.
        self.assertIn(os.path.realpath(os.path.join(VENV_BIN, "clay-usd")), paths)

    def test_pip_install_gives_a_clay_beside_its_tools(self):
        clay = os.path.join(VENV_BIN, "clay")
        self.assertTrue(os.access(clay, os.X_OK), "pip install put no clay in the environment")
        paths = self.demo_steps(clay, "venv")
        plugins = os.path.realpath(os.path.join(VENV, "lib", "clay"))
        for plugin in ("libclay_image.so", "libclay_viewer.so"):
            self.assertIn(os.path.join(plugins, plugin), paths)


if __name__ == "__main__":
    unittest.main()

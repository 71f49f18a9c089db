# SPDX-License-Identifier: Apache-2.0
"""What clay loads at start: VTK and OpenImageIO live in plugins (libclay_viewer.so,
libclay_image.so) that only the commands drawing or writing images load, so `clay info`,
`clay field` and `clay --version` start without them (issue 23). Checked on the binary's
dynamic section (readelf) and by running a copy of clay with no plugin beside it."""
import os
import shutil
import subprocess

from clay_support import CLAY, Case, clay, example, run


def needed(path):
    out = run("readelf", "-d", path, check=True).stdout
    return [line.split("[")[1].split("]")[0] for line in out.splitlines() if "(NEEDED)" in line]


class Startup(Case):
    def test_clay_needs_neither_vtk_nor_openimageio(self):
        libraries = needed(CLAY)
        self.assertTrue(any(n.startswith("libopenvdb") for n in libraries), libraries)
        self.assertFalse([n for n in libraries if "vtk" in n.lower() or "OpenImageIO" in n],
                         libraries)

    def test_the_viewer_plugin_needs_vtk(self):
        plugin = os.path.join(os.path.dirname(CLAY), "libclay_viewer.so")
        self.assertTrue(any("vtk" in n.lower() for n in needed(plugin)))

    def test_without_its_plugins_clay_still_runs_what_needs_none(self):
        alone = os.path.join(self.dir, "clay")
        shutil.copy(CLAY, alone)
        env = {k: v for k, v in os.environ.items() if not k.startswith("CLAY")}
        env["LD_LIBRARY_PATH"] = ""
        version = run(alone, "--version", env=env, check=True)
        self.assertIn("VTK 9", version.stdout)
        run(alone, "info", example("collision-two.model"), env=env, check=True)
        out = os.path.join(self.dir, "s.png")
        r = run(alone, "slice", example("collision-two.model"), "--axis", "z", "--at", "0",
                "-o", out, env=dict(env, DISPLAY=os.environ.get("DISPLAY", ":0")))
        self.assertEqual(r.returncode, 3, r.stderr)
        self.assertIn("cannot load libclay_viewer.so", r.stderr)
        self.assertIn("set CLAY_PLUGIN_DIR", r.stderr)
        self.assertFalse(os.path.exists(out))
        # Given the plugins' directory, the same copy draws the slice.
        plugins = os.path.dirname(CLAY)
        r = subprocess.run([alone, "slice", example("collision-two.model"), "--axis", "z",
                            "--at", "0", "-o", out], capture_output=True, text=True,
                           env=dict(os.environ, CLAY_PLUGIN_DIR=plugins))
        self.assertEqual(r.returncode, 0, r.stderr)
        self.assertTrue(os.path.getsize(out) > 0)

    def test_version_lists_the_libraries(self):
        r = clay("--version", check=True)
        for name in ("OpenVDB", "Embree", "TetGen", "VTK"):
            self.assertIn(name, r.stdout)

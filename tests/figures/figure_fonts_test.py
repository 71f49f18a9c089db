# SPDX-License-Identifier: Apache-2.0
"""Every text the figure plots of examples/figures/ draw is at least plotting.MIN_TEXT_PX
(11) pixels high at the default panel, 640x480 (issue 26: "Readable at 640x480"), read
from the scripts' font sizes and plotting.py's rule rather than from the pictures: a font
size in points is points x DPI / 72 pixels.

Needs an interpreter with matplotlib and the `clay` module (the .venv's, as
figures_test.py's plots do); runs no figure script.
"""
import ast
import glob
import os
import re
import sys
import unittest

from clay_support import EXAMPLES, SRC

FIGURES_DIR = os.path.join(EXAMPLES, "figures")
os.environ["SIZE"] = "640x480"  # the default panel, the size the rule is for
sys.path.insert(0, FIGURES_DIR)

import matplotlib  # noqa: E402

matplotlib.use("Agg")
import plotting  # noqa: E402
import script_text  # noqa: E402
from matplotlib import font_manager  # noqa: E402

NAMED = ("small", "medium", "large", "larger", "x-large", "xx-large")  # none under "small"
# Font sizes that are not literals, and why they are large enough.
COMPUTED = {("script_text.py", "size"): "script_text.fit: never under plotting.min_points()"}
# The scripts script_text.py prints (Figs 3.5, 4.4, 4.12, 4.21, 4.24).
SCRIPTS = ("arm.model", "dancer.model", "stickleg.model", "dino.model", "dino-dance.anim")


def pixels(points):
    return points * plotting.DPI / 72


def font_sizes():
    """(script, line, value) of every fontsize= keyword in the figure scripts: the
    literal, or the name of the variable passed."""
    found = []
    for path in sorted(glob.glob(os.path.join(FIGURES_DIR, "*.py"))):
        with open(path) as f:
            tree = ast.parse(f.read(), path)
        for node in ast.walk(tree):
            if isinstance(node, ast.Call):
                for kw in node.keywords:
                    if kw.arg == "fontsize":
                        value = (kw.value.value if isinstance(kw.value, ast.Constant)
                                 else ast.unparse(kw.value))
                        found.append((os.path.basename(path), node.lineno, value))
    return found


class FontSizes(unittest.TestCase):
    def test_the_rule_is_eleven_pixels_at_640x480(self):
        self.assertEqual(plotting.MIN_TEXT_PX, 11)
        self.assertEqual(plotting.panel_size(), (640, 480))
        self.assertAlmostEqual(pixels(plotting.min_points()), 11)
        self.assertAlmostEqual(font_manager.font_scalings[plotting.SMALLEST],
                               plotting.SMALLEST_SCALE, places=3)

    def test_every_figure_size_gives_small_text_of_eleven_pixels(self):
        # A panel, a strip's half-size frames (Figs 3.26-3.28, 3.31's network) and rows of
        # panels side by side (chapter 2, Appendix B).
        for width, height, columns in ((640, 480, False), (320, 240, False),
                                       (1600, 240, True), (2560, 480, True)):
            with self.subTest(size=(width, height, columns)):
                small = plotting.base_points(width, height, columns) * plotting.SMALLEST_SCALE
                self.assertGreaterEqual(pixels(small), 11 - 1e-9)

    def test_matplotlib_default_sizes_are_not_under_small(self):
        plotting.figure(320, 240)
        for key in ("axes.titlesize", "axes.labelsize", "xtick.labelsize", "ytick.labelsize",
                    "legend.fontsize", "figure.titlesize", "legend.title_fontsize"):
            size = matplotlib.rcParams[key] or "medium"
            with self.subTest(key=key):
                points = font_manager.FontProperties(size=size).get_size_in_points()
                self.assertGreaterEqual(pixels(points), 11 - 1e-9, (key, size))

    def test_no_script_writes_a_smaller_font_size(self):
        sizes = font_sizes()
        self.assertGreater(len(sizes), 20)  # the parse found the scripts' sizes
        for script, line, value in sizes:
            with self.subTest(script=script, line=line, fontsize=value):
                if isinstance(value, str) and (script, value) in COMPUTED:
                    continue
                if isinstance(value, str):
                    self.assertIn(value, NAMED)
                else:
                    self.assertGreaterEqual(pixels(value), 11)

    def test_printed_scripts_are_not_shrunk_below_the_least_size(self):
        for name in SCRIPTS:
            text = " ".join(script_text.script_words(os.path.join(EXAMPLES, name)))
            size, spacing, wrapped = script_text.fit(text, 640, 480)
            with self.subTest(script=name):
                self.assertGreaterEqual(pixels(size), 11 - 1e-9)
                self.assertEqual(wrapped.split(), text.split())  # every word printed
                lines = wrapped.count("\n") + 1  # and within the panel's height
                self.assertLessEqual(lines * spacing * pixels(size), 0.97 * 480)

    def test_clay_slice_writes_no_text_under_eleven_pixels(self):
        # The cross-sections' own labels (VTK, viewer/slice_view.cpp): font sizes in pixels.
        with open(os.path.join(SRC, "viewer", "slice_view.cpp")) as f:
            source = f.read()
        sizes = [int(n) for n in re.findall(r"\btext\([^;]*?,\s*(\d+),", source)]
        axis = re.search(r"kAxisLabelPx = (\d+), kAxisTitlePx = (\d+);", source)
        self.assertIsNotNone(axis)
        sizes += [int(n) for n in axis.groups()]
        self.assertIn("UseFontSizeFromPropertyOn", source)  # the axes use those sizes
        self.assertGreaterEqual(len(sizes), 5)
        for size in sizes:
            self.assertGreaterEqual(size, 11)

    def test_the_shell_scripts_draw_no_text_of_their_own(self):
        # Their labels come from the plots above (or from clay's own pictures): no
        # oiiotool --text of a size this test cannot see.
        for path in glob.glob(os.path.join(FIGURES_DIR, "*.sh")):
            with self.subTest(script=os.path.basename(path)), open(path) as f:
                self.assertNotIn("--text", f.read())
        self.assertTrue(os.path.isdir(SRC))


if __name__ == "__main__":
    unittest.main()

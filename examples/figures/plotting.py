# SPDX-License-Identifier: Apache-2.0
"""Shared by the figure plots of examples/figures/*.py: a matplotlib figure of exactly one
panel's size (SIZE of make-all.sh), so that oiiotool can put plots beside Clay's renders
and slices, and the test can cut the panels out of the mosaic; and the motion cache
`clay animate` writes, for the plots drawn from it."""
import json
import os
import tempfile

import matplotlib

matplotlib.use("Agg")  # no display: the scripts run under xvfb-run or none at all
import matplotlib.pyplot as plt  # noqa: E402

import clay  # noqa: E402

DPI = 100
# Every text of a figure at the default SIZE, 640x480, is at least MIN_TEXT_PX pixels high
# (its font size in pixels, points x DPI / 72; issue 26). The scripts write no size smaller
# than SMALLEST ("small", 0.833 of font.size), or numbers below min_points().
MIN_TEXT_PX = 11
DEFAULT_PANEL = (640, 480)
SMALLEST = "small"
SMALLEST_SCALE = 0.833  # matplotlib's "small" against font.size


def panel_size():
    """(width, height) in pixels of one panel, from SIZE=WxH (the figure scripts' size)."""
    w, h = os.environ.get("SIZE", "640x480").split("x")
    return int(w), int(h)


def min_points():
    """The least font size in points a figure at this SIZE may use: MIN_TEXT_PX at the
    default panel, in proportion at other sizes (the test's 240x180 panels)."""
    pw, ph = panel_size()
    scale = min(pw / DEFAULT_PANEL[0], ph / DEFAULT_PANEL[1])
    return MIN_TEXT_PX * scale * 72 / DPI


def base_points(width, height, columns=False):
    """font.size in points of a figure WIDTH x HEIGHT pixels (COLUMNS: panels side by
    side, scaled by the height only): 10 points at a 640x480 panel, in proportion to the
    figure's size, but never so small that SMALLEST text is under min_points() (a strip's
    half-size panels keep full-size labels)."""
    scale = height / 480 if columns else min(width / 640, height / 480)
    return max(10 * scale, min_points() / SMALLEST_SCALE)


def figure(width=None, height=None, **subplots):
    """A figure of WIDTH x HEIGHT pixels (one panel by default) and its axes, with the
    font size of base_points."""
    pw, ph = panel_size()
    width, height = width or pw, height or ph
    scale = min(width / 640, height / 480) if "ncols" not in subplots else height / 480
    plt.rcParams.update({"font.size": base_points(width, height, "ncols" in subplots),
                         "lines.linewidth": max(0.8, 1.8 * scale)})
    fig, axes = plt.subplots(figsize=(width / DPI, height / DPI), dpi=DPI, **subplots)
    return fig, axes


def save(fig, path):
    """Writes the figure at exactly its pixel size (no bbox tightening, which would change
    it) with an opaque white background, like the renders' --background 1,1,1."""
    fig.savefig(path, dpi=DPI, facecolor="white")
    plt.close(fig)


def animate(model, anim, frames, **options):
    """The lines of the motion cache `clay animate` (the module's in-process command) writes
    for FRAMES, (A, B) or N, with its --set/--knob OPTIONS: the header (which lists the
    coherence connections) first, then one dict a frame (docs/motion-cache.md)."""
    with tempfile.TemporaryDirectory() as tmp:
        path = os.path.join(tmp, "motion.jsonl")
        clay.animate(model, anim, frames=frames, output=path, quiet=True, **options)
        with open(path) as f:
            return [json.loads(line) for line in f if line.strip()]


def primitive_index(scene, end):
    """The index into scene.primitives of a connection's end [component name, index]."""
    name, index = end
    return scene.components[scene.component_index(name)].first_primitive + index

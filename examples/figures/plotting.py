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


def panel_size():
    """(width, height) in pixels of one panel, from SIZE=WxH (the figure scripts' size)."""
    w, h = os.environ.get("SIZE", "640x480").split("x")
    return int(w), int(h)


def figure(width=None, height=None, **subplots):
    """A figure of WIDTH x HEIGHT pixels (one panel by default) and its axes. Fonts scale
    with the panel, so a 240x180 test panel still has readable (if crowded) labels."""
    pw, ph = panel_size()
    width, height = width or pw, height or ph
    scale = min(width / 640, height / 480) if "ncols" not in subplots else height / 480
    plt.rcParams.update({"font.size": max(4.0, 10 * scale), "lines.linewidth": max(0.8, 1.8 * scale)})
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

# SPDX-License-Identifier: Apache-2.0
"""The Dancer's ABC field on a NumPy grid, a slice of it plotted with matplotlib, then her
jump animated and baked from Python (docs/python.md walks through it).

Run from anywhere with the repository's environment: .venv/bin/python
examples/python/dancer_slice.py [OUTDIR]   (default out/python)."""

import logging
import os
import sys

import matplotlib

matplotlib.use("Agg")  # files only, no display needed
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402

import clay  # noqa: E402

EXAMPLES = os.path.join(os.path.dirname(os.path.abspath(__file__)), "..")
out = sys.argv[1] if len(sys.argv) > 1 else "out/python"
os.makedirs(out, exist_ok=True)

# 1. The model, and its field on the plane z = 0: one call for the whole grid.
dancer = clay.load_model(os.path.join(EXAMPLES, "dancer.model"))
(x0, y0, _), (x1, y1, _) = dancer.bounds
xs, ys = np.linspace(x0, x1, 300), np.linspace(y0, y1, 600)
X, Y = np.meshgrid(xs, ys)
points = np.stack([X, Y, np.zeros_like(X)], axis=-1).reshape(-1, 3)
values, components, gradients = dancer.field(points)
F = values.reshape(X.shape)
winner = components.reshape(X.shape)

# 2. The slice: the field, the isosurface's contour, and where each component wins.
fig, (left, right) = plt.subplots(1, 2, figsize=(9, 8), sharey=True)
image = left.imshow(F, origin="lower", extent=(x0, x1, y0, y1), cmap="magma")
left.contour(X, Y, F, levels=[dancer.iso], colors="white", linewidths=1)
left.set_title(f"ABC field at z = 0, isovalue {dancer.iso:g}")
fig.colorbar(image, ax=left, shrink=0.6)
# The Dancer is grey all over: colour the components by index instead (-1, none: white).
palette = np.vstack([plt.cm.tab20(np.arange(len(dancer.components)) % 20)[:, :3], [1, 1, 1]])
shade = np.where(F >= dancer.iso, 1.0, 0.45)[..., None]
right.imshow(palette[winner] * shade + (1 - shade), origin="lower", extent=(x0, x1, y0, y1))
right.contour(X, Y, winner, levels=np.arange(len(dancer.components)) + 0.5, colors="black",
              linewidths=0.4)
right.set_title("winning component (outside the surface: pale)")
for ax in (left, right):
    ax.set_xlabel("x")
left.set_ylabel("y")
fig.tight_layout()
fig.savefig(os.path.join(out, "dancer-field-slice.png"), dpi=80)
inside = np.count_nonzero(F >= dancer.iso)
print(f"{len(points)} points, {inside} inside the surface; "
      f"largest gradient {np.linalg.norm(gradients, axis=1).max():.3g}")

# 3. Animate her jump (Fig 4.11) and follow the head's first primitive.
jump = clay.Animation(dancer, os.path.join(EXAMPLES, "dancer-jump.anim"),
                      knobs={"squash_stretch": 0.3})
head = jump.scene(0).components[dancer.component_index("Dancer/head")].first_primitive
heights = [jump.scene(t).primitives.center[head][1] for t in jump.frames]
print(f"frames {jump.frames.start}-{jump.frames.stop - 1}: the head rises "
      f"{max(heights) - heights[0]:.2f} units")

# 4. Bake the same animation to .vdb frames with the CLI's own bake, and a USD stage.
logging.basicConfig(level=logging.INFO, format="%(message)s")  # progress: logger "clay"
clay.bake(os.path.join(EXAMPLES, "dancer.model"), anim=os.path.join(EXAMPLES, "dancer-jump.anim"),
          knob={"squash_stretch": 0.3}, voxel=0.5, frames=(0, 6),
          output=os.path.join(out, "frames", "dancer.####.vdb"),
          usd=os.path.join(out, "dancer.usda"))

# SPDX-License-Identifier: Apache-2.0
"""A limb in its local coordinate system (Fig 4.5, "Designing a limb in local coordinates:
the longitudinal axis is aligned with the Y-axis, the top of the limb lies at the origin
and its front is the negative Z-axis"): the limb's surface with the X, Y and Z axes drawn
through the origin, the front (-Z) marked.

MODEL is a model of the one limb, its component's script copied as it is, so that Clay
places it at its local coordinates (fig-4.05.sh cuts it out of the Dancer). The surface is
the mesh `clay mesh` extracts (in-process); it is drawn half transparent because
matplotlib's 3D axes do not hide lines behind surfaces, and the axes should show through.

  limb_axes.py MODEL OUT.png TITLE
"""
import math
import os
import sys
import tempfile

import numpy as np
from matplotlib.colors import LightSource

import clay
from plotting import figure, save


def mesh(model):
    """(vertices (N, 3), triangles (M, 3)) of the model's surface, from `clay mesh`'s OBJ."""
    with tempfile.TemporaryDirectory() as tmp:
        path = os.path.join(tmp, "limb.obj")
        clay.mesh(model, voxel=0.25, output=path, quiet=True)
        vertices, faces = [], []
        with open(path) as f:
            for line in f:
                word = line.split()
                if word and word[0] == "v":
                    vertices.append([float(v) for v in word[1:4]])
                elif word and word[0] == "f":
                    faces.append([int(v.split("/")[0]) - 1 for v in word[1:4]])
    return np.array(vertices), np.array(faces)


def main(argv):
    if len(argv) != 3:
        sys.exit(__doc__)
    model, out, title = argv
    vertices, faces = mesh(model)
    fig = figure()[0]
    fig.clf()
    ax = fig.add_subplot(projection="3d")
    ax.set_position([-0.25, -0.3, 1.5, 1.5])  # 3D axes leave wide margins of their own
    ax.set_axis_off()
    # The limb's Y is up: matplotlib's vertical axis is its third, so (X, Y, Z) is drawn
    # at (X, Z, Y). Seen from the front-right and a little above, the front (-Z) facing
    # the reader's left.
    ax.view_init(elev=15, azim=-35)
    x, y, z = vertices[:, 0], vertices[:, 1], vertices[:, 2]
    ax.plot_trisurf(x, z, y, triangles=faces, color="0.75", alpha=0.55, linewidth=0,
                    shade=True, lightsource=LightSource(azdeg=300, altdeg=45))
    lo, hi = vertices.min(axis=0), vertices.max(axis=0)
    reach = 1.25 * np.abs(np.concatenate([lo, hi])).max()
    for axis, colour, name in ((0, "tab:red", "X"), (1, "tab:green", "Y"), (2, "tab:blue", "Z")):
        end = np.zeros(3)
        end[axis] = reach
        ax.plot([-end[0], end[0]], [-end[2], end[2]], [-end[1], end[1]], color=colour,
                lw=1.0, ls=":")
        ax.quiver(0, 0, 0, end[0], end[2], end[1], color=colour, lw=1.2,
                  arrow_length_ratio=0.08)
        ax.text(end[0] * 1.05, end[2] * 1.05, end[1] * 1.05, name, color=colour,
                fontsize="small")
    ax.text(0, -reach * 1.05, 0, "-Z front", color="tab:blue", fontsize="small", ha="right")
    ax.scatter([0], [0], [0], color="k", s=8, depthshade=False)
    for setter in (ax.set_xlim, ax.set_ylim, ax.set_zlim):
        setter(-reach, reach)
    ax.set_box_aspect((1, 1, 1))
    fig.text(0.03, 0.95, title, va="top")
    save(fig, out)


if __name__ == "__main__":
    main(sys.argv[1:])

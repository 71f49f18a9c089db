# SPDX-License-Identifier: Apache-2.0
"""A model's coherence connection network (Fig 3.33, "A model of Tripod with a connection
network"): each primitive at rest as a ball of its radius in isolation-ish size, numbered
in model order (the p0..p6 of the Tripod's motion table), each connection a line between
the two primitives it keeps within its distance range.

The connections are the ones Clay makes: the header of the motion cache that `clay
animate` writes (one frame, in-process through the `clay` module), and the primitives'
rest positions are the model's as `clay.load_model` places them.

  network.py MODEL ANIM OUT.png VIEW_X,VIEW_Y,VIEW_Z

VIEW is the direction the camera looks along, z up (as `clay render --view ... --up
0,0,1`), so the diagram can stand beside the render from the same side.
"""
import math
import sys

import clay
from plotting import animate, figure, primitive_index, save

def network(model, anim):
    """(scene, [(i, j, r_min, r_max)]) with i, j indices into scene.primitives."""
    scene = clay.load_model(model)
    header = animate(model, anim, (0, 0))[0]
    return scene, [(primitive_index(scene, c["a"]), primitive_index(scene, c["b"]),
                    c["r_min"], c["r_max"]) for c in header.get("connections", [])]

def main(argv):
    if len(argv) != 4:
        sys.exit(__doc__)
    model, anim, out, view = argv
    vx, vy, vz = (float(v) for v in view.split(","))
    scene, connections = network(model, anim)
    prims = scene.primitives
    centres = prims.center
    owner = prims.component

    fig = figure()[0]
    fig.clf()
    ax = fig.add_subplot(projection="3d")
    ax.set_position([-0.05, -0.05, 1.1, 1.05])  # 3D axes leave wide margins of their own
    # The camera looks along VIEW, so it sits on the opposite side of the subject.
    ax.view_init(elev=math.degrees(math.atan2(-vz, math.hypot(vx, vy))),
                 azim=math.degrees(math.atan2(-vy, -vx)))
    for i, j, r_min, r_max in connections:
        (x0, y0, z0), (x1, y1, z1) = centres[i], centres[j]
        ax.plot([x0, x1], [y0, y1], [z0, z1], color="k", lw=1.2)
    colours = [scene.components[c].colour for c in owner]
    # Marker areas in points², growing with each primitive's radius of influence and with
    # the panel (600 points² for the largest at 640x480).
    sizes = 600 * (prims.radius / prims.radius.max()) ** 2 * (fig.get_figheight() / 4.8) ** 2
    ax.scatter(centres[:, 0], centres[:, 1], centres[:, 2], s=sizes, c=colours,
               edgecolors="k", depthshade=False, alpha=0.85)
    for n, (x, y, z) in enumerate(centres):
        ax.text(x, y, z + 0.35, f"p{n}", fontsize="small", ha="center")
    lo, hi = centres.min(axis=0) - 0.8, centres.max(axis=0) + 0.8
    span = (hi - lo).max() / 2
    mid = (lo + hi) / 2
    for setter, m in zip((ax.set_xlim, ax.set_ylim, ax.set_zlim), mid):
        setter(m - span, m + span)
    ax.set_box_aspect((1, 1, 1))
    ax.set_xlabel("x")
    ax.set_ylabel("y")
    ax.set_zlabel("z")
    ax.set_title(f"{len(connections)} connections, {len(centres)} primitives", y=0.95)
    save(fig, out)

if __name__ == "__main__":
    main(sys.argv[1:])

"""A model's appearance graph (thesis 3.2.1, Fig 3.5): links as boxes, joints as circles,
each at the middle of its component's primitives in the plane z = 0 as Clay places them, so
the graph lies over the model's shape; an edge for each pair of components that blend.

The graph is read from Clay (Scene.to_json, as `clay info --json` prints it): the
components with their joint flags, and the blendable pairs. With the default blending
properties (3.3) a joint blends with exactly the links it joins, so those pairs are the
graph's edges; a model with extra `blendable` lines would show them as edges too.

  graph.py MODEL OUT.png
"""
import sys

import numpy as np

import clay
from plotting import figure, panel_size, save


def main(argv):
    if len(argv) != 2:
        sys.exit(__doc__)
    scene = clay.load_model(argv[0])
    info = scene.to_json()
    comps = [c for o in info["objects"] for c in o["components"]]
    where = {c["name"]: np.mean([p["center"][:2] for p in c["primitives"]], axis=0)
             for c in comps}
    fig, ax = figure()
    ax.set_position([0.02, 0.02, 0.96, 0.96])
    for a, b in info["blendable"]:
        (x0, y0), (x1, y1) = where[a], where[b]
        ax.plot([x0, x1], [y0, y1], color="k", lw=1.2, zorder=1)
    for c in comps:
        x, y = where[c["name"]]
        box = dict(boxstyle="circle,pad=0.4" if c["joint"] else "round,pad=0.4",
                   fc="white" if c["joint"] else "0.88", ec="k")
        ax.text(x, y, c["name"].split("/")[-1], ha="center", va="center", bbox=box,
                fontsize="small", zorder=2)
    pts = np.array(list(where.values()))
    lo, hi = pts.min(axis=0), pts.max(axis=0)
    w, h = panel_size()
    mid, half = (lo + hi) / 2, max((hi - lo)[0] / 2, (hi - lo)[1] / 2 * w / h) * 1.3 + 1
    ax.set_xlim(mid[0] - half, mid[0] + half)
    ax.set_ylim(mid[1] - half * h / w, mid[1] + half * h / w)
    ax.axis("off")
    ax.plot([], [], "s", color="0.88", mec="k", label="link")
    ax.plot([], [], "o", color="white", mec="k", label="joint")
    ax.legend(loc="upper right", fontsize="small")
    save(fig, argv[1])


if __name__ == "__main__":
    main(sys.argv[1:])

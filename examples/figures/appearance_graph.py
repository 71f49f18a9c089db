# SPDX-License-Identifier: Apache-2.0
"""A model's appearance graph (3.2.1; Fig 4.20, "... the designed appearance graph"): its
links as boxes and its joints as dots, each joint joined to the links it lies between,
laid out where the model places them (seen from the side, z drawn obliquely so that a
left limb stands beside its right one).

Everything comes from the model as Clay loads it, `Scene.to_json()` (`clay info --json`):
the components and whether each is a joint, their world primitives, and the blending
properties. The joint's lines are its blendable pairs with links: by default a joint
blends only with its links (3.3.1), which is the appearance graph itself; a model that
makes a joint unblendable with one of its links would lose that line here.

  appearance_graph.py MODEL OUT.png
"""
import sys

import clay
from plotting import figure, save

OBLIQUE = (0.45, 0.3)  # where a unit of z goes in the drawing's (x, y)


def graph(model):
    """({name: (x, y, is_joint)}, [(joint, link)]) from the model's scene description."""
    scene = clay.load_model(model).to_json()
    nodes = {}
    for obj in scene["objects"]:
        for c in obj["components"]:
            centres = [p["center"] for p in c["primitives"]]
            x, y, z = (sum(v[i] for v in centres) / len(centres) for i in range(3))
            nodes[c["name"]] = (x + OBLIQUE[0] * z, y + OBLIQUE[1] * z, c["joint"])
    edges = [(a, b) if nodes[a][2] else (b, a) for a, b in scene["blendable"]
             if nodes[a][2] != nodes[b][2]]
    return nodes, edges


def main(argv):
    if len(argv) != 2:
        sys.exit(__doc__)
    nodes, edges = graph(argv[0])
    fig, ax = figure()
    ax.set_position([0.01, 0.01, 0.98, 0.98])
    ax.set_axis_off()
    ax.set_aspect("equal")
    for joint, link in edges:
        (x0, y0, _), (x1, y1, _) = nodes[joint], nodes[link]
        ax.plot([x0, x1], [y0, y1], color="k", lw=2, zorder=1)
    for name, (x, y, joint) in nodes.items():
        label = name.split("/", 1)[1]
        if joint:
            ax.plot(x, y, "o", color="k", ms=7, zorder=2)
            ax.annotate(label, (x, y), xytext=(2, 2), textcoords="offset points",
                        fontsize="small", color="0.35", zorder=3)
        else:
            ax.text(x, y, label, ha="center", va="center", fontsize="small", zorder=3,
                    bbox=dict(boxstyle="round,pad=0.45", fc="wheat", ec="k", lw=1))
    xs = [x for x, _, _ in nodes.values()]
    ys = [y for _, y, _ in nodes.values()]
    # Margins for the labels, in proportion to the graph's size (a 3-node arm or a Dino).
    pad = 0.12 * max(max(xs) - min(xs), max(ys) - min(ys)) + 0.5
    ax.set_xlim(min(xs) - pad, max(xs) + pad)
    ax.set_ylim(min(ys) - pad, max(ys) + pad)
    joints = sum(j for _, _, j in nodes.values())
    ax.set_title(f"{len(nodes) - joints} links, {joints} joints", fontsize="small", y=0.93)
    save(fig, argv[1])


if __name__ == "__main__":
    main(sys.argv[1:])

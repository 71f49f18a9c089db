# SPDX-License-Identifier: Apache-2.0
"""Fig 3.3's pictures of a model with no structure (examples/dali.model): a) its primitives
as spheres, lighter for positive strengths and darker for negative, each of radius
proportional to its radius of influence; b), c) the same primitives moved closer together
or further apart (scaled about their centre), which `clay render` then shows losing the
model's appearance by unwanted blending and by coherence loss.

The primitives are Clay's (scene.primitives, world coordinates); the moved models keep
every radius, strength and potential and are written back as modelling scripts.

  dali.py spheres MODEL OUT.png      a), seen from the front (looking along -z)
  dali.py scaled MODEL K OUT.model   every centre c moved to m + K (c - m), m their mean
"""
import sys

import numpy as np
from matplotlib.patches import Circle

import clay
from plotting import figure, panel_size, save

SCALE = 0.45  # sphere radius / radius of influence: the spheres stay apart enough to read


def spheres(scene, out):
    p = scene.primitives
    fig, ax = figure()
    ax.set_position([0, 0, 1, 1])
    for i in np.argsort(p.center[:, 2]):  # back to front
        (x, y, _), positive = p.center[i], p.strength[i] > 0
        ax.add_patch(Circle((x, y), SCALE * p.radius[i], fc="0.85" if positive else "0.3",
                            ec="k", lw=0.6))
    r = SCALE * p.radius[:, None]
    (x0, y0, _), (x1, y1, _) = (p.center - r).min(axis=0), (p.center + r).max(axis=0)
    w, h = panel_size()
    cx, cy = (x0 + x1) / 2, (y0 + y1) / 2
    half = max(x1 - x0, (y1 - y0) * w / h) / 2 * 1.08
    ax.set_xlim(cx - half, cx + half)
    ax.set_ylim(cy - half * h / w, cy + half * h / w)
    ax.axis("off")
    save(fig, out)


def scaled(scene, k, out):
    p = scene.primitives
    m = p.center.mean(axis=0)
    lines = [f"iso {scene.iso!r}", "object Moved colour Grey", "  component clay"]
    for i in range(len(p)):
        c = m + k * (p.center[i] - m)
        lines.append("    point ({!r},{!r},{!r}) {} {!r} {!r}".format(
            *c, p.potential[i], p.radius[i], p.strength[i]))
    with open(out, "w") as f:
        f.write("\n".join(lines + ["end", ""]))


def main(argv):
    if len(argv) == 3 and argv[0] == "spheres":
        spheres(clay.load_model(argv[1]), argv[2])
    elif len(argv) == 4 and argv[0] == "scaled":
        scaled(clay.load_model(argv[1]), float(argv[2]), argv[3])
    else:
        sys.exit(__doc__)


if __name__ == "__main__":
    main(sys.argv[1:])

# SPDX-License-Identifier: Apache-2.0
"""Fig 4.16, "Knob control of animation parameters": the squash_stretch knob k in [-1, 1]
against the component firmness it gives (thesis 4.10: the quadratic through (-1, p_max),
(0, p_init), (1, p_min) for a parameter that decreases as the quality increases), for a
few initial values p_init, as Clay applies it.

The values are Clay's, not re-typed: for each k, `clay animate` (the module's in-process
command) runs the Tripod for one frame with --knob squash_stretch=k, and the firmness is
read back from the connection ranges the motion cache's header lists. Clay sets a
connection's range from the distance d at rest and the firmness (anim/distance_constraint):
r_min = f_min d and r_max = d_max + f_max (d - d_max), where d_max, the longest distance
the two primitives stay joined at, is r_max at f_max = 0, i.e. at k = 1.

  knob_curves.py MODEL ANIM OUT_PREFIX    writes OUT_PREFIX-fmin.png, OUT_PREFIX-fmax.png
"""
import sys

import numpy as np

import clay
from plotting import animate, figure, primitive_index, save

KS = np.linspace(-1.0, 1.0, 21)
# Initial firmness values (p_init) to draw, with the other value of the pair held fixed:
# the Tripod's own 0.9 / 0.8 among them.
F_MIN_INITS = (0.9, 0.6, 0.3)
F_MAX_INITS = (0.8, 0.5, 0.2)
COLOURS = ("tab:blue", "tab:green", "tab:red")


def connection(model, anim, firmness, k):
    """(r_min, r_max, d) of the cache's first connection for `firmness f_min f_max` and
    squash_stretch = k; d is its primitives' distance in the rest model."""
    header = animate(model, anim, (0, 0), set=[f"firmness {firmness[0]} {firmness[1]}"],
                     knob={"squash_stretch": k})[0]
    c = header["connections"][0]
    scene = clay.load_model(model)
    a, b = (scene.primitives.center[primitive_index(scene, end)] for end in (c["a"], c["b"]))
    return c["r_min"], c["r_max"], float(np.linalg.norm(a - b))


def curves(model, anim, which, inits, fixed):
    """{p_init: [firmness at each k]} of f_min (which = 0) or f_max (which = 1)."""
    out = {}
    for p in inits:
        firmness = (p, fixed) if which == 0 else (fixed, p)
        ranges = [connection(model, anim, firmness, k) for k in KS]
        if which == 0:
            out[p] = [r_min / d for r_min, _, d in ranges]
        else:
            d_max = ranges[-1][1]  # k = 1: f_max = 0, so r_max = d_max
            out[p] = [(r_max - d_max) / (d - d_max) for _, r_max, d in ranges]
    return out


def plot(values, name, out):
    fig, ax = figure()
    for (p, ys), colour in zip(values.items(), COLOURS):
        ax.plot(KS, ys, color=colour, marker="o", markersize=2.5, label=f"{name}, p_init = {p:g}")
        ax.plot([0], [p], "o", color=colour, markersize=6, mfc="none")
    ax.set_xlim(-1.05, 1.05)
    ax.set_ylim(-0.03, 1.03)
    ax.set_xlabel("knob squash_stretch, k")
    ax.set_ylabel(f"component firmness {name}")
    ax.set_title(f"Knob control of {name} (limits [0, 1])")
    ax.grid(True, color="0.92")
    ax.legend(fontsize="small")
    fig.tight_layout()
    save(fig, out)
    print(out)


def main(argv):
    if len(argv) != 3:
        sys.exit(__doc__)
    model, anim, prefix = argv
    plot(curves(model, anim, 0, F_MIN_INITS, 0.5), "f_min", f"{prefix}-fmin.png")
    plot(curves(model, anim, 1, F_MAX_INITS, 0.9), "f_max", f"{prefix}-fmax.png")


if __name__ == "__main__":
    main(sys.argv[1:])

# SPDX-License-Identifier: Apache-2.0
"""The potential curves of thesis 2.3.1: potential value against distance from a point
generator, evaluated by Clay itself (the `clay` module's Scene.field on a model of one
point primitive, R = 1, s = 1, along a ray), not by re-typing the formulas.

  potentials.py curve POTENTIAL OUT.png   one curve (the left half of Figs 2.3-2.5)
  potentials.py compare OUT.png           every potential of Clay in one plot (Fig 2.6)
  potentials.py segment POTENTIAL OUT.png a line segment generator's field against the
                                          distance from it (the left half of Fig 2.10)

The panel size is SIZE=WxH (as for the other figure scripts).
"""
import os
import sys
import tempfile

import numpy as np

import clay
from plotting import figure, save

# Clay's four potentials (docs/modelling-language.md), as the thesis names them. POV, the
# thesis's default (3.2.1), is not among 2.3.1's pioneers, so Fig 2.6 draws it dashed.
NAMES = {"Blinn": "Blinn", "Nishimura": "Nishimura et al.", "Wyvill": "Wyvill et al.",
         "POV": "POV (Clay's default)"}
# Fig 2.6's order from the bottom up; each curve keeps one colour in every plot.
COLOURS = {"Blinn": "tab:blue", "Nishimura": "tab:green", "Wyvill": "tab:red", "POV": "0.45"}
R_MAX = 1.25  # past the radius of influence (R = 1), to show where each curve stops


def curve(potential):
    """(r, f(r)) of one point generator with the potential at R = 1, s = 1: Clay's field
    of a one-primitive model along the +x axis. With one component there is no blending or
    collision term, so the field is the potential itself."""
    with tempfile.TemporaryDirectory() as tmp:
        path = os.path.join(tmp, f"{potential}.model")
        with open(path, "w") as f:
            f.write(f"iso 0.5\nobject One\n  component c\n    point (0,0,0) {potential} 1 1\nend\n")
        scene = clay.load_model(path)
    r = np.linspace(0.0, R_MAX, 501)
    points = np.stack([r, np.zeros_like(r), np.zeros_like(r)], axis=1)
    values, _, _ = scene.field(points)
    return r, values


def axes_style(ax):
    ax.set_xlim(0, R_MAX)
    ax.set_ylim(-0.02, 1.05)
    ax.set_xlabel("distance r (R = 1)")
    ax.set_ylabel("potential f(r)")
    ax.axvline(1.0, color="0.8", lw=0.8, zorder=0)
    ax.grid(True, color="0.92")


def plot_one(potential, out):
    fig, ax = figure()
    r, f = curve(potential)
    ax.plot(r, f, color=COLOURS[potential])
    axes_style(ax)
    ax.set_title(f"{NAMES[potential]}'s potential, s = 1, R = 1"
                 + (", k = 12" if potential == "Blinn" else ""))
    fig.tight_layout()
    save(fig, out)


def plot_all(out):
    fig, ax = figure()
    for potential in ("Blinn", "Nishimura", "Wyvill", "POV"):
        r, f = curve(potential)
        ax.plot(r, f, color=COLOURS[potential], label=NAMES[potential],
                ls="--" if potential == "POV" else "-")
    axes_style(ax)
    ax.set_title("Potential functions, s = 1, R = 1")
    ax.legend()
    fig.tight_layout()
    save(fig, out)


def plot_segment(potential, out):
    """Fig 2.10's field of a distance: a segment (0,0,0)-(2,0,0), R = 1, s = 1, sampled by
    Clay across its middle and along its axis past its end. The two rays give one curve,
    the potential of the distance to the segment, which is what the figure shows."""
    with tempfile.TemporaryDirectory() as tmp:
        path = os.path.join(tmp, "segment.model")
        with open(path, "w") as f:
            f.write(f"iso 0.5\nobject One\n  component c\n"
                    f"    segment (0,0,0) (2,0,0) {potential} 1 1\nend\n")
        scene = clay.load_model(path)
    r = np.linspace(0.0, R_MAX, 501)
    zero = np.zeros_like(r)
    across = scene.field(np.stack([np.full_like(r, 1.0), r, zero], axis=1))[0]
    along = scene.field(np.stack([2.0 + r, zero, zero], axis=1))[0]
    fig, ax = figure()
    ax.plot(r, across, color=COLOURS[potential], label="across the middle")
    ax.plot(r, along, "k:", label="along the axis, past the end")
    axes_style(ax)
    ax.set_xlabel("distance r from the segment (R = 1)")
    ax.set_title(f"A line segment's field: {NAMES[potential]}'s potential of r")
    ax.legend()
    fig.tight_layout()
    save(fig, out)


def main(argv):
    if len(argv) == 3 and argv[0] == "curve" and argv[1] in NAMES:
        plot_one(argv[1], argv[2])
    elif len(argv) == 3 and argv[0] == "segment" and argv[1] in NAMES:
        plot_segment(argv[1], argv[2])
    elif len(argv) == 2 and argv[0] == "compare":
        plot_all(argv[1])
    else:
        sys.exit(__doc__)


if __name__ == "__main__":
    main(sys.argv[1:])

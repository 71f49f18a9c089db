# SPDX-License-Identifier: Apache-2.0
"""Figs 2.7-2.9 and 2.11: the other authors' potentials and distances that thesis 2.3.1
compares, plotted from their published formulas (as 2.3.1 gives them) beside Clay's
Wyvill et al. potential (Clay's own values, potentials.py), which Clay has and they are
compared to. The helpers here are shared by chapter2_shapes.py and chapter2_blends.py.

  chapter2.py FIGURE OUT.png   FIGURE one of 2.7 2.8 2.9 2.11

The panel size is SIZE=WxH (as for the other figure scripts); a figure of N panels is
N panels wide.
"""
import math
import sys

import numpy as np
import potentials
from plotting import figure, panel_size, save

ISOVALUES = (0.2, 0.3, 0.4, 0.5, 0.6, 0.7, 0.8)  # "from the outside inwards"
CLAY_LABEL = "Clay's Wyvill et al. (R = 1)"


def panels(n):
    """A figure of N panels side by side, each SIZE, and its N axes."""
    w, h = panel_size()
    fig, axes = figure(width=n * w, height=h, ncols=n)
    return fig, list(np.atleast_1d(axes))


def finish(fig, out, top=1.0):
    """Lays the figure out (below TOP, a fraction of its height, to leave room for a
    suptitle) and saves it."""
    fig.tight_layout(rect=(0, 0, 1, top))
    save(fig, out)


def clay_wyvill(r):
    """Clay's Wyvill et al. potential (R = 1, s = 1) at distances R: its field of one point
    primitive along a ray (potentials.curve), interpolated; 0 past the ray's end."""
    rs, fs = potentials.curve("Wyvill")
    return np.interp(np.asarray(r, dtype=float), rs, fs, right=0.0)


def grid(xlim, ylim, n=None):
    """(X, Y) of a sampling grid over XLIM x YLIM, about two samples a panel pixel."""
    w, _ = panel_size()
    n = n or 2 * w
    m = int(round(n * (ylim[1] - ylim[0]) / (xlim[1] - xlim[0])))
    return np.meshgrid(np.linspace(*xlim, n), np.linspace(*ylim, m))


def field_map(ax, x, y, field, levels, title, thick=0.5):
    """The field shaded (blue 0 to red 1, like `clay slice --field`) with black contours
    at LEVELS, the contour THICK drawn heavier."""
    extent = (x.min(), x.max(), y.min(), y.max())
    ax.imshow(np.clip(field, 0, 1), origin="lower", extent=extent, cmap="jet", vmin=0, vmax=1)
    for level in levels:
        ax.contour(x, y, field, levels=[level], colors="k",
                   linewidths=2.0 if math.isclose(level, thick) else 0.7)
    ax.set_aspect("equal")
    ax.set_xlabel("x")
    ax.set_ylabel("y")
    ax.set_title(title)


# The potentials of 2.3.1 as functions of r / R (R = 1 throughout).
def bezier(t, b=(1, 1, 1, 0, 0, 0)):
    """Kacic-Alesic and Wyvill's Bernstein-Bezier potential, n = len(B) - 1: the caption's
    b_1 = b_2 = b_3 = 1, b_4 = b_5 = b_6 = 0 are the six control values counted from 1."""
    n = len(b) - 1
    t = np.clip(t, 0, 1)
    return sum(bi * math.comb(n, i) * t**i * (1 - t) ** (n - i) for i, bi in enumerate(b))


def arctangent(t, c1=100.0, c2=0.5):
    """0.5 - arctan(c1 (r/R - c2)) / pi: a near step at r = c2 R, never quite 0."""
    return 0.5 - np.arctan(c1 * (t - c2)) / np.pi


def blanc_schlick(t, p=1.0):
    """Blanc and Schlick's piecewise rational potential of r (r in units of R)."""
    r2 = np.asarray(t, dtype=float) ** 2
    inner = 1 - (3 * r2) ** 2 / (p + (4.5 - 4 * p) * r2)
    outer = (1 - r2) ** 2 / (0.75 - p + (1.5 + 4 * p) * r2)
    return np.where(r2 < 0.25, inner, np.where(r2 < 1, outer, 0.0))


POTENTIALS = {  # figure: (potential, its name and parameters, the caption's isovalues)
    "2.7": (bezier, "Bezier, n = 5, R = 1", ISOVALUES),
    "2.8": (arctangent, "arctangent, R = 1, c1 = 100, c2 = 1/2",
            (0.2, 0.3, 0.5, 0.7, 0.9, 0.95, 0.99)),
    "2.9": (blanc_schlick, "Blanc and Schlick, p = 1", ISOVALUES),
}


def curve_panel(ax, potential, name):
    """The POTENTIAL (of r / R) against r beside Clay's Wyvill et al. potential."""
    r = np.linspace(0, 1.25, 801)
    ax.plot(r, potential(r), color="tab:purple", label=name.split(",")[0])
    ax.plot(r, clay_wyvill(r), "--", color="0.45", label=CLAY_LABEL)
    potentials.axes_style(ax)
    ax.set_title(f"{name[0].upper()}{name[1:]}")
    ax.legend(loc="upper right")


def two_points(potential, levels, ax, title):
    """Two point generators 1 apart (R = 1), their potentials summed, with contours."""
    x, y = grid((-1.5, 1.5), (-1.125, 1.125))
    field = potential(np.hypot(x + 0.5, y)) + potential(np.hypot(x - 0.5, y))
    field_map(ax, x, y, field, levels, title)


def potential_figure(number, out):
    """Figs 2.7-2.9: the curve (left) and two generators' isosurfaces (right)."""
    potential, name, levels = POTENTIALS[number]
    fig, (left, right) = panels(2)
    curve_panel(left, potential, name)
    two_points(potential, levels, right,
               "Two generators 1 apart: " + ", ".join(f"{v:g}" for v in levels))
    finish(fig, out)


def clover(u, v, m=0.25, direction=(1.0, 0.0)):
    """Blanc and Schlick's clover distance in the plane z = 0 (R = 1): t^2 over
    m + (1 - m)(2 cos^2 theta - 1)^2, theta the angle between the direction D and CP (the
    OCR's cos theta = s^2 / t^2 read as cos^2 theta, s = D . CP)."""
    t2 = u**2 + v**2
    s = u * direction[0] + v * direction[1]
    cos2 = np.divide(s**2, t2, out=np.ones_like(t2), where=t2 > 0)
    return np.sqrt(t2 / (m + (1 - m) * (2 * cos2 - 1) ** 2))


def distances_figure(out):
    """Fig 2.11: one point generator, Blanc and Schlick's potential (p = 1) of the
    Euclidean distance and of the clover distance (m = 0.25, D along x)."""
    fig, (left, right) = panels(2)
    x, y = grid((-1.2, 1.2), (-0.9, 0.9))
    field_map(left, x, y, blanc_schlick(np.hypot(x, y)), ISOVALUES, "Euclidean distance")
    field_map(right, x, y, blanc_schlick(clover(x, y)), ISOVALUES,
              "Clover distance, m = 0.25, D = (1, 0, 0)")
    finish(fig, out)


def dispatch(figures, argv, usage):
    """Makes figure argv[0] (a key of `figures`: a function of the output path) into argv[1];
    exits with `usage` otherwise. The chapter-2 scripts' command line."""
    if len(argv) == 2 and argv[0] in figures:
        figures[argv[0]](argv[1])
    else:
        sys.exit(usage)


def main(argv):
    if len(argv) == 2 and argv[0] in POTENTIALS:
        potential_figure(argv[0], argv[1])
    elif len(argv) == 2 and argv[0] == "2.11":
        distances_figure(argv[1])
    else:
        sys.exit(__doc__)


if __name__ == "__main__":
    main(sys.argv[1:])

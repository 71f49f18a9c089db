# SPDX-License-Identifier: Apache-2.0
"""Figs 2.21-2.22: procedural blending at a branching (Bloomenthal) and smoothing before
blending (McPheeters), plotted from thesis 2.4.4's description beside Clay's own blend
of the same generators (the sum within a component, evaluated by Clay).

  chapter2_branching.py FIGURE OUT.png   FIGURE one of 2.21 2.22
"""
import math
import sys

import numpy as np
from chapter2 import clay_wyvill, dispatch, finish, grid, panels
from chapter2_blends import clay_field
from matplotlib.patches import Circle

ISO = 0.5
LENGTH, REACH = 1.5, 0.6  # each branch's length and R of its primitive (units)


def closest_on_segment(px, py, ax, ay, bx, by):
    """The point of segment AB closest to each P (arrays)."""
    dx, dy = bx - ax, by - ay
    t = np.clip(((px - ax) * dx + (py - ay) * dy) / (dx * dx + dy * dy + 1e-300), 0, 1)
    return ax + t * dx, ay + t * dy


def branches(angle):
    """The two branches from the origin, ANGLE (degrees) apart, symmetric about +y."""
    half = math.radians(angle) / 2
    return [(LENGTH * math.sin(s * half), LENGTH * math.cos(s * half)) for s in (-1, 1)]


def procedural_distance(x, y, angle):
    """The text's procedure: P1, P2 the points of the two branches closest to P; the
    distance from P to the skeleton is its distance to the segment P1 P2, the base of the
    triangle O P1 P2."""
    (ax, ay), (bx, by) = branches(angle)
    p1 = closest_on_segment(x, y, 0.0, 0.0, ax, ay)
    p2 = closest_on_segment(x, y, 0.0, 0.0, bx, by)
    q = closest_on_segment(x, y, *p1, *p2)
    return np.hypot(x - q[0], y - q[1])


def branching_panel(ax, angle):
    """The procedural field's surface at a branching of ANGLE degrees, and Clay's sum."""
    x, y = grid((-1.6, 1.6), (-0.6, 1.8))
    field = clay_wyvill(procedural_distance(x, y, angle) / REACH)
    ax.contourf(x, y, field, levels=[ISO, 2], colors=["0.8"])
    ax.contour(x, y, field, levels=[ISO], colors="k", linewidths=2)
    (bx1, by1), (bx2, by2) = branches(angle)
    clay_sum = clay_field([f"segment (0,0,0) ({bx1},{by1},0) Wyvill {REACH} 1",
                           f"segment (0,0,0) ({bx2},{by2},0) Wyvill {REACH} 1"], x, y)
    ax.contour(x, y, clay_sum, levels=[ISO], colors="tab:red", linewidths=1.5, linestyles="--")
    ax.plot([bx1, 0, bx2], [by1, 0, by2], "b-", lw=1.5)
    ax.set_aspect("equal", adjustable="datalim")
    ax.set_title(f"branches {angle}° apart")
    ax.set_xlabel("x")
    ax.set_ylabel("y")


def construction_panel(ax, angle=70, p=(0.25, 0.8)):
    """The triangle O P1 P2 for one point P and the distance taken."""
    (bx1, by1), (bx2, by2) = branches(angle)
    px, py = np.array([p[0]]), np.array([p[1]])
    p1 = [float(c[0]) for c in closest_on_segment(px, py, 0.0, 0.0, bx1, by1)]
    p2 = [float(c[0]) for c in closest_on_segment(px, py, 0.0, 0.0, bx2, by2)]
    q = [float(c[0]) for c in closest_on_segment(px, py, *p1, *p2)]
    ax.fill([0, p1[0], p2[0]], [0, p1[1], p2[1]], color="tab:orange", alpha=0.35)
    ax.plot([bx1, 0, bx2], [by1, 0, by2], "b-", lw=2, label="branches (skeleton)")
    ax.plot([p1[0], p2[0]], [p1[1], p2[1]], "k-", lw=2, label="base P1 P2")
    ax.plot([p[0], p1[0]], [p[1], p1[1]], "k:", lw=1)
    ax.plot([p[0], p2[0]], [p[1], p2[1]], "k:", lw=1)
    ax.plot([p[0], q[0]], [p[1], q[1]], "r-", lw=2, label="distance from P")
    for name, (u, v) in (("O", (0, 0)), ("P", p), ("P1", p1), ("P2", p2)):
        ax.plot(u, v, "ko", ms=4)
        ax.annotate(name, (u, v), xytext=(5, -12), textcoords="offset points")
    ax.set_aspect("equal", adjustable="datalim")
    ax.set_xlim(-1.3, 1.3)
    ax.set_ylim(-0.3, 1.6)
    ax.set_title("P1, P2: the branches' points closest to P")
    ax.legend(loc="lower right")


def branching_figure(out):
    """Fig 2.21: the construction, then branchings at 120 and 60 degrees."""
    fig, (left, middle, right) = panels(3)
    construction_panel(left)
    branching_panel(middle, 120)
    branching_panel(right, 60)
    fig.suptitle("Procedural blending (black, shaded; Wyvill et al.'s potential, "
                 f"R = {REACH:g}, of the distance to P1 P2) and Clay's sum (red dashed)")
    finish(fig, out, top=0.92)


def algebraic_sphere(r):
    """An implicitly defined sphere as a potential: 1 - r^2 inside r < 1, 0 outside,
    whose slope jumps from -2 to 0 at r = 1."""
    return np.where(r < 1, 1 - r**2, 0.0)


def smooth(v):
    """McPheeters' f_smooth(v) = 7/4 v^3 - 3/4 v^4: 0 and 1 at 0 and 1, flat at 0."""
    return 1.75 * v**3 - 0.75 * v**4


def summed_panel(ax, potential, title, apart=1.3):
    """Two generators APART units apart, their POTENTIALs summed, the surface at ISO."""
    x, y = grid((-1.6, 1.6), (-1.2, 1.2))
    field = potential(np.hypot(x + apart / 2, y)) + potential(np.hypot(x - apart / 2, y))
    ax.contourf(x, y, field, levels=[ISO, 10], colors=["0.8"])
    ax.contour(x, y, field, levels=[ISO], colors="k", linewidths=2)
    for s in (-1, 1):  # the edges of the areas of influence, where the slope jumps
        ax.add_patch(Circle(
            (s * apart / 2, 0), 1, fill=False, ls=":", color="0.4"))
    ax.set_aspect("equal", adjustable="datalim")
    ax.set_title(title)
    ax.set_xlabel("x")
    ax.set_ylabel("y")


def smoothing_figure(out):
    """Fig 2.22: the potentials, then the summed spheres before and after f_smooth."""
    fig, (curves, before, after) = panels(3)
    r = np.linspace(0, 1.25, 501)
    curves.plot(r, algebraic_sphere(r), color="tab:blue", label="f = 1 - r² (r < 1)")
    curves.plot(r, smooth(algebraic_sphere(r)), color="tab:green", label="f_smooth(f)")
    curves.plot(r, clay_wyvill(r), "--", color="0.45", label="Clay's Wyvill et al.")
    curves.set_xlabel("distance r (R = 1)")
    curves.set_ylabel("potential")
    curves.set_title("The potentials")
    curves.grid(True, color="0.92")
    curves.legend()
    summed_panel(before, algebraic_sphere, "Σ before smoothing: creases")
    summed_panel(after, lambda d: smooth(algebraic_sphere(d)), "Σ after smoothing")
    fig.suptitle("Two spheres 1.3 apart blended by summation, iso 0.5 (dotted: R = 1)")
    finish(fig, out, top=0.92)


FIGURES = {"2.21": branching_figure, "2.22": smoothing_figure}


if __name__ == "__main__":
    dispatch(FIGURES, sys.argv[1:], __doc__)

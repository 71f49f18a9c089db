# SPDX-License-Identifier: Apache-2.0
"""Figs 2.12-2.15: the algebraic primitives of thesis 2.3.2, plotted from the formulas
2.3.2 gives (none is a Clay primitive; Fig 2.13's field is Clay's Wyvill et al. potential
of the distance scaled by the superellipse, chapter2.clay_wyvill).

  chapter2_shapes.py FIGURE OUT.png   FIGURE one of 2.12 2.13 2.14 2.15
"""
import math
import sys

import numpy as np
from chapter2 import ISOVALUES, clay_wyvill, dispatch, field_map, finish, grid, panels

HEIN = (0.3, 0.7, 1, 2, math.pi, 100)  # Fig 2.12's exponents, from the centre out


def superellipse(w, a=1.0, b=1.0, n=2001):
    """Points of |x/a|^w + |y/b|^w = 1, the superellipse of exponent W."""
    t = np.linspace(0, 2 * np.pi, n)
    c, s = np.cos(t), np.sin(t)
    return (a * np.sign(c) * np.abs(c) ** (2 / w), b * np.sign(s) * np.abs(s) ** (2 / w))


def hein_figure(out):
    """Fig 2.12: the superellipses of HEIN's exponents."""
    fig, (ax,) = panels(1)
    for i, w in enumerate(HEIN):
        x, y = superellipse(w)
        ax.plot(x, y, color=f"C{i}", label="w = " + ("π" if w == math.pi else f"{w:g}"))
    ax.set_aspect("equal")
    ax.set_xlim(-1.15, 2.05)
    ax.set_ylim(-1.2, 1.2)
    ax.set_xlabel("x")
    ax.set_ylabel("y")
    ax.grid(True, color="0.92")
    ax.set_title("Superellipses |x|^w + |y|^w = 1")
    ax.legend(loc="center right")
    finish(fig, out)


def wyvill_superellipse(out, a=1.0, b=0.6, w=4.0):
    """Fig 2.13: Wyvill and Wyvill's superellipse. R(alpha), the distance along OP at
    which the field drops to zero, solves R^w cos^w(alpha) / a^w + R^w sin^w(alpha) / b^w
    = 1 (2D: beta = 90 degrees - alpha); the field at P is the potential of |OP| / R."""
    fig, (ax,) = panels(1)
    x, y = grid((-1.4, 1.4), (-1.05, 1.05))
    alpha = np.arctan2(y, x)
    reach = (np.abs(np.cos(alpha) / a) ** w + np.abs(np.sin(alpha) / b) ** w) ** (-1 / w)
    field_map(ax, x, y, clay_wyvill(np.hypot(x, y) / reach), ISOVALUES,
              f"Wyvill and Wyvill: a = {a:g}, b = {b:g}, w = {w:g}")
    sx, sy = superellipse(w, a, b)
    ax.plot(sx, sy, "w--", lw=1.2)
    angle = math.radians(35)
    q = (abs(math.cos(angle) / a) ** w + abs(math.sin(angle) / b) ** w) ** (-1 / w)
    p = 0.55 * q
    ax.plot([0, q * math.cos(angle)], [0, q * math.sin(angle)], "w-", lw=1.5)
    for name, d in (("O", 0.0), ("P", p), ("Q", q)):
        px, py = d * math.cos(angle), d * math.sin(angle)
        ax.plot(px, py, "wo", ms=5)
        ax.annotate(name, (px, py), xytext=(4, -14), textcoords="offset points",
                    color="white", fontweight="bold")
    ax.annotate("R = |OQ|: the field is 0 at Q", (q * math.cos(angle), q * math.sin(angle)),
                xytext=(0.35, 0.85), color="white")
    finish(fig, out)


def plane_section(w, n=600):
    """(U, V, g) over the plane x + y + z = 1 in orthonormal coordinates (U, V) about
    (1/3, 1/3, 1/3): g = |x|^w + |y|^w + |z|^w, the superellipsoid is g = 1."""
    e1 = np.array([1.0, -1.0, 0.0]) / math.sqrt(2)
    e2 = np.array([1.0, 1.0, -2.0]) / math.sqrt(6)
    u, v = np.meshgrid(np.linspace(-1.1, 1.1, n), np.linspace(-0.85, 0.85, n))
    pts = 1 / 3 + u[..., None] * e1 + v[..., None] * e2
    return u, v, (np.abs(pts) ** w).sum(axis=-1)


def hyperquadric_figure(out):
    """Fig 2.14: the octahedron |x| + |y| + |z| = 1 (w1 = w2 = w3 = 1) and the plane
    x + y + z = 1, whose section of it is a triangle (every |x_i| = x_i there), beside
    the sections of superellipsoids of larger w (a circle at w = 2), which no 2D
    superellipse can make."""
    fig = panels(2)[0]
    fig.clf()
    ax3 = fig.add_subplot(1, 2, 1, projection="3d")
    verts = np.array([[1, 0, 0], [-1, 0, 0], [0, 1, 0], [0, -1, 0], [0, 0, 1], [0, 0, -1]])
    edges = [(a, b) for a in range(6) for b in range(a + 1, 6) if a // 2 != b // 2]
    for a, b in edges:  # every pair of vertices not opposite
        ax3.plot(*zip(verts[a], verts[b], strict=True), color="0.3", lw=1)
    tri = np.array([[1, 0, 0], [0, 1, 0], [0, 0, 1], [1, 0, 0]])
    ax3.plot_trisurf(tri[:3, 0], tri[:3, 1], tri[:3, 2], color="tab:orange", alpha=0.9)
    s, t = np.meshgrid(np.linspace(-0.6, 1.6, 2), np.linspace(-0.6, 1.6, 2))
    ax3.plot_surface(s, t, 1 - s - t, color="tab:blue", alpha=0.15)
    ax3.plot(*tri.T, color="tab:red", lw=2)
    ax3.set_title("|x| + |y| + |z| = 1 and the plane x + y + z = 1")
    for name in "xyz":
        getattr(ax3, f"set_{name}label")(name)
        getattr(ax3, f"set_{name}lim")(-1, 1)
    ax = fig.add_subplot(1, 2, 2)
    for i, w in enumerate((1, 1.2, 1.5, 2)):
        u, v, g = plane_section(w)
        ax.contour(u, v, g, levels=[1], colors=[f"C{i + 3}" if w != 1 else "tab:red"],
                   linewidths=2)
        ax.plot([], [], color=f"C{i + 3}" if w != 1 else "tab:red", label=f"w = {w:g}")
    ax.set_aspect("equal")
    ax.set_xlabel("u (in the plane)")
    ax.set_ylabel("v (in the plane)")
    ax.set_title("Sections by x + y + z = 1")
    ax.legend(loc="upper right")
    finish(fig, out)


def frep_figure(out, a0=0.12, a1=0.6, a2=0.6):
    """Fig 2.15: Pasko et al.'s blending union of a square (the R-intersection, min, of
    four half-planes 1 - |x| >= 0, 1 - |y| >= 0) and a circle, f >= 0 inside:
    F = max(f1, f2) + a0 / (1 + (f1/a1)^2 + (f2/a2)^2), outside the primitives for
    a0 > 0 (dashed), inside for a0 < 0 (dotted); the displacement never vanishes, so the
    blend is global."""
    fig, (ax,) = panels(1)
    x, y = grid((-1.6, 2.4), (-2.0, 1.5))
    square = np.minimum(np.minimum(1 - x, 1 + x), np.minimum(1 - y, 1 + y))
    centre, rho = (1.1, 0.7), 0.7
    circle = (rho**2 - (x - centre[0]) ** 2 - (y - centre[1]) ** 2) / (2 * rho)
    union = np.maximum(square, circle)
    ax.contourf(x, y, union, levels=[0, 10], colors=["0.85"])
    ax.contour(x, y, square, levels=[0], colors="k", linewidths=1.0)
    ax.contour(x, y, circle, levels=[0], colors="k", linewidths=1.0)
    for sign, style, name in ((1, "--", "outside, a0 > 0"), (-1, ":", "inside, a0 < 0")):
        blend = union + sign * a0 / (1 + (square / a1) ** 2 + (circle / a2) ** 2)
        ax.contour(x, y, blend, levels=[0], colors="tab:red", linewidths=2, linestyles=style)
        ax.plot([], [], style, color="tab:red", lw=2, label=f"blend {name}")
    ax.plot([], [], "k-", lw=1, label="square and circle")
    ax.set_aspect("equal")
    ax.set_xlabel("x")
    ax.set_ylabel("y")
    ax.set_title(f"Blending union, |a0| = {a0:g}, a1 = a2 = {a1:g}")
    ax.legend(loc="lower right")
    finish(fig, out)


FIGURES = {"2.12": hein_figure, "2.13": wyvill_superellipse, "2.14": hyperquadric_figure,
           "2.15": frep_figure}


if __name__ == "__main__":
    dispatch(FIGURES, sys.argv[1:], __doc__)

# SPDX-License-Identifier: Apache-2.0
"""The plane diagrams of point primitives that introduce implicit surfaces: thesis Figs 2.1
(two heat sources), 2.2 (the basic elements) and Appendix B's Figs 1 (a surface around A
and B) and 2 (the grid: crosses where a primitive influences, boundary cells grey).

Everything drawn is Clay's: the field is the model's Scene.field on the plane z = 0, the
generators and radii of influence are scene.primitives; only the labels are added here.

  elements.py heat MODEL OUT.png       Fig 2.1: the field as temperature, the iso solid
  elements.py elements MODEL OUT.png   Fig 2.2: the diagram (left panel)
  elements.py profile MODEL OUT.png    Fig 2.2: the field function along the generators
  elements.py ab MODEL OUT.png         Appendix B Fig 1
  elements.py grid MODEL N OUT.png     Appendix B Fig 2, an N x N cell grid
"""
import os
import string
import sys
import tempfile

import numpy as np
from matplotlib.patches import Circle, Rectangle

import clay
from plotting import figure, panel_size, save


def plane(scene, n=None):
    """(X, Y, F) over the model's bounds at z = 0, widened to the panel's aspect so that
    circles stay round."""
    (x0, y0, _), (x1, y1, _) = scene.bounds
    w, h = panel_size()
    cx, cy = (x0 + x1) / 2, (y0 + y1) / 2
    half = max(x1 - x0, (y1 - y0) * w / h) / 2 * 1.05
    xs = np.linspace(cx - half, cx + half, n or w)
    ys = np.linspace(cy - half * h / w, cy + half * h / w, n or h)
    X, Y = np.meshgrid(xs, ys)
    points = np.stack([X.ravel(), Y.ravel(), np.zeros(X.size)], axis=1)
    return X, Y, scene.field(points)[0].reshape(X.shape)


def axes(fig, ax, X, Y):
    ax.set_position([0, 0, 1, 1])
    ax.set_xlim(X.min(), X.max())
    ax.set_ylim(Y.min(), Y.max())
    ax.set_aspect("equal")
    ax.axis("off")


def heat(scene, out):
    """Temperature: the field's values shaded, a few other isotherms thin and grey, the
    isosurface at the model's iso solid; the sources are the generators."""
    X, Y, F = plane(scene)
    fig, ax = figure()
    axes(fig, ax, X, Y)
    ax.contourf(X, Y, F, levels=np.linspace(1e-3, F.max(), 12), cmap="Reds", alpha=0.8)
    others = [v for v in (0.2, 0.35, 0.65, 0.8) if v != scene.iso and v < F.max()]
    ax.contour(X, Y, F, levels=others, colors="0.4", linewidths=0.6, linestyles="dashed")
    ax.contour(X, Y, F, levels=[scene.iso], colors="k")
    c = scene.primitives.center
    ax.plot(c[:, 0], c[:, 1], "k*", ms=8)
    ax.text(0.02, 0.96, f"solid: temperature {scene.iso:g}, dashed: other isotherms",
            transform=ax.transAxes, va="top", fontsize="small")
    save(fig, out)


def influence(ax, scene, labels=True):
    """Each generator as a dot and its area of influence as a grey circle."""
    prims = scene.primitives
    for i, ((x, y, _), r) in enumerate(zip(prims.center, prims.radius)):
        ax.add_patch(Circle((x, y), r, fill=False, color="0.55", lw=0.9))
        ax.plot(x, y, "ko", ms=3)
        if labels:
            ax.text(x, y - 0.12 * r, string.ascii_uppercase[i], ha="center", va="top")


def elements(scene, out):
    X, Y, F = plane(scene)
    fig, ax = figure()
    axes(fig, ax, X, Y)
    ax.contourf(X, Y, F, levels=[scene.iso, F.max() + 1], colors=["#e8d7b5"])
    ax.contour(X, Y, F, levels=[scene.iso], colors="k")
    influence(ax, scene, labels=False)
    (x, y, _), r = scene.primitives.center[0], scene.primitives.radius[0]
    ax.annotate("", (x - r * 0.7071, y + r * 0.7071), (x, y),
                arrowprops=dict(arrowstyle="->", color="0.3"))
    ax.text(x - r * 0.3, y + r * 0.45, "R", color="0.3")
    ax.annotate("generator", (x, y), (x - 0.2 * r, y - 0.55 * r), ha="center",
                arrowprops=dict(arrowstyle="->"))
    ax.text(x - 0.75 * r, y - 0.8 * r, "area of\ninfluence", color="0.3", ha="center")
    ax.text(X.mean(), Y.mean(), "isovolume", ha="center", va="center")
    top = Y[:, 0][np.flatnonzero((F >= scene.iso).any(axis=1)).max()]
    ax.annotate(f"isosurface F = {scene.iso:g}", (X.mean(), top), (X.mean(), Y.max() * 0.9),
                ha="center", arrowprops=dict(arrowstyle="->"))
    save(fig, out)


def profile(scene, out):
    """The field along the line through the first two generators: each primitive's field
    function alone (one-primitive models) and their sum, the model's field."""
    c = scene.primitives.center
    t = np.linspace(-0.6, 1.6, 600)
    line = c[0] + np.outer(t, c[1] - c[0])
    x = t * np.linalg.norm(c[1] - c[0])
    fig, ax = figure()
    ax.plot(x, scene.field(line)[0], "k", label="scalar field F")
    for i in range(2):
        ax.plot(x, alone(scene, i).field(line)[0], "--", lw=0.9,
                label=f"field function of generator {'AB'[i]}")
    ax.axhline(scene.iso, color="tab:red", lw=0.9)
    ax.text(x[0], scene.iso, " isovalue", color="tab:red", va="bottom")
    ax.set_xlabel("position along the generators")
    ax.set_ylabel("field value")
    ax.legend(loc="upper right", fontsize="small")
    fig.tight_layout()
    save(fig, out)


def alone(scene, i):
    """Clay's scene of primitive I alone (the scene's iso), for its own field function."""
    p = scene.primitives
    with tempfile.TemporaryDirectory() as tmp:
        path = os.path.join(tmp, "one.model")
        with open(path, "w") as f:
            f.write("iso {}\nobject One\n  component c\n    point ({:.17g},{:.17g},{:.17g}) "
                    "{} {:.17g} {:.17g}\nend\n".format(scene.iso, *p.center[i], p.potential[i],
                                                       p.radius[i], p.strength[i]))
        return clay.load_model(path)


def ab(scene, out):
    X, Y, F = plane(scene)
    fig, ax = figure()
    axes(fig, ax, X, Y)
    ax.contourf(X, Y, F, levels=[scene.iso, F.max() + 1], colors=["#d9e4f0"])
    ax.contour(X, Y, F, levels=[scene.iso], colors="k")
    prims = scene.primitives
    for i, (x, y, _) in enumerate(prims.center):
        ax.plot(x, y, "ko", ms=4)
        ax.text(x, y + 0.08 * prims.radius[i], "AB"[i], ha="center", fontsize="large")
    save(fig, out)


def grid(scene, n, out):
    """Grid points (Clay's field at the corners of N x N cells): a cross where some
    primitive's area of influence holds it (the field there has a contribution), a dot
    elsewhere; a cell grey where its corners straddle the iso (a boundary cell)."""
    X, Y, F = plane(scene, n + 1)
    prims = scene.primitives
    fig, ax = figure()
    axes(fig, ax, X, Y)
    inside = F >= scene.iso
    corners = inside[:-1, :-1] + 0 + inside[1:, :-1] + inside[:-1, 1:] + inside[1:, 1:]
    dx, dy = X[0, 1] - X[0, 0], Y[1, 0] - Y[0, 0]
    for j, i in zip(*np.nonzero((corners > 0) & (corners < 4))):
        ax.add_patch(Rectangle((X[j, i], Y[j, i]), dx, dy, color="0.78", lw=0))
    for x in X[0]:
        ax.axvline(x, color="0.85", lw=0.5)
    for y in Y[:, 0]:
        ax.axhline(y, color="0.85", lw=0.5)
    points = np.stack([X.ravel(), Y.ravel(), np.zeros(X.size)], axis=1)
    influenced = np.zeros(X.size, bool)
    for i in range(len(prims)):
        influenced |= alone(scene, i).field(points)[0] > 0  # inside its area of influence
    influenced = influenced.reshape(X.shape)
    ax.plot(X[influenced], Y[influenced], "kx", ms=3, mew=0.7)
    ax.plot(X[~influenced], Y[~influenced], ".", color="0.6", ms=1.5)
    Xf, Yf, Ff = plane(scene)
    ax.contour(Xf, Yf, Ff, levels=[scene.iso], colors="k", linewidths=1.2)
    influence(ax, scene)
    save(fig, out)


def main(argv):
    if len(argv) == 3 and argv[0] in ("heat", "elements", "profile", "ab"):
        globals()[argv[0]](clay.load_model(argv[1]), argv[2])
    elif len(argv) == 4 and argv[0] == "grid":
        grid(clay.load_model(argv[1]), int(argv[2]), argv[3])
    else:
        sys.exit(__doc__)


if __name__ == "__main__":
    main(sys.argv[1:])

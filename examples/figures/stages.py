# SPDX-License-Identifier: Apache-2.0
"""Fig 3.9, "Implicit surfaces with blending properties: stages of the algorithm", on a
cross-section of a model, from Clay's fields (the `clay` module), one panel a stage:

  a) the components as specified: each one's undeformed surface F_C = iso, overlapping;
  b) the decomposition: each component restricted to its maximal influence area M(C)
     (tinted), its undeformed surface clipped to it;
  c) the deformed components: in each M(C) the deformed field's surface (Clay's ABC field
     where C wins), blending with blendable neighbours and in precise contact with the
     others;
  d) their union: the final surface.

  stages.py MODEL OUT_PREFIX [Z]   writes OUT_PREFIX-a.png ... OUT_PREFIX-d.png (plane z = Z)

Components get colours of their own (the model's may share an object's), so that the
regions can be told apart.
"""
import sys

import matplotlib
import numpy as np

import clay
from diagram import component_fields
from plotting import figure, panel_size, save


def main(argv):
    if len(argv) not in (2, 3):
        sys.exit(__doc__)
    model, prefix = argv[:2]
    z = float(argv[2]) if len(argv) == 3 else 0.0
    scene = clay.load_model(model)
    n = len(scene.components)
    colours = [np.asarray(matplotlib.colormaps["tab10"](c % 10)[:3]) for c in range(n)]

    (x0, y0, _), (x1, y1, _) = scene.bounds
    w, h = panel_size()
    cx, cy = (x0 + x1) / 2, (y0 + y1) / 2
    half = max(x1 - x0, (y1 - y0) * w / h) / 2
    xs = np.linspace(cx - half, cx + half, w)
    ys = np.linspace(cy - half * h / w, cy + half * h / w, h)
    X, Y = np.meshgrid(xs, ys)
    points = np.stack([X.ravel(), Y.ravel(), np.full(X.size, z)], axis=1)
    value, winner, _ = scene.field(points)
    fields = component_fields(scene, points)
    iso = scene.iso
    best = fields.argmax(axis=0)
    in_m = fields.max(axis=0) > 0  # decision 8: the largest undeformed field is positive
    extent = (xs[0], xs[-1], ys[0], ys[-1])
    # Shown: the surfaces, undeformed and deformed, with a margin, not every area of
    # influence (the grid covers those), at the panel's aspect.
    shown = ((fields.max(axis=0) >= iso) | (value >= iso)).reshape(X.shape)
    sx, sy = X[shown], Y[shown]
    mx, my = (sx.min() + sx.max()) / 2, (sy.min() + sy.max()) / 2
    hx = max(sx.max() - sx.min(), (sy.max() - sy.min()) * w / h) / 2 * 1.08
    view = (mx - hx, mx + hx, my - hx * h / w, my + hx * h / w)

    def panel(stage, title, draw):
        fig, ax = figure()
        ax.set_position([0.01, 0.01, 0.98, 0.91])
        draw(ax)
        ax.set_xlim(view[0], view[1])
        ax.set_ylim(view[2], view[3])
        ax.set_aspect("equal")
        ax.set_xticks([])
        ax.set_yticks([])
        ax.set_title(f"{stage}) {title}", fontsize="small")
        save(fig, f"{prefix}-{stage}.png")

    def tint(ax, where_of, strength):
        rgb = np.ones((len(points), 3))
        for c in range(n):
            sel = where_of(c)
            rgb[sel] = 1 - strength * (1 - colours[c])
        ax.imshow(rgb.reshape(X.shape + (3,)), origin="lower", extent=extent,
                  interpolation="nearest")

    def outline(ax, f, colour, **style):
        if np.nanmax(f) >= iso:
            ax.contour(X, Y, f.reshape(X.shape), levels=[iso], colors=[colour], **style)

    def a(ax):
        for c in range(n):
            outline(ax, fields[c], colours[c], linewidths=1.5)

    def b(ax):
        tint(ax, lambda c: in_m & (best == c), 0.25)
        for c in range(n):
            outline(ax, np.where(best == c, fields[c], np.nan), colours[c], linewidths=1.5)

    def c(ax):
        tint(ax, lambda c: (value >= iso) & (winner == c), 0.6)
        for k in range(n):
            outline(ax, np.where(winner == k, value, np.nan), colours[k], linewidths=1.5)

    def d(ax):
        ax.contourf(X, Y, value.reshape(X.shape), levels=[iso, np.inf], colors=["0.82"])
        outline(ax, value, "k", linewidths=1.5)

    panel("a", "components (undeformed)", a)
    panel("b", "restricted to M(C)", b)
    panel("c", "deformed components", c)
    panel("d", "their union", d)


if __name__ == "__main__":
    main(sys.argv[1:])

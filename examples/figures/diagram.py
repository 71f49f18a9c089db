# SPDX-License-Identifier: Apache-2.0
"""The diagrams of thesis 3.3 (Figs 3.12, 3.14, 3.17, 3.18): how the deformed field of one
component C is made, on a cross-section. Drawn from Clay's fields (the `clay` module):

- the surface (black) and, tinted, which component wins each point inside it: the ABC
  field of the whole model, Scene.field;
- the areas of influence cut by the plane (grey circles): the model's primitives;
- M(C), C's maximal influence area (dashed): where C's own undeformed field F_C is
  positive and no other component's is larger, 3.3.3;
- within M(C), where the deformation terms apply: cross-hatched where F_C >= iso and
  one unblendable component's F_U >= iso too (the collision term, Fig 3.12), dotted where
  two or more are (Fig 3.14's three-object region); vertical lines where a blendable
  component influences C's space and no unblendable one does (the blending term alone),
  horizontal lines where both do (Figs 3.17, 3.18).

Each undeformed field F_X is Clay's field of a one-component model holding X's primitives
as the scene places them (world coordinates), so no formula is re-typed here.

  diagram.py MODEL COMPONENT OUT.png [Z]     the plane z = Z (default 0)
"""
import os
import sys
import tempfile

import numpy as np
from matplotlib.patches import Circle, Patch
from plotting import figure, panel_size, save

import clay


def component_fields(scene, points):
    """F_X(points) for every component X alone: (components, N)."""
    prims = scene.primitives
    out = np.zeros((len(scene.components), len(points)))
    with tempfile.TemporaryDirectory() as tmp:
        for c in range(len(scene.components)):
            lines = [f"iso {scene.iso}", "object Alone", "  component c"]
            for i in np.flatnonzero(prims.component == c):
                a = "({:.17g},{:.17g},{:.17g})".format(*prims.center[i])
                generator = f"point {a}"
                if prims.segment[i]:
                    generator = "segment {} ({:.17g},{:.17g},{:.17g})".format(a, *prims.end[i])
                extra = f" {prims.blobbiness[i]:.17g}" if prims.potential[i] == "blinn" else ""
                lines.append(f"    {generator} {prims.potential[i]} {prims.radius[i]:.17g} "
                             f"{prims.strength[i]:.17g}{extra}")
            if len(lines) == 3:
                continue  # a component with no primitives has no field
            path = os.path.join(tmp, f"c{c}.model")
            with open(path, "w") as f:
                f.write("\n".join(lines + ["end", ""]))
            out[c] = clay.load_model(path).field(points)[0]
    return out


def main(argv):
    if len(argv) not in (3, 4):
        sys.exit(__doc__)
    model, name, out = argv[:3]
    z = float(argv[3]) if len(argv) == 4 else 0.0
    scene = clay.load_model(model)
    focus = scene.component_index(name)
    n = len(scene.components)
    blendable = {b if a == focus else a for a, b in scene.blendable if focus in (a, b)}
    unblendable = [c for c in range(n) if c != focus and c not in blendable]

    (x0, y0, _), (x1, y1, _) = scene.bounds
    w, h = panel_size()
    # A square-pixel grid over the bounds, fitted to the panel's aspect.
    cx, cy, half = (x0 + x1) / 2, (y0 + y1) / 2, max(x1 - x0, (y1 - y0) * w / h) / 2 * 1.04
    xs = np.linspace(cx - half, cx + half, 2 * w // 3)
    ys = np.linspace(cy - half * h / w, cy + half * h / w, 2 * h // 3)
    X, Y = np.meshgrid(xs, ys)
    points = np.stack([X.ravel(), Y.ravel(), np.full(X.size, z)], axis=1)
    value, winner, _ = scene.field(points)
    fields = component_fields(scene, points)
    shape = X.shape
    iso = scene.iso

    fig, ax = figure()
    ax.set_position([0.01, 0.01, 0.98, 0.92])
    # Tinted inside the surface by the winning component, as `clay slice` fills regions.
    rgb = np.ones((len(points), 3))
    inside = value >= iso
    for c in range(n):
        sel = inside & (winner == c)
        rgb[sel] = 0.55 + 0.45 * np.asarray(scene.components[c].colour)
    ax.imshow(rgb.reshape(shape + (3,)), origin="lower", extent=(xs[0], xs[-1], ys[0], ys[-1]),
              interpolation="nearest")
    ax.contour(X, Y, value.reshape(shape), levels=[iso], colors="k", linewidths=1.5)
    prims = scene.primitives
    for (px, py, pz), r in zip(prims.center, prims.radius, strict=True):
        if abs(pz - z) < r:
            ax.add_patch(Circle((px, py), np.sqrt(r * r - (pz - z) ** 2), fill=False,
                                color="0.55", lw=0.7))

    others = np.delete(fields, focus, axis=0)
    own = fields[focus]
    in_m = (own > 0) & (own >= (others.max(axis=0) if len(others) else 0))
    ax.contour(X, Y, in_m.reshape(shape).astype(float), levels=[0.5], colors="k",
               linewidths=1.2, linestyles="--")
    colliding = (own >= iso) & in_m
    over = (fields[unblendable] >= iso).sum(axis=0) if unblendable else np.zeros(len(points))
    # How many blendable components influence each point, and whether an unblendable does.
    nb = (fields[sorted(blendable)] > 0).sum(axis=0) if blendable else np.zeros(len(points))
    touched_u = ((fields[unblendable] > 0).any(axis=0) if unblendable
                 else np.zeros(len(points), bool))
    marks = [(colliding & (over == 1), "xxx", "collision: F_C and one F_U ≥ iso"),
             (colliding & (over >= 2), "...", "collision: F_C and two F_U ≥ iso"),
             (in_m & (nb == 1) & ~touched_u, "|||", "blending: one blendable influences"),
             (in_m & (nb >= 1) & ((nb >= 2) | touched_u), "---",
              "blending: another component influences too")]
    legend = [Patch(facecolor="none", edgecolor="k", ls="--", label=f"M({name})")]
    for mask, hatch, label in marks:
        if mask.any():
            ax.contourf(X, Y, mask.reshape(shape).astype(float), levels=[0.5, 1.5], colors="none",
                        hatches=[hatch])
            legend.append(Patch(facecolor="none", edgecolor="k", hatch=hatch, label=label))
    for c in range(n):
        legend.append(Patch(color=0.55 + 0.45 * np.asarray(scene.components[c].colour),
                            label=scene.components[c].name + (" (C)" if c == focus else "")))
    ax.legend(handles=legend, fontsize="small", loc="upper left", framealpha=0.85)
    ax.set_xlim(xs[0], xs[-1])
    ax.set_ylim(ys[0], ys[-1])
    ax.set_aspect("equal")
    ax.set_xticks([])
    ax.set_yticks([])
    ax.set_title(f"z = {z:g}: deforming {name}", fontsize="small")
    save(fig, out)


if __name__ == "__main__":
    main(sys.argv[1:])

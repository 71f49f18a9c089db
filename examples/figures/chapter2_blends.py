# SPDX-License-Identifier: Apache-2.0
"""Figs 2.16-2.20: the blending methods of thesis 2.4, plotted from the formulas 2.4
gives, beside Clay's own blend (the sum within a component).

Figs 2.16-2.20, "two primitives, defined by Wyvill et al.'s field function, approaching
each other": two point primitives (R = 1, Iso = 0.5), their fields f1, f2 Clay's Wyvill
et al. potential (chapter2.clay_wyvill), centres D apart for four D. The inside of the
blend is shaded and its outline black; Clay's sum f1 + f2 = 0.5, evaluated by Clay on a
model of the two primitives (Scene.field), is the dashed red line, and the primitives'
own surfaces (f = 0.5, radius 0.5) dotted.

Ricci's and the R-function union combine the fields themselves, their isosurface at
Iso. The range-controlled blends of algebraic surfaces F = 0 (Rockwood and Owen,
Middleditch and Sears, Hoffman and Hopcroft) take F_i = 1 - f_i / Iso: 0 on a primitive's
surface, negative inside, 1 at the edge of its influence, so a range of 1 reaches that
edge. Rockwood and Owen's formula, written with 1 - F, is given f_i / Iso.

  chapter2_blends.py FIGURE OUT.png   FIGURE one of 2.16 2.17 2.18 2.19 2.20
"""
import os
import sys
import tempfile

import numpy as np
from chapter2 import clay_wyvill, finish, grid, panels

import clay

ISO = 0.5
APART = (1.8, 1.4, 1.1, 0.8)  # the centres' distances of the four panels
XLIM, YLIM = (-1.8, 1.8), (-1.0, 1.0)  # about the axes' shape in a 4:3 panel


def ricci(f1, f2, p=1.5):
    """Ricci's union (f1^p + f2^p)^(1/p) > Iso."""
    return (f1**p + f2**p) ** (1 / p) > ISO


def r_function(f1, f2, alpha=0.0):
    """The R-function union (f1 + f2 + sqrt(f1^2 + f2^2 - 2 alpha f1 f2)) / (1 + alpha)."""
    return (f1 + f2 + np.sqrt(f1**2 + f2**2 - 2 * alpha * f1 * f2)) / (1 + alpha) > ISO


def rockwood_owen(f1, f2, w=2.0, r1=1.0, r2=1.0):
    """Inside 1 - (1 - (1 - F1)/r1)^w - (1 - (1 - F2)/r2)^w = 0, F_i = f_i / Iso: the
    terms are at least 0 (f_i >= 0, r = 1) and one above 1 is inside that primitive."""
    a1 = np.maximum(0, 1 - (1 - f1 / ISO) / r1)
    a2 = np.maximum(0, 1 - (1 - f2 / ISO) / r2)
    return a1**w + a2**w > 1


def corner(g1, g2, r1, r2, inside_blend):
    """Inside either primitive (g < 0), or in the blend: between both surfaces and the
    chord g1/r1 + g2/r2 = 1 of the blend's end points, where INSIDE_BLEND holds."""
    between = (g1 >= 0) & (g2 >= 0) & (g1 / r1 + g2 / r2 < 1)
    return (g1 < 0) | (g2 < 0) | (between & inside_blend)


def hoffman_hopcroft(f1, f2, v=0.5, r1=1.0, r2=1.0):
    """The conic r2^2 F1^2 + r1^2 F2^2 + 2v F1 F2 - 2 r1 r2^2 F1 - 2 r1^2 r2 F2 +
    r1^2 r2^2 = 0, tangent to F1 = 0 at F2 = r2 and to F2 = 0 at F1 = r1; positive at
    F1 = F2 = 0, so the blend is where it is positive."""
    g1, g2 = 1 - f1 / ISO, 1 - f2 / ISO
    h = (r2**2 * g1**2 + r1**2 * g2**2 + 2 * v * g1 * g2 - 2 * r1 * r2**2 * g1
         - 2 * r1**2 * r2 * g2 + r1**2 * r2**2)
    return corner(g1, g2, r1, r2, h > 0)


def middleditch_sears(f1, f2, u=0.5, r=1.0):
    """(1 - u) F1 F2 - u (F1 + F2 - r)^2 = 0, negative at F1 = F2 = 0. The OCR's + sign
    has no zero between the surfaces (it needs F1 F2 < 0): this sign is the one that
    blends, and it is Hoffman and Hopcroft's conic with v = (3u - 1) / 2u."""
    g1, g2 = 1 - f1 / ISO, 1 - f2 / ISO
    m = (1 - u) * g1 * g2 - u * (g1 + g2 - r) ** 2
    return corner(g1, g2, r, r, m < 0)


BLENDS = {  # figure: (inside test, title)
    "2.16": (ricci, "Ricci's union, p = 1.5"),
    "2.17": (middleditch_sears, "Middleditch and Sears, u = 1/2, r = 1"),
    "2.18": (rockwood_owen, "Rockwood and Owen, w = 2, r1 = r2 = 1"),
    "2.19": (hoffman_hopcroft, "Hoffman and Hopcroft, v = 1/2, r1 = r2 = 1"),
    "2.20": (r_function, "R-function union, α = 0"),
}


def clay_field(primitives, x, y):
    """Clay's field over the grid (X, Y) at z = 0 of one component of PRIMITIVES (lines
    of the modelling language)."""
    with tempfile.TemporaryDirectory() as tmp:
        path = os.path.join(tmp, "pair.model")
        with open(path, "w") as f:
            f.write("iso 0.5\nobject Pair\n  component c\n"
                    + "".join(f"    {p}\n" for p in primitives) + "end\n")
        scene = clay.load_model(path)
    points = np.stack([x.ravel(), y.ravel(), np.zeros(x.size)], axis=1)
    return scene.field(points)[0].reshape(x.shape)


def outline(ax, x, y, inside, **style):
    """The boundary of the boolean grid INSIDE, drawn with matplotlib's contour STYLE."""
    ax.contour(x, y, inside.astype(float), levels=[0.5], **style)


def blend_panel(ax, inside_test, d):
    """Two primitives D apart: the blend INSIDE_TEST's union, Clay's sum and each alone."""
    x, y = grid(XLIM, YLIM)
    f1, f2 = clay_wyvill(np.hypot(x + d / 2, y)), clay_wyvill(np.hypot(x - d / 2, y))
    inside = inside_test(f1, f2)
    ax.contourf(x, y, inside.astype(float), levels=[0.5, 1.5], colors=["0.8"])
    outline(ax, x, y, inside, colors="k", linewidths=2)
    outline(ax, x, y, (f1 > ISO) | (f2 > ISO), colors="0.4", linewidths=1, linestyles=":")
    clay_sum = clay_field([f"point ({-d / 2},0,0) Wyvill 1 1", f"point ({d / 2},0,0) Wyvill 1 1"],
                          x, y)
    ax.contour(x, y, clay_sum, levels=[ISO], colors="tab:red", linewidths=1.5,
               linestyles="--")
    ax.set_aspect("equal", adjustable="datalim")  # the panel's shape: tight_layout fits it
    ax.set_title(f"centres {d:g} apart")
    ax.set_xlabel("x")


def blend_figure(number, out):
    """Figs 2.16-2.20: the blend of BLENDS[NUMBER] for each distance of APART."""
    inside_test, title = BLENDS[number]
    fig, axes = panels(len(APART))
    for ax, d in zip(axes, APART, strict=True):
        blend_panel(ax, inside_test, d)
    axes[0].set_ylabel("y")
    fig.suptitle(f"{title} (black, shaded); Clay's sum (red dashed); each primitive alone "
                 "(dotted)")
    finish(fig, out, top=0.93)


def main(argv):
    if len(argv) == 2 and argv[0] in BLENDS:
        blend_figure(argv[0], argv[1])
    else:
        sys.exit(__doc__)


if __name__ == "__main__":
    main(sys.argv[1:])

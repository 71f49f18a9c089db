# SPDX-License-Identifier: Apache-2.0
"""A planar component's connection network frame by frame (Figs 3.26-3.28, "a network of
connections shown in the first frame", and Fig 3.31's bottom row, where "connections
between them have been breached"): the primitives at each frame's positions as circles of
a quarter of their radius in isolation, numbered in model order, and each coherence connection a
line, solid black where the two primitives are within its [R_min, R_max] range, dashed red where
it is breached.

The positions and connections are Clay's: the motion cache that `clay animate` writes
(in-process through the `clay` module). The picture is the plane z = 0 (x right, y up),
where the chunk of examples/clay-chunk.model lies, with one scale for every frame.

  network_frames.py MODEL ANIM OUT.png F1,F2,...

Writes one panel of half the figure size (a strip's frame) per frame, side by side.
"""
import math
import sys

from matplotlib.patches import Circle
from plotting import animate, figure, panel_size, save

# A connection is breached when its primitives are further apart than R_max, or closer
# than R_min, by more than rounding.
SLACK = 1e-6


def frames_of(model, anim, last):
    """(header, {frame: [(component, index, centre, radius)]}) of frames 0..LAST."""
    lines = animate(model, anim, (0, last))
    out = {}
    for frame in lines[1:]:
        out[frame["frame"]] = [(p["component"], p["index"], p["center"], p["radius"])
                               for p in frame["primitives"]]
    return lines[0], out


def main(argv):
    if len(argv) != 4:
        sys.exit(__doc__)
    model, anim, out, wanted = argv
    wanted = [int(f) for f in wanted.split(",")]
    header, frames = frames_of(model, anim, max(wanted))
    iso = header["iso"]
    pw, ph = panel_size()
    fig, axes = figure(len(wanted) * pw // 2, ph // 2, ncols=len(wanted))
    if len(wanted) == 1:
        axes = [axes]
    # One scale for all the frames: the centres' box over them, with a margin for the
    # discs and labels.
    xs = [p[2][0] for f in wanted for p in frames[f]]
    ys = [p[2][1] for f in wanted for p in frames[f]]
    margin = 0.5
    x0, x1, y0, y1 = min(xs) - margin, max(xs) + margin, min(ys) - margin, max(ys) + margin
    # The panels are 4:3; widen the shorter side so circles stay round.
    half_w, half_h = (x1 - x0) / 2, (y1 - y0) / 2
    half_w, half_h = max(half_w, half_h * 4 / 3), max(half_h, half_w * 3 / 4)
    cx, cy = (x0 + x1) / 2, (y0 + y1) / 2
    for ax, f in zip(axes, wanted, strict=True):
        prims = frames[f]
        at = {(c, i): centre for c, i, centre, _ in prims}
        breached = 0
        for c in header["connections"]:
            a, b = at[tuple(c["a"])], at[tuple(c["b"])]
            d = math.dist(a, b)
            bad = d > c["r_max"] + SLACK or d < c["r_min"] - SLACK
            breached += bad
            ax.plot([a[0], b[0]], [a[1], b[1]], color="red" if bad else "k",
                    ls="--" if bad else "-", lw=1.0, zorder=1)
        for n, (_, _, centre, radius) in enumerate(prims):
            # A disc a quarter of the radius in isolation, so the lines stay readable.
            ax.add_patch(Circle(centre[:2], 0.25 * radius * math.sqrt(1 - iso),
                                facecolor="wheat", edgecolor="k", zorder=2))
            ax.text(centre[0] + 0.12, centre[1] + 0.12, f"p{n}", fontsize="small",
                    zorder=3)
        ax.set_xlim(cx - half_w, cx + half_w)
        ax.set_ylim(cy - half_h, cy + half_h)
        ax.set_aspect("equal")
        ax.set_xticks([])
        ax.set_yticks([])
        for side in ax.spines.values():
            side.set_visible(False)
        ax.set_title(f"frame {f}: {len(header['connections']) - breached} kept, "
                     f"{breached} breached", fontsize="small", y=0.92)
    fig.subplots_adjust(left=0, right=1, bottom=0, top=1, wspace=0)
    save(fig, out)


if __name__ == "__main__":
    main(sys.argv[1:])

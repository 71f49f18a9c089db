# SPDX-License-Identifier: Apache-2.0
"""Fig 4.23, "A storyboard": the key poses of the Dino's dance (examples/dino-dance.anim),
one a movement of its script, each rendered by Clay (`clay render`, frames FRAMES.####.png)
and captioned with the movement that ends there, in a row of W/2 x H/2 panels.

  storyboard.py FRAMES OUT.png
"""
import sys
import textwrap

import matplotlib.image as mpimg
from plotting import figure, panel_size, save

# The key frames and what the script's movements (its `times` blocks) do up to each.
STORY = [(0, "the Dino stands"),
         (2, "1-2: the neck starts to bow"),
         (6, "2-6: neck and head bow down, link by link"),
         (8, "6-8: it sinks, front legs spread, neck up, tail lifts"),
         (10, "8-10: it rises, the front legs swap, the tail swings"),
         (12, "9-12: it sinks on spread back legs")]


def main(argv):
    if len(argv) != 2:
        sys.exit(__doc__)
    frames, out = argv
    pw, ph = panel_size()
    fig, axes = figure(len(STORY) * pw // 2, ph // 2, ncols=len(STORY))
    fig.subplots_adjust(0, 0, 1, 1, 0, 0)  # each frame fills its panel exactly
    for ax, (frame, caption) in zip(axes, STORY, strict=True):
        ax.imshow(mpimg.imread(f"{frames}.{frame:04d}.png"), interpolation="none")
        ax.set_axis_off()
        ax.text(0.5, 0.04, textwrap.fill(f"frame {frame}. {caption}", 30), ha="center",
                va="bottom", fontsize="small", transform=ax.transAxes)
    save(fig, out)


if __name__ == "__main__":
    main(sys.argv[1:])

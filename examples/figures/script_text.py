# SPDX-License-Identifier: Apache-2.0
"""A script file as a picture, for figures that print a script (Figs 4.4, 4.12, 4.21, 4.24):
the file's own words, flowed into lines of monospace text as the thesis prints its scripts
(newlines mean nothing in the modelling or the animation language, and `#` starts a
comment in both), on one panel of SIZE=WxH.

  script_text.py FILE OUT.png

Comments (Clay's additions: the thesis's scripts have none) are left out; every other word
is printed as it is, in file order.
"""
import sys
import textwrap

from plotting import DPI, figure, min_points, panel_size, save


def script_words(path):
    words = []
    with open(path) as f:
        for line in f:
            for word in line.split():
                if word.startswith("#"):
                    break  # a comment runs to the end of the line
                words.append(word)
    return words


def fit(text, width, height):
    """(size in points, line spacing in em, the text wrapped) of the largest monospace
    size, down to plotting's min_points(), at which TEXT fits a WIDTH x HEIGHT panel: a
    glyph is about 0.6 em wide and a line 1.2 em high (72 points an inch, DPI pixels an
    inch). A text too long at the least size closes its lines up to 1.0 em before it is
    let run off the panel's foot (with a warning)."""
    least = min_points()
    sizes = [s / 4 for s in range(40, 0, -1) if s / 4 > least] + [least]
    tries = [(size, 1.2) for size in sizes] + [(least, 1.1), (least, 1.0)]
    for size, spacing in tries:
        em = size * DPI / 72
        wrapped = textwrap.fill(text, width=int(0.97 * width / (0.6 * em)))
        if wrapped.count("\n") + 1 <= 0.97 * height / (spacing * em):
            return size, spacing, wrapped
    print(f"script_text.py: the text overflows the panel at {least:.1f} pt", file=sys.stderr)
    return size, spacing, wrapped


def main(argv):
    if len(argv) != 2:
        sys.exit(__doc__)
    text = " ".join(script_words(argv[0]))
    size, spacing, wrapped = fit(text, *panel_size())
    fig, ax = figure()
    ax.set_axis_off()
    ax.set_position([0, 0, 1, 1])
    ax.text(0.015, 0.985, wrapped, family="monospace", fontsize=size, va="top", ha="left",
            linespacing=spacing, transform=ax.transAxes)
    save(fig, argv[1])


if __name__ == "__main__":
    main(sys.argv[1:])

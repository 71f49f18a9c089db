# SPDX-License-Identifier: Apache-2.0
"""Fig 4.22d: the components' cross-section with the flesh around them, from two
`clay slice` pictures of one plane, size and --region (so that their axes coincide):

  slice_flesh.py COMPONENTS.png FLESHED.png OUT.png [--colour R,G,B]

COMPONENTS is the model without its skin, with the primitives' areas of influence (Fig
4.22c); FLESHED the model with its flesh, drawn without them (its hundreds of overlapping
circles hide everything). A picture's inside is what its black isocontour encloses (the
pixels that the background, flooded from the picture's border, does not reach: some
regions' shades are white too). Inside the fleshed isocontour and outside the components'
the plane is in the flesh only: drawn in COLOUR (default a tan, apart from the components'
greys) under the components' circles, with the fleshed isocontour. Everything else is the
components' picture: their regions, contact lines and circles, the axes and the scale bar.
"""
import argparse

import numpy as np
from PIL import Image


def dark(px):
    return px.max(axis=2) < 100  # the isocontour and the axes (black, antialiased)


def inside(px):
    """What the picture's black lines enclose: not reached from its border without
    crossing one."""
    wall = dark(px)
    thick = wall.copy()  # a pixel thicker, so that no antialiased gap lets the flood in
    thick[1:, :] |= wall[:-1, :]
    thick[:-1, :] |= wall[1:, :]
    thick[:, 1:] |= wall[:, :-1]
    thick[:, :-1] |= wall[:, 1:]
    wall = thick
    out = np.zeros_like(wall)
    out[0, :] = out[-1, :] = True
    out[:, 0] = out[:, -1] = True
    out &= ~wall
    while True:
        grown = out.copy()
        grown[1:, :] |= out[:-1, :]
        grown[:-1, :] |= out[1:, :]
        grown[:, 1:] |= out[:, :-1]
        grown[:, :-1] |= out[:, 1:]
        grown &= ~wall
        if (grown == out).all():
            return ~out
        out = grown


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("components")
    ap.add_argument("fleshed")
    ap.add_argument("out")
    ap.add_argument("--colour", default="214,178,128")
    args = ap.parse_args()
    a = np.asarray(Image.open(args.components).convert("RGB")).astype(int)
    b = np.asarray(Image.open(args.fleshed).convert("RGB")).astype(int)
    if a.shape != b.shape:
        raise SystemExit(f"{args.components} and {args.fleshed} differ in size")
    flesh = inside(b) & ~inside(a) & ~dark(a)
    out = a.copy()
    background = a.min(axis=2) >= 254
    out[flesh & background] = [int(c) for c in args.colour.split(",")]
    line = dark(b) & ~inside(a) & ~dark(a)
    out[line] = b[line]
    Image.fromarray(out.astype(np.uint8)).save(args.out)


if __name__ == "__main__":
    main()

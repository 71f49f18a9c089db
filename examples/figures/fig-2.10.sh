#!/usr/bin/env bash
# SPDX-License-Identifier: Apache-2.0
# Fig 2.10, "Left: Distance as field function; Right: isosurfaces created by one line
# segment generator at isovalues (from the outside inwards): .2, .3, .4, .5, .6, .7, .8".
# Left: Clay's field of one segment generator (Wyvill et al.'s potential, R = 1, s = 1)
# against the distance from it, across and beyond its end (potentials.py). Right: the
# field map of the segment (length 2) with those contours (iso 0.5 black).
source "$(dirname "${BASH_SOURCE[0]}")/lib.sh"
"$PYTHON" "$here/potentials.py" segment Wyvill "$tmp/curve.png"
printf 'iso 0.5\nobject Segment\n  component c\n    segment (-1,0,0) (1,0,0) Wyvill 1 1\nend\n' > "$tmp/segment.model"
"$CLAY" slice "$tmp/segment.model" --axis z --at 0 --field \
  --contours 0.2,0.3,0.4,0.6,0.7,0.8 --no-legend --size "$SIZE" -q -o "$tmp/map.png"
oiiotool "$tmp/curve.png" --ch R,G,B "$tmp/map.png" --ch R,G,B --mosaic 2x1 -o "$OUT/fig-2.10.png"
echo "$OUT/fig-2.10.png"

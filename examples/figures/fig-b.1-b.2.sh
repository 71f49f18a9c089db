#!/usr/bin/env bash
# SPDX-License-Identifier: Apache-2.0
# Appendix B, Fig 1, "An implicit surface around two skeletal elements, or primitives, A
# and B": the diagram at z = 0 beside the 3D surface; Fig 2, "(2D case) Three primitives
# A, B and C defining an implicit surface in a 2D grid …": Clay's field at the corners of a
# 16 x 16 grid, crosses where a primitive's area of influence (circle) holds the point,
# boundary cells grey (elements.py).
source "$(dirname "${BASH_SOURCE[0]}")/lib.sh"
printf 'iso 0.5\nobject AB\n  component c\n    point (-0.55,0,0) POV 1 1\n    point (0.55,0,0) POV 1 1\nend\n' \
  > "$tmp/ab.model"
"$PYTHON" "$here/elements.py" ab "$tmp/ab.model" "$tmp/ab.png"
"$CLAY" render --fit surface "$tmp/ab.model" --method exact --width "$W" --height "$H" --background 1,1,1 \
  --spp "$SPP" -o "$tmp/ab-3d.jpg" -q
oiiotool "$tmp/ab.png" --ch R,G,B "$tmp/ab-3d.jpg" --mosaic 2x1 -o "$OUT/fig-b.1.png"
echo "$OUT/fig-b.1.png"
printf 'iso 0.5\nobject ABC\n  component c\n    point (-1,-0.4,0) POV 1.6 1\n    point (0.6,-0.6,0) POV 1.3 1\n    point (0.1,0.9,0) POV 1.2 1\nend\n' \
  > "$tmp/abc.model"
"$PYTHON" "$here/elements.py" grid "$tmp/abc.model" 16 "$tmp/grid.png"
oiiotool "$tmp/grid.png" --ch R,G,B -o "$OUT/fig-b.2.png"
echo "$OUT/fig-b.2.png"

#!/usr/bin/env bash
# SPDX-License-Identifier: Apache-2.0
# Fig 2.1, "An isosurface of equal temperature around two heat sources (solid line)", and
# Fig 2.2, "Basic elements of implicit surfaces", on one model of two point generators
# (POV, R = 1, 1.1 apart, iso 0.5), drawn from Clay's field at z = 0 (elements.py). Fig
# 2.2's second panel is the field along the generators: each field function alone, their
# sum and the isovalue.
source "$(dirname "${BASH_SOURCE[0]}")/lib.sh"
printf 'iso 0.5\nobject Sources\n  component c\n    point (-0.55,0,0) POV 1 1\n    point (0.55,0,0) POV 1 1\nend\n' \
  > "$tmp/two.model"
"$PYTHON" "$here/elements.py" heat "$tmp/two.model" "$tmp/heat.png"
oiiotool "$tmp/heat.png" --ch R,G,B -o "$OUT/fig-2.01.png"
echo "$OUT/fig-2.01.png"
"$PYTHON" "$here/elements.py" elements "$tmp/two.model" "$tmp/elements.png"
"$PYTHON" "$here/elements.py" profile "$tmp/two.model" "$tmp/profile.png"
oiiotool "$tmp/elements.png" --ch R,G,B "$tmp/profile.png" --ch R,G,B --mosaic 2x1 -o "$OUT/fig-2.02.png"
echo "$OUT/fig-2.02.png"

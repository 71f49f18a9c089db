#!/usr/bin/env bash
# SPDX-License-Identifier: Apache-2.0
# Fig 3.9, "Implicit surfaces with blending properties: stages of the algorithm", on the
# cross-section z = 0 of Fig 3.21's two self-colliding objects (stages.py): a) the
# components undeformed, b) restricted to their maximal influence areas, c) deformed,
# d) their union.
source "$(dirname "${BASH_SOURCE[0]}")/lib.sh"
"$PYTHON" "$here/stages.py" "$EX/two-objects-self-collision.model" "$tmp/stage"
oiiotool "$tmp/stage-a.png" --ch R,G,B "$tmp/stage-b.png" --ch R,G,B "$tmp/stage-c.png" \
  --ch R,G,B "$tmp/stage-d.png" --ch R,G,B --mosaic 4x1 -o "$OUT/fig-3.09.png"
echo "$OUT/fig-3.09.png"

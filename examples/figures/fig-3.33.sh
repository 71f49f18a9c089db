#!/usr/bin/env bash
# SPDX-License-Identifier: Apache-2.0
# Fig 3.33, "A model of Tripod with a connection network": the Tripod at rest (the view of
# Fig 3.34, z up) beside its coherence connections as Clay makes them for tripod.anim
# (network.py: the motion cache header's connections between the primitives p0..p6 that
# the motion table numbers), seen from the same side.
source "$(dirname "${BASH_SOURCE[0]}")/lib.sh"
view=-7,9,-2
"$CLAY" render --fit surface "$EX/tripod.model" --method exact --width "$W" --height "$H" \
  --background 1,1,1 --spp "$SPP" --view "$view" --up 0,0,1 --fov 40 -o "$tmp/tripod.jpg" -q
"$PYTHON" "$here/network.py" "$EX/tripod.model" "$EX/tripod.anim" "$tmp/network.png" "$view"
oiiotool "$tmp/tripod.jpg" "$tmp/network.png" --ch R,G,B --mosaic 2x1 -o "$OUT/fig-3.33.png"
echo "$OUT/fig-3.33.png"

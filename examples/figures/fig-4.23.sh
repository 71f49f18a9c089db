#!/usr/bin/env bash
# SPDX-License-Identifier: Apache-2.0
# Fig 4.23, "A storyboard": the thesis's is sketched by hand; here the key poses of the
# Dino's dance (examples/dino-dance.anim, the Dino without its flesh as in Fig 4.25, seen
# from the side), one at the end of each movement of the script, captioned with what the
# movement does (storyboard.py).
source "$(dirname "${BASH_SOURCE[0]}")/lib.sh"
sed '/^skin/d' "$EX/dino.model" >"$tmp/dino-bare.model"
"$CLAY" render --fit surface "$tmp/dino-bare.model" --anim "$EX/dino-dance.anim" --frames 0-12 \
  --method exact --width "$((W / 2))" --height "$((H / 2))" --background 1,1,1 --spp "$SPP" \
  --view 0,0,-1 -o "$tmp/pose.####.png" -q
"$PYTHON" "$here/storyboard.py" "$tmp/pose" "$tmp/fig-4.23.png"
oiiotool "$tmp/fig-4.23.png" --ch R,G,B -o "$OUT/fig-4.23.png"
echo "$OUT/fig-4.23.png"

#!/usr/bin/env bash
# SPDX-License-Identifier: Apache-2.0
# Fig 4.1, "Three layers in the new model: object components, flesh and skin": Stickleg's
# components and the coat of flesh generated for them, cut by z = 0, with the skin (the
# isosurface over both) as Clay's field draws it (flesh_spheres.py section), beside the
# skin rendered (frame 0 of stickleg-jump.anim).
source "$(dirname "${BASH_SOURCE[0]}")/lib.sh"
"$PYTHON" "$here/flesh_spheres.py" "$EX/stickleg.model" "$EX/stickleg-jump.anim" \
  "$tmp/layers.png" section
"$CLAY" render --fit surface "$EX/stickleg.model" --anim "$EX/stickleg-jump.anim" --frames 0 --method exact \
  --width "$W" --height "$H" --background 1,1,1 --spp "$SPP" -o "$tmp/skin.jpg" -q
oiiotool "$tmp/layers.png" --ch R,G,B "$tmp/skin.jpg" --mosaic 2x1 -o "$OUT/fig-4.01.png"
echo "$OUT/fig-4.01.png"

#!/usr/bin/env bash
# SPDX-License-Identifier: Apache-2.0
# Figs 4.2 and 4.3 (bottom rows): a model's components, the flesh primitives generated for
# them "represented by spheres" (flesh_spheres.py, frame 0 of the animation as Clay makes
# it), and the components blended with their flesh (the render of that frame). 4.2: the
# coat of flesh on Stickleg (stickleg-jump.anim); 4.3: strands of flesh, the Dancer's hair
# (dancer-lean-hair.anim, settled under gravity). The top rows, "creating flesh
# primitives", are every sample of the generation (flesh_generation.py, from Clay's trace).
source "$(dirname "${BASH_SOURCE[0]}")/lib.sh"
for spec in 4.02:stickleg:stickleg-jump 4.03:dancer:dancer-lean-hair; do
  IFS=: read -r fig model anim <<< "$spec"
  "$CLAY" render --fit surface "$EX/$model.model" --method exact --width "$W" --height "$H" \
    --background 1,1,1 --spp "$SPP" -o "$tmp/$fig-bare.jpg" -q
  "$PYTHON" "$here/flesh_spheres.py" "$EX/$model.model" "$EX/$anim.anim" "$tmp/$fig-spheres.png"
  "$CLAY" render --fit surface "$EX/$model.model" --anim "$EX/$anim.anim" --frames 0 --method exact \
    --width "$W" --height "$H" --background 1,1,1 --spp "$SPP" -o "$tmp/$fig-flesh.jpg" -q
  oiiotool "$tmp/$fig-bare.jpg" "$tmp/$fig-spheres.png" --ch R,G,B "$tmp/$fig-flesh.jpg" \
    --mosaic 3x1 -o "$OUT/fig-$fig.png"
  echo "$OUT/fig-$fig.png"
done
"$PYTHON" "$here/flesh_generation.py" "$EX/stickleg.model" "$EX/stickleg-jump.anim" \
  "$OUT/fig-4.02-top.png" coat
"$PYTHON" "$here/flesh_generation.py" "$EX/dancer.model" "$EX/dancer-lean-hair.anim" \
  "$OUT/fig-4.03-top.png" strand
echo "$OUT/fig-4.02-top.png $OUT/fig-4.03-top.png"

#!/usr/bin/env bash
# SPDX-License-Identifier: Apache-2.0
# Fig 3.3, "a) A model inspired by the work of Salvador Dali: Lighter spheres represent
# positive primitives, darker spheres represent negative primitives, the radius of each
# sphere is proportional to the radius of influence of the corresponding primitive. b)
# Loosing appearance by unwanted blending c) Loosing appearance by coherence loss":
# examples/dali.model as spheres (dali.py) and rendered, then its primitives moved 0.6
# times as far from their centre (b) and 1.6 times as far (c), rendered.
source "$(dirname "${BASH_SOURCE[0]}")/lib.sh"
"$PYTHON" "$here/dali.py" spheres "$EX/dali.model" "$tmp/spheres.png"
"$PYTHON" "$here/dali.py" scaled "$EX/dali.model" 0.6 "$tmp/closer.model"
"$PYTHON" "$here/dali.py" scaled "$EX/dali.model" 1.6 "$tmp/apart.model"
for m in "$EX/dali.model" "$tmp/closer.model" "$tmp/apart.model"; do
  "$CLAY" render --fit surface "$m" --method exact --width "$W" --height "$H" --background 1,1,1 \
    --spp "$SPP" --view -0.3,-0.2,-1 -o "$tmp/$(basename "$m" .model).jpg" -q
done
oiiotool "$tmp/spheres.png" --ch R,G,B "$tmp/dali.jpg" "$tmp/closer.jpg" "$tmp/apart.jpg" \
  --mosaic 4x1 -o "$OUT/fig-3.03.png"
echo "$OUT/fig-3.03.png"

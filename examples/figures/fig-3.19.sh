#!/usr/bin/env bash
# Fig 3.19: the naive blending term (all blendable components added) is C0-discontinuous below the hinge (left); the proposed conditional term is continuous (right). Field colour maps with contour lines.
source "$(dirname "${BASH_SOURCE[0]}")/lib.sh"
for rule in naive conditional; do
  "$CLAY" slice "$EX/self-collision.model" --axis z --at 0 --blending "$rule" --field \
    --contours 0.2,0.3,0.4,0.6,0.7 --region -3.5,3.5,-3.5,2 --size "$SIZE" -q -o "$tmp/$rule.png"
done
oiiotool "$tmp/naive.png" "$tmp/conditional.png" --ch R,G,B --mosaic 2x1 -o "$OUT/fig-3.19.png"
echo "$OUT/fig-3.19.png"

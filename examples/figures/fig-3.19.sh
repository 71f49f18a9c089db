#!/usr/bin/env bash
# SPDX-License-Identifier: Apache-2.0
# Fig 3.19: the naive blending term (all blendable components added) is C0-discontinuous
# (left); the proposed conditional term is continuous (right). Field colour maps with
# contour lines, on Fig 3.16's hinge and links. The plane z = 2 and the close-up are chosen
# so that the isocontour crosses the edge of the hinge's maximal influence area, where the
# naive term adds the second link's field at once: the contour steps by about 0.3 units
# there (at z = 0 it only grazes that area and the step is 0.03 units, 2 pixels).
source "$(dirname "${BASH_SOURCE[0]}")/lib.sh"
for rule in naive conditional; do
  "$CLAY" slice "$EX/self-collision.model" --axis z --at 2 --blending "$rule" --field \
    --contours 0.2,0.3,0.4,0.6,0.7 --region -1.6,1.6,-1.6,0.8 --size "$SIZE" -q -o "$tmp/$rule.png"
done
oiiotool "$tmp/naive.png" "$tmp/conditional.png" --ch R,G,B --mosaic 2x1 -o "$OUT/fig-3.19.png"
echo "$OUT/fig-3.19.png"

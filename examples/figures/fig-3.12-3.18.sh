#!/usr/bin/env bash
# SPDX-License-Identifier: Apache-2.0
# The diagrams of 3.3 (diagram.py): Fig 3.12 (two colliding objects, for the left one),
# Fig 3.14 (three, for the top one), Figs 3.17 and 3.18 (self-collision, for the joint and
# for a link): M(C) dashed, the collision and blending areas hatched, the areas of
# influence grey, on the models of Figs 3.11, 3.13 and 3.16 at z = 0.
source "$(dirname "${BASH_SOURCE[0]}")/lib.sh"
for spec in 3.12:collision-two:Left/ball 3.14:collision-three:A/ball \
            3.17:self-collision:Vee/hinge 3.18:self-collision:Vee/left; do
  IFS=: read -r fig model component <<< "$spec"
  "$PYTHON" "$here/diagram.py" "$EX/$model.model" "$component" "$tmp/$fig.png"
  oiiotool "$tmp/$fig.png" --ch R,G,B -o "$OUT/fig-$fig.png"
  echo "$OUT/fig-$fig.png"
done

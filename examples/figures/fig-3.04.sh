#!/usr/bin/env bash
# SPDX-License-Identifier: Apache-2.0
# Fig 3.4, "The flexibility of appearance specification: the number of primitives or their
# spacial relationship are not fixed, which is useful for "squash and stretch" effects":
# one appearance graph (link1 - joint - link2), link2 of one primitive (examples/
# stretch.model) and of three (stretch-long.model), from one fixed camera so that the
# lengths compare.
source "$(dirname "${BASH_SOURCE[0]}")/lib.sh"
for m in stretch stretch-long; do
  "$CLAY" render --fit surface "$EX/$m.model" --method exact --width "$W" --height "$H" --background 1,1,1 \
    --spp "$SPP" --eye 3.2,2,13 --target 3.2,0,0 -o "$tmp/$m.jpg" -q
done
oiiotool "$tmp/stretch.jpg" "$tmp/stretch-long.jpg" --mosaic 2x1 -o "$OUT/fig-3.04.png"
echo "$OUT/fig-3.04.png"

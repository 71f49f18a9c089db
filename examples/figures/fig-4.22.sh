#!/usr/bin/env bash
# SPDX-License-Identifier: Apache-2.0
# Fig 4.22: modelling the Dino (examples/dino.model): a) its components, b) with flesh,
# c) a 2D cross-section (z = 0) with the primitives of the components marked (their areas
# of influence), d) the same with the flesh, whose regions are drawn without the areas of
# influence (434 overlapping circles hid them). "Without flesh" is the model without its
# skin line; the flesh is the coat that clay animate generates at frame 0 of
# examples/dino-dance.anim.
source "$(dirname "${BASH_SOURCE[0]}")/lib.sh"
sed '/^skin/d' "$EX/dino.model" >"$tmp/dino-bare.model"
view=0.3,-0.3,-1
anim=(--anim "$EX/dino-dance.anim" --frames 0)
"$CLAY" render --fit surface "$tmp/dino-bare.model" --method exact --width "$W" --height "$H" \
  --background 1,1,1 --spp "$SPP" --view "$view" -o "$tmp/a.jpg" -q
"$CLAY" render --fit surface "$EX/dino.model" "${anim[@]}" --method exact --width "$W" --height "$H" \
  --background 1,1,1 --spp "$SPP" --view "$view" -o "$tmp/b.####.jpg" -q
"$CLAY" slice "$tmp/dino-bare.model" --axis z --at 0 --size "$SIZE" --no-legend -q \
  -o "$tmp/c.png"
"$CLAY" slice "$EX/dino.model" "${anim[@]}" --axis z --at 0 --size "$SIZE" --no-legend \
  --no-primitives -q \
  -o "$tmp/d.png"
oiiotool "$tmp/a.jpg" "$tmp/b.0000.jpg" "$tmp/c.png" --ch R,G,B "$tmp/d.png" --ch R,G,B \
  --mosaic 4x1 -o "$OUT/fig-4.22.png"
echo "$OUT/fig-4.22.png"

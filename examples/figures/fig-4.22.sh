#!/usr/bin/env bash
# SPDX-License-Identifier: Apache-2.0
# Fig 4.22: modelling the Dino (examples/dino.model): a) its components, b) with flesh,
# c) a 2D cross-section (z = 0) with the primitives of the components marked (their areas
# of influence), d) the same with the flesh: c's picture with the plane's flesh (inside the
# fleshed model's isocontour, outside the components') drawn in tan around the components
# (slice_flesh.py; the flesh's own 434 overlapping circles hid everything). Both slices
# show one window, the fleshed Dino's, so that their axes coincide. "Without flesh" is the
# model without its skin line; the flesh is the coat that clay animate generates at frame
# 0 of examples/dino-dance.anim.
source "$(dirname "${BASH_SOURCE[0]}")/lib.sh"
sed '/^skin/d' "$EX/dino.model" >"$tmp/dino-bare.model"
# a) and b) by Figs 4.25-4.26's camera (looking along (0.3,-0.3,-1), fitted to the fleshed
# Dino over the dance): the default camera's bounding sphere left the Dino half as wide.
camera=(--eye -16.68,23.9,44.27 --target -3.23,10.5,0.07 --fov 36)
anim=(--anim "$EX/dino-dance.anim" --frames 0)
"$CLAY" render --fit surface "$tmp/dino-bare.model" --method exact --width "$W" --height "$H" \
  --background 1,1,1 --spp "$SPP" "${camera[@]}" -o "$tmp/a.jpg" -q
"$CLAY" render --fit surface "$EX/dino.model" "${anim[@]}" --method exact --width "$W" --height "$H" \
  --background 1,1,1 --spp "$SPP" "${camera[@]}" -o "$tmp/b.####.jpg" -q
region=(--region -23,17,0,27)
"$CLAY" slice "$tmp/dino-bare.model" --axis z --at 0 --size "$SIZE" --no-legend "${region[@]}" \
  -q -o "$tmp/c.png"
"$CLAY" slice "$EX/dino.model" "${anim[@]}" --axis z --at 0 --size "$SIZE" --no-legend \
  --no-primitives "${region[@]}" -q -o "$tmp/fleshed.png"
"$PYTHON" "$here/slice_flesh.py" "$tmp/c.png" "$tmp/fleshed.png" "$tmp/d.png"
oiiotool "$tmp/a.jpg" "$tmp/b.0000.jpg" "$tmp/c.png" --ch R,G,B "$tmp/d.png" --ch R,G,B \
  --mosaic 4x1 -o "$OUT/fig-4.22.png"
echo "$OUT/fig-4.22.png"

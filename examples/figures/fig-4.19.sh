#!/usr/bin/env bash
# SPDX-License-Identifier: Apache-2.0
# Fig 4.19: tuning the effects on the Dancer's hair: a) reference, b) lighter, c) looser,
# d) suspended. Frames 0 (strands grown outwards), 1-4 (the hair falls while she crouches:
# d's alternating damping holds it up longer), 9-12 (up, it hangs), 18 (down, it lifts
# slightly) and 22 (landed). The strands are drawn brown (strand_colour.py; the model's
# hair is the head's grey) and the camera looks from her right side, a little behind and
# above, so that the hair hanging down her back stands out beside the head.
source "$(dirname "${BASH_SOURCE[0]}")/lib.sh"
frames="0 1 2 4 9 12 18 22"
view=(--view -0.8,-0.25,-0.55)
export STRAND_COLOUR=0.45,0.2,0.07
strip fig-4.19a "$EX/dancer.model" "$EX/dancer-jump-hair.anim" "$frames" "${view[@]}"
strip fig-4.19b "$EX/dancer.model" "$EX/dancer-jump-hair.anim" "$frames" "${view[@]}" \
  --set "gravity (0,-5,0)"
strip fig-4.19c "$EX/dancer.model" "$EX/dancer-jump-hair.anim" "$frames" "${view[@]}" \
  --set "flesh firmness 0.2 0.1"
strip fig-4.19d "$EX/dancer.model" "$EX/dancer-jump-hair.anim" "$frames" "${view[@]}" \
  --set "damping -0.1 0.5" --set "bounce full"

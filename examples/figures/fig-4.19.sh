#!/usr/bin/env bash
# SPDX-License-Identifier: Apache-2.0
# Fig 4.19: tuning the effects on the Dancer's hair: a) reference, b) lighter, c) looser,
# d) suspended. Frames 0 (strands grown outwards), 2-6 (crouch, the hair falls), 9-12 (up,
# it hangs), 18 (down, it lifts slightly), 22-26 (landed, it bounces on).
source "$(dirname "${BASH_SOURCE[0]}")/lib.sh"
frames="0 2 6 9 12 18 22 26"
strip fig-4.19a "$EX/dancer.model" "$EX/dancer-jump-hair.anim" "$frames"
strip fig-4.19b "$EX/dancer.model" "$EX/dancer-jump-hair.anim" "$frames" \
  --set "gravity (0,-5,0)"
strip fig-4.19c "$EX/dancer.model" "$EX/dancer-jump-hair.anim" "$frames" \
  --set "flesh firmness 0.2 0.1"
strip fig-4.19d "$EX/dancer.model" "$EX/dancer-jump-hair.anim" "$frames" \
  --set "damping -0.1 0.5" --set "bounce full"

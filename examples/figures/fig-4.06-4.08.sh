#!/usr/bin/env bash
# SPDX-License-Identifier: Apache-2.0
# Figs 4.6-4.8, the elementary movements of dance notation on the Dancer
# (examples/dancer-movements.anim, one movement after another): 4.6 the head's rotatory
# movement (alpha = -pi/3), the head and shoulders from above and in front (a camera fixed
# on them: nothing else moves), so that its turn shows; 4.7 the left arm's plane
# movement (alpha = 5pi/12, beta = 11pi/12), from the front; 4.8 the left leg's conical
# movement (alpha = -2pi around a cone of beta = pi/8 placed by gamma = delta = pi/12),
# from the front and the side.
source "$(dirname "${BASH_SOURCE[0]}")/lib.sh"
anim="$EX/dancer-movements.anim"
strip fig-4.06 "$EX/dancer.model" "$anim" "0 2 4 6" --eye 0,32,18 --target 0,13,0 --up 0,1,0 \
  --fov 35
strip fig-4.07 "$EX/dancer.model" "$anim" "6 8 10 12"
strip fig-4.08 "$EX/dancer.model" "$anim" "12 14 16 18 20" --view -0.6,-0.2,-1

#!/usr/bin/env bash
# SPDX-License-Identifier: Apache-2.0
# Fig 3.34: Tripod jumping (z is up in this model): at rest, lifting its legs (10), the
# crouch (15), the jump up and right (25, 40), the legs coming down (50, 60), and
# standing again (75). A fixed camera from the right and above, so that all three legs
# show (from the front the trunkhead hides the back leg), close on the surface over the
# whole jump: the default camera (decision 68) fits the areas of influence, half as wide
# again as the surface, and left the Tripod a third of the panel's height. The target is
# the middle of the surface's box over frames 0-75 (x -2.7..3.9, y -2.1..2.7, z 0..6.2);
# every frame stays inside the panel (figures_test checks it). The floor is the script's,
# `floor (0,0,1) 0`.
source "$(dirname "${BASH_SOURCE[0]}")/lib.sh"
strip fig-3.34 "$EX/tripod.model" "$EX/tripod.anim" "0 10 15 25 40 50 60 75" --floor 0,0,1,0 \
  --eye 9.696,-3.338,7.603 --target 0.6,0.3,2.6 --up 0,0,1 --fov 40

#!/usr/bin/env bash
# SPDX-License-Identifier: Apache-2.0
# Fig 4.9, "A lean to the side specified using a dance notation script": the Dancer without
# flesh (examples/dancer-lean.anim), frames 0-8. Compare Fig 4.15, the same lean with hair.
# A fixed camera from the front, as close as her surface's box over frames 0-8 allows
# (x -14.9..18.0, y -24.2..18.9, z -4.6..2.9, measured on a 70-point lattice with
# clay.Animation): the default camera fits that box's bounding sphere and left her three
# quarters of the panel's height. Tall panels (W/2 x H), as Fig 4.10's: the box's width
# (the lean) fills 0.92 of the panel's, and she stands some 1.7 times as many pixels tall
# as in W/2 x H/2 panels.
source "$(dirname "${BASH_SOURCE[0]}")/lib.sh"
PANEL="$((W / 2))x$H" strip fig-4.09 "$EX/dancer.model" "$EX/dancer-lean.anim" "0 1 2 3 4 5 6 7 8" \
  --eye 1.58,-2.65,64 --target 1.58,-2.65,-0.86 --fov 45

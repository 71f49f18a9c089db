#!/usr/bin/env bash
# SPDX-License-Identifier: Apache-2.0
# Fig 4.17: Stickleg dancing a samba: stretch at the hip's middle point (frames 3, 9, 14), squash at
# its extremes (6, 12, 16), the flesh following the hip and coming to rest by frame 19.
# A fixed camera from the front, as close as the surface's box over these frames allows
# (x -4.7..4.7, y -0.3..9.7, z -2..2, measured on a 70-point lattice with clay.Animation):
# the default camera fits that box's bounding sphere, whose diameter is its diagonal, and
# left Stickleg two thirds as tall, the stretch and squash at the hip hard to see. Tall
# panels (W/2 x H), as Fig 4.10's: the box's width (the hip's swing) fills 0.92 of the
# panel's, and Stickleg stands some 1.6 times as many pixels tall as in W/2 x H/2 panels.
source "$(dirname "${BASH_SOURCE[0]}")/lib.sh"
PANEL="$((W / 2))x$H" strip fig-4.17 "$EX/stickleg.model" "$EX/stickleg-samba.anim" "0 3 6 9 12 14 16 19" \
  --eye 0,4.7,16.8 --target 0,4.7,0 --fov 49

#!/usr/bin/env bash
# SPDX-License-Identifier: Apache-2.0
# Fig 3.32, "Propagation of motion in a graph": one translation given to one primitive
# (the Tripod's right foot, examples/tripod-pull.anim) pulls the knee, the trunkhead and
# through it the other two legs: the whole model moves up and towards +x. Seen as Fig
# 3.34 is, from straight behind the back leg and above (z up), so that all three legs
# show (from the front the trunkhead hid the back leg) and +x is to the left.
source "$(dirname "${BASH_SOURCE[0]}")/lib.sh"
strip fig-3.32 "$EX/tripod.model" "$EX/tripod-pull.anim" "0 2 4 6 8" \
  --view 0,-0.93,-0.35 --up 0,0,1

#!/usr/bin/env bash
# SPDX-License-Identifier: Apache-2.0
# Fig 3.32, "Propagation of motion in a graph": one translation given to one primitive
# (the Tripod's right foot, examples/tripod-pull.anim) pulls the knee, the trunkhead and
# through it the other two legs: the whole model moves up and to the right (seen from the
# front, z up).
source "$(dirname "${BASH_SOURCE[0]}")/lib.sh"
strip fig-3.32 "$EX/tripod.model" "$EX/tripod-pull.anim" "0 2 4 6 8" \
  --view 0,1,0 --up 0,0,1 --fov 40

#!/usr/bin/env bash
# SPDX-License-Identifier: Apache-2.0
# Fig 3.34: Tripod jumping (z is up in this model): at rest, lifting its legs (10), the
# crouch (15), the jump up and to +x (25, 40), the legs coming down (50, 60), and
# standing again (75). The camera looks from straight behind the back leg, 21 degrees
# above the floor: from the front the trunkhead hides the back leg, and
# from high above (the earlier camera) it hid the legs under the trunkhead and the legs
# pressed together at frame 40. So +x, where it jumps, is to the left. The default camera
# (decision 68) turned by --view, fitted to the surface, frames every frame; the floor is
# the script's, `floor (0,0,1) 0`.
source "$(dirname "${BASH_SOURCE[0]}")/lib.sh"
strip fig-3.34 "$EX/tripod.model" "$EX/tripod.anim" "0 10 15 25 40 50 60 75" --floor 0,0,1,0 \
  --view 0,-0.93,-0.35 --up 0,0,1

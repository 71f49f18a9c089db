#!/usr/bin/env bash
# SPDX-License-Identifier: Apache-2.0
# Fig 4.10, "Choreography using dance notation: three variations of a dance movement": one
# strip a variation (examples/dancer-variation-1..3.anim), frames 0-5, a row each as the
# thesis stacks them. Frames 0-1 are the shared first motion element; from frame 2 the
# torso turns further in each (frame 4, the text's), and leans back more at frame 5 with
# the right leg bent more. Seen a little from the side and above, so that the turn and the
# backward lean show, by one fixed camera for the three, so that their frames compare.
source "$(dirname "${BASH_SOURCE[0]}")/lib.sh"
for i in 1 2 3; do
  strip "fig-4.10-$i" "$EX/dancer.model" "$EX/dancer-variation-$i.anim" "0 1 2 3 4 5" \
    --eye -29,13,72 --target 0,-1,0
done

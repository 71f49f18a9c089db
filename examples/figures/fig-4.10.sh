#!/usr/bin/env bash
# SPDX-License-Identifier: Apache-2.0
# Fig 4.10, "Choreography using dance notation: three variations of a dance movement": one
# strip a variation (examples/dancer-variation-1..3.anim), frames 0-5, a row each as the
# thesis stacks them. Frames 0-1 are the shared first motion element; from frame 2 the
# torso turns further in each (frame 4, the text's), and leans back more at frame 5 with
# the right leg bent more. Seen a little from the side and above, so that the turn and the
# backward lean show, by one fixed camera for the three, so that their frames compare.
# Tall panels (W/2 x H), the camera as close as the widest frame (variation 1's frame 2,
# the arms open) allows: the Dancer some 0.8 of the panel's height, where 240-pixel-high
# panels left her 160 pixels tall. No shadows: at this size the key light's cast shadows
# of the arms and legs read as flat black patches on the hips and shoulders, and the
# shading alone models the form.
source "$(dirname "${BASH_SOURCE[0]}")/lib.sh"
for i in 1 2 3; do
  PANEL="$((W / 2))x$H" strip "fig-4.10-$i" "$EX/dancer.model" "$EX/dancer-variation-$i.anim" \
    "0 1 2 3 4 5" --eye -30.4,13,71.44 --target -1.4,-1,-0.56 --fov 37 --no-shadows
done

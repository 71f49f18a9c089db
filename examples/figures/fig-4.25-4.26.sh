#!/usr/bin/env bash
# SPDX-License-Identifier: Apache-2.0
# Figs 4.25-4.26: a dancing dinosaur (examples/dino-dance.anim), without flesh (the model
# without its skin line) and with flesh (the coats of examples/dino.model's skin). One
# fixed camera for both, looking along (0.3,-0.3,-1) as the default camera did, as close
# as the fleshed Dino's surface over frames 0-14 allows (measured on the renders: its box
# over the frames at a wider field of view, centred and fitted to 0.9 of the panel; the
# default camera fits that box's bounding sphere and left the Dino half the panel's
# height, its dance hard to see). The dance's angles are decision 99's.
source "$(dirname "${BASH_SOURCE[0]}")/lib.sh"
sed '/^skin/d' "$EX/dino.model" >"$tmp/dino-bare.model"
frames="0 2 4 6 8 10 12 14"
camera=(--eye -16.68,23.9,44.27 --target -3.23,10.5,0.07 --fov 36)
strip fig-4.25 "$tmp/dino-bare.model" "$EX/dino-dance.anim" "$frames" "${camera[@]}"
strip fig-4.26 "$EX/dino.model" "$EX/dino-dance.anim" "$frames" "${camera[@]}"

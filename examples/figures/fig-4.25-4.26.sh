#!/usr/bin/env bash
# SPDX-License-Identifier: Apache-2.0
# Figs 4.25-4.26: a dancing dinosaur (examples/dino-dance.anim), without flesh (the model
# without its skin line) and with flesh (the coats of examples/dino.model's skin). One
# fixed camera for both, looking along (0.3,-0.3,-1) as the default camera did, as close
# as the fleshed Dino's surface over frames 0-14 allows (x -20.9..16.0, y -0.7..23.6,
# z -7.2..7.2, measured on a 70-point lattice with clay.Animation): the default camera
# fits that box's bounding sphere and left the Dino half the panel's height, its dance
# hard to see.
source "$(dirname "${BASH_SOURCE[0]}")/lib.sh"
sed '/^skin/d' "$EX/dino.model" >"$tmp/dino-bare.model"
frames="0 2 4 6 8 10 12 14"
camera=(--eye -15.9,24.9,44.2 --target -2.45,11.5,0 --fov 40)
strip fig-4.25 "$tmp/dino-bare.model" "$EX/dino-dance.anim" "$frames" "${camera[@]}"
strip fig-4.26 "$EX/dino.model" "$EX/dino-dance.anim" "$frames" "${camera[@]}"

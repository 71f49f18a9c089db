#!/usr/bin/env bash
# SPDX-License-Identifier: Apache-2.0
# Figs 4.25-4.26: a dancing dinosaur (examples/dino-dance.anim), without flesh (the model
# without its skin line) and with flesh (the coats of examples/dino.model's skin).
source "$(dirname "${BASH_SOURCE[0]}")/lib.sh"
sed '/^skin/d' "$EX/dino.model" >"$tmp/dino-bare.model"
frames="0 2 4 6 8 10 12 14"
strip fig-4.25 "$tmp/dino-bare.model" "$EX/dino-dance.anim" "$frames" --view 0.3,-0.3,-1
strip fig-4.26 "$EX/dino.model" "$EX/dino-dance.anim" "$frames" --view 0.3,-0.3,-1

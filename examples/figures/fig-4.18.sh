#!/usr/bin/env bash
# SPDX-License-Identifier: Apache-2.0
# Fig 4.18: Stickleg jumping with a) firm flesh and b) very loose flesh "that drops on the
# floor before following the motion". a) sets the flesh firmness to 0.9 / 0.9; b) turns
# the follow_through knob to 1 (4.10: looser and heavier flesh, stronger gravity, more
# damping) rather than the thesis's chains of flesh, which Clay's coats do not make.
# The floor is the script's, `floor (0,1,0) 0`.
source "$(dirname "${BASH_SOURCE[0]}")/lib.sh"
frames="0 3 5 7 9 12 16 20"
strip fig-4.18a "$EX/stickleg.model" "$EX/stickleg-jump.anim" "$frames" \
  --set "flesh firmness 0.9 0.9" --floor 0,1,0,0
strip fig-4.18b "$EX/stickleg.model" "$EX/stickleg-jump.anim" "$frames" \
  --knob follow_through=1 --floor 0,1,0,0

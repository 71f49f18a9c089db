#!/usr/bin/env bash
# SPDX-License-Identifier: Apache-2.0
# Fig 4.15, "A lean to the side specified using dance notation: hair is modelled using
# strands of flesh and follows the motion of the head": frames 0-5, where the text follows
# the hair (hanging at 0, stretching over 1-5), then two of the rest of the lean. The
# strands are drawn brown (strand_colour.py; the model's hair is the head's grey) and the
# camera looks from behind her right shoulder, so that the hair hanging down her back is
# seen beside the head rather than over it and the lean to the side still shows.
source "$(dirname "${BASH_SOURCE[0]}")/lib.sh"
STRAND_COLOUR=0.45,0.2,0.07 strip fig-4.15 "$EX/dancer.model" "$EX/dancer-lean-hair.anim" \
  "0 1 2 3 4 5 8 12" --view -0.5,-0.25,-0.83

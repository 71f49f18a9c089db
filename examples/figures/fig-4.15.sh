#!/usr/bin/env bash
# SPDX-License-Identifier: Apache-2.0
# Fig 4.15, "A lean to the side specified using dance notation: hair is modelled using
# strands of flesh and follows the motion of the head": frames 0-5, where the text follows
# the hair (hanging at 0, stretching over 1-5), then two of the rest of the lean. The
# strands are drawn brown (strand_colour.py; the model's hair is the head's grey) and the
# camera looks from behind her right shoulder, so that the hair hanging down her back is
# seen beside the head rather than over it and the lean to the side still shows. The
# camera is fixed on the head, the hair and the shoulders over the frames (their primitives
# span x -9.6..4.2, y 5.5..16.5, z -6.2..5.3 in the motion cache), a close-up: the default
# camera framed the whole Dancer, some 100 pixels tall, and the hair read as a hood.
source "$(dirname "${BASH_SOURCE[0]}")/lib.sh"
STRAND_COLOUR=0.45,0.2,0.07 strip fig-4.15 "$EX/dancer.model" "$EX/dancer-lean-hair.anim" \
  "0 1 2 3 4 5 8 12" --eye 13,19.5,25.5 --target -2.5,11.5,0 --fov 38

#!/usr/bin/env bash
# SPDX-License-Identifier: Apache-2.0
# Fig 4.15, "A lean to the side specified using dance notation: hair is modelled using
# strands of flesh and follows the motion of the head": frames 0-5, where the text follows
# the hair (hanging at 0, stretching over 1-5), then two of the rest of the lean.
source "$(dirname "${BASH_SOURCE[0]}")/lib.sh"
strip fig-4.15 "$EX/dancer.model" "$EX/dancer-lean-hair.anim" "0 1 2 3 4 5 8 12"

#!/usr/bin/env bash
# SPDX-License-Identifier: Apache-2.0
# Fig 4.11, 'A jump in "first" landing in "second" specified using dance notation with
# location change': every frame of examples/dancer-jump.anim (the script of the figure),
# 0 the rest pose to 7 the landing; then the same jump landing as 4.8.3's text tells it,
# examples/dancer-jump-second.anim (decision 74).
source "$(dirname "${BASH_SOURCE[0]}")/lib.sh"
strip fig-4.11 "$EX/dancer.model" "$EX/dancer-jump.anim" "0 1 2 3 4 5 6 7"
strip fig-4.11-second "$EX/dancer.model" "$EX/dancer-jump-second.anim" "0 1 2 3 4 5 6 7"

#!/usr/bin/env bash
# SPDX-License-Identifier: Apache-2.0
# Fig 3.15: a collision between four objects, 3D and a 2D cross-section; then the same
# under `contact max` (docs/contact.md), which fills the printed rule's cavities where
# three or more objects meet.
source "$(dirname "${BASH_SOURCE[0]}")/lib.sh"
still fig-3.15 "$EX/collision-four.model" --axis z --at 0
sed '0,/^iso /s//contact max\n&/' "$EX/collision-four.model" > "$tmp/collision-four-max.model"
still fig-3.15-max "$tmp/collision-four-max.model" --axis z --at 0

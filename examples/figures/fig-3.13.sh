#!/usr/bin/env bash
# SPDX-License-Identifier: Apache-2.0
# Fig 3.13: a collision between three objects, 3D and a 2D cross-section; then the same
# under `contact max` (docs/contact.md), which fills the printed rule's cavity where the
# three objects meet.
source "$(dirname "${BASH_SOURCE[0]}")/lib.sh"
still fig-3.13 "$EX/collision-three.model" --axis z --at 0
sed '0,/^iso /s//contact max\n&/' "$EX/collision-three.model" > "$tmp/collision-three-max.model"
still fig-3.13-max "$tmp/collision-three-max.model" --axis z --at 0

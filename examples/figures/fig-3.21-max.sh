#!/usr/bin/env bash
# SPDX-License-Identifier: Apache-2.0
# Fig 3.21 bottom under `contact max` (docs/contact.md): the four components that meet at
# the centre leave the printed rule's cavity there (fig-3.21.sh); the largest unblendable
# field alone fills it.
source "$(dirname "${BASH_SOURCE[0]}")/lib.sh"
sed '0,/^iso /s//contact max\n&/' "$EX/two-objects-self-collision.model" \
  > "$tmp/two-objects-self-collision-max.model"
still fig-3.21-bottom-max "$tmp/two-objects-self-collision-max.model" --axis z --at 0

#!/usr/bin/env bash
# SPDX-License-Identifier: Apache-2.0
# Fig 4.17: Stickleg dancing a samba: stretch at the hip's middle point (frames 3, 9, 14), squash at
# its extremes (6, 12, 16), the flesh following the hip and coming to rest by frame 19.
source "$(dirname "${BASH_SOURCE[0]}")/lib.sh"
strip fig-4.17 "$EX/stickleg.model" "$EX/stickleg-samba.anim" "0 3 6 9 12 14 16 19"

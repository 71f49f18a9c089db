#!/usr/bin/env bash
# SPDX-License-Identifier: Apache-2.0
# Fig 3.13: a collision between three objects, 3D and a 2D cross-section.
source "$(dirname "${BASH_SOURCE[0]}")/lib.sh"
still fig-3.13 "$EX/collision-three.model" --axis z --at 0

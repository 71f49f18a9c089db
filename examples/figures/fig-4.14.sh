#!/usr/bin/env bash
# SPDX-License-Identifier: Apache-2.0
# Fig 4.14: Stickleg jumps with flesh controlled by a) the geometric restriction method, b) geometric restriction with Lennard-Jones forces.
source "$(dirname "${BASH_SOURCE[0]}")/lib.sh"
strip fig-4.14a "$EX/stickleg.model" "$EX/stickleg-jump.anim" "0 4 8 12 16 20" \
  --set "flesh motion geometric"
strip fig-4.14b "$EX/stickleg.model" "$EX/stickleg-jump.anim" "0 4 8 12 16 20"

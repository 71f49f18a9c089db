#!/usr/bin/env bash
# SPDX-License-Identifier: Apache-2.0
# Fig 3.10: an object built of two blendable components (a joint and its link), 3D and a
# 2D cross-section; the balls of Fig 3.11, blending where those collide.
source "$(dirname "${BASH_SOURCE[0]}")/lib.sh"
still fig-3.10 "$EX/blend-two.model" --axis z --at 0

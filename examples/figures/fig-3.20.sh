#!/usr/bin/env bash
# SPDX-License-Identifier: Apache-2.0
# Fig 3.20: left, all primitives blend; middle, the collision between two legs; right, a 2D cross-section of the collision.
source "$(dirname "${BASH_SOURCE[0]}")/lib.sh"
still fig-3.20-left "$EX/hip-legs-blend-all.model" --axis z --at 0
still fig-3.20 "$EX/hip-legs.model" --axis z --at 0

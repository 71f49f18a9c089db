#!/usr/bin/env bash
# SPDX-License-Identifier: Apache-2.0
# Fig 3.16: self-collision in an object, 3D and a 2D cross-section.
source "$(dirname "${BASH_SOURCE[0]}")/lib.sh"
still fig-3.16 "$EX/self-collision.model" --axis z --at 0

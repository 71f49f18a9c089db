#!/usr/bin/env bash
# SPDX-License-Identifier: Apache-2.0
# Fig 3.7, "Two approaches to unwanted blending (3D and 2D cross sections): overlapping
# objects (left column) and precise contact surface between objects (right column)":
# Fig 3.11's two balls under `contact overlap` (examples/collision-two-overlap.model) and
# under the thesis's contact, each its 3D view beside its cross-section z = 0.
source "$(dirname "${BASH_SOURCE[0]}")/lib.sh"
still fig-3.07-left "$EX/collision-two-overlap.model" --axis z --at 0
still fig-3.07-right "$EX/collision-two.model" --axis z --at 0

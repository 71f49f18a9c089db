#!/usr/bin/env bash
# SPDX-License-Identifier: Apache-2.0
# Fig 3.21: two objects, each in self-collision. Top: no self-collision calculated; bottom: with self-collisions.
# The top 3D view's X-shaped slits are steps of the ABC field, not tears: the blending term
# drops a component where the other object's overtakes it (docs/decisions.md, decision 94).
source "$(dirname "${BASH_SOURCE[0]}")/lib.sh"
still fig-3.21-top "$EX/two-objects-blend-all.model" --axis z --at 0
still fig-3.21-bottom "$EX/two-objects-self-collision.model" --axis z --at 0

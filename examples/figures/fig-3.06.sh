#!/usr/bin/env bash
# SPDX-License-Identifier: Apache-2.0
# Fig 3.6, "A model of Pinocchio's head: Pinocchio's nose grows when he lies - extra
# primitives were added to the nose model to achieve the growing effect. The script gives
# the top left version of the model": examples/pinocchio.model (the first frame), then
# its nose with 2, 4 and 6 primitives more (grow.py writes them as a motion cache).
source "$(dirname "${BASH_SOURCE[0]}")/lib.sh"
"$PYTHON" "$here/grow.py" "$EX/pinocchio.model" Pinocchio/nose 4 2 0.9 "$tmp/nose.jsonl"
strip fig-3.06 "$EX/pinocchio.model" "$tmp/nose.jsonl" "0 1 2 3"

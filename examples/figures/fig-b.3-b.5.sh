#!/usr/bin/env bash
# SPDX-License-Identifier: Apache-2.0
# Appendix B, Fig 3 ("Static image test: 128 primitives, radius 25": 3D and the field on
# the cross-section z = 50, the middle of the 100³ world) and Fig 5 ("Animation test: 128
# primitives, radius 25, randomly moving 100 primitives": frames 0, 2, ..., 10). The scene
# and its motion are the bench's own (clay_appendix_b_bench --write-scene: the same seeds
# and construction as the frames it times); BENCH= another build's bench binary.
source "$(dirname "${BASH_SOURCE[0]}")/lib.sh"
BENCH="${BENCH:-$(dirname "$CLAY")/../bench/clay_appendix_b_bench}"
"$BENCH" --write-scene "$tmp" --count 128 --radius 25 --moved 100 --frames 10
still fig-b.3 "$tmp/scene.model" --axis z --at 50 --region 0,100,0,100 --field \
  --no-primitives --no-legend
strip fig-b.5 "$tmp/scene.model" "$tmp/scene.motion.jsonl" "0 2 4 6 8 10"

#!/usr/bin/env bash
# Appendix B, Fig 3 ("Static image test: 128 primitives, radius 25": 3D and the field on
# the cross-section z = 50, the middle of the 100³ world) and Fig 5 ("Animation test: 128
# primitives, radius 25, randomly moving 100 primitives": frames 0, 2, ..., 10). The scene
# and its motion cache are built the bench's way by appendix_b_scene.py, from another
# random draw (the bench cannot write its scenes out).
source "$(dirname "${BASH_SOURCE[0]}")/lib.sh"
"$PYTHON" "$here/appendix_b_scene.py" 128 25 100 10 "$tmp"
still fig-b.3 "$tmp/scene.model" --axis z --at 50 --region 0,100,0,100 --field \
  --no-primitives --no-legend
strip fig-b.5 "$tmp/scene.model" "$tmp/scene.motion.jsonl" "0 2 4 6 8 10"

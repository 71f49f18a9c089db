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
"$CLAY" render "$tmp/scene.model" --motion "$tmp/scene.motion.jsonl" --frames 0-10 \
  --method exact --width "$((W / 2))" --height "$((H / 2))" --background 1,1,1 \
  --spp "$SPP" -o "$tmp/b5.####.jpg" -q
panels=()
for f in 0 2 4 6 8 10; do panels+=("$(printf '%s/b5.%04d.jpg' "$tmp" "$f")"); done
oiiotool "${panels[@]}" --mosaic "${#panels[@]}x1" -o "$OUT/fig-b.5.png"
echo "$OUT/fig-b.5.png"

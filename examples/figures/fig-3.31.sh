#!/usr/bin/env bash
# SPDX-License-Identifier: Apache-2.0
# Fig 3.31: a component deformed by three consecutive motions, "each row in the figure
# corresponds to one primitive being translated" (one strip per motion: frames 0-8, 8-16,
# 16-24 of chunk-three-pulls.anim), and a last row of the network during the third motion
# (network_frames.py), where the connections the first two left breached are dashed red.
source "$(dirname "${BASH_SOURCE[0]}")/lib.sh"
anim="$EX/chunk-three-pulls.anim"
strip fig-3.31-1 "$EX/clay-chunk.model" "$anim" "0 2 4 6 8"
strip fig-3.31-2 "$EX/clay-chunk.model" "$anim" "8 10 12 14 16"
strip fig-3.31-3 "$EX/clay-chunk.model" "$anim" "16 18 20 22 24"
"$PYTHON" "$here/network_frames.py" "$EX/clay-chunk.model" "$anim" "$tmp/network.png" \
  16,18,20,22,24
oiiotool "$tmp/network.png" --ch R,G,B -o "$OUT/fig-3.31-network.png"
echo "$OUT/fig-3.31-network.png"

#!/usr/bin/env bash
# SPDX-License-Identifier: Apache-2.0
# Figs 3.22-3.25, the coherence diagrams of 3.4.1-3.4.2, from the connections and frames of
# `clay animate` (connections.py): 3.22 the arm's network (examples/arm.model, chains in
# each link, `adjacent on` between each joint and its links); 3.23 two primitives at
# Clay's d_max; 3.24 the same pair with the radii of the thesis's approximation; 3.25 one
# push and one pull (firmness 0.5 0.5).
source "$(dirname "${BASH_SOURCE[0]}")/lib.sh"
# A motion of nothing, so that the cache's header lists the network.
printf 'object Arm\nframes 0 1\nnetwork chain\nadjacent on\ntimes 1 1\n  move upper_arm 0 (0,0,0)\nend\n' \
  > "$tmp/still.anim"
"$PYTHON" "$here/connections.py" types "$EX/arm.model" "$tmp/still.anim" "$tmp/types.png"
oiiotool "$tmp/types.png" --ch R,G,B -o "$OUT/fig-3.22.png"
for pair in 3.23:exact 3.24:approx; do
  "$PYTHON" "$here/connections.py" "${pair#*:}" "$tmp/${pair#*:}.png"
  oiiotool "$tmp/${pair#*:}.png" --ch R,G,B -o "$OUT/fig-${pair%%:*}.png"
done
"$PYTHON" "$here/connections.py" push "$tmp/push.png"
"$PYTHON" "$here/connections.py" pull "$tmp/pull.png"
oiiotool "$tmp/push.png" --ch R,G,B "$tmp/pull.png" --ch R,G,B --mosaic 2x1 -o "$OUT/fig-3.25.png"
ls "$OUT"/fig-3.2[2-5].png

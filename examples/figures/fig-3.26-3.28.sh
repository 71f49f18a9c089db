#!/usr/bin/env bash
# SPDX-License-Identifier: Apache-2.0
# Figs 3.26-3.28: coherence within a component (firmness 0.9/0.5) for three networks of
# connections, each "shown in the first frame": the network as Clay makes it
# (network_frames.py, from the motion cache) before the rendered frames. One fixed camera
# from the front for the three, as close as the chunk's surface over frames 0-10 allows
# (x -5.8..1.9, y -2.1..1.9, z -1.2..1.2 for the three networks, measured on a 70-point
# lattice with clay.Animation): the default camera fits the bounding sphere of that long,
# flat box and left the chunk some 90 pixels tall.
source "$(dirname "${BASH_SOURCE[0]}")/lib.sh"
for net in chain star neighbours; do
  "$PYTHON" "$here/network_frames.py" "$EX/clay-chunk.model" "$EX/chunk-pull-$net.anim" \
    "$tmp/network-$net.png" 0
  oiiotool "$tmp/network-$net.png" --ch R,G,B -o "$tmp/network-$net.jpg"
  FIRST_PANEL="$tmp/network-$net.jpg" \
    strip "fig-3.2x-$net" "$EX/clay-chunk.model" "$EX/chunk-pull-$net.anim" "0 2 4 6 8 10" \
    --eye -1.93,0,9.5 --target -1.93,0,0 --fov 40
done

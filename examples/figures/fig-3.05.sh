#!/usr/bin/env bash
# SPDX-License-Identifier: Apache-2.0
# Fig 3.5, "Specifying a model for a simplified arm: script, appearance graph and model":
# the words of examples/arm.model flowed as the thesis prints scripts (script_text.py),
# its appearance graph as Clay reads it (appearance_graph.py), and the arm rendered.
source "$(dirname "${BASH_SOURCE[0]}")/lib.sh"
"$PYTHON" "$here/script_text.py" "$EX/arm.model" "$tmp/script.png"
"$PYTHON" "$here/appearance_graph.py" "$EX/arm.model" "$tmp/graph.png"
"$CLAY" render --fit surface "$EX/arm.model" --method exact --width "$W" --height "$H" \
  --background 1,1,1 --spp "$SPP" -o "$tmp/arm.jpg" -q
oiiotool "$tmp/script.png" --ch R,G,B "$tmp/graph.png" --ch R,G,B "$tmp/arm.jpg" --mosaic 3x1 \
  -o "$OUT/fig-3.05.png"
echo "$OUT/fig-3.05.png"

#!/usr/bin/env bash
# SPDX-License-Identifier: Apache-2.0
# Fig 4.4, "A script file and a model of a dancer": the words of examples/dancer.model
# flowed as the thesis prints them (script_text.py), beside the Dancer rendered in its
# neutral position.
source "$(dirname "${BASH_SOURCE[0]}")/lib.sh"
"$PYTHON" "$here/script_text.py" "$EX/dancer.model" "$tmp/script.png"
"$CLAY" render --fit surface "$EX/dancer.model" --method exact --width "$W" --height "$H" \
  --background 1,1,1 --spp "$SPP" -o "$tmp/dancer.jpg" -q
oiiotool "$tmp/script.png" --ch R,G,B "$tmp/dancer.jpg" --mosaic 2x1 -o "$OUT/fig-4.04.png"
echo "$OUT/fig-4.04.png"

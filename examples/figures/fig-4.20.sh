#!/usr/bin/env bash
# SPDX-License-Identifier: Apache-2.0
# Fig 4.20, "Initial sketches and the designed appearance graph": the appearance graph of
# examples/dino.model as Clay loads it (appearance_graph.py). The charcoal sketches are
# drawings and are not made.
source "$(dirname "${BASH_SOURCE[0]}")/lib.sh"
"$PYTHON" "$here/appearance_graph.py" "$EX/dino.model" "$tmp/graph.png"
oiiotool "$tmp/graph.png" --ch R,G,B -o "$OUT/fig-4.20.png"
echo "$OUT/fig-4.20.png"

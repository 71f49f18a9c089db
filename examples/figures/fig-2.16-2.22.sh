#!/usr/bin/env bash
# SPDX-License-Identifier: Apache-2.0
# Figs 2.16-2.22, the blending methods of thesis 2.4 from their published formulas beside
# Clay's sum (evaluated by Clay): two Wyvill et al. primitives approaching each other under
# Ricci's, Middleditch and Sears', Rockwood and Owen's, Hoffman and Hopcroft's and the
# R-function unions (chapter2_blends.py); Bloomenthal's procedural blending at a branching
# and McPheeters' smoothing before summation (chapter2_branching.py).
source "$(dirname "${BASH_SOURCE[0]}")/lib.sh"
for fig in 2.16 2.17 2.18 2.19 2.20 2.21 2.22; do
  script=chapter2_blends.py
  [[ "$fig" == 2.21 || "$fig" == 2.22 ]] && script=chapter2_branching.py
  "$PYTHON" "$here/$script" "$fig" "$tmp/fig-$fig.png"
  oiiotool "$tmp/fig-$fig.png" --ch R,G,B -o "$OUT/fig-$fig.png"
  echo "$OUT/fig-$fig.png"
done

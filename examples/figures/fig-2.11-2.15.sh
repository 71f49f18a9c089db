#!/usr/bin/env bash
# SPDX-License-Identifier: Apache-2.0
# Figs 2.11-2.15 from the formulas of thesis 2.3.1-2.3.2: Euclidean and clover distances
# with Blanc and Schlick's potential (chapter2.py); Piet Hein's superellipses, Wyvill and
# Wyvill's superellipse (Clay's Wyvill et al. potential of the scaled distance), the
# triangle cut from the octahedron |x| + |y| + |z| = 1, and Pasko et al.'s blending union
# of a square and a circle (chapter2_shapes.py). None is a Clay primitive.
source "$(dirname "${BASH_SOURCE[0]}")/lib.sh"
for fig in 2.11 2.12 2.13 2.14 2.15; do
  script=chapter2_shapes.py
  [[ "$fig" == 2.11 ]] && script=chapter2.py
  "$PYTHON" "$here/$script" "$fig" "$tmp/fig-$fig.png"
  oiiotool "$tmp/fig-$fig.png" --ch R,G,B -o "$OUT/fig-$fig.png"
  echo "$OUT/fig-$fig.png"
done

#!/usr/bin/env bash
# SPDX-License-Identifier: Apache-2.0
# Figs 2.7-2.9, Kacic-Alesic and Wyvill's Bezier and arctangent potentials and Blanc and
# Schlick's, which Clay does not have: left the potential from its published formula (2.3.1)
# beside Clay's Wyvill et al. potential (dashed, Clay's own values); right the isosurfaces
# of two point generators 1 apart (R = 1) at the caption's isovalues (chapter2.py).
source "$(dirname "${BASH_SOURCE[0]}")/lib.sh"
for fig in 2.7 2.8 2.9; do
  "$PYTHON" "$here/chapter2.py" "$fig" "$tmp/fig-$fig.png"
  oiiotool "$tmp/fig-$fig.png" --ch R,G,B -o "$OUT/fig-$fig.png"
  echo "$OUT/fig-$fig.png"
done

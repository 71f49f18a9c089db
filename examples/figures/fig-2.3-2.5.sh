#!/usr/bin/env bash
# SPDX-License-Identifier: Apache-2.0
# Figs 2.3-2.5 for Blinn's, Nishimura et al.'s and Wyvill et al.'s potentials. Left: the
# potential against distance (R = 1, s = 1; Blinn's k = 12 is the thesis's a = 12, b = 1),
# evaluated by Clay's field on a one-primitive model (potentials.py). Right: isosurfaces of
# two point generators at isovalues .2 to .8 (from the outside inwards), generators 1
# apart, as a field map with those contours.
source "$(dirname "${BASH_SOURCE[0]}")/lib.sh"
for pair in 2.3:Blinn 2.4:Nishimura 2.5:Wyvill; do
  fig="${pair%%:*}" potential="${pair#*:}"
  "$PYTHON" "$here/potentials.py" curve "$potential" "$tmp/$potential-curve.png"
  printf 'iso 0.5\nobject Pair\n  component %s\n    point (-0.5,0,0) %s 1 1\n    point (0.5,0,0) %s 1 1\nend\n' \
    "$potential" "$potential" "$potential" > "$tmp/$potential.model"
  "$CLAY" slice "$tmp/$potential.model" --axis z --at 0 --field \
    --contours 0.2,0.3,0.4,0.6,0.7,0.8 --no-legend --size "$SIZE" -q -o "$tmp/$potential-map.png"
  oiiotool "$tmp/$potential-curve.png" --ch R,G,B "$tmp/$potential-map.png" --ch R,G,B --mosaic 2x1 \
    -o "$OUT/fig-$fig.png"
  echo "$OUT/fig-$fig.png"
done

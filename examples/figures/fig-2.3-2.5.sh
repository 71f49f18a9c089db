#!/usr/bin/env bash
# SPDX-License-Identifier: Apache-2.0
# Figs 2.3-2.5 for Blinn's, Nishimura et al.'s and Wyvill et al.'s potentials. Left: the
# potential against distance (R = 1, s = 1; Blinn's k = 12 is the thesis's a = 12, b = 1),
# evaluated by Clay's field on a one-primitive model (potentials.py). Right: isosurfaces of
# two point generators at isovalues .2 to .8 (from the outside inwards), as a field map
# with those contours. Nishimura's and Wyvill's generators are 1 apart (= R). Blinn's
# Gaussian with a = 12 is 2 exp(-3) = 0.1 halfway between generators 1 apart, below every
# isovalue, so its contours would never merge; 0.6 apart it is 2 exp(-1.08) = 0.68 there:
# the contours .2 to .6 enclose both generators (blended) and .7, .8 each one.
source "$(dirname "${BASH_SOURCE[0]}")/lib.sh"
for triple in 2.3:Blinn:0.3 2.4:Nishimura:0.5 2.5:Wyvill:0.5; do
  IFS=: read -r fig potential x <<< "$triple"
  "$PYTHON" "$here/potentials.py" curve "$potential" "$tmp/$potential-curve.png"
  printf 'iso 0.5\nobject Pair\n  component %s\n    point (-%s,0,0) %s 1 1\n    point (%s,0,0) %s 1 1\nend\n' \
    "$potential" "$x" "$potential" "$x" "$potential" > "$tmp/$potential.model"
  "$CLAY" slice "$tmp/$potential.model" --axis z --at 0 --field \
    --contours 0.2,0.3,0.4,0.6,0.7,0.8 --no-legend --size "$SIZE" -q -o "$tmp/$potential-map.png"
  oiiotool "$tmp/$potential-curve.png" --ch R,G,B "$tmp/$potential-map.png" --ch R,G,B --mosaic 2x1 \
    -o "$OUT/fig-$fig.png"
  echo "$OUT/fig-$fig.png"
done

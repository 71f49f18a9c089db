#!/usr/bin/env bash
# SPDX-License-Identifier: Apache-2.0
# Fig 4.16, "Knob control of animation parameters": the squash_stretch knob against the
# component firmness f_min (left) and f_max (right) it sets, for three initial values
# each, as Clay computes them (knob_curves.py reads them back from `clay animate`'s
# connection ranges on the Tripod). The thesis draws the mapping once, for one parameter.
source "$(dirname "${BASH_SOURCE[0]}")/lib.sh"
"$PYTHON" "$here/knob_curves.py" "$EX/tripod.model" "$EX/tripod.anim" "$tmp/knobs" >/dev/null
oiiotool "$tmp/knobs-fmin.png" --ch R,G,B "$tmp/knobs-fmax.png" --ch R,G,B --mosaic 2x1 \
  -o "$OUT/fig-4.16.png"
echo "$OUT/fig-4.16.png"

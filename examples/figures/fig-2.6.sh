#!/usr/bin/env bash
# SPDX-License-Identifier: Apache-2.0
# Fig 2.6: the potential functions of 2.3.1's three pioneers in one plot (Blinn at the
# bottom, Nishimura et al. in the middle, Wyvill et al. on top), plus Clay's default POV
# dashed, each evaluated by Clay's field on a one-primitive model (potentials.py).
source "$(dirname "${BASH_SOURCE[0]}")/lib.sh"
"$PYTHON" "$here/potentials.py" compare "$tmp/fig-2.6.png"
oiiotool "$tmp/fig-2.6.png" --ch R,G,B -o "$OUT/fig-2.6.png"
echo "$OUT/fig-2.6.png"

#!/usr/bin/env bash
# SPDX-License-Identifier: Apache-2.0
# Fig 4.24, "The animation script for Dino": the words of examples/dino-dance.anim (the
# "dinotation" that Figs 4.25-4.26 render) flowed as the thesis prints its scripts
# (script_text.py; newlines mean nothing in the animation language either). Clay's
# reading of the legible part of the thesis's script, see the script's header.
source "$(dirname "${BASH_SOURCE[0]}")/lib.sh"
"$PYTHON" "$here/script_text.py" "$EX/dino-dance.anim" "$tmp/script.png"
oiiotool "$tmp/script.png" --ch R,G,B -o "$OUT/fig-4.24.png"
echo "$OUT/fig-4.24.png"

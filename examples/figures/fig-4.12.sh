#!/usr/bin/env bash
# SPDX-License-Identifier: Apache-2.0
# Fig 4.12, "A model of Stickleg" (the list of figures' caption; the OCR lost the figure's
# own): the words of examples/stickleg.model as the thesis prints its scripts
# (script_text.py), beside Stickleg's two links and hip joint alone (the model rendered:
# flesh exists only once an animation generates it) and covered with its coat of flesh
# (frame 0 of stickleg-jump.anim, as Fig 4.2 shows it).
source "$(dirname "${BASH_SOURCE[0]}")/lib.sh"
"$PYTHON" "$here/script_text.py" "$EX/stickleg.model" "$tmp/script.png"
render=(--method exact --width "$W" --height "$H" --background 1,1,1 --spp "$SPP" -q)
"$CLAY" render --fit surface "$EX/stickleg.model" "${render[@]}" -o "$tmp/bare.jpg"
"$CLAY" render --fit surface "$EX/stickleg.model" --anim "$EX/stickleg-jump.anim" --frames 0 \
  "${render[@]}" -o "$tmp/flesh.jpg"
oiiotool "$tmp/script.png" --ch R,G,B "$tmp/bare.jpg" "$tmp/flesh.jpg" --mosaic 3x1 \
  -o "$OUT/fig-4.12.png"
echo "$OUT/fig-4.12.png"

#!/usr/bin/env bash
# SPDX-License-Identifier: Apache-2.0
# Fig 4.21, "The modelling script for Dino": the words of examples/dino.model flowed as the
# thesis prints its scripts (script_text.py). The script is Clay's design (the OCR of the
# thesis's is unreadable; see the model's header), so only the layout is the thesis's.
source "$(dirname "${BASH_SOURCE[0]}")/lib.sh"
"$PYTHON" "$here/script_text.py" "$EX/dino.model" "$tmp/script.png"
oiiotool "$tmp/script.png" --ch R,G,B -o "$OUT/fig-4.21.png"
echo "$OUT/fig-4.21.png"

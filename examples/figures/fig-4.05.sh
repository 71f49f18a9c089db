#!/usr/bin/env bash
# SPDX-License-Identifier: Apache-2.0
# Fig 4.5, "Designing a limb in local coordinates: the longitudinal axis is aligned with the
# Y-axis, the top of the limb lies at the origin and its front is the negative Z-axis": the
# two sample limbs of the text, an "arm" and a "head", the Dancer's r_upper_arm and head
# (examples/dancer.model), each cut out of the script as it is into a model of its own, so
# that Clay places it at its local coordinates, drawn with its axes (limb_axes.py).
source "$(dirname "${BASH_SOURCE[0]}")/lib.sh"
panels=()
for spec in r_upper_arm:arm head:head; do
  IFS=: read -r component title <<< "$spec"
  { sed -n '/^iso /p' "$EX/dancer.model"
    echo "object $title colour Grey"
    sed -n "/^component $component /,/blend SUM/p" "$EX/dancer.model"
    echo end; } > "$tmp/$title.model"
  "$PYTHON" "$here/limb_axes.py" "$tmp/$title.model" "$tmp/$title.png" "$title"
  panels+=("$tmp/$title.png" --ch R,G,B)
done
oiiotool "${panels[@]}" --mosaic 2x1 -o "$OUT/fig-4.05.png"
echo "$OUT/fig-4.05.png"

#!/usr/bin/env bash
# SPDX-License-Identifier: Apache-2.0
# Fig 3.1, "An example of unwanted blending, Left: undesired situation, Right: corrected":
# the Dancer with `blendable all` added (every pair of components blends: arms and legs
# melt into the body) beside examples/dancer.model's default blending properties.
# Fig 3.2, "An example of coherence loss, Left: undesired situation, Right: corrected":
# frame 4 of examples/dancer-hand-pull.anim without connections (the hand comes away)
# and with the default coherence (the arm follows the hand).
source "$(dirname "${BASH_SOURCE[0]}")/lib.sh"
render() {  # render OUT.jpg MODEL [OPTIONS...]
  local out="$1" model="$2"
  shift 2
  "$CLAY" render --fit surface "$model" --method exact --width "$W" --height "$H" --background 1,1,1 \
    --spp "$SPP" -o "$out" -q "$@"
}
sed 's/^end$/blendable all\nend/' "$EX/dancer.model" > "$tmp/dancer-blend-all.model"
render "$tmp/all.jpg" "$tmp/dancer-blend-all.model"
render "$tmp/default.jpg" "$EX/dancer.model"
oiiotool "$tmp/all.jpg" "$tmp/default.jpg" --mosaic 2x1 -o "$OUT/fig-3.01.png"
echo "$OUT/fig-3.01.png"
anim=(--anim "$EX/dancer-hand-pull.anim" --frames 4)
render "$tmp/loose.####.jpg" "$EX/dancer.model" "${anim[@]}" --set 'network none' \
  --set 'adjacent off'
render "$tmp/coherent.####.jpg" "$EX/dancer.model" "${anim[@]}"
oiiotool "$tmp/loose.0004.jpg" "$tmp/coherent.0004.jpg" --mosaic 2x1 -o "$OUT/fig-3.02.png"
echo "$OUT/fig-3.02.png"

#!/usr/bin/env bash
# Fig 3.34: Tripod jumping (z is up in this model).
source "$(dirname "${BASH_SOURCE[0]}")/lib.sh"
strip fig-3.34 "$EX/tripod.model" "$EX/tripod.anim" "0 10 20 30 40 50 60 75" \
  --view -7,9,-2 --up 0,0,1 --fov 40

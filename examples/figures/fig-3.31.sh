#!/usr/bin/env bash
# Fig 3.31: a component deformed by three consecutive motions.
source "$(dirname "${BASH_SOURCE[0]}")/lib.sh"
strip fig-3.31 "$EX/clay-chunk.model" "$EX/chunk-three-pulls.anim" "0 4 8 12 16 20 24"

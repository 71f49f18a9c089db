#!/usr/bin/env bash
# Fig 4.17: Stickleg dancing a samba: stretch and squash, the flesh following the hip (follow through).
source "$(dirname "${BASH_SOURCE[0]}")/lib.sh"
strip fig-4.17 "$EX/stickleg.model" "$EX/stickleg-samba.anim" "0 3 6 9 12 15 17 19"

#!/usr/bin/env bash
# SPDX-License-Identifier: Apache-2.0
# Fig 4.9, "A lean to the side specified using a dance notation script": the Dancer without
# flesh (examples/dancer-lean.anim), frames 0-8. Compare Fig 4.15, the same lean with hair.
source "$(dirname "${BASH_SOURCE[0]}")/lib.sh"
strip fig-4.09 "$EX/dancer.model" "$EX/dancer-lean.anim" "0 1 2 3 4 5 6 7 8"

#!/usr/bin/env bash
# SPDX-License-Identifier: Apache-2.0
# Figs 3.29-3.30: a firmer (0.9/0.9) and a looser (0.9/0.2) component under the same pull.
source "$(dirname "${BASH_SOURCE[0]}")/lib.sh"
strip fig-3.29 "$EX/clay-chunk.model" "$EX/chunk-pull-firm.anim" "0 2 4 6 8 10"
strip fig-3.30 "$EX/clay-chunk.model" "$EX/chunk-pull-loose.anim" "0 2 4 6 8 10"

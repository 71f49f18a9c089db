#!/usr/bin/env bash
# SPDX-License-Identifier: Apache-2.0
# Fig 3.8: top, an arm with all its parts blending together; bottom, default blending.
source "$(dirname "${BASH_SOURCE[0]}")/lib.sh"
still fig-3.08-top "$EX/arm-blend-all.model" --axis z --at 0
still fig-3.08-bottom "$EX/arm.model" --axis z --at 0

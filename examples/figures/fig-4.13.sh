#!/usr/bin/env bash
# SPDX-License-Identifier: Apache-2.0
# Fig 4.13, "Lennard-Jones interaction forces between two point masses": Clay's pair force
# of the flesh (lennard_jones.py, from the Python module's clay.lennard_jones_force).
source "$(dirname "${BASH_SOURCE[0]}")/lib.sh"
"$PYTHON" "$here/lennard_jones.py" "$OUT/fig-4.13.png"
echo "$OUT/fig-4.13.png"

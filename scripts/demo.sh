#!/usr/bin/env bash
# Sets Clay up, builds it and runs the main job on the bundled Dancer (thesis Fig 4.4):
# a summary of the model, then the ABC field probed at a few points of its body.
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
build="${CLAY_BUILD_DIR:-$root/build}"

"$root/scripts/build.sh"
clay="$build/cli/clay"
"$clay" info "$root/examples/dancer.model"
echo
"$clay" field "$root/examples/dancer.model" --points "$root/examples/dancer-probe.pts"

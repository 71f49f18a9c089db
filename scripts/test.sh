#!/usr/bin/env bash
# Sets Clay up, builds it and runs the whole test suite through CTest. VTK renders through
# X only, so the suite runs under a virtual display (xvfb-run). Tests assert no timings; a
# hang fails its test after --timeout seconds (the slowest test takes under a minute).
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
build="${CLAY_BUILD_DIR:-$root/build}"

"$root/scripts/build.sh"
cd "$build"
xvfb-run -a ctest --output-on-failure --timeout 900 --parallel "$(nproc)" "$@"

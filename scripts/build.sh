#!/usr/bin/env bash
# Sets Clay up on this machine and builds it: installs the Debian packages it needs (only
# those missing), configures with CMake + Ninja (Release) and builds into build/.
# Environment: CLAY_BUILD_DIR (default build), CLAY_BUILD_TYPE (default Release).
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
build="${CLAY_BUILD_DIR:-$root/build}"

"$root/scripts/install-deps.sh"

if [ ! -f "$build/build.ninja" ]; then
  launcher=()
  # A compiler cache, where one is installed, makes rebuilds of other checkouts cheap.
  if command -v ccache >/dev/null; then
    launcher=(-DCMAKE_CXX_COMPILER_LAUNCHER=ccache -DCMAKE_C_COMPILER_LAUNCHER=ccache)
  fi
  cmake -S "$root" -B "$build" -G Ninja "${launcher[@]}" \
    -DCMAKE_BUILD_TYPE="${CLAY_BUILD_TYPE:-Release}" -DCLAY_WERROR=ON >&2
fi
cmake --build "$build" --parallel "$(nproc)" >&2
echo "clay: built $build/cli/clay" >&2

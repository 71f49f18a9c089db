#!/usr/bin/env bash
# SPDX-License-Identifier: Apache-2.0
# Sets Clay up on this machine and builds it: installs the Debian packages it needs (only
# those missing) and the Python environment .venv (scripts/setup-python.sh), configures with
# CMake + Ninja (Release), builds into build/ and installs the Python module into .venv
# (scripts/install-python-module.sh, which builds the module's own targets).
# Arguments: the CMake targets to build (default: all of them, the tests, benchmarks and fuzz
# replays included; scripts/demo.sh builds only `clay`, what it runs).
# Environment: CLAY_BUILD_DIR (default build), CLAY_BUILD_TYPE (default Release), CLAY_VENV.
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
build="${CLAY_BUILD_DIR:-$root/build}"

"$root/scripts/install-deps.sh"
"$root/scripts/setup-python.sh"
python="${CLAY_VENV:-$root/.venv}/bin/python"

# Configure when there is no build yet, or the build predates the module or another venv.
if [ ! -f "$build/build.ninja" ] ||
   ! grep -qx 'CLAY_BUILD_PYTHON:BOOL=ON' "$build/CMakeCache.txt" 2>/dev/null ||
   ! grep -qx "Python_EXECUTABLE:FILEPATH=$python" "$build/CMakeCache.txt" 2>/dev/null; then
  launcher=()
  # A compiler cache, where one is installed, makes rebuilds of other checkouts cheap.
  if command -v ccache >/dev/null; then
    launcher=(-DCMAKE_CXX_COMPILER_LAUNCHER=ccache -DCMAKE_C_COMPILER_LAUNCHER=ccache)
  fi
  cmake -S "$root" -B "$build" -G Ninja "${launcher[@]}" \
    -DCMAKE_BUILD_TYPE="${CLAY_BUILD_TYPE:-Release}" -DCLAY_WERROR=ON \
    -DCLAY_BUILD_PYTHON=ON -DPython_EXECUTABLE:FILEPATH="$python" >&2
fi
targets=()
for target in "$@"; do targets+=(--target "$target"); done
cmake --build "$build" --parallel "$(nproc)" "${targets[@]}" >&2
echo "clay: built $build/cli/clay" >&2
CLAY_BUILD_DIR="$build" "$root/scripts/install-python-module.sh"

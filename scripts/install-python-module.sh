#!/usr/bin/env bash
# SPDX-License-Identifier: Apache-2.0
# Installs the `clay` Python package into .venv from the CMake build directory that
# scripts/build.sh built (the module clay._core is built there with the clay executable, from
# the same static libraries): pip only packages what is built, in a second or two. Also puts
# clay-usd, clay-farm and clay-plot (what `clay usd`, `clay farm` and `clay volume --plot`
# run) into .venv/bin, and links them beside the built clay (BUILD/cli), where clay looks
# for its external commands.
# Environment: CLAY_BUILD_DIR (default build), CLAY_BUILD_TYPE (default Release), CLAY_VENV.
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
build="${CLAY_BUILD_DIR:-$root/build}"
venv="${CLAY_VENV:-$root/.venv}"

"$venv/bin/python" -m pip install -q --no-build-isolation --no-deps --force-reinstall \
  -Cbuild-dir="$build" -Ccmake.build-type="${CLAY_BUILD_TYPE:-Release}" "$root" >&2
echo "clay: Python module installed in $venv ($("$venv/bin/python" -c 'import clay; print(clay.__file__)'))" >&2
for tool in clay-usd clay-farm clay-plot; do
  ln -sfn "$venv/bin/$tool" "$build/cli/$tool"
done

#!/usr/bin/env bash
# SPDX-License-Identifier: Apache-2.0
# Sets Clay up, builds it and runs the whole test suite through CTest. VTK renders through
# X only, so the suite runs under a virtual display (xvfb-run). Tests assert no absolute
# timings (the one comparison of times, tests/python/test_gil.py, is relative to the call it
# times and allows three tries); a hang fails its test after --timeout seconds. Blender (bpy,
# scripts/setup-blender.sh) is set up for tests/python/test_blender.py unless CLAY_BLENDER=0.
# Then, unless CTest arguments were given or CLAY_FUZZ_CI=0, the short sanitized fuzz run:
# a clang build of the fuzz targets, a replay of every seed, reproducer and committed corpus
# input under ASan+UBSan, and 30 s of fuzzing a target (scripts/fuzz.sh ci, about 7 min).
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
build="${CLAY_BUILD_DIR:-$root/build}"

"$root/scripts/build.sh"
# Blender for tests/python/test_blender.py: bpy in a venv of its own (.venv-blender, about
# 20 s on a fresh machine, nothing after); CLAY_BLENDER=0 skips it, and the test with it.
if [[ "${CLAY_BLENDER:-1}" != 0 ]]; then
  "$root/scripts/setup-blender.sh"
  export CLAY_BLENDER_PYTHON="${CLAY_BLENDER_VENV:-$root/.venv-blender}/bin/python"
else
  export CLAY_BLENDER_SKIP=1
fi
# The pure-Python package: ruff, and mypy --strict on its sources with the built module's
# stub (_core.pyi) beside them, in a copy (pyproject.toml says how; errors name python/clay).
"$root/.venv/bin/ruff" check "$root/python/clay" "$root/tests/support"
typed="$build/python-typed"
rm -rf "$typed" && mkdir -p "$typed" && cp -r "$root/python/clay" "$typed/"
cp "$build/python/clay/_core.pyi" "$typed/clay/"
(cd "$root" && .venv/bin/mypy "$typed/clay" | sed "s|$typed/clay|python/clay|g")
cd "$build"
xvfb-run -a ctest --output-on-failure --timeout 900 --parallel "$(nproc)" "$@"
if [[ $# -eq 0 && "${CLAY_FUZZ_CI:-1}" != 0 ]]; then
  "$root/scripts/fuzz.sh" ci
fi

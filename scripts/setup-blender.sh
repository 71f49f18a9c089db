#!/usr/bin/env bash
# SPDX-License-Identifier: Apache-2.0
# Sets up the Blender the tests run, idempotently: the virtual environment .venv-blender/ at
# the repository root, made from Debian's /usr/bin/python3 (3.11, what bpy 4.2 needs) WITHOUT
# the system site-packages, with the pinned packages of requirements-blender.txt (bpy, Blender
# as a Python module, about 350 MB, and the NumPy it was built for). It cannot be .venv:
# Debian's pyopenvdb there needs NumPy 1.24. A second run with nothing changed takes a
# fraction of a second (a stamp file, as scripts/setup-python.sh does).
# tests/python/test_blender.py runs Blender as .venv-blender/bin/python (CLAY_BLENDER_PYTHON).
# Environment: CLAY_BLENDER_VENV (default <repo>/.venv-blender).
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
# shellcheck source=scripts/venv.sh
. "$root/scripts/venv.sh"
# Without the system site-packages: Debian's NumPy would shadow bpy's. The check loads
# Blender's own Python modules (bpy, its OpenVDB and USD).
ensure_venv "${CLAY_BLENDER_VENV:-$root/.venv-blender}" false "$root/requirements-blender.txt" \
  "Blender environment" 'import bpy, sys; sys.exit(bpy.app.version < (4, 2, 0))'

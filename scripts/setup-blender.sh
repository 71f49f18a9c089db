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
venv="${CLAY_BLENDER_VENV:-$root/.venv-blender}"
requirements="$root/requirements-blender.txt"
base=/usr/bin/python3

# A venv of another interpreter, or one with the system site-packages (Debian's NumPy would
# shadow bpy's), or made for another place, is remade.
if [ -x "$venv/bin/python" ] && ! grep -qx 'include-system-site-packages = false' "$venv/pyvenv.cfg" 2>/dev/null; then
  echo "clay: $venv has the system site-packages; remaking it" >&2
  rm -rf "$venv"
fi
if [ -x "$venv/bin/python" ] &&
   [ "$("$venv/bin/python" -c 'import sys; print(sys.base_prefix)' 2>/dev/null)" != /usr ]; then
  echo "clay: $venv was not made from $base; remaking it" >&2
  rm -rf "$venv"
fi
if [ -x "$venv/bin/python" ]; then
  made_for="$(sed -n 's/^command = .* \(\/[^ ]*\)$/\1/p' "$venv/pyvenv.cfg" 2>/dev/null)"
  if [ -n "$made_for" ] && [ "$(realpath -m "$made_for")" != "$(realpath -m "$venv")" ]; then
    echo "clay: $venv was made for $made_for; remaking it" >&2
    rm -rf "$venv"
  fi
fi
if [ ! -x "$venv/bin/python" ]; then
  echo "clay: making the Blender environment $venv" >&2
  "$base" -m venv "$venv"
fi

stamp="$venv/.clay-requirements"
want="$(cat "$requirements" <("$venv/bin/python" -VV) | sha256sum | cut -d' ' -f1)"
if [ "$(cat "$stamp" 2>/dev/null)" != "$want" ]; then
  echo "clay: installing bpy (requirements-blender.txt) into $venv" >&2
  "$venv/bin/python" -m pip install -q --upgrade 'pip==26.3.1'
  "$venv/bin/python" -m pip install -q -r "$requirements"
  # Fails loudly if broken; Blender's own Python modules (bpy, its OpenVDB and USD) load.
  "$venv/bin/python" -c 'import bpy, sys; sys.exit(bpy.app.version < (4, 2, 0))'
  echo "$want" >"$stamp"
fi
echo "clay: Blender environment $venv ready" >&2

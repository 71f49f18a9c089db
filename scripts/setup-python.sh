#!/usr/bin/env bash
# SPDX-License-Identifier: Apache-2.0
# Sets up Clay's Python environment, idempotently: the virtual environment .venv/ at the
# repository root, made from Debian's /usr/bin/python3 with --system-site-packages (so
# Debian's pyopenvdb and numpy stay importable), with the pinned packages of
# requirements-dev.txt. A second run with nothing changed takes a fraction of a second.
# Building and installing the `clay` module itself is scripts/install-python-module.sh.
# Environment: CLAY_VENV (default <repo>/.venv).
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
venv="${CLAY_VENV:-$root/.venv}"
requirements="$root/requirements-dev.txt"
base=/usr/bin/python3

# A venv made by another interpreter, or without the system site-packages, is remade.
if [ -x "$venv/bin/python" ] && ! grep -qx 'include-system-site-packages = true' "$venv/pyvenv.cfg" 2>/dev/null; then
  echo "clay: $venv lacks the system site-packages; remaking it" >&2
  rm -rf "$venv"
fi
if [ -x "$venv/bin/python" ] &&
   [ "$("$venv/bin/python" -c 'import sys; print(sys.base_prefix)' 2>/dev/null)" != /usr ]; then
  echo "clay: $venv was not made from $base; remaking it" >&2
  rm -rf "$venv"
fi
# A venv made for another place (a copied or moved checkout) has its scripts' #! lines
# pointing there, where anyone might create a python: remade here.
if [ -x "$venv/bin/python" ]; then
  made_for="$(sed -n 's/^command = .* \(\/[^ ]*\)$/\1/p' "$venv/pyvenv.cfg" 2>/dev/null)"
  if [ -n "$made_for" ] && [ "$(realpath -m "$made_for")" != "$(realpath -m "$venv")" ]; then
    echo "clay: $venv was made for $made_for; remaking it" >&2
    rm -rf "$venv"
  fi
fi
if [ ! -x "$venv/bin/python" ]; then
  echo "clay: making the Python environment $venv" >&2
  "$base" -m venv --system-site-packages "$venv"
fi

# Reinstall only when the requirements (or the interpreter) changed since the last run.
stamp="$venv/.clay-requirements"
want="$(cat "$requirements" <("$venv/bin/python" -VV) | sha256sum | cut -d' ' -f1)"
if [ "$(cat "$stamp" 2>/dev/null)" != "$want" ]; then
  echo "clay: installing the Python packages of requirements-dev.txt into $venv" >&2
  "$venv/bin/python" -m pip install -q --upgrade 'pip==26.3.1'
  "$venv/bin/python" -m pip install -q -r "$requirements"
  "$venv/bin/python" -c 'import pyopenvdb, numpy, pxr, nanobind' # fails loudly if broken
  echo "$want" >"$stamp"
fi
echo "clay: Python environment $venv ready" >&2

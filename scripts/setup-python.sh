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
# shellcheck source=scripts/venv.sh
. "$root/scripts/venv.sh"
ensure_venv "${CLAY_VENV:-$root/.venv}" true "$root/requirements-dev.txt" "Python environment" \
  'import pyopenvdb, numpy, pxr, nanobind'

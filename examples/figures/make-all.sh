#!/usr/bin/env bash
# SPDX-License-Identifier: Apache-2.0
# Makes every figure of examples/figures/ into out/figures/ (or $OUT) with Clay's own
# commands. Usage: examples/figures/make-all.sh [OUT] (CLAY= the binary, SIZE= WxH per
# panel, default 640x480, SPP= samples per pixel of the 3D pictures, default 4). Without
# an X display it re-runs itself under xvfb-run, which `clay slice` needs for VTK's
# off-screen rendering.
set -euo pipefail
here="$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)"
root="$(cd "$here/../.." && pwd)"
export CLAY="${CLAY:-$root/build/cli/clay}"
export OUT="${1:-${OUT:-$root/out/figures}}"
export SIZE="${SIZE:-640x480}"
export SPP="${SPP:-4}"
if [[ -z "${DISPLAY:-}" ]]; then exec xvfb-run -a "$0" "$@"; fi
[[ -x "$CLAY" ]] || { echo "make-all.sh: no clay binary at $CLAY (run scripts/build.sh)" >&2; exit 1; }
start=$SECONDS
for script in "$here"/fig-*.sh; do
  echo "== $(basename "$script")" >&2
  "$script" >&2
done
echo "figures in $OUT ($((SECONDS - start)) s)" >&2

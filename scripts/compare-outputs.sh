#!/usr/bin/env bash
# SPDX-License-Identifier: Apache-2.0
# Compares the outputs of two clay builds on every bundled example, byte for byte: each
# model's description (`clay info --json`), the field at a lattice of points (`clay field
# --json`), the baked grids of every model and animation (`clay bake`, all grids), a mesh
# (`clay mesh`), an exact render (`clay render --method exact`), a slice (`clay slice`) and
# a USD stage of a baked sequence (the clay-usd tool of each side's Python package). Used to
# show that a change leaves the behaviour bit for bit as it was (issue 18: `contact sum` is
# the default; issue 22: the house moved with no change). Prints one line per output and
# exits 1 if any differs.
#
#   scripts/compare-outputs.sh OLD_CLAY NEW_CLAY [WORKDIR]
#
# OLD_CLAY "-" reuses WORKDIR/old from an earlier run (outputs of a build since replaced);
# NEW_CLAY "-" makes WORKDIR/old alone, for such a later run.
# CLAY_OLD_PYTHONPATH / CLAY_NEW_PYTHONPATH: where each side's `clay` package is (for the
# stage), default the .venv's own.
set -euo pipefail
old="$1"
new="$2"
work="${3:-$(mktemp -d)}"
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
ex="$root/examples"
mkdir -p "$work/old" "$work/new"
sides=(old new)
[[ $old == - ]] && sides=(new)
[[ $new == - ]] && sides=(old)  # the old side's outputs alone, to compare later
venv_python="${CLAY_VENV:-$root/.venv}/bin/python"
differ=0
compare() {  # NAME: compares work/old/NAME with work/new/NAME
  [[ $new == - ]] && return 0
  # A .vdb file's header holds a random UUID (36 bytes from offset 21), an .exr file the
  # time it was written (OpenImageIO's DateTime): skip those.
  if /usr/bin/python3 - "$work/old/$1" "$work/new/$1" <<'PY'; then
import re, sys
a, b = (open(p, "rb").read() for p in sys.argv[1:3])
if sys.argv[1].endswith(".vdb"):
    a, b = a[:21] + a[57:], b[:21] + b[57:]
if sys.argv[1].endswith(".exr"):
    stamp = re.compile(rb"\d{4}:\d\d:\d\d \d\d:\d\d:\d\d")
    a, b = stamp.sub(b"", a, count=1), stamp.sub(b"", b, count=1)
sys.exit(0 if a == b else 1)
PY
    echo "identical  $1"
  else
    echo "DIFFERENT  $1"
    differ=1
  fi
}
run() {  # NAME COMMAND...: runs the command with both binaries, output in DIR/NAME
  local name="$1"
  shift
  for side in "${sides[@]}"; do
    local bin="$old"
    [[ $side == new ]] && bin="$new"
    (cd "$work/$side" && "$bin" "${@//@OUT@/$work/$side/$name}" >"$work/$side/$name.stdout" 2>/dev/null) || true
  done
  compare "$name.stdout"
}

# The field at 2197 points of each model's bounds, with gradients (17 significant digits).
for model in "$ex"/*.model; do
  name="$(basename "$model" .model)"
  pts="$work/$name.pts"
  bounds_clay="$new"
  [[ $new == - ]] && bounds_clay="$old"
  "$bounds_clay" info --json "$model" | /usr/bin/python3 -c '
import json, sys
b = json.load(sys.stdin)["bounds"]
lo, hi = b["min"], b["max"]
n = 13
for i in range(n):
    for j in range(n):
        for k in range(n):
            t = [(i + 0.5) / n, (j + 0.5) / n, (k + 0.5) / n]
            print(" ".join(repr(lo[a] + (hi[a] - lo[a]) * t[a]) for a in range(3)))
' >"$pts"
  run "$name.info" info --json "$model"
  run "$name.field" field "$model" --points "$pts" --json
  # (".still": an animation below has the same name, and its bake the same file names.)
  run "$name.still" bake "$model" --voxel 0.25 --grids all -o @OUT@.####.vdb -q
  compare "$name.still.0001.vdb"
done
# Animations: every script baked, with its motion cache.
for pair in "stickleg.model stickleg-samba.anim" "stickleg.model stickleg-jump.anim" \
  "dancer.model dancer-jump-hair.anim" "tripod.model tripod.anim" \
  "clay-chunk.model chunk-three-pulls.anim"; do
  set -- $pair
  name="${2%.anim}"
  run "$name.animate" animate "$ex/$1" "$ex/$2" -o @OUT@.jsonl -q
  compare "$name.animate.jsonl"
  run "$name.bake" bake "$ex/$1" --anim "$ex/$2" --frames 0-6 --voxel 0.3 --grids all \
    -o @OUT@.####.vdb -q
  for f in 0000 0003 0006; do compare "$name.bake.$f.vdb"; done
done
# A mesh and an exact render of the collisions.
for name in collision-three collision-four two-objects-self-collision; do
  run "$name.mesh" mesh "$ex/$name.model" --voxel 0.05 -o @OUT@.ply -q
  compare "$name.mesh.ply"
  run "$name.render" render "$ex/$name.model" --method exact --width 200 --height 150 \
    -o @OUT@.exr -q
  compare "$name.render.exr"
done
# A slice through each collision, and the USD stage of a baked sequence (relative paths,
# so that the two sides' stages can be the same bytes).
for name in collision-three collision-four; do
  run "$name.slice" slice "$ex/$name.model" --axis z --size 400x300 -o @OUT@.png -q
  compare "$name.slice.png"
done
for side in "${sides[@]}"; do
  pp="${CLAY_OLD_PYTHONPATH:-}"
  [[ $side == new ]] && pp="${CLAY_NEW_PYTHONPATH:-}"
  (cd "$work/$side" && PYTHONPATH="$pp" "$venv_python" - <<'PY' >stage.stdout 2>&1) || true
import sys
try:
    from clay.stage.write import write_stage
except ImportError:
    from clay.stage import write_stage
write_stage("stickleg-samba.bake.####.vdb", "stickleg-samba.usda", fps=24.0, name="stickleg")
PY
done
compare "stickleg-samba.usda"
echo "outputs in $work"
exit "$differ"

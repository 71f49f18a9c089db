#!/usr/bin/env bash
# SPDX-License-Identifier: Apache-2.0
# Sets Clay up (Debian packages, the .venv with the clay Python module), builds it and runs
# the main job on the bundled Dancer (thesis Fig 4.4): her jump of Fig 4.11 with hair
# strands of flesh (Fig 4.19a) animated into a motion cache (dance notation, Lennard-Jones
# flesh), then baked into a .vdb sequence that Houdini, Blender and OpenVDB's tools read,
# with a USD stage of it (docs/pipeline.md), and one frame's contents listed.
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
build="${CLAY_BUILD_DIR:-$root/build}"
out="${CLAY_DEMO_OUT:-$root/out/dancer-jump}"

# Only what the demo runs: the clay command (and its image plugin); the module comes with
# the install step. scripts/test.sh builds the rest.
"$root/scripts/build.sh" clay
clay="$build/cli/clay"
mkdir -p "$out"
# sed reads the whole listing (head would leave clay a SIGPIPE, fatal under pipefail).
"$clay" info "$root/examples/dancer.model" | sed -n 1p
"$clay" animate "$root/examples/dancer.model" "$root/examples/dancer-jump-hair.anim" \
  -o "$out/dancer-jump.motion.jsonl"
"$clay" bake "$root/examples/dancer.model" --motion "$out/dancer-jump.motion.jsonl" \
  --voxel 0.25 -o "$out/dancer.####.vdb" --usd "$out/dancer.usda"
echo
"$clay" info "$out/dancer.0009.vdb" | grep -v '^  clay_components'
echo
echo "Frames 0-30 in $out/ — open them in Houdini (File SOP; \`density\` renders as it is, \`vel\`"
echo "drives motion blur in Karma), Blender (Add > Volume > Import OpenVDB; Velocity Grid: vel),"
echo "mesh one (clay mesh $out/dancer.0009.vdb -o dancer.ply) or render"
echo "the sequence (clay render '$out/dancer.####.vdb' -o dancer.####.png). The USD stage"
echo "$out/dancer.usda loads in Houdini Solaris, Blender and usdview (docs/pipeline.md);"
echo "from Python: .venv/bin/python examples/python/dancer_slice.py (docs/python.md)."

#!/usr/bin/env bash
# Sets Clay up, builds it and runs the main job on the bundled Dancer (thesis Fig 4.4):
# its five-frame arm sway (a motion cache) baked into a .vdb sequence that Houdini,
# Blender and OpenVDB's tools read, then the first frame's contents listed.
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
build="${CLAY_BUILD_DIR:-$root/build}"
out="${CLAY_DEMO_OUT:-$root/out/dancer-sway}"

"$root/scripts/build.sh"
clay="$build/cli/clay"
"$clay" info "$root/examples/dancer.model" | head -n 1
"$clay" bake "$root/examples/dancer.model" --motion "$root/examples/dancer-sway.motion.jsonl" \
  --voxel 0.15 -o "$out/dancer.####.vdb"
echo
"$clay" info "$out/dancer.0001.vdb" | grep -v '^  clay_components'
echo
echo "Frames in $out/ — open them in Houdini (File SOP), Blender (Add > Volume > Import"
echo "OpenVDB) or mesh one: vdb_tool -read $out/dancer.0001.vdb -ls2mesh -write dancer.obj"

#!/usr/bin/env bash
# The figures of docs/farm.md: `clay farm bake` against a plain `clay bake` of the same
# frames on this machine, every bake limited to one thread (--threads 1).
#   1. overhead: plain bake vs the farm with one local worker (default chunk);
#   2. one and two local workers;
#   3. the chunk-size trade-off (one worker, chunks of $CHUNKS frames).
# Usage: bench/farm_bench.sh [REPEATS]  (env CLAY: the clay binary, default build/cli/clay;
# MODEL, ANIM, FRAMES, VOXEL: the job, default the Dancer's jump with hair, 1-24, 0.25;
# CHUNKS: the chunk sizes, default "1 2 4 8 24", "" for none).
# Prints one line per run: what, wall seconds. About 4 minutes with REPEATS=2 at voxel
# 0.25; VOXEL=0.125 CHUNKS= bench/farm_bench.sh takes about 6.
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
clay="${CLAY:-$root/build/cli/clay}"
model="${MODEL:-$root/examples/dancer.model}"
anim="${ANIM:-$root/examples/dancer-jump-hair.anim}"
frames="${FRAMES:-1-24}"
voxel="${VOXEL:-0.25}"
chunks="${CHUNKS-1 2 4 8 24}"
repeats="${1:-2}"
work="$(mktemp -d)"
trap 'rm -rf "$work"' EXIT

run() {  # run NAME COMMAND...: wall seconds of COMMAND on fresh output
  local name="$1"; shift
  rm -rf "$work/out"
  local t0 t1
  t0=$(date +%s.%N)
  "$@" >/dev/null 2>"$work/log" || { cat "$work/log" >&2; exit 1; }
  t1=$(date +%s.%N)
  printf '%-28s %6.2f s\n' "$name" "$(echo "$t1 - $t0" | bc)"
}

for r in $(seq "$repeats"); do
  run "plain clay bake" "$clay" bake "$model" --anim "$anim" --frames "$frames" \
    --voxel "$voxel" --threads 1 -o "$work/out/d.####.vdb" -q
  for k in 1 2; do
    run "farm, $k local worker(s)" "$clay" farm bake "$model" --anim "$anim" \
      --frames "$frames" --voxel "$voxel" --threads 1 -o "$work/out/d.####.vdb" --workers "$k" -q
  done
  for n in $chunks; do
    run "farm, 1 worker, chunk $n" "$clay" farm bake "$model" --anim "$anim" \
      --frames "$frames" --voxel "$voxel" --threads 1 -o "$work/out/d.####.vdb" --workers 1 \
      --chunk "$n" -q
  done
done

#!/usr/bin/env bash
# Measures Clay on the large inputs of bench/large_inputs.py (docs/benchmarks/large-inputs.md):
# for each, the load (`clay info`), a one-frame bake at a voxel size that fits the default
# budget, and a bake at a voxel size the budget refuses; wall time and peak RSS of each from
# GNU time, with the estimate clay printed. Usage: bench/large_inputs.sh [CLAY] [REPEAT]
# (defaults build/cli/clay, 1). Prints one tab-separated line a run to stdout.
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
clay="${1:-$root/build/cli/clay}"
repeat="${2:-1}"
python="$root/.venv/bin/python"
[[ -x "$python" ]] || python=python3
dir="$(mktemp -d)"
trap 'rm -rf "$dir"' EXIT
"$python" "$root/bench/large_inputs.py" "$dir"

# run LABEL MODEL ARGS...: one line "label  model  exit  seconds  peak-MB  last stderr line"
run() {
  local label="$1" model="$2"
  shift 2
  local status=0
  /usr/bin/time -f "%e %M" -o "$dir/time" "$clay" "$@" >"$dir/out" 2>"$dir/err" || status=$?
  local seconds kb
  read -r seconds kb < <(tail -1 "$dir/time")
  local said
  said="$( (grep -v '^Command exited' "$dir/err" || head -1 "$dir/out") | tail -1 | cut -c1-160)"
  printf '%s\t%s\t%d\t%s\t%d\t%s\n' "$label" "$model" "$status" "$seconds" "$((kb / 1024))" "$said"
}

printf 'run\tmodel\texit\tseconds\tpeak MB\tclay said\n'
for ((r = 0; r < repeat; r++)); do
  for m in one-component-100k one-component-65k objects-10k chain-5000; do
    run load "$m" info "$dir/$m.model"
    run bake-0.25 "$m" bake "$dir/$m.model" --voxel 0.25 --grids density -o "$dir/$m.vdb"
    run bake-0.05 "$m" bake "$dir/$m.model" --voxel 0.05 --grids density -o "$dir/$m-fine.vdb"
    rm -f "$dir"/*.vdb
  done
done

#!/usr/bin/env bash
# SPDX-License-Identifier: Apache-2.0
# Appendix B, Figs 4, 6 and 7: the plots of its Tables 1-8 (grid-data time against the
# primitives' radius, static scene; time per frame against the number of primitives moved,
# animation), drawn from bench/appendix_b_bench.cpp's own Markdown output beside the
# thesis's tables (appendix_b.py). The full run takes 25 minutes, too long for make-all.sh,
# so this plots the run recorded in docs/benchmarks/appendix-b.md; APPENDIX_B_RUN=FILE
# plots another (`clay_appendix_b_bench > FILE`; a --quick run has none of these tables).
source "$(dirname "${BASH_SOURCE[0]}")/lib.sh"
run="${APPENDIX_B_RUN:-$EX/../docs/benchmarks/appendix-b.md}"
# Fig 4: one panel per primitive count (32, 128); Figs 6 and 7: one per radius (20, 40, 50).
mosaic() {
  local name="$1" panels=()
  shift
  mapfile -t panels < <("$@")
  local args=()
  for p in "${panels[@]}"; do args+=("$p" --ch R,G,B); done
  oiiotool "${args[@]}" --mosaic "${#panels[@]}x1" -o "$OUT/$name.png"
  echo "$OUT/$name.png"
}
mosaic fig-b.4 "$PYTHON" "$here/appendix_b.py" static "$run" "$tmp/b4"
mosaic fig-b.6 "$PYTHON" "$here/appendix_b.py" animation "$run" 32 "$tmp/b6"
mosaic fig-b.7 "$PYTHON" "$here/appendix_b.py" animation "$run" 128 "$tmp/b7"

# SPDX-License-Identifier: Apache-2.0
# Shared by the figure scripts: source it, then call `still` or `strip`.
# CLAY (the binary), PYTHON (an interpreter that imports clay, for the plots), OUT (the
# output directory), SIZE (WxH of each panel) and SPP (samples per pixel of the 3D
# pictures, default 4: smooth silhouettes) come from make-all.sh; the scripts also run
# alone from a build: CLAY=build/cli/clay ./fig-3.11.sh
set -euo pipefail
here="$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)"
EX="$(cd "$here/.." && pwd)"
CLAY="${CLAY:-$(cd "$EX/.." && pwd)/build/cli/clay}"
OUT="${OUT:-$(cd "$EX/.." && pwd)/out/figures}"
SIZE="${SIZE:-640x480}"
SPP="${SPP:-4}"
# The plots (matplotlib) evaluate Clay through its Python module, installed in .venv by
# scripts/build.sh.
PYTHON="${PYTHON:-$(cd "$EX/.." && pwd)/.venv/bin/python}"
W="${SIZE%x*}"
H="${SIZE#*x}"
mkdir -p "$OUT"
tmp="$(mktemp -d)"
trap 'rm -rf "$tmp"' EXIT

# The 3D pictures are framed by `clay render`'s default camera, which covers the subject
# over every frame rendered (pass --view to turn it, not --eye, which would fix it), fitted
# to the isosurface (--fit surface) rather than the areas of influence around it.

# still NAME MODEL [SLICE OPTIONS...] [-- RENDER OPTIONS...]: the exact 3D picture of the
# model beside its cross-section (`clay slice`), as OUT/NAME.png.
still() {
  local name="$1" model="$2"
  shift 2
  local slice=() render=()
  while (($#)); do
    if [[ "$1" == "--" ]]; then shift; render=("$@"); break; fi
    slice+=("$1")
    shift
  done
  "$CLAY" render --fit surface "$model" --method exact --width "$W" --height "$H" --background 1,1,1 \
    --spp "$SPP" -o "$tmp/$name-3d.jpg" -q "${render[@]+"${render[@]}"}"
  "$CLAY" slice "$model" --size "$SIZE" -o "$tmp/$name-slice.png" -q "${slice[@]}"
  oiiotool "$tmp/$name-3d.jpg" "$tmp/$name-slice.png" --ch R,G,B --mosaic 2x1 -o "$OUT/$name.png"
  echo "$OUT/$name.png"
}

# strip NAME MODEL ANIM "F1 F2 ..." [RENDER OPTIONS...]: frames of an animation rendered
# with the exact method, side by side in one row, as OUT/NAME.png. ANIM is an animation
# script, or a motion cache (.jsonl) that a figure's Python wrote. FIRST_PANEL=PNG puts a
# picture of one frame's size (W/2 x H/2, e.g. a network diagram) before the frames.
# STRAND_COLOUR=R,G,B draws the strands of flesh in that colour (strand_colour.py: the
# renders' id AOV, the model unchanged); the render options' --set are passed on to it.
# PANEL=WxH sets a frame's size instead (e.g. "$((W / 2))x$H", a tall panel for a
# standing figure).
strip() {
  local name="$1" model="$2" anim="$3" frames="$4"
  shift 4
  local first last
  first="$(echo "$frames" | tr ' ' '\n' | sort -n | head -1)"
  last="$(echo "$frames" | tr ' ' '\n' | sort -n | tail -1)"
  local input=(--anim "$anim")
  [[ "$anim" == *.jsonl ]] && input=(--motion "$anim")
  local ext=jpg
  [[ -n "${STRAND_COLOUR:-}" ]] && ext=exr
  local panel="${PANEL:-$((W / 2))x$((H / 2))}"
  "$CLAY" render --fit surface "$model" "${input[@]}" --frames "$first-$last" --method exact \
    --width "${panel%x*}" --height "${panel#*x}" --background 1,1,1 \
    --spp "$SPP" -o "$tmp/$name.####.$ext" -q "$@"
  if [[ -n "${STRAND_COLOUR:-}" ]]; then
    local sets=() opts=("$@")
    for ((i = 0; i + 1 < ${#opts[@]}; i++)); do
      [[ "${opts[i]}" == --set ]] && sets+=(--set "${opts[i + 1]}")
    done
    "$PYTHON" "$here/strand_colour.py" "$model" "$anim" "${sets[@]+"${sets[@]}"}" \
      --colour "$STRAND_COLOUR" --background 1,1,1 "$tmp/$name".*.exr
  fi
  local panels=()
  [[ -n "${FIRST_PANEL:-}" ]] && panels+=("$FIRST_PANEL")
  for f in $frames; do panels+=("$(printf '%s/%s.%04d.jpg' "$tmp" "$name" "$f")"); done
  oiiotool "${panels[@]}" --mosaic "${#panels[@]}x1" -o "$OUT/$name.png"
  echo "$OUT/$name.png"
}

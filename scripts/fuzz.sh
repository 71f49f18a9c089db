#!/usr/bin/env bash
# SPDX-License-Identifier: Apache-2.0
# libFuzzer on the inputs Clay reads (fuzz/, docs/reliability.md): the modelling parser, the
# animation parser, the motion-cache reader and the .vdb frame reader, built with clang and
# -fsanitize=fuzzer,address,undefined into build-fuzz/ (CLAY_FUZZ_DIR).
#
#   scripts/fuzz.sh build                 configure and build the four targets
#   scripts/fuzz.sh run MINUTES [TARGET]  fuzz each target (or one) for MINUTES, growing the
#                                         working corpus build-fuzz/corpus/TARGET; a crash
#                                         stops with its input in build-fuzz/artifacts/
#   scripts/fuzz.sh replay                run every target once over its committed corpus,
#                                         its seeds and every reproducer in tests/data
#   scripts/fuzz.sh ci                    build, replay, then fuzz each target for
#                                         CLAY_FUZZ_CI_SECONDS (default 30) seconds
#
# Every run is held to 2 GB of RSS and 10 s an input: a hostile input that makes a reader
# allocate or loop beyond that is a finding, as is a crash, a sanitizer report or an
# uncaught exception (clay's internal errors included).
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
build="${CLAY_FUZZ_DIR:-$root/build-fuzz}"
targets=(model_parser anim_parser motion_cache vdb_frame)
rss_mb=2048
timeout_s=10

seeds() {  # the seed files of target $1 (fuzz/seeds.txt: TARGET GLOB lines)
  local pattern
  while read -r target pattern; do
    [[ "$target" == "$1" ]] || continue
    compgen -G "$root/$pattern" || true
  done < <(grep -v '^#' "$root/fuzz/seeds.txt")
}

dict() {
  case "$1" in
    model_parser) echo "$root/fuzz/dict/model.dict" ;;
    anim_parser) echo "$root/fuzz/dict/anim.dict" ;;
    motion_cache) echo "$root/fuzz/dict/motion.dict" ;;
    vdb_frame) echo "$root/fuzz/dict/vdb.dict" ;;
  esac
}

build_targets() {
  "$root/scripts/install-deps.sh" clang libclang-rt-14-dev
  if [ ! -f "$build/build.ninja" ]; then
    local launcher=()
    if command -v ccache >/dev/null; then
      launcher=(-DCMAKE_CXX_COMPILER_LAUNCHER=ccache -DCMAKE_C_COMPILER_LAUNCHER=ccache)
    fi
    local flags="-fsanitize=address,undefined -fno-sanitize-recover=undefined"
    flags+=" -fsanitize-ignorelist=$root/fuzz/ubsan-ignorelist.txt"
    flags+=" -fsanitize=fuzzer-no-link -fno-omit-frame-pointer -g"
    CC=clang CXX=clang++ cmake -S "$root" -B "$build" -G Ninja "${launcher[@]}" \
      -DCMAKE_BUILD_TYPE=RelWithDebInfo -DCLAY_FUZZ=ON -DCLAY_BUILD_TESTS=OFF \
      -DCLAY_BUILD_BENCH=OFF -DCMAKE_C_FLAGS="$flags" -DCMAKE_CXX_FLAGS="$flags" \
      -DCMAKE_EXE_LINKER_FLAGS="-fsanitize=address,undefined" >&2
  fi
  cmake --build "$build" --parallel "$(nproc)" \
    --target "${targets[@]/#/clay_fuzz_}" >&2
}

export ASAN_OPTIONS="${ASAN_OPTIONS:-detect_leaks=0:allocator_may_return_null=0}"
export UBSAN_OPTIONS="${UBSAN_OPTIONS:-print_stacktrace=1:halt_on_error=1}"

replay() {
  local failed=0
  for t in "${targets[@]}"; do
    local inputs=()
    mapfile -t inputs < <(seeds "$t"; find "$root/fuzz/corpus/$t" -type f 2>/dev/null)
    if "$build/fuzz/clay_fuzz_$t" -rss_limit_mb=$rss_mb -timeout=$timeout_s "${inputs[@]}" \
        >"$build/replay-$t.log" 2>&1; then
      echo "clay fuzz: replayed ${#inputs[@]} inputs through $t" >&2
    else
      echo "clay fuzz: $t FAILED on replay (see $build/replay-$t.log)" >&2
      tail -30 "$build/replay-$t.log" >&2
      failed=1
    fi
  done
  return $failed
}

fuzz() {  # fuzz target $1 for $2 seconds
  local t="$1" seconds="$2"
  local corpus="$build/corpus/$t" artifacts="$build/artifacts/$t/"
  mkdir -p "$corpus" "$artifacts"
  local seeddir="$build/seeds/$t"
  rm -rf "$seeddir" && mkdir -p "$seeddir"
  seeds "$t" | while read -r f; do cp "$f" "$seeddir/"; done
  [ -d "$root/fuzz/corpus/$t" ] && cp "$root/fuzz/corpus/$t"/* "$seeddir/" 2>/dev/null || true
  local log="$build/fuzz-$t.log"
  if "$build/fuzz/clay_fuzz_$t" -max_total_time="$seconds" -rss_limit_mb=$rss_mb \
      -timeout=$timeout_s -max_len=131072 -dict="$(dict "$t")" -artifact_prefix="$artifacts" \
      -print_final_stats=1 "$corpus" "$seeddir" >"$log" 2>&1; then
    local runs
    runs=$(grep -o 'stat::number_of_executed_units: *[0-9]*' "$log" | grep -o '[0-9]*$' || echo '?')
    echo "clay fuzz: $t: $runs runs in $seconds s, no finding ($(ls "$corpus" | wc -l) in corpus)" >&2
  else
    echo "clay fuzz: $t FOUND A PROBLEM (input in $artifacts, log $log)" >&2
    grep -E "ERROR|SUMMARY|runtime error|uncaught|terminate" "$log" | head -10 >&2
    return 1
  fi
}

case "${1:-}" in
  build) build_targets ;;
  replay) replay ;;
  run)
    minutes="${2:?minutes}"
    # libFuzzer takes -max_total_time=0 as no limit at all.
    [ "$minutes" -ge 1 ] 2>/dev/null || { echo "clay fuzz: MINUTES must be 1 or more" >&2; exit 2; }
    shift 2
    chosen=("${@:-${targets[@]}}")
    status=0
    for t in "${chosen[@]}"; do fuzz "$t" $((minutes * 60)) || status=1; done
    exit $status
    ;;
  ci)
    build_targets
    status=0
    replay || status=1
    for t in "${targets[@]}"; do fuzz "$t" "${CLAY_FUZZ_CI_SECONDS:-30}" || status=1; done
    exit $status
    ;;
  *)
    sed -n '2,17p' "$0" | sed 's/^# \{0,1\}//' >&2
    exit 2
    ;;
esac

#!/usr/bin/env bash
# SPDX-License-Identifier: Apache-2.0
# Builds Clay with AddressSanitizer and UndefinedBehaviorSanitizer (the default compiler's)
# into build-asan/ (CLAY_ASAN_DIR) and runs the C++ suite under them; with --cli, the
# command-line suite too (the clay it runs is the sanitized one). Any report fails the run
# (halt_on_error). Not part of .ci/run: the second full build takes about half an hour here
# (docs/reliability.md).
#
#   scripts/sanitize.sh [--cli] [GTEST_FILTER]
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
build="${CLAY_ASAN_DIR:-$root/build-asan}"
cli=0
if [ "${1:-}" = "--cli" ]; then
  cli=1
  shift
fi
filter="${1:-*}"

"$root/scripts/install-deps.sh"
if [ ! -f "$build/build.ninja" ]; then
  launcher=()
  if command -v ccache >/dev/null; then
    launcher=(-DCMAKE_CXX_COMPILER_LAUNCHER=ccache -DCMAKE_C_COMPILER_LAUNCHER=ccache)
  fi
  flags="-fsanitize=address,undefined -fno-sanitize-recover=undefined -fno-omit-frame-pointer"
  cmake -S "$root" -B "$build" -G Ninja "${launcher[@]}" -DCMAKE_BUILD_TYPE=RelWithDebInfo \
    -DCLAY_BUILD_BENCH=OFF -DCMAKE_C_FLAGS="$flags" -DCMAKE_CXX_FLAGS="$flags" \
    -DCMAKE_EXE_LINKER_FLAGS="-fsanitize=address,undefined" \
    -DCMAKE_SHARED_LINKER_FLAGS="-fsanitize=address,undefined" >&2
fi
cmake --build "$build" --parallel "$(nproc)" >&2

# Leaks are not checked: OpenVDB, TBB and VTK keep registries alive until exit.
export ASAN_OPTIONS="detect_leaks=0:halt_on_error=1:abort_on_error=0"
export UBSAN_OPTIONS="print_stacktrace=1:halt_on_error=1"
status=0
# One gtest shard a core, from the source directory as ctest runs them.
shards="$(nproc)"
pids=()
for ((i = 0; i < shards; i++)); do
  (cd "$root" && GTEST_TOTAL_SHARDS=$shards GTEST_SHARD_INDEX=$i xvfb-run -a \
    "$build/tests/clay_tests" --gtest_filter="$filter" --gtest_brief=1 \
    >"$build/sanitize-shard$i.log" 2>&1) &
  pids+=($!)
done
for ((i = 0; i < shards; i++)); do
  if wait "${pids[$i]}"; then
    tail -n 2 "$build/sanitize-shard$i.log" >&2
  else
    echo "clay: shard $i FAILED ($build/sanitize-shard$i.log):" >&2
    grep -E "FAILED|ERROR|runtime error|SUMMARY" "$build/sanitize-shard$i.log" | head -20 >&2
    status=1
  fi
done
cd "$build"
if [ $cli -eq 1 ]; then
  CLAY_SANITIZED=1 xvfb-run -a ctest --output-on-failure --parallel "$(nproc)" -R '^py\.' ||
    status=1
fi
if [ $status -eq 0 ]; then
  echo "clay: the sanitized suite passed with no report" >&2
else
  echo "clay: the sanitized suite FAILED (see above)" >&2
fi
exit $status

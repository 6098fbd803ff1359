#!/usr/bin/env bash
# Long fuzzing runs outside CI: builds the libFuzzer targets in build/fuzz (clang, AddressSanitizer and
# UndefinedBehaviorSanitizer, every library instrumented for coverage guidance), then runs each in turn for
# SECONDS each (default 3600), niced, growing a working copy of its seed corpus under build/fuzz-long/.
# Usage: scripts/fuzz-long.sh [SECONDS] [TARGET...]   e.g. scripts/fuzz-long.sh 600 fuzz_bvh fuzz_gltf
# Each run's log is build/fuzz-long/<target>.log; its last lines (executions, exec/s, cov, ft, corpus size)
# are the figures for docs/RELIABILITY.md. Crashing inputs are kept as build/fuzz-long/<target>-crash-*.
# Leaks inside libassimp are suppressed (tests/lsan.supp), as in the test suite. An input times out after 120 s
# of wall time: the runs are niced, and on a machine busy with builds an input of 3 s took 44 s.
# Exits non-zero when a target found a crash.
set -euo pipefail
root=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
seconds=${1:-3600}
shift || true
targets=("$@")
cmake -S "$root" -B "$root/build/fuzz" -G Ninja -DCMAKE_BUILD_TYPE=None "-DCMAKE_CXX_FLAGS=-O1 -g1" \
  -DCMAKE_CXX_COMPILER=clang++ -DRIGFORGE_SANITIZE=ON -DRIGFORGE_BUILD_FUZZ=ON -DRIGFORGE_FUZZ_COVERAGE=ON \
  -DRIGFORGE_BUILD_TESTS=OFF -DRIGFORGE_BUILD_APPS=OFF -DRIGFORGE_BUILD_BENCH=OFF -DRIGFORGE_BUILD_PYTHON=OFF \
  -DRIGFORGE_HEADER_CHECK=OFF >/dev/null
mapfile -t all < <(cd "$root/fuzz" && ls ./*_fuzz.cpp | sed 's|^\./|fuzz_|; s|_fuzz\.cpp$||')
cmake --build "$root/build/fuzz" --parallel "$(nproc)" --target "${all[@]}"
if [ ${#targets[@]} -eq 0 ]; then
  targets=("${all[@]}")
fi
out="$root/build/fuzz-long"
mkdir -p "$out"
failed=0
for name in "${targets[@]}"; do
  fuzzer="$root/build/fuzz/fuzz/$name"
  [ -x "$fuzzer" ] || { echo "no $fuzzer: expected one of ${all[*]}" >&2; exit 2; }
  work="$out/$name-corpus"
  mkdir -p "$work"
  cp -r "$root/fuzz/corpus/${name#fuzz_}"/. "$work"/ 2>/dev/null || true
  echo "-- $name for $seconds s (log: $out/$name.log)"
  if ! LSAN_OPTIONS="suppressions=$root/tests/lsan.supp" nice -n 10 "$fuzzer" -max_total_time="$seconds" -max_len=65536 -rss_limit_mb=4096 -timeout=120 \
      -print_final_stats=1 -artifact_prefix="$out/$name-" "$work" >"$out/$name.log" 2>&1; then
    failed=1
    echo "   $name FAILED: see $out/$name.log" >&2
  fi
  grep -E '^#[0-9]+[[:space:]]+(DONE|pulse|NEW|REDUCE)' "$out/$name.log" | tail -n 1 || true
  grep -E '^stat::(number_of_executed_units|average_exec_per_sec|peak_rss_mb)' "$out/$name.log" || true
done
exit "$failed"

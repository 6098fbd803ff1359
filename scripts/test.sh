#!/usr/bin/env bash
# Quick start (2): installs what is needed, then runs the whole test suite:
#   1. a Release build with warnings as errors, and every GoogleTest (glTF-Validator checks included);
#   2. the same suite built with AddressSanitizer + UndefinedBehaviorSanitizer (-O1);
#   3. each libFuzzer target for a short fixed time from its seed corpus.
# Exits non-zero on the first failure.
set -euo pipefail
root=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
fuzz_seconds=${RIGFORGE_FUZZ_SECONDS:-30}
bash "$root/scripts/setup.sh"

echo "== release build (warnings are errors) =="
bash "$root/scripts/build.sh" build/release -DRIGFORGE_WERROR=ON
ctest --test-dir "$root/build/release" --output-on-failure --parallel "$(nproc)" --timeout 600

echo "== AddressSanitizer + UndefinedBehaviorSanitizer build =="
# Warnings are already errors in stage 1; GCC's -fsanitize builds add false maybe-uninitialized warnings
# inside libstdc++, so this stage does not treat them as errors.
bash "$root/scripts/build.sh" build/sanitize -DCMAKE_BUILD_TYPE=None "-DCMAKE_CXX_FLAGS=-O1 -g1" \
  -DRIGFORGE_SANITIZE=ON -DRIGFORGE_BUILD_BENCH=OFF
ASAN_OPTIONS=detect_leaks=1:abort_on_error=1 LSAN_OPTIONS="suppressions=$root/tests/lsan.supp" \
  UBSAN_OPTIONS=print_stacktrace=1:halt_on_error=1 \
  ctest --test-dir "$root/build/sanitize" --output-on-failure --parallel "$(nproc)" --timeout 1200

echo "== fuzz smoke runs (${fuzz_seconds} s each) =="
bash "$root/scripts/build.sh" build/fuzz -DCMAKE_BUILD_TYPE=RelWithDebInfo -DCMAKE_CXX_COMPILER=clang++ \
  -DRIGFORGE_BUILD_FUZZ=ON -DRIGFORGE_BUILD_APPS=OFF -DRIGFORGE_BUILD_TESTS=OFF -DRIGFORGE_BUILD_BENCH=OFF
for fuzzer in "$root"/build/fuzz/fuzz/fuzz_*; do
  name=$(basename "$fuzzer")
  corpus="$root/fuzz/corpus/${name#fuzz_}"
  work=$(mktemp -d)
  cp -r "$corpus"/. "$work"/ 2>/dev/null || true
  echo "-- $name"
  "$fuzzer" -max_total_time="$fuzz_seconds" -max_len=65536 -rss_limit_mb=4096 -print_final_stats=1 \
    -artifact_prefix="$root/build/fuzz/$name-" "$work" 2>&1 | tail -n 12
  rm -rf "$work"
done
echo "all test stages passed"

#!/usr/bin/env bash
# Quick start (2): installs what is needed, then runs the whole test suite:
#   1. a Release build with warnings as errors (library, CLI, editor, Python module, Blender add-on, tests; the
#      benchmarks are left to scripts/build-benchmarks.sh and the headers compiled one by one to
#      scripts/check-headers.sh) and every CTest test: each GoogleTest (glTF-Validator and Blender checks
#      included), the Python module's pytest files, the add-on's headless Blender runs and the layer check
#      (scripts/check-layers.py);
#   2. one clang build of the libraries with AddressSanitizer + UndefinedBehaviorSanitizer at -O1 (test sources at
#      -O0), without the programs: every GoogleTest of the library layers again except the whole-pipeline tests
#      listed in tests/sanitizer-long-tests.txt; the tests of the command-line tool (labelled "cli"), the editor
#      app's end-to-end runs and the Python module are the first stage's (scripts/test-sanitizer-long.sh builds
#      the tool into this tree and runs its tests and the listed ones under the sanitizers), then each libFuzzer
#      target for a short fixed time from its seed corpus
#      (RIGFORGE_FUZZ_SECONDS, 5 s each, two at a time): a smoke run of each harness on its corpus and random
#      mutations, the libraries not instrumented for coverage here; scripts/fuzz-long.sh builds a
#      coverage-guided tree and runs them for hours.
# Exits non-zero on the first failure.
set -euo pipefail
root=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
fuzz_seconds=${RIGFORGE_FUZZ_SECONDS:-5}
echo "== setup ($(date +%T)) =="
bash "$root/scripts/setup.sh"

echo "== release build (warnings are errors) ($(date +%T)) =="
bash "$root/scripts/build.sh" build/release -DRIGFORGE_WERROR=ON -DRIGFORGE_BUILD_BENCH=OFF -DRIGFORGE_HEADER_CHECK=OFF
echo "-- release tests ($(date +%T))"
ctest --test-dir "$root/build/release" --output-on-failure --parallel "$(nproc)" --timeout 600

echo "== AddressSanitizer + UndefinedBehaviorSanitizer + libFuzzer build (clang, -O1, tests -O0) ($(date +%T)) =="
bash "$root/scripts/build.sh" build/sanitize -DCMAKE_BUILD_TYPE=None "-DCMAKE_CXX_FLAGS=-O1 -g1" \
  -DCMAKE_CXX_COMPILER=clang++ -DRIGFORGE_SANITIZE=ON -DRIGFORGE_BUILD_FUZZ=ON -DRIGFORGE_FUZZ_COVERAGE=OFF -DRIGFORGE_BUILD_BENCH=OFF \
  -DRIGFORGE_HEADER_CHECK=OFF -DRIGFORGE_BUILD_APPS=OFF -DRIGFORGE_BUILD_STUDIO=OFF -DRIGFORGE_BUILD_PYTHON=OFF
echo "-- sanitizer tests ($(date +%T))"
ASAN_OPTIONS=detect_leaks=1:abort_on_error=1 LSAN_OPTIONS="suppressions=$root/tests/lsan.supp" \
  UBSAN_OPTIONS=print_stacktrace=1:halt_on_error=1 \
  ctest --test-dir "$root/build/sanitize" --output-on-failure --parallel "$(nproc)" --timeout 1200 \
  --exclude-regex "$(bash "$root/scripts/sanitizer-long-tests.sh")"

echo "== fuzz smoke runs (${fuzz_seconds} s each, $(nproc) at a time) ($(date +%T)) =="
# One fuzzer for RIGFORGE_FUZZ_SECONDS from a copy of its seed corpus, its last lines into $2.
fuzz_one() {
  local fuzzer=$1 log=$2
  local name work status=0
  name=$(basename "$fuzzer")
  work=$(mktemp -d)
  cp -r "$root/fuzz/corpus/${name#fuzz_}"/. "$work"/ 2>/dev/null || true
  LSAN_OPTIONS="suppressions=$root/tests/lsan.supp" "$fuzzer" -max_total_time="$fuzz_seconds" -max_len=65536 \
    -rss_limit_mb=4096 -timeout=30 -print_final_stats=1 -artifact_prefix="$root/build/sanitize/$name-" "$work" \
    >"$log.full" 2>&1 || status=$?
  { echo "-- $name (exit $status)"; tail -n 12 "$log.full"; } >"$log"
  rm -rf "$work" "$log.full"
  return "$status"
}
fuzzers=("$root"/build/sanitize/fuzz/fuzz_*)
logs=$(mktemp -d)
failed=0
for ((first = 0; first < ${#fuzzers[@]}; first += $(nproc))); do
  pids=()
  for ((i = first; i < first + $(nproc) && i < ${#fuzzers[@]}; ++i)); do
    fuzz_one "${fuzzers[i]}" "$logs/$i.log" &
    pids+=($!)
  done
  for pid in "${pids[@]}"; do wait "$pid" || failed=1; done
done
cat "$logs"/*.log
rm -rf "$logs"
if [[ $failed -ne 0 ]]; then
  echo "a fuzz smoke run failed (see its exit status above)" >&2
  exit 1
fi
echo "all test stages passed ($(date +%T))"

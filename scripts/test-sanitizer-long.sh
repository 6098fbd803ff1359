#!/usr/bin/env bash
# After scripts/test.sh: builds the command-line tool into the AddressSanitizer + UndefinedBehaviorSanitizer tree
# that test.sh left without it, then runs there what test.sh's sanitizer stage leaves out: the whole-pipeline
# tests of tests/sanitizer-long-tests.txt and every test of the tool (CTest label "cli") except the Blender
# imports (they test Blender reading files the release stage already wrote); about 25 minutes on 2 cores. Fails
# when a listed line matches no test, so the list cannot silently go stale.
set -euo pipefail
root=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
if [[ ! -d "$root/build/sanitize" ]]; then
  echo "test-sanitizer-long.sh: build/sanitize is missing; run scripts/test.sh first" >&2
  exit 1
fi
echo "== the command-line tool and its tests in build/sanitize ($(date +%T)) =="
bash "$root/scripts/build.sh" build/sanitize -DRIGFORGE_BUILD_APPS=ON
regex=$(bash "$root/scripts/sanitizer-long-tests.sh")
listed=$(grep -v '^#' "$root/tests/sanitizer-long-tests.txt" | grep -vc '^$')
for ((line = 1; line <= listed; ++line)); do
  found=$(ctest --test-dir "$root/build/sanitize" -N --tests-regex "$(bash "$root/scripts/sanitizer-long-tests.sh" --line "$line")" |
    sed -n 's/^Total Tests: //p')
  if [[ "$found" == "0" ]]; then
    echo "test-sanitizer-long.sh: line $line of tests/sanitizer-long-tests.txt names no test" >&2
    exit 1
  fi
done
sanitized_ctest() {
  ASAN_OPTIONS=detect_leaks=1:abort_on_error=1 LSAN_OPTIONS="suppressions=$root/tests/lsan.supp" \
    UBSAN_OPTIONS=print_stacktrace=1:halt_on_error=1 \
    ctest --test-dir "$root/build/sanitize" --output-on-failure --parallel "$(nproc)" --timeout 1200 "$@"
}
echo "-- the listed tests ($(date +%T))"
sanitized_ctest --tests-regex "$regex" --label-exclude '^cli$'
echo "-- the tool's tests ($(date +%T))"
sanitized_ctest --label-regex '^cli$' --exclude-regex '^BlenderImport\.'
echo "all sanitizer tests passed ($(date +%T))"

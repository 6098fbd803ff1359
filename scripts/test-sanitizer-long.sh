#!/usr/bin/env bash
# After scripts/test.sh: runs the whole-pipeline tests that test.sh leaves out of its sanitizer stage
# (tests/sanitizer-long-tests.txt) in the AddressSanitizer + UndefinedBehaviorSanitizer build, about 20 minutes
# on 2 cores. Fails when a listed line matches no test, so the list cannot silently go stale.
set -euo pipefail
root=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
if [[ ! -d "$root/build/sanitize" ]]; then
  echo "test-sanitizer-long.sh: build/sanitize is missing; run scripts/test.sh first" >&2
  exit 1
fi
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
ASAN_OPTIONS=detect_leaks=1:abort_on_error=1 LSAN_OPTIONS="suppressions=$root/tests/lsan.supp" \
  UBSAN_OPTIONS=print_stacktrace=1:halt_on_error=1 \
  ctest --test-dir "$root/build/sanitize" --output-on-failure --parallel "$(nproc)" --timeout 1200 \
  --tests-regex "$regex"

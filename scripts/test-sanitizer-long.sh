#!/usr/bin/env bash
# After scripts/test.sh: runs the whole-pipeline tests that test.sh leaves out of its sanitizer stage
# (tests/sanitizer-long-tests.txt) in the AddressSanitizer + UndefinedBehaviorSanitizer build, about 15 minutes
# on 2 cores. Fails when a listed name matches no test, so the list cannot silently go stale.
set -euo pipefail
root=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
if [[ ! -d "$root/build/sanitize" ]]; then
  echo "test-sanitizer-long.sh: build/sanitize is missing; run scripts/test.sh first" >&2
  exit 1
fi
regex=$(bash "$root/scripts/sanitizer-long-tests.sh")
listed=$(grep -v '^#' "$root/tests/sanitizer-long-tests.txt" | grep -vc '^$')
found=$(ctest --test-dir "$root/build/sanitize" -N --tests-regex "$regex" | sed -n 's/^Total Tests: //p')
if [[ "$found" != "$listed" ]]; then
  echo "test-sanitizer-long.sh: tests/sanitizer-long-tests.txt lists $listed tests, $found exist" >&2
  exit 1
fi
ASAN_OPTIONS=detect_leaks=1:abort_on_error=1 LSAN_OPTIONS="suppressions=$root/tests/lsan.supp" \
  UBSAN_OPTIONS=print_stacktrace=1:halt_on_error=1 \
  ctest --test-dir "$root/build/sanitize" --output-on-failure --parallel "$(nproc)" --timeout 1200 \
  --tests-regex "$regex"

#!/usr/bin/env bash
# Prints tests/sanitizer-long-tests.txt as one CTest regular expression, ^(name|name|...)( .*)?$: each line is a
# CTest name (a parameterized one may be followed by its "  # GetParam() = …" suffix), and a "*" in a line
# stands for any text (Suite.Case/* is every parameter of a case). With --line N: the expression of line N alone.
set -euo pipefail
root=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
entries=$(grep -v '^#' "$root/tests/sanitizer-long-tests.txt" | grep -v '^$')
if [[ "${1:-}" == "--line" ]]; then
  entries=$(sed -n "${2}p" <<<"$entries")
fi
names=$(sed 's/[].[^$()+?{}|\\]/\\&/g; s/\*/.*/g' <<<"$entries" | paste -sd'|')
echo "^(${names})( .*)?\$"

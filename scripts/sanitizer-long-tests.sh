#!/usr/bin/env bash
# Prints tests/sanitizer-long-tests.txt as one CTest regular expression, ^(name|name|...)$.
set -euo pipefail
root=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
names=$(grep -v '^#' "$root/tests/sanitizer-long-tests.txt" | grep -v '^$' | sed 's/\./\\./g' | paste -sd'|')
echo "^(${names})\$"

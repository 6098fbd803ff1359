#!/usr/bin/env bash
# Compiles every public header on its own (target rigforge_header_check, cmake/HeaderCheck.cmake) in
# build/release, with warnings as errors. CI's scripts/test.sh leaves it out to stay within its time.
set -euo pipefail
root=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
cmake -S "$root" -B "$root/build/release" -G Ninja -DRIGFORGE_WERROR=ON -DRIGFORGE_HEADER_CHECK=ON >/dev/null
cmake --build "$root/build/release" --parallel "$(nproc)" --target rigforge_header_check

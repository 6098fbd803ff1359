#!/usr/bin/env bash
# Builds the Google Benchmark programs (bench/) into build/release/bench/ with warnings as errors. CI's
# scripts/test.sh leaves them out to stay within its time; run this after it, or before measuring.
set -euo pipefail
root=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
bash "$root/scripts/build.sh" build/release -DRIGFORGE_WERROR=ON -DRIGFORGE_BUILD_BENCH=ON

#!/usr/bin/env bash
# Configures and builds one RigForge build tree. Usage: scripts/build.sh DIR [extra cmake arguments]
# (e.g. scripts/build.sh build/release -DRIGFORGE_WERROR=ON). Run scripts/setup.sh first.
set -euo pipefail
root=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
dir=$1
shift
cmake -S "$root" -B "$root/$dir" -G Ninja "$@" >/dev/null
cmake --build "$root/$dir" --parallel "$(nproc)"

#!/usr/bin/env bash
# Quick start (1): installs what is needed, builds RigForge and runs its demo on built-in defaults: the static
# HUMAN.blend mesh is rigged, CMU's 01_01.bvh (forward jumps) is retargeted onto it, and both are drawn (build/demo/).
set -euo pipefail
root=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
bash "$root/scripts/setup.sh"
bash "$root/scripts/build.sh" build/release -DRIGFORGE_BUILD_BENCH=OFF -DRIGFORGE_HEADER_CHECK=OFF
"$root/build/release/apps/rigforge/rigforge" demo -o "$root/build/demo"

#!/usr/bin/env bash
# Installs everything RigForge needs on a Debian 12 machine (run as root): the Debian packages listed in
# scripts/debian-packages.txt, and from npm into build/tools (not globally) the Khronos glTF-Validator and the
# charting scripts that study reports inline (vega, vega-lite, vega-embed; pinned versions).
# Safe to run again: it installs only what is missing.
set -euo pipefail
root=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
mapfile -t packages < <(grep -v '^\s*#' "$root/scripts/debian-packages.txt" | sed '/^\s*$/d')

missing=()
for package in "${packages[@]}"; do
  dpkg-query -W -f='${Status}' "$package" 2>/dev/null | grep -q 'install ok installed' || missing+=("$package")
done
command -v npm >/dev/null 2>&1 || missing+=(npm)
if [ ${#missing[@]} -gt 0 ]; then
  echo "setup: installing ${missing[*]}"
  export DEBIAN_FRONTEND=noninteractive
  apt-get update -qq
  apt-get install -y -qq --no-install-recommends "${missing[@]}" >/dev/null
fi

tools="$root/build/tools"
if [ ! -f "$tools/node_modules/gltf-validator/package.json" ]; then
  echo "setup: installing gltf-validator into build/tools"
  mkdir -p "$tools"
  [ -f "$tools/package.json" ] || echo '{"name":"rigforge-tools","private":true}' >"$tools/package.json"
  npm install --prefix "$tools" --no-audit --no-fund --silent gltf-validator@2.0.0-dev.3.10 >/dev/null
fi
# The study report's charts (src/study/study_report_scripts.cpp reads these packages' browser builds).
report_packages=(vega@5.33.1 vega-lite@5.23.0 vega-embed@6.29.0)
report_missing=()
for spec in "${report_packages[@]}"; do
  name=${spec%@*} version=${spec##*@}
  installed=$(node -p "require(process.argv[1]).version" "$tools/node_modules/$name/package.json" 2>/dev/null || true)
  [ "$installed" = "$version" ] || report_missing+=("$spec")
done
if [ ${#report_missing[@]} -gt 0 ]; then
  echo "setup: installing ${report_missing[*]} into build/tools"
  mkdir -p "$tools"
  [ -f "$tools/package.json" ] || echo '{"name":"rigforge-tools","private":true}' >"$tools/package.json"
  npm install --prefix "$tools" --no-audit --no-fund --silent --save-exact "${report_packages[@]}" >/dev/null
fi

#!/usr/bin/env bash
# The screenshot of the Blender add-on for the README (docs/images/blender-addon.png): Debian's Blender runs with
# a real window on a virtual X display (xvfb-run, Mesa's software OpenGL), installs the add-on from its zip into a
# temporary user folder (nothing of the user's own Blender setup is read or changed), opens HUMAN.blend, Auto-Rigs
# its body, retargets CMU's 01_01.bvh (forward jumps) onto the new armature, goes to the top of the first jump,
# opens the 3D view's sidebar on the RigForge tab, widened and scrolled to the end of the Auto-Rig report, the
# Retarget panel with its metrics and the Chain Map, frames the character and writes the window once it has drawn
# (scripts/blender-addon-screenshot.py does the Blender side, with Blender's event simulation for what 3.4 has no
# API for). The picture replaces OUTPUT only when every step succeeded; any failure exits non-zero.
# Usage: scripts/blender-addon-screenshot.sh [ZIP] [OUTPUT.png]
#   (defaults: build/release/rigforge_blender.zip, docs/images/blender-addon.png; RIGFORGE_MODELS_DIR=DIR for
#   models other than /usr/share/assimp/models; the zip is not built here)
set -euo pipefail
root=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
zip=$(realpath -m "${1:-$root/build/release/rigforge_blender.zip}")
output=$(realpath -m "${2:-$root/docs/images/blender-addon.png}")
models=${RIGFORGE_MODELS_DIR:-/usr/share/assimp/models}
for tool in blender xvfb-run; do
  command -v "$tool" >/dev/null || { echo "$0: $tool not found (scripts/debian-packages.txt)" >&2; exit 1; }
done
[[ -f $zip ]] || { echo "$0: no add-on zip at $zip (build the target rigforge_blender_zip)" >&2; exit 1; }
for file in "$models/BLEND/HUMAN.blend" "$models/BVH/01_01.bvh"; do
  [[ -f $file ]] || { echo "$0: $file not found" >&2; exit 1; }
done
mkdir -p "$(dirname "$output")"
home=$(mktemp -d)
trap 'rm -rf "$home"' EXIT

# A private user folder, no PYTHONPATH: the add-on imports the rigforge copy inside the zip, as a user's would.
status=0
env BLENDER_USER_SCRIPTS="$home/scripts" BLENDER_USER_CONFIG="$home/config" BLENDER_USER_DATAFILES="$home/datafiles" \
  PYTHONPATH= PYTHONNOUSERSITE=1 LIBGL_ALWAYS_SOFTWARE=1 GALLIUM_DRIVER=llvmpipe \
  xvfb-run -a -s "-screen 0 1600x1000x24" \
  timeout 600 blender --factory-startup --enable-event-simulate --window-geometry 0 0 1600 1000 --python-exit-code 1 \
  --python "$root/scripts/blender-addon-screenshot.py" -- "$zip" "$models" "$home/screenshot.png" \
  >"$home/log" 2>&1 || status=$?
grep '^RIGFORGE_SCREENSHOT ' "$home/log" || true
if [[ $status -ne 0 ]] || ! grep -q '^RIGFORGE_SCREENSHOT done' "$home/log" || [[ ! -s $home/screenshot.png ]]; then
  echo "$0: Blender failed (exit status $status); its output:" >&2
  tail -n 60 "$home/log" >&2
  exit 1
fi
mv "$home/screenshot.png" "$output"
echo "wrote $output"

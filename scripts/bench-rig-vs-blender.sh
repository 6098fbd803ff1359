#!/usr/bin/env bash
# Rigging speed against the rigging targets (docs/PERFORMANCE.md) and against Blender 3.4's automatic weights, in one run:
#   1. bench_rig_rig_end_to_end: RigForge's whole rig (prepare, fit, heat weights) of a 50k-vertex humanoid,
#      a damaged 50k scan with loose pieces and fins, HUMAN.blend and a 540k-triangle damaged scan, with the
#      stage split and peak memory;
#   2. bench_rig_blender_weights: on each of those meshes, RigForge's rig again, then Blender's ARMATURE_AUTO
#      parenting (bone heat) with RigForge's fitted skeleton (scripts/blender-auto-weights.py), timed.
# Prints both as Markdown tables. Usage: scripts/bench-rig-vs-blender.sh [BUILD_DIR] (default build/release,
# configured with benchmarks on; the two targets are built first). RIGFORGE_BLENDER_WORKDIR=DIR keeps the
# PLY, skeleton JSON and Blender's output of each case.
set -euo pipefail
root=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
build=${1:-$root/build/release}
cmake --build "$build" --target bench_rig_rig_end_to_end bench_rig_blender_weights -j2 >/dev/null
out=$(mktemp -d)
trap 'rm -rf "$out"' EXIT
echo "load before: $(cut -d' ' -f1-3 /proc/loadavg) on $(nproc) CPUs" >&2
"$build/bench/bench_rig_rig_end_to_end" --benchmark_format=json --benchmark_out="$out/rig.json" \
  --benchmark_out_format=json >/dev/null
"$build/bench/bench_rig_blender_weights" --benchmark_out="$out/blender.json" --benchmark_out_format=json \
  >/dev/null
echo "load after: $(cut -d' ' -f1-3 /proc/loadavg)" >&2
python3 - "$out/rig.json" "$out/blender.json" <<'EOF'
import json
import sys

rig = json.load(open(sys.argv[1]))["benchmarks"]
blender = json.load(open(sys.argv[2]))["benchmarks"]


def count(value):
    return f"{value / 1000:.0f}k" if value >= 10000 else f"{value:.0f}"


print("RigForge end to end, single thread (mean of the iterations); CPU seconds, wall in brackets:\n")
print("| mesh | vertices / triangles | analysed vertices | prepare + transfer (wall) | fit | heat weights "
      "| total | peak RSS | heat fallbacks |")
print("|---|---|---|---|---|---|---|---|---|")
for b in rig:
    if "error_message" in b:
        print(f"| {b.get('label', b['name'])} | failed: {b['error_message']} |")
        continue
    print(f"| {b['label']} | {count(b['vertices'])} / {count(b['triangles'])} | {count(b['analysis_vertices'])} "
          f"| ({b['prep_s']:.2f} s) | {b['fit_cpu_s']:.2f} s ({b['fit_s']:.2f} s) "
          f"| {b['weights_cpu_s']:.2f} s ({b['weights_s']:.2f} s) "
          f"| {b['cpu_time'] / 1000:.2f} s ({b['real_time'] / 1000:.2f} s) | {b['peak_MiB']:.0f} MiB "
          f"| {b['fallbacks']:.0f} |")

print("\nBlender 3.4 automatic weights (ARMATURE_AUTO, -t 1) on the same mesh and RigForge's fitted skeleton; "
      "CPU seconds, wall in brackets:\n")
print("| mesh | vertices / triangles | RigForge heat weights | RigForge whole rig | Blender automatic weights "
      "| ratio, weights | ratio, whole rig | Blender | RigForge |")
print("|---|---|---|---|---|---|---|---|---|")
for b in blender:
    if "error_message" in b:
        print(f"| {b.get('label', b['name'])} | failed: {b['error_message']} |")
        continue
    blender_outcome = "bone-heat failure reported" if b["bl_heat_failed"] else "no warning"
    blender_outcome += f"; {b['bl_empty_bones']:.0f} empty bones, {count(b['bl_unweighted'])} unweighted vertices"
    rigforge_outcome = f"{b['rf_fallbacks']:.0f} components fell back; {b['rf_empty_joints']:.0f} joints unweighted"
    print(f"| {b['label']} | {count(b['vertices'])} / {count(b['triangles'])} "
          f"| {b['rf_weights_cpu_s']:.2f} s ({b['rf_weights_s']:.2f} s) "
          f"| {b['rf_total_cpu_s']:.2f} s ({b['rf_total_s']:.2f} s) | {b['bl_cpu_s']:.2f} s ({b['bl_s']:.2f} s) "
          f"| {b['ratio_weights_cpu']:.1f}× | {b['ratio_cpu']:.1f}× | {blender_outcome} | {rigforge_outcome} |")
EOF

#!/usr/bin/env python3
"""How cost grows with the work, as PNG plots from the benchmarks' JSON (docs/PERFORMANCE.md, "Growth").

Usage: scripts/plot-growth.py OUT_DIR [--run BUILD_DIR] [RETARGET_JSON RIG_JSON]
  --run BUILD_DIR  runs build/release/bench/bench_retarget_retarget (BM_RetargetFrames, BM_RetargetJoints)
                   and bench_rig_rig_growth (BM_RigGrowth) there with --benchmark_format=json first
                   (scripts/build-benchmarks.sh builds them); otherwise reads the two JSON files given.
Writes OUT_DIR/growth_retarget_frames.png, growth_retarget_joints.png and growth_rig.png (time and peak
memory against triangles), and prints each plot's points.
"""
import json
import subprocess
import sys
from pathlib import Path

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402


def run_bench(binary, filters, out):
    subprocess.run([str(binary), f"--benchmark_filter={filters}", "--benchmark_format=json",
                    f"--benchmark_out={out}"], check=True, stdout=subprocess.DEVNULL)
    return out


def rows(path, prefix):
    data = json.loads(Path(path).read_text())
    return [b for b in data["benchmarks"] if b["name"].startswith(prefix) and b.get("run_type") != "aggregate"]


def seconds(bench):
    scale = {"ns": 1e-9, "us": 1e-6, "ms": 1e-3, "s": 1.0}[bench["time_unit"]]
    return bench["real_time"] * scale


def plot(path, xs, ys, xlabel, ylabel, title, second=None, loglog=False):
    figure, axis = plt.subplots(figsize=(6, 4), dpi=110)
    axis.plot(xs, ys, "o-", color="tab:blue", label=ylabel)
    axis.set_xlabel(xlabel)
    axis.set_ylabel(ylabel, color="tab:blue")
    if loglog:
        axis.set_xscale("log")
        axis.set_yscale("log")
    if second:
        other = axis.twinx()
        other.plot(xs, second[0], "s--", color="tab:red", label=second[1])
        other.set_ylabel(second[1], color="tab:red")
        if loglog:
            other.set_yscale("log")
    axis.set_title(title)
    axis.grid(True, which="both", alpha=0.3)
    figure.tight_layout()
    figure.savefig(path)
    plt.close(figure)
    print(f"{path}:")
    for i, x in enumerate(xs):
        print(f"  {xlabel} {x:g}: {ylabel} {ys[i]:.4g}" + (f", {second[1]} {second[0][i]:.4g}" if second else ""))


def main(argv):
    if not argv:
        print(__doc__)
        return 2
    out = Path(argv[0])
    out.mkdir(parents=True, exist_ok=True)
    if len(argv) >= 3 and argv[1] == "--run":
        bench = Path(argv[2]) / "bench"
        retarget = run_bench(bench / "bench_retarget_retarget", "BM_RetargetFrames|BM_RetargetJoints",
                             out / "retarget_growth.json")
        rig = run_bench(bench / "bench_rig_rig_growth", "BM_RigGrowth", out / "rig_growth.json")
    elif len(argv) >= 3:
        retarget, rig = argv[1], argv[2]
    else:
        print(__doc__)
        return 2
    frames = rows(retarget, "BM_RetargetFrames/")
    xs = [int(b["name"].split("/")[1]) for b in frames]
    plot(out / "growth_retarget_frames.png", xs, [seconds(b) for b in frames], "frames", "seconds",
         "Retarget time against clip length (65 joints)", loglog=True)
    joints = rows(retarget, "BM_RetargetJoints/")
    plot(out / "growth_retarget_joints.png", [b["joints"] for b in joints],
         [1e6 * seconds(b) / 2000.0 for b in joints], "target joints", "µs per frame",
         "Retarget time per frame against skeleton size (2 000 frames)")
    rigs = sorted(rows(rig, "BM_RigGrowth/"), key=lambda b: b["triangles"])
    plot(out / "growth_rig.png", [b["triangles"] for b in rigs], [seconds(b) for b in rigs], "triangles",
         "seconds", "Whole rig against mesh size", second=([b["peak_MiB"] for b in rigs], "peak MiB"),
         loglog=True)
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))

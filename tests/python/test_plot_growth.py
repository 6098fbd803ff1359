"""scripts/plot-growth.py: the growth plots of docs/PERFORMANCE.md from benchmark JSON (here written by hand,
in Google Benchmark's format), one PNG per plot and every point printed."""
import json
import subprocess
import sys

import numpy as np

import rigforge


def bench(name, milliseconds, **counters):
    return {"name": name, "run_type": "iteration", "real_time": milliseconds, "time_unit": "ms", **counters}


def test_three_plots_with_their_points(source_dir, out):
    retarget = {"benchmarks": [bench(f"BM_RetargetFrames/{n}/real_time", 0.03 * n) for n in (500, 2000, 8000)]
                + [bench(f"BM_RetargetJoints/{k}/real_time", 10.0 * (k + 1), joints=20 + 10 * k) for k in range(3)]}
    rig = {"benchmarks": [bench(f"BM_RigGrowth/mesh:{code}/iterations:1", 400.0 * (i + 1),
                                triangles=12000 * 4 ** i, peak_MiB=30.0 * (i + 1))
                          for i, code in enumerate((12, 1012, 2012))]}
    (out / "retarget.json").write_text(json.dumps(retarget))
    (out / "rig.json").write_text(json.dumps(rig))
    run = subprocess.run([sys.executable, str(source_dir / "scripts" / "plot-growth.py"), str(out / "plots"),
                          str(out / "retarget.json"), str(out / "rig.json")], capture_output=True, text=True)
    assert run.returncode == 0, run.stderr
    for name in ("growth_retarget_frames", "growth_retarget_joints", "growth_rig"):
        image = rigforge.load_png(str(out / "plots" / f"{name}.png"))
        assert image.shape[0] > 200 and image.shape[1] > 300
        assert np.unique(image.reshape(-1, image.shape[2]), axis=0).shape[0] > 10, "something is drawn"
    assert "frames 8000: seconds 0.24" in run.stdout
    assert "target joints 40: µs per frame 15" in run.stdout
    assert "triangles 192000: seconds 1.2, peak MiB 90" in run.stdout

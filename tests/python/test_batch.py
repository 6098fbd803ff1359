"""Batches from Python: plan a manifest, run it, skip what is done, read its status, stop it part-way."""

import json
import shutil
import subprocess

import pytest

import rigforge


def write_manifest(folder, jobs):
    """The manifest in `folder`, with the outputs and logs of an earlier run of the test removed."""
    for old in ("out", "glb", "library.batch"):
        shutil.rmtree(folder / old, ignore_errors=True)
    path = folder / "library.json"
    path.write_text(json.dumps({"rigforge": "batch", "version": 1, "name": "library", "jobs": jobs}))
    return path


JOBS = [
    {"name": "walks", "retarget": {"motions": ["{models}/BVH/01_0*.bvh"], "characters": ["{models}/X/BCN_Epileptic.X"],
                                   "output": "out/{character}/{motion}.bvh"}},
    {"name": "glb", "convert": {"inputs": [{"outputsOf": "walks"}], "output": "glb/{input}.glb", "fps": 30}},
]


def test_a_batch_plans_runs_skips_and_reports_like_the_cli(out, models, cli):
    plan = rigforge.load_batch(str(write_manifest(out, JOBS)), models=str(models))
    assert len(plan) == 4 and plan.stages == 2
    assert [job["stage"] for job in plan.jobs] == [0, 0, 1, 1]
    assert plan.jobs[2]["depends_on"] == [0]
    seen = []
    summary = rigforge.run_batch(plan, progress=lambda fraction, name: seen.append((fraction, name)))
    assert (summary["done"], summary["skipped"], summary["failed"]) == (4, 0, 0)
    assert seen[-1][0] == 1.0 and len(seen) == 4
    retarget = summary["results"][0]
    assert retarget["metrics"]["frames"] > 1000 and retarget["metrics"]["footSlidingAfterCm"] < 1.0
    assert (out / "glb" / "01_03.glb").is_file()
    again = rigforge.run_batch(plan)
    assert (again["done"], again["skipped"]) == (0, 4)
    status = rigforge.batch_status(plan)
    assert status["complete"] and status["done"] == 4
    # The CLI sees the same batch as done.
    printed = subprocess.run([cli, "batch", str(out / "library.json"), "--status", "--models", str(models)],
                             capture_output=True, text=True, check=True).stdout
    assert "4 done, 0 failed, 0 stale, 0 missing" in printed


def test_returning_false_stops_the_batch_and_keeps_what_finished(out, models):
    plan = rigforge.load_batch(str(write_manifest(out, JOBS)), models=str(models))
    with pytest.raises(rigforge.CancelledError):
        rigforge.run_batch(plan, jobs=1, progress=lambda fraction, name: False)
    status = rigforge.batch_status(plan)
    assert status["done"] == 1 and status["missing"] == 3
    assert rigforge.run_batch(plan, jobs=1)["skipped"] == 1


def test_bad_manifests_and_shards_raise_with_the_place(out, models):
    bad = [{"name": "a", "rig": {"meshes": ["{models}/OBJ/box.obj"], "output": "o/{mesh}.glb", "weights": "paint"}}]
    with pytest.raises(rigforge.Error, match="/jobs/0/rig/weights"):
        rigforge.load_batch(str(write_manifest(out, bad)), models=str(models))
    plan = rigforge.load_batch(str(write_manifest(out, JOBS)), models=str(models))
    with pytest.raises(rigforge.UsageError, match="expected I/N"):
        rigforge.run_batch(plan, shard=(3, 2))
    part = rigforge.run_batch(plan, shard="1/2", stage=0)
    assert [r["name"] for r in part["results"]] == ["walks: 01_03 \u2192 BCN_Epileptic"]

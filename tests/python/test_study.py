"""Studies from Python: read a study file, run it into a report folder, read its results back."""

import json

import pytest

import rigforge

RIG_STUDY = {
    "rigforge": "study", "version": 1, "name": "python rig study", "kind": "rig",
    "inputs": {"meshes": [{"synthetic": {"seeds": [2]}}], "skinFrames": 4, "voxelSize": 0.02},
    "methods": [{"name": "heat"}, {"name": "nearest", "rig": {"weights": "nearest", "influences": 8}}],
}


def write_study(folder, study):
    path = folder / "study.json"
    path.write_text(json.dumps(study))
    return path


def test_a_rig_study_runs_draws_its_sheets_and_reads_back(out, models):
    study = rigforge.load_study(str(write_study(out, RIG_STUDY)), models=str(models))
    assert study.kind == "rig"
    assert study.meshes == ["seed 2"]
    assert [m.name for m in study.methods] == ["heat", "nearest"]
    assert study.methods[1].options["rig"] == {"weights": "nearest", "influences": 8}
    seen = []
    results = rigforge.run_study(study, str(out / "report"), reuse=False,
                                 progress=lambda fraction, next_cell: seen.append(next_cell))
    assert [c["method"] for c in results["cells"]] == ["heat", "nearest"]
    for cell in results["cells"]:
        assert cell["ok"], cell["error"]
        assert 0.0 < cell["metrics"]["jointErrorMeanPercent"] < 3.0
        assert (out / "report" / cell["sheet"]).is_file()  # drawn on the module's render thread
    assert any("seed 2" in text for text in seen)
    assert (out / "report" / "index.html").is_file()
    again = rigforge.load_study_results(str(out / "report" / "results.json"))
    assert again["cells"][0]["metrics"] == results["cells"][0]["metrics"]
    rerun = rigforge.run_study(study, str(out / "report"), sheets=False)
    assert all(cell["cached"] for cell in rerun["cells"])


def test_study_mistakes_raise_with_the_key(out, models):
    bad = dict(RIG_STUDY, methods=[{"name": "a", "rig": {"weights": "paint"}}])
    with pytest.raises(rigforge.InvalidDataError) as raised:
        rigforge.load_study(str(write_study(out, bad)), models=str(models))
    assert raised.value.location == "/methods/0/rig/weights"
    with pytest.raises(rigforge.IoError):
        rigforge.load_study(str(out / "none.json"))

"""docs/PYTHON.md's worked example runs as written: it rigs the human, retargets the walk onto it, plots the
foot heights and writes a GLB that the glTF-Validator accepts and that plays the walk."""

import os
import re
import subprocess

import numpy as np

import rigforge


def worked_example(source_dir):
    text = (source_dir / "docs" / "PYTHON.md").read_text()
    section = text[text.index("## A worked example"):]
    return re.search(r"```python\n(.*?)```", section, re.S).group(1)


def test_the_worked_example_runs(source_dir, out, capsys):
    code = worked_example(source_dir)
    here = os.getcwd()
    os.chdir(out)
    try:
        exec(compile(code, "docs/PYTHON.md", "exec"), {})
    finally:
        os.chdir(here)
    printed = capsys.readouterr().out
    assert "effector error max" in printed
    assert (out / "foot_heights.png").read_bytes()[:8] == b"\x89PNG\r\n\x1a\n"
    glb = out / "HUMAN_01_01.glb"
    validator = source_dir / "build" / "tools" / "node_modules" / "gltf-validator"
    subprocess.run(["node", str(source_dir / "scripts" / "validate-gltf.mjs"), str(validator), str(glb)], check=True,
                   capture_output=True)
    human = rigforge.load(str(glb))
    assert len(human.clips) == 1 and human.clips[0].duration > 20.0
    assert human.meshes and all(p.weights.shape[0] == p.vertex_count for m in human.meshes for p in m.primitives)
    hips = rigforge.sample_positions(human, 0, np.linspace(0, human.clips[0].duration, 50))[:, 0]
    assert np.ptp(hips[:, 2]) > 1.0 or np.ptp(hips[:, 0]) > 1.0, "the character moves across the floor"

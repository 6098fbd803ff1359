"""Shared fixtures of the Python module's tests: paths to real data, the CLI and an output folder.

CTest sets RIGFORGE_MODELS_DIR (Debian's assimp-testmodels), RIGFORGE_CLI (the rigforge tool of the same
build), RIGFORGE_SOURCE_DIR and RIGFORGE_TEST_OUTPUT_DIR, and puts the build tree's package on PYTHONPATH.
"""

import os
import pathlib

import pytest


def _env_path(name):
    value = os.environ.get(name)
    if not value:
        pytest.fail(f"{name} is not set: run the Python tests through ctest")
    return pathlib.Path(value)


@pytest.fixture(scope="session")
def models():
    """Debian's assimp-testmodels folder."""
    return _env_path("RIGFORGE_MODELS_DIR")


@pytest.fixture(scope="session")
def cli():
    """The rigforge command-line tool of the same build."""
    return _env_path("RIGFORGE_CLI")


@pytest.fixture(scope="session")
def source_dir():
    return _env_path("RIGFORGE_SOURCE_DIR")


@pytest.fixture
def out(request):
    """A fresh folder for this test's files, under the build tree's test output."""
    folder = _env_path("RIGFORGE_TEST_OUTPUT_DIR") / request.node.name
    folder.mkdir(parents=True, exist_ok=True)
    for old in folder.iterdir():
        if old.is_file():
            old.unlink()
    return folder


@pytest.fixture(scope="session")
def walk_bvh(models):
    """CMU's 01_01 walk (BVH)."""
    return models / "BVH" / "01_01.bvh"


@pytest.fixture(scope="session")
def human_mesh(models):
    """The static A-pose human of the test models (the demo's input)."""
    return models / "BLEND" / "HUMAN.blend"

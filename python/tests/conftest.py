"""Shared fixtures: the source tree, the CLI binary ctest passes in, the built-in quadruped."""
import os
import pathlib

import pytest

SOURCE_DIR = pathlib.Path(os.environ.get("GAITTUNE_SOURCE_DIR", pathlib.Path(__file__).resolve().parents[2]))


@pytest.fixture(scope="session")
def source_dir():
    return SOURCE_DIR


@pytest.fixture(scope="session")
def gaittune_bin():
    path = os.environ.get("GAITTUNE_BIN")
    if not path or not os.access(path, os.X_OK):
        pytest.skip("GAITTUNE_BIN (the gaittune binary, set by ctest) is not set")
    return path


@pytest.fixture(scope="session")
def quadruped_urdf():
    return str(SOURCE_DIR / "models" / "quadruped.urdf")


@pytest.fixture(scope="session")
def robot(quadruped_urdf):
    import gaittune

    return gaittune.Robot.load(quadruped_urdf)

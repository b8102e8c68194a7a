"""Shared fixtures: the source tree, the CLI binary ctest passes in, the built-in quadruped."""
import os
import pathlib
import subprocess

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


@pytest.fixture(scope="session")
def tiny_tune(tmp_path_factory, gaittune_bin):
    """The output folder of `gaittune tune problems/tiny.yaml --budget 1`: one evaluation, at the start point."""
    out = tmp_path_factory.mktemp("tiny") / "tune"
    subprocess.run([gaittune_bin, "tune", str(SOURCE_DIR / "problems" / "tiny.yaml"), "--budget", "1", "--out",
                    str(out), "--quiet"], check=True, capture_output=True)
    return out

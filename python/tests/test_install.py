"""cmake --install puts the module into the Python site directory under the prefix, importable from there."""
import os
import subprocess
import sys

import pytest


def test_install_component(tmp_path):
    build = os.environ.get("GAITTUNE_BUILD_DIR")
    site = os.environ.get("GAITTUNE_PYTHON_INSTALL_DIR")
    if not build or not site:
        pytest.skip("GAITTUNE_BUILD_DIR / GAITTUNE_PYTHON_INSTALL_DIR (set by ctest) are not set")
    prefix = tmp_path / "prefix"
    subprocess.run(["cmake", "--install", build, "--prefix", str(prefix), "--component", "python"], check=True,
                   capture_output=True)
    env = dict(os.environ, PYTHONPATH=str(prefix / site))
    out = subprocess.run([sys.executable, "-c", "import gaittune; print(gaittune.__file__)"], check=True, env=env,
                         capture_output=True, text=True, cwd=tmp_path)
    assert out.stdout.strip().startswith(str(prefix / site))

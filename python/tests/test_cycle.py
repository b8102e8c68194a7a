"""cycle() against `gaittune cycle --quick` on the same parameter set: cycle.json equal but for wall-clock times."""
import json
import subprocess

import pytest

import gaittune

TIMING_KEYS = {"seconds", "floquet_seconds"}


def without_timing(j):
    if isinstance(j, dict):
        return {k: without_timing(v) for k, v in j.items() if k not in TIMING_KEYS}
    if isinstance(j, list):
        return [without_timing(v) for v in j]
    return j


def test_quick_cycle_matches_cli(tmp_path, gaittune_bin, quadruped_urdf, source_dir):
    params = str(source_dir / "problems" / "params" / "hand.yaml")
    out = tmp_path / "cli"
    subprocess.run([gaittune_bin, "cycle", "--params", params, "--model", quadruped_urdf, "--speed", "1.5", "--quick",
                    "--out", str(out), "--no-plots"], check=True, capture_output=True)
    with open(out / "cycle.json") as f:
        expected = json.load(f)
    robot = gaittune.Robot.load(quadruped_urdf)
    got = gaittune.cycle(robot, gaittune.ControllerParams.load(params, 1.5), 1.5, quick=True)
    assert list(got) == list(expected)
    assert without_timing(got) == without_timing(expected)
    assert got["quick"] and got["stable"]  # hand.yaml at 1.5 m/s is a stable cycle (CHANGELOG 1.0.0)
    print(f"\ncycle(quick) == gaittune cycle --quick: cycle score {got['cycle_score']!r}")


def test_cycle_bad_input(robot, source_dir):
    params = gaittune.ControllerParams()
    with pytest.raises(ValueError, match="controller"):
        gaittune.cycle(robot, params, 1.5, controller="stand")
    with pytest.raises(ValueError, match="speed"):
        gaittune.cycle(robot, params, float("nan"))
    with pytest.raises(TypeError):
        gaittune.cycle(robot, None, 1.5)

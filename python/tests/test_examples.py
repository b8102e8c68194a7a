"""examples/python/ run as a user runs them (a subprocess, small arguments, in a temporary folder), their output
checked against the module: the sweep's table against simulate, Optuna's stored trials against Problem.evaluate,
table2's difference against the documented bound."""
import os
import re
import subprocess
import sys
import time

import pytest

import gaittune
from conftest import SOURCE_DIR

EXAMPLES = SOURCE_DIR / "examples" / "python"


def run_example(name, *args, cwd, check=True):
    # the module under test, whatever the folder (PYTHONPATH may be relative)
    env = dict(os.environ, PYTHONPATH=os.pathsep.join([os.path.dirname(gaittune.__file__),
                                                       os.environ.get("PYTHONPATH", "")]))
    start = time.monotonic()
    proc = subprocess.run([sys.executable, str(EXAMPLES / name), *map(str, args)], cwd=cwd, capture_output=True,
                          text=True, env=env, timeout=120)
    print(f"\n{name} {' '.join(map(str, args))}: {time.monotonic() - start:.2f} s, exit {proc.returncode}")
    if check:
        assert proc.returncode == 0, proc.stdout + proc.stderr
    return proc


def need(module):
    try:
        __import__(module)
    except ImportError as e:
        pytest.skip(f"{module} is not importable ({e}): Debian python3-{module}")


def test_speed_sweep(tmp_path):
    need("matplotlib")
    speeds = [1.0, 2.0]
    proc = run_example("speed_sweep.py", "--duration", 2, "--speeds", *speeds, "--out", "sweep.png", cwd=tmp_path)
    png = tmp_path / "sweep.png"
    assert png.is_file() and png.stat().st_size > 1000
    assert png.read_bytes()[:8] == b"\x89PNG\r\n\x1a\n"
    # the table's rows are simulate's summaries at those speeds
    rows = [line.split() for line in proc.stdout.splitlines() if re.match(r"\s*\d+\.\d\d\s", line)]
    assert len(rows) == len(speeds)
    robot = gaittune.Robot.load(str(SOURCE_DIR / "models" / "quadruped.urdf"))
    for row, speed in zip(rows, speeds):
        summary, _ = gaittune.simulate(robot, str(SOURCE_DIR / "problems" / "params" / "hand.yaml"), speed=speed,
                                       duration=2.0)
        assert float(row[0]) == speed
        assert row[1:4] == [f"{summary[k]:.3f}" for k in
                            ("mean_speed_x", "stance_roll_rms_deg", "stance_pitch_rms_deg")]
        assert row[5] == str(summary["fell"])


def test_optuna_tiny(tmp_path):
    need("optuna")
    import optuna

    storage = f"sqlite:///{tmp_path / 'study.sqlite'}"
    proc = run_example("optuna_tiny.py", "--trials", 3, "--storage", storage, "--out", "out", cwd=tmp_path)
    problem = gaittune.Problem.load(str(SOURCE_DIR / "problems" / "tiny.yaml"))
    study = optuna.load_study(study_name=problem.name, storage=storage)
    assert len(study.trials) == 3
    assert study.trials[0].params == dict(zip(problem.param_names, problem.initial))  # the enqueued start
    lower, upper = problem.bounds
    # every stored objective (the best's among them) is Problem.evaluate of the stored parameters, bit for bit
    for trial in study.trials:
        assert list(trial.params) == problem.param_names
        for name, lo, hi in zip(problem.param_names, lower, upper):
            assert lo <= trial.params[name] <= hi
        assert problem.evaluate(trial.params)["objective"] == trial.value, trial.number
    best = study.best_trial
    assert problem.evaluate(best.params)["objective"] == best.value
    assert f"best objective {best.value!r}" in proc.stdout
    # rerun on the same storage: the study grows, the start is not enqueued again
    run_example("optuna_tiny.py", "--trials", 1, "--storage", storage, cwd=tmp_path)
    assert len(optuna.load_study(study_name=problem.name, storage=storage).trials) == 4
    assert not (tmp_path / "out" / "optuna.sqlite").exists()  # --storage given: nothing in the default place


def test_table2_urdf(tmp_path):
    proc = run_example("table2_urdf.py", cwd=tmp_path)
    diff = float(re.search(r"max relative difference (\S+)", proc.stdout).group(1))
    assert 0 < diff < 1e-5  # the recursive closed chain's ground mass approximation: nonzero, below the bound
    assert len([line for line in proc.stdout.splitlines() if "foot" in line]) == 1 + 14  # header + 2^4 - 2 sets
    # an unmet tolerance and a missing URDF exit non-zero
    assert run_example("table2_urdf.py", "--tol", 1e-20, cwd=tmp_path, check=False).returncode == 1
    assert run_example("table2_urdf.py", tmp_path / "missing.urdf", cwd=tmp_path, check=False).returncode != 0

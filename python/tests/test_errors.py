"""Bad input raises ValueError (gaittune.InputError) naming the file and the field; nothing crashes."""
import numpy as np
import pytest

import gaittune


def test_missing_robot_file(tmp_path):
    missing = str(tmp_path / "nowhere.urdf")
    with pytest.raises(ValueError, match="nowhere.urdf") as info:
        gaittune.Robot.load(missing)
    assert isinstance(info.value, gaittune.InputError) and info.value.file == missing


def test_missing_problem_and_params_files(tmp_path):
    with pytest.raises(ValueError, match="none.yaml"):
        gaittune.Problem.load(str(tmp_path / "none.yaml"))
    with pytest.raises(ValueError, match="none.yaml"):
        gaittune.ControllerParams.load(str(tmp_path / "none.yaml"))


def test_nan_parameter_in_file_names_file_and_field(tmp_path):
    path = tmp_path / "bad.yaml"
    path.write_text("stance:\n  k_roll: .nan\n")
    with pytest.raises(ValueError, match="k_roll") as info:
        gaittune.ControllerParams.load(str(path))
    assert "bad.yaml" in str(info.value)
    assert info.value.field == "stance.k_roll"


def test_nan_parameter_set_and_evaluate(source_dir):
    p = gaittune.ControllerParams()
    with pytest.raises(ValueError, match="stance.k_roll"):
        p.set("stance.k_roll", float("nan"))
    with pytest.raises(ValueError, match="no_such"):
        p.get("stance.no_such")
    problem = gaittune.Problem.load(str(source_dir / "problems" / "tiny.yaml"))
    with pytest.raises(ValueError, match="step.k_vx") as info:
        problem.evaluate(np.array([1000.0, float("nan")]))
    assert info.value.file.endswith("tiny.yaml")
    with pytest.raises(ValueError, match="x"):
        problem.evaluate(np.zeros(3))
    with pytest.raises(ValueError, match="unknown.name"):
        problem.evaluate({"unknown.name": 1.0})


def test_bad_arguments(robot):
    with pytest.raises(ValueError, match="q"):
        gaittune.crba(robot, np.zeros(3))
    with pytest.raises(ValueError, match="quaternion"):
        gaittune.crba(robot, np.zeros(robot.nq))
    q = np.zeros(robot.nq)
    q[3] = 1
    with pytest.raises(ValueError, match="v"):
        gaittune.aba(robot, q, np.full(robot.nv, np.nan), np.zeros(robot.nv))
    with pytest.raises(ValueError, match="no_foot"):
        gaittune.osc_closed_recursive(robot, q, np.zeros(robot.nv), ["no_foot"])
    with pytest.raises(ValueError, match="controller"):
        gaittune.simulate(robot, controller="moonwalk")
    with pytest.raises(ValueError, match="duration"):
        gaittune.simulate(robot, duration=float("nan"))
    with pytest.raises(TypeError):
        gaittune.simulate(robot, params=3)


def test_wrong_arguments_raise_never_crash(robot, source_dir):
    """Every function with arguments of the wrong kind, shape or value: an exception, never a crash."""
    q = np.concatenate([[0, 0, 0.6, 1, 0, 0, 0], robot.stand_pose])
    v = np.zeros(robot.nv)
    feet = robot.feet[:2]
    calls = [
        lambda: gaittune.aba(None, q, v, v),
        lambda: gaittune.aba(robot, "q", v, v),
        lambda: gaittune.aba(robot, q.reshape(1, -1), v, v),
        lambda: gaittune.aba(robot, q, v, v[:-1]),
        lambda: gaittune.rnea(robot, q, v, ["a"] * robot.nv),
        lambda: gaittune.crba(robot, np.full(robot.nq, np.inf)),
        lambda: gaittune.osc_open_recursive(robot, q, v, feet, np.zeros((3, 3))),
        lambda: gaittune.osc_open_closed_form(robot, q, v, feet, np.zeros(6)),
        lambda: gaittune.osc_closed_recursive(robot, q, v, feet, ground_mass=-1.0),
        lambda: gaittune.osc_closed_recursive(robot, q, v, feet, ground_mass=float("nan")),
        lambda: gaittune.osc_closed_closed_form(robot, q, v, [""]),
        lambda: gaittune.pin_contacts(robot, q, v, ["nope"]),
        lambda: gaittune.Robot.load(str(source_dir / "problems" / "tiny.yaml")),  # a problem, not a robot YAML
        lambda: gaittune.Robot.load(str(source_dir / "models")),  # a folder
        lambda: gaittune.ControllerParams.load(str(source_dir / "models" / "quadruped.urdf")),
        lambda: gaittune.ControllerParams.bounds("nope"),
        lambda: gaittune.ControllerParams().set("stance.k_roll", 1e12),
        lambda: gaittune.simulate(robot, controller="stand", speed=1.5),  # stand takes no speed
        lambda: gaittune.simulate(robot, speed=1.0, commands=str(source_dir / "problems" / "courses" / "turn-90.yaml")),
        lambda: gaittune.simulate(robot, commands=str(source_dir / "problems" / "courses" / "missing.yaml")),
        lambda: gaittune.simulate(robot, commands=str(source_dir / "problems" / "tiny.yaml")),  # not a course
        lambda: gaittune.simulate(robot, dt=0.0),
        lambda: gaittune.simulate(robot, terrain="lava"),
        lambda: gaittune.simulate(robot, record_every=0),
        lambda: gaittune.simulate(robot, params=str(source_dir / "missing.yaml")),
        lambda: gaittune.Problem.load(str(source_dir / "problems" / "params" / "hand.yaml")),
        lambda: gaittune.Study.open(str(source_dir)),
        lambda: gaittune.export_gains(str(source_dir / "problems" / "tiny.yaml")),
        lambda: gaittune.cycle(robot, gaittune.ControllerParams(), 1.5, threads=-1),
    ]
    for k, call in enumerate(calls):
        with pytest.raises((ValueError, TypeError)):
            call()

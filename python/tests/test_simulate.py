"""simulate() against the command line's own output files, and two simulations in parallel threads."""
import csv
import json
import multiprocessing
import os
import subprocess
import threading
import time

import numpy as np
import pytest

import gaittune

# Measured wall-clock times: the only keys of summary.json that differ from run to run.
TIMING_KEYS = {"real_time_factor", "wall_s", "bullet_us_per_step", "controller_us_per_step"}


def read_csv(path):
    with open(path, newline="") as f:
        rows = list(csv.reader(f))
    header, body = rows[0], np.array([[float(x) for x in r] for r in rows[1:]])
    return {name: body[:, i] for i, name in enumerate(header)}


def same_bits(a, b):
    a, b = np.asarray(a, dtype=np.float64), np.asarray(b, dtype=np.float64)
    return a.shape == b.shape and np.array_equal(a.view(np.uint64), b.view(np.uint64))


def test_simulate_drives_a_course_as_the_cli_does(tmp_path, gaittune_bin, quadruped_urdf, source_dir):
    """commands=: the course gives the speeds, the summary the tracking figures, the same bits as --commands."""
    params = str(source_dir / "problems" / "params" / "steer.yaml")
    course = str(source_dir / "problems" / "courses" / "turn-90.yaml")
    out = tmp_path / "cli"
    subprocess.run([gaittune_bin, "simulate", "--model", quadruped_urdf, "--params", params, "--commands", course,
                    "--duration", "7", "--out", str(out), "--no-plots"], check=True, capture_output=True)
    with open(out / "summary.json") as f:
        expected = json.load(f)
    summary, traj = gaittune.simulate(gaittune.Robot.load(quadruped_urdf), params, commands=course, duration=7.0)
    assert list(summary) == list(expected)
    for key, value in expected.items():
        if key not in TIMING_KEYS:
            assert same_bits(summary[key], value) if isinstance(value, float) else summary[key] == value, key
    assert summary["commanded_speed_m_s"] == expected["commanded_speed_m_s"]
    assert np.isfinite(summary["track_vx_rms_m_s"]) and "yaw_rate_cmd_rad_s" in traj
    assert np.max(np.abs(traj["yaw_rate_cmd_rad_s"])) > 0  # the turn starts at 6 s


@pytest.mark.parametrize("with_params", [False, True])
def test_simulate_matches_cli_bit_for_bit(tmp_path, gaittune_bin, quadruped_urdf, source_dir, with_params):
    params = str(source_dir / "problems" / "params" / "hand.yaml") if with_params else None
    out = tmp_path / "cli"
    cmd = [gaittune_bin, "simulate", "--model", quadruped_urdf, "--controller", "osc-closed", "--speed", "1.5",
           "--duration", "2", "--out", str(out), "--no-plots"]
    if params:
        cmd += ["--params", params]
    subprocess.run(cmd, check=True, capture_output=True)
    with open(out / "summary.json") as f:
        expected = json.load(f)

    robot = gaittune.Robot.load(quadruped_urdf)
    summary, traj = gaittune.simulate(robot, params, controller="osc-closed", speed=1.5, duration=2.0)

    assert list(summary) == list(expected)  # same keys in the same order
    compared = 0
    for key, value in expected.items():
        if key in TIMING_KEYS:
            continue
        got = summary[key]
        if isinstance(value, float):
            assert isinstance(got, float) and same_bits(got, value), key
        else:
            assert got == value, key
        compared += 1
    assert compared == len(expected) - len(TIMING_KEYS)
    assert not summary["fell"] and summary["control_steps"] == 2000

    cli_traj = read_csv(out / "trajectory.csv")
    assert list(traj) == list(cli_traj)  # trajectory.csv's columns, in its order
    for name, column in cli_traj.items():
        assert same_bits(traj[name], column), name
    print(f"\nsimulate == CLI: {compared} summary keys and {len(cli_traj)} x {len(cli_traj['time_s'])} trajectory "
          f"values bit for bit (params {'hand.yaml' if params else 'defaults'}; timing keys skipped)")


def test_perturbed_start_is_seeded(robot):
    a, ta = gaittune.simulate(robot, duration=0.5, perturb_seed=7)
    b, tb = gaittune.simulate(robot, duration=0.5, perturb_seed=7)
    c, tc = gaittune.simulate(robot, duration=0.5)
    assert a["perturb_seed"] == 7 and c["perturb_seed"] == 0  # as the CLI's summary.json (0: not perturbed)
    assert all(same_bits(ta[k], tb[k]) for k in ta)  # the perturbation is a function of the seed
    assert not same_bits(ta["base_z_m"], tc["base_z_m"])


def test_params_object_equals_params_file(robot, source_dir):
    path = str(source_dir / "problems" / "params" / "hand.yaml")
    by_file, _ = gaittune.simulate(robot, path, duration=1.0)
    by_object, _ = gaittune.simulate(robot, gaittune.ControllerParams.load(path), duration=1.0)
    for key in by_file:
        if key not in TIMING_KEYS | {"params"}:
            assert by_file[key] == by_object[key], key


def _timed_child(urdf, duration, barrier, results):
    robot = gaittune.Robot.load(urdf)
    gaittune.simulate(robot, duration=0.2)
    barrier.wait()
    t0 = time.perf_counter()
    gaittune.simulate(robot, duration=duration)
    results.put(time.perf_counter() - t0)


def two_processes(urdf, duration):
    """Seconds two processes take for one simulation each, started together: what the machine gives two runs."""
    ctx = multiprocessing.get_context("fork")
    barrier, results = ctx.Barrier(3), ctx.Queue()
    children = [ctx.Process(target=_timed_child, args=(urdf, duration, barrier, results)) for _ in range(2)]
    for c in children:
        c.start()
    barrier.wait()
    times = [results.get(timeout=60) for _ in children]
    for c in children:
        c.join()
    return max(times)


def test_threads_simulating_right_after_import_finish(quadruped_urdf):
    """Two threads that simulate first thing after the import, with no run before them on the main thread, finish:
    NumPy's C API was looked up lazily, in a static whose guard deadlocked against the GIL."""
    import sys

    script = (
        "import concurrent.futures as cf, sys, gaittune\n"
        f"robot = gaittune.Robot.load({quadruped_urdf!r})\n"
        "run = lambda s: gaittune.simulate(robot, duration=0.3, perturb_seed=s)[0]['fell']\n"
        "with cf.ThreadPoolExecutor(2) as ex:\n"
        "    print(list(ex.map(run, [1, 2, 3, 4])))\n"
    )
    env = dict(os.environ, PYTHONPATH=os.pathsep.join(p for p in sys.path if p))
    r = subprocess.run([sys.executable, "-c", script], env=env, capture_output=True, text=True, timeout=120)
    assert r.returncode == 0, r.stderr
    assert r.stdout.strip() == "[False, False, False, False]"


@pytest.mark.skipif((os.cpu_count() or 1) < 2, reason="needs 2 cores to run two simulations at once")
def test_two_threads_run_in_parallel(robot, quadruped_urdf):
    duration = 20.0  # about 0.3 s of wall time on this machine kind
    gaittune.simulate(robot, duration=0.2)  # warm up

    def one():
        gaittune.simulate(robot, duration=duration)

    threads_ratio, processes_ratio = [], []
    for _ in range(3):  # other work on the machine may take a core for a moment: best of three
        t0 = time.perf_counter()
        one()
        single = time.perf_counter() - t0
        threads = [threading.Thread(target=one) for _ in range(2)]
        t0 = time.perf_counter()
        for t in threads:
            t.start()
        for t in threads:
            t.join()
        threads_ratio.append((time.perf_counter() - t0) / single)
        processes_ratio.append(two_processes(quadruped_urdf, duration) / single)
        print(f"\none run {single:.3f} s; two at once: threads {threads_ratio[-1]:.2f}x, "
              f"processes {processes_ratio[-1]:.2f}x one run")
        if threads_ratio[-1] < 1.7:
            return
    if min(processes_ratio) >= 1.7:
        # Another session keeps a core busy (the scheduler shares the cores between sessions, whatever their
        # thread count): no second core to show, for threads or processes alike.
        pytest.skip(f"the machine gives no second core now: two processes take {min(processes_ratio):.2f}x one "
                    f"run, two threads {min(threads_ratio):.2f}x")
    assert min(threads_ratio) < 1.7


def test_ctrl_c_stops_a_long_simulation(robot):
    import signal

    timer = threading.Timer(0.3, lambda: os.kill(os.getpid(), signal.SIGINT))
    t0 = time.perf_counter()
    timer.start()
    with pytest.raises(KeyboardInterrupt):
        gaittune.simulate(robot, duration=3600.0, record_every=1000)
    timer.join()
    assert time.perf_counter() - t0 < 10


def test_robot_yaml_runs_as_cli_robot(tmp_path, gaittune_bin, source_dir):
    """A robot YAML naming its URDF (the 30 kg quadruped_b) loads as `simulate --robot` loads it, with --scale."""
    yaml = str(source_dir / "models" / "quadruped_b.yaml")
    out = tmp_path / "cli"
    subprocess.run([gaittune_bin, "simulate", "--robot", yaml, "--controller", "osc-closed", "--speed", "1.0",
                    "--duration", "1", "--scale", "--out", str(out), "--no-plots"], check=True, capture_output=True)
    with open(out / "summary.json") as f:
        expected = json.load(f)
    robot = gaittune.Robot.load(yaml)
    assert 20 < robot.mass < 40
    summary, _ = gaittune.simulate(robot, controller="osc-closed", speed=1.0, duration=1.0, scale=True)
    assert {k: v for k, v in summary.items() if k not in TIMING_KEYS} == {
        k: v for k, v in expected.items() if k not in TIMING_KEYS}

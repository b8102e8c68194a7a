"""Problem.evaluate against `gaittune tune`: the study row of a one-evaluation tune (its start point)."""
import json
import math
import subprocess

import gaittune


def test_evaluate_matches_cli_tune(tiny_tune, gaittune_bin, source_dir):
    problem_path = str(source_dir / "problems" / "tiny.yaml")
    listed = subprocess.run([gaittune_bin, "study", str(tiny_tune), "--json", "--top", "1"], check=True,
                            capture_output=True, text=True)
    row = json.loads(listed.stdout)["evaluations"][0]

    problem = gaittune.Problem.load(problem_path)
    assert problem.param_names == ["stance.k_roll", "step.k_vx"]
    x = problem.initial
    assert {n: row["params"][n] for n in problem.param_names} == dict(zip(problem.param_names, x.tolist()))

    e = problem.evaluate(x)
    assert e["objective"] == row["objective"]
    assert e["score"] == row["score"]
    assert e["feasible"] == row["feasible"]
    for name, value in row["terms"].items():
        got = e["terms"][name]
        assert (value is None and math.isnan(got)) or got == value, name
    assert [r["perturb_seed"] for r in e["runs"]] == [0, 1]
    # the same point as a dict, on one thread: the same value (no value depends on the threads)
    again = problem.evaluate(dict(zip(problem.param_names, x)), threads=1)
    assert again["objective"] == e["objective"]
    print(f"\nProblem.evaluate == gaittune tune's study row: objective {e['objective']!r} bit for bit")


def test_run_is_a_run_of_evaluate(source_dir):
    problem = gaittune.Problem.load(str(source_dir / "problems" / "tiny.yaml"))
    e = problem.evaluate(problem.initial)
    result, traj = problem.run(problem.initial, run=1)
    timing = {"wall_s", "real_time_factor", "bullet_us_per_step", "controller_us_per_step"}
    assert result["score"] == e["runs"][1]["score"] and result["perturb_seed"] == 1
    assert {k: v for k, v in result["summary"].items() if k not in timing} == {
        k: v for k, v in e["runs"][1]["summary"].items() if k not in timing}
    assert "time_s" in traj and len(traj["time_s"]) > 1000

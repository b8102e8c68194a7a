"""Study.top and export_gains against `gaittune study --json` and `gaittune export` on the same tune."""
import json
import subprocess

import pytest

import gaittune


def test_study_top_matches_cli(tiny_tune, gaittune_bin):
    listed = subprocess.run([gaittune_bin, "study", str(tiny_tune), "--json", "--top", "5"], check=True,
                            capture_output=True, text=True)
    expected = json.loads(listed.stdout)
    study = gaittune.Study.open(str(tiny_tune))
    assert study.problem_name == expected["problem"] == "tiny"
    assert study.path == expected["study"]
    assert len(study) == 1
    assert study.top(5) == expected["evaluations"]  # same keys, order and numbers (shortest round trip in JSON)
    assert gaittune.Study.open(study.path).top(0) == expected["evaluations"]


@pytest.mark.parametrize("fmt", ["yaml", "json", "csv", "cpp"])
def test_export_matches_cli(tiny_tune, gaittune_bin, fmt):
    best = str(tiny_tune / "best.yaml")
    cli = subprocess.run([gaittune_bin, "export", best, "--format", fmt], check=True, capture_output=True, text=True)
    assert gaittune.export_gains(best, fmt) == cli.stdout


def test_export_round_trip(tiny_tune, source_dir):
    """The exported gains are the best's parameters: the JSON export read back against best.yaml's, every
    parameter once, the tuned ones marked."""
    best = str(tiny_tune / "best.yaml")
    exported = json.loads(gaittune.export_gains(best, "json"))
    params = gaittune.ControllerParams.load(best)
    tuned = set(gaittune.Problem.load(str(source_dir / "problems" / "tiny.yaml")).param_names)
    seen = []
    for part in exported["parts"].values():
        for gain in part["gains"].values():
            name = gain["param"]
            assert gain["values"] == [params.get(name)], name  # one stage
            assert gain["tuned"] == (name in tuned), name
            seen.append(name)
    assert sorted(seen) == sorted(gaittune.ControllerParams.names())
    with pytest.raises(ValueError, match="format"):
        gaittune.export_gains(best, "xml")


def test_replay_matches_cli(tiny_tune, gaittune_bin, tmp_path):
    """replay() reproduces the stored objective bit for bit and writes what `gaittune replay` writes."""
    best = str(tiny_tune / "best.yaml")
    cli_out, py_out = tmp_path / "cli", tmp_path / "py"
    subprocess.run([gaittune_bin, "replay", best, "--out", str(cli_out), "--no-plots", "--no-report"], check=True,
                   capture_output=True)
    r = gaittune.replay(best, str(py_out), plots=False)
    assert r["checked"] and r["reproduced"] and not r["mismatches"]
    assert r["objective"] == r["stored_objective"]
    with open(cli_out / "summary.json") as f:
        cli_summary = json.load(f)
    with open(py_out / "summary.json") as f:
        py_summary = json.load(f)
    timing = {"wall_s", "real_time_factor", "bullet_us_per_step", "controller_us_per_step"}  # tune::isTimingKey's
    assert list(py_summary) == list(cli_summary)
    assert {k: v for k, v in py_summary.items() if k not in timing} == {
        k: v for k, v in cli_summary.items() if k not in timing}
    assert (py_out / "trajectory.csv").read_text() == (cli_out / "trajectory.csv").read_text()
    assert r["recorded"]["summary"]["survived_s"] == cli_summary["survived_s"]


def test_report_matches_cli(tiny_tune, gaittune_bin, tmp_path):
    cli_html, py_html = tmp_path / "cli.html", tmp_path / "py.html"
    done = subprocess.run([gaittune_bin, "report", str(tiny_tune), "--out", str(cli_html)], capture_output=True,
                          text=True)
    if done.returncode != 0 and "three" in done.stderr.lower():
        pytest.skip("three.js is not installed (Debian libjs-three): " + done.stderr.strip())
    assert done.returncode == 0, done.stderr
    r = gaittune.report(str(tiny_tune), out=str(py_html))
    assert r["path"] == str(py_html) and r["bytes"] == py_html.stat().st_size and r["frames"] > 0
    assert py_html.read_bytes() == cli_html.read_bytes()

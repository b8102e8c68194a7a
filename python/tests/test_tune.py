"""tune() against `gaittune tune` on the tiny problem: the same study and the same best, resumable by either."""
import json
import subprocess

import pytest

import gaittune


def best_gains(folder):
    j = json.loads(gaittune.export_gains(str(folder / "best.yaml"), "json"))
    j["provenance"].pop("created_utc")
    return j


def test_tune_matches_cli_and_resumes(tmp_path, gaittune_bin, source_dir):
    problem = str(source_dir / "problems" / "tiny.yaml")
    py_out, cli_out = tmp_path / "py", tmp_path / "cli"
    result = gaittune.tune(problem, str(py_out), budget=3, threads=1)
    subprocess.run([gaittune_bin, "tune", problem, "--budget", "3", "--out", str(cli_out), "--quiet"], check=True,
                   capture_output=True)
    assert result["simulated"] + result["cached"] == 3 and result["best"] == str(py_out / "best.yaml")
    assert result["report_html"]["path"] == str(py_out / "report.html") and (py_out / "report.html").is_file()
    py_rows, cli_rows = gaittune.Study.open(str(py_out)).top(0), gaittune.Study.open(str(cli_out)).top(0)
    assert len(py_rows) >= 2 and py_rows == cli_rows  # every stored evaluation, bit for bit, in the same order
    assert best_gains(py_out) == best_gains(cli_out)
    assert result["stages"][0]["objective"] == cli_rows[0]["objective"]

    # a study the module wrote is the command line's: it resumes it (same code hash), and the other way round
    with pytest.raises(ValueError, match="resume"):
        gaittune.tune(problem, str(py_out), budget=4)
    subprocess.run([gaittune_bin, "tune", problem, "--resume", "--budget", "4", "--out", str(py_out), "--quiet"],
                   check=True, capture_output=True)
    gaittune.tune(problem, str(cli_out), resume=True, budget=4)
    resumed = gaittune.Study.open(str(py_out)).top(0)
    assert resumed == gaittune.Study.open(str(cli_out)).top(0) and len(resumed) > len(py_rows)
    assert best_gains(py_out) == best_gains(cli_out)
    print(f"\ntune == gaittune tune: {len(py_rows)} stored evaluations bit for bit, best objective "
          f"{cli_rows[0]['objective']!r}; each resumed the other's study to budget 4: {len(resumed)} rows, equal again")


def test_tune_bad_input(tmp_path, source_dir):
    with pytest.raises(ValueError, match="budget"):
        gaittune.tune(str(source_dir / "problems" / "tiny.yaml"), str(tmp_path / "x"), budget=0)
    with pytest.raises(ValueError, match="missing.yaml"):
        gaittune.tune(str(tmp_path / "missing.yaml"), str(tmp_path / "y"))

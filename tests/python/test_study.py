"""Studies from Python: the same runs and report as `uavnav experiment`."""

import json
import subprocess

import pytest

import uavnav

STUDY = """name = "tiny"
scenario = "simple-avoid"
methods = ["sac", "per-sac"]
proposed = "per-sac"
seeds = 1
steps = 900
set = ["train.learning_starts=300", "eval.every=450", "eval.episodes=1", "eval.test_episodes=3"]
"""


def test_run_study_is_uavnav_experiment(tmp_path, uavnav_bin):
    study = tmp_path / "tiny.toml"
    study.write_text(STUDY)
    assert {"ablation-2d", "main-3d"} <= set(uavnav.studies())
    res = uavnav.run_study(str(study), out=tmp_path / "py", jobs=2)
    assert (res["finished"], res["skipped"], res["interrupted"], res["failed"]) == (2, 0, 0, [])
    assert res["report"] == str(tmp_path / "py" / "report.md")
    subprocess.run([uavnav_bin, "experiment", str(study), "--out", str(tmp_path / "cli"), "--jobs", "2"],
                   capture_output=True, check=True)
    for m in ["sac", "per-sac"]:
        for f in ["model.safetensors", "test.json", "test_episodes.jsonl"]:
            a = (tmp_path / "py" / m / "seed0" / f).read_bytes()
            b = (tmp_path / "cli" / m / "seed0" / f).read_bytes()
            assert a == b, f"{m}/{f}"
    # The same call again skips the finished runs; the report rebuilds.
    again = uavnav.run_study(str(study), out=tmp_path / "py", jobs=2)
    assert (again["finished"], again["skipped"]) == (0, 2)
    (tmp_path / "py" / "report.md").unlink()
    assert uavnav.report(tmp_path / "py") == str(tmp_path / "py" / "report.md")
    assert (tmp_path / "py" / "report.md").read_text().startswith("# tiny:")
    # The runs as plain records, each equal to its test.json; the report's numbers agree.
    runs = uavnav.load_results(tmp_path / "py", as_frame=False)
    assert [(r["method"], r["seed"]) for r in runs] == [("sac", 0), ("per-sac", 0)]
    for r in runs:
        test = json.loads((tmp_path / "py" / r["method"] / "seed0" / "test.json").read_text())
        assert r["success_rate"] == test["summary"]["success_rate"]
    rep = uavnav.load_report(tmp_path / "py")
    success = rep["metrics"][0]
    assert success["key"] == "success_rate" and success["primary"]
    assert [m["mean"] for m in success["methods"]] == [r["success_rate"] for r in runs]
    with pytest.raises(ValueError, match="unknown study `nope`"):
        uavnav.run_study("nope")
    # Not a study directory is bad input, as from the CLI (exit code 2).
    with pytest.raises(ValueError, match=r"nothing-here is not a study directory \(no experiment.toml\)"):
        uavnav.report(tmp_path / "nothing-here")


GRID = STUDY.replace('name = "tiny"', 'name = "tiny-grid"') + """
[grid]
[[grid.factor]]
name = "kappa"
key = "per.kappa"
levels = [0.6, 0.8]
default = 0.6
methods = ["per-sac"]
"""


def test_grid_points_are_records_with_their_levels(tmp_path):
    study = tmp_path / "grid.toml"
    study.write_text(GRID)
    res = uavnav.run_study(str(study), out=tmp_path / "g", jobs=2)
    assert res["finished"] == 3
    runs = uavnav.load_results(tmp_path / "g", as_frame=False)
    assert [(r["arm"], r["method"], r["levels"]) for r in runs] == [
        ("sac", "sac", {}),
        ("per-sac", "per-sac", {}),
        ("per-sac@kappa=0.8", "per-sac", {"kappa": "0.8"}),
    ]
    config = (tmp_path / "g" / "per-sac@kappa=0.8" / "seed0" / "config.toml").read_text()
    assert "kappa = 0.8" in config
    point = uavnav.load_report(tmp_path / "g")["metrics"][0]["grid"][0]["curves"][0]["points"][1]
    assert point["arm"] == "per-sac@kappa=0.8" and point["mean"] == runs[2]["success_rate"]

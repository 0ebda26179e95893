"""A study directory's results for your own analysis: one record per
finished run (its test summary), and the report's numbers as
``report.json`` holds them. Only the standard library is needed; with
pandas installed, ``load_results`` returns a DataFrame unless told not to.
"""

from __future__ import annotations

import json
import os
import tomllib
from pathlib import Path


def load_results(study_dir: str | os.PathLike, as_frame: bool | None = None):
    """One record per finished run of the study in ``study_dir``: ``study``,
    ``method``, ``seed`` and every field of the run's test summary
    (``success_rate``, ``collision_rate``, ``avg_episode_length``,
    ``normalized_return``, ...), read from ``METHOD/seedS/test.json``.
    Unfinished runs are left out. ``as_frame``: ``True`` for a pandas
    DataFrame, ``False`` for a list of dicts, ``None`` (default) for a
    DataFrame when pandas is installed and a list otherwise.
    """
    d = Path(study_dir)
    with open(d / "experiment.toml", "rb") as f:
        study = tomllib.load(f)
    records = []
    for method in study["methods"]:
        for seed in range(study["seeds"]):
            test = d / method / f"seed{seed}" / "test.json"
            if test.exists():
                summary = json.loads(test.read_text())["summary"]
                records.append({"study": study["name"], "method": method, "seed": seed, **summary})
    if as_frame is False:
        return records
    try:
        import pandas
    except ImportError:
        if as_frame:
            raise
        return records
    return pandas.DataFrame.from_records(records)


def load_report(study_dir: str | os.PathLike) -> dict:
    """The numbers of the study's last report (``report.json``, written by
    ``uavnav report`` or :func:`uavnav.report`): per metric, every method's
    mean, interval, IQM and per-seed values, and the comparisons."""
    return json.loads((Path(study_dir) / "report.json").read_text())

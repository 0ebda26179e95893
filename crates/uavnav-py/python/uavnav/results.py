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
    ``arm`` (the run directory's name: the method, or for a grid point
    ``METHOD@FACTOR=LEVEL,...``), ``method``, ``levels`` (the grid point's
    factors and levels as strings; empty at the defaults), ``seed`` and
    every field of the run's test summary (``success_rate``,
    ``collision_rate``, ``avg_episode_length``, ``spl``, ...), read from
    ``ARM/seedS/test.json``. Unfinished runs are left out. ``as_frame``:
    ``True`` for a pandas DataFrame, ``False`` for a list of dicts, ``None``
    (default) for a DataFrame when pandas is installed and a list otherwise.
    """
    d = Path(study_dir)
    with open(d / "experiment.toml", "rb") as f:
        study = tomllib.load(f)
    # The methods at their defaults first (the study's order), then the grid's points.
    grid = sorted(p.name for p in d.iterdir() if p.is_dir() and "@" in p.name and p.name.split("@")[0] in study["methods"])
    records = []
    for arm in list(study["methods"]) + grid:
        method, _, point = arm.partition("@")
        levels = dict(part.split("=", 1) for part in point.split(",")) if point else {}
        for seed in range(study["seeds"]):
            test = d / arm / f"seed{seed}" / "test.json"
            if test.exists():
                summary = json.loads(test.read_text())["summary"]
                records.append(
                    {"study": study["name"], "arm": arm, "method": method, "levels": levels, "seed": seed, **summary}
                )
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

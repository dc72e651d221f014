"""Results databases (``results/NAME/results.sqlite``, experiments/README.md) as pandas DataFrames.

``load(path)`` gives one row per (cell, trial, system): the cell's key and sweep parameters (one
column per swept config path, named by the path), the trial's seed, world seed, status, error and
wall time, the system, then one column per metric and the dialog cost (``dialog.questions``,
``dialog.items``, ``dialog.corrections``). ``load(path, form="long")`` gives one row per stored
metric instead. ``table(path, name)`` is one table of the schema as it is stored.
"""

from __future__ import annotations

import json
import os
import sqlite3

import pandas as pd

from rpd._core import ConfigError, DataError, IoError

SCHEMA_VERSION = "2"
TABLES = ("meta", "provenance", "cells", "trials", "metrics", "dialog_cost", "failures")


def _connect(path: str) -> sqlite3.Connection:
    if os.path.isdir(path):
        path = os.path.join(path, "results.sqlite")
    if not os.path.isfile(path):
        raise IoError(f"{path}: no such results database")
    # read only: never creates or changes the file
    con = sqlite3.connect(f"file:{path}?mode=ro", uri=True)
    try:
        names = {r[0] for r in con.execute("SELECT name FROM sqlite_master WHERE type='table'")}
    except sqlite3.DatabaseError as e:
        con.close()
        raise DataError(f"{path}: not an SQLite database ({e})") from None
    missing = [t for t in TABLES if t not in names]
    if missing:
        con.close()
        raise DataError(f"{path}: not an rpd results database: missing tables {missing}")
    row = con.execute("SELECT value FROM meta WHERE key='schema_version'").fetchone()
    if row is None or str(row[0]) != SCHEMA_VERSION:
        con.close()
        raise DataError(
            f"{path}: meta.schema_version: expected {SCHEMA_VERSION}; got "
            f"{None if row is None else row[0]}"
        )
    return con


def table(path: str, name: str) -> pd.DataFrame:
    """One table of the schema (meta, provenance, cells, trials, metrics, dialog_cost, failures)."""
    if name not in TABLES:
        raise ConfigError(f"results.table: name: expected one of {list(TABLES)}; got '{name}'")
    con = _connect(path)
    try:
        return pd.read_sql_query(f"SELECT * FROM {name}", con)
    finally:
        con.close()


def meta(path: str) -> dict:
    """The meta table as a dict (schema_version, experiment, config, config_path, created)."""
    con = _connect(path)
    try:
        return {k: v for k, v in con.execute("SELECT key, value FROM meta")}
    finally:
        con.close()


def load(path: str, form: str = "wide") -> pd.DataFrame:
    """The trials of a results database (a file, or the folder holding results.sqlite).

    form="wide": one row per (cell, trial, system), a column per metric (NaN where a system has
    no value of that metric); form="long": one row per stored metric value (columns cell, key,
    the parameters, trial, seed, world_seed, status, system, metric, value). Crashed trials
    appear with their error and no metrics. Raises IoError for a missing file and DataError for
    a file that is not a results database of this schema version.
    """
    if form not in ("wide", "long"):
        raise ConfigError(f"results.load: form: expected one of ['wide', 'long']; got '{form}'")
    con = _connect(path)
    try:
        cells = pd.read_sql_query("SELECT cell, key, parameters FROM cells", con)
        trials = pd.read_sql_query(
            "SELECT cell, trial, seed, world_seed, status, error, wall_seconds FROM trials", con
        )
        metrics = pd.read_sql_query("SELECT cell, trial, system, name, value FROM metrics", con)
        cost = pd.read_sql_query(
            "SELECT cell, trial, system, questions, items, corrections FROM dialog_cost", con
        )
    finally:
        con.close()

    # the sweep parameters: one column per config path, values parsed as YAML scalars are kept as
    # the text stored, numbers converted
    params: list[str] = []
    rows = []
    for _, c in cells.iterrows():
        entry = {"cell": c["cell"], "key": c["key"]}
        for p, v in json.loads(c["parameters"] or "[]"):
            if p not in params:
                params.append(p)
            entry[p] = _scalar(v)
        rows.append(entry)
    cell_frame = pd.DataFrame(rows, columns=["cell", "key", *params])
    base = trials.merge(cell_frame, on="cell", how="left")
    base = base[["cell", "key", *params, "trial", "seed", "world_seed", "status", "error",
                 "wall_seconds"]]

    if form == "long":
        long = metrics.rename(columns={"name": "metric"})
        out = base.merge(long, on=["cell", "trial"], how="left")
        return out.sort_values(["cell", "trial", "system", "metric"], na_position="first",
                               ignore_index=True)

    wide = metrics.pivot_table(index=["cell", "trial", "system"], columns="name", values="value",
                               aggfunc="first")
    wide.columns.name = None
    wide = wide.reset_index()
    cost = cost.rename(columns={"questions": "dialog.questions", "items": "dialog.items",
                                "corrections": "dialog.corrections"})
    systems = pd.concat([wide[["cell", "trial", "system"]], cost[["cell", "trial", "system"]]])
    systems = systems.drop_duplicates()
    out = base.merge(systems, on=["cell", "trial"], how="left")
    out = out.merge(wide, on=["cell", "trial", "system"], how="left")
    out = out.merge(cost, on=["cell", "trial", "system"], how="left")
    return out.sort_values(["cell", "trial", "system"], na_position="first", ignore_index=True)


def _scalar(value):
    if isinstance(value, str):
        for convert in (int, float):
            try:
                return convert(value)
            except ValueError:
                pass
    return value

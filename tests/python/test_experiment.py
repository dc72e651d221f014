"""An experiment run from Python and its results database as a pandas DataFrame."""

import sqlite3

import pandas as pd
import pytest

import rpd
import rpd.results


@pytest.fixture(scope="module")
def database(source_dir, tmp_path_factory):
    root = tmp_path_factory.mktemp("results")
    config = str(source_dir / "tests/data/experiment/tiny_sweep.yaml")
    summary = rpd.run_experiment(config, results=str(root), jobs=2)
    assert summary.total == 4 and summary.ran == 4 and summary.crashed == 0
    again = rpd.run_experiment(config, results=str(root), jobs=1)
    assert again.skipped == 4 and again.ran == 0  # resumed: nothing to do
    return summary.database


def test_load_wide(database):
    df = rpd.results.load(database)
    assert isinstance(df, pd.DataFrame)
    # 2 cells x 2 trials x 2 systems (full, no_dialog)
    assert len(df) == 8
    assert set(df["system"]) == {"full", "no_dialog"}
    assert sorted(df["oracle.error_rate"].unique()) == [0.0, 0.2]
    assert (df["status"] == "ok").all()
    # every stored metric value, read with sqlite3 directly, is in its cell of the frame
    con = sqlite3.connect(database)
    rows = con.execute("SELECT cell, trial, system, name, value FROM metrics").fetchall()
    (seeds,) = con.execute("SELECT count(DISTINCT seed) FROM trials").fetchone()
    con.close()
    assert rows
    indexed = df.set_index(["cell", "trial", "system"])
    for cell, trial, system, name, value in rows:
        assert indexed.loc[(cell, trial, system), name] == pytest.approx(value, nan_ok=True)
    assert df["seed"].nunique() == seeds == 4
    full = df[df["system"] == "full"]
    assert full["dialog.questions"].notna().all()


def test_load_long_and_tables(database):
    long = rpd.results.load(database, form="long")
    con = sqlite3.connect(database)
    (count,) = con.execute("SELECT count(*) FROM metrics").fetchone()
    con.close()
    assert len(long) == count
    assert {"metric", "value", "key", "world_seed"} <= set(long.columns)
    assert rpd.results.meta(database)["experiment"] == "tiny_sweep"
    assert len(rpd.results.table(database, "cells")) == 2


def test_malformed_databases(tmp_path, database):
    with pytest.raises(rpd.IoError, match="no such results database"):
        rpd.results.load(str(tmp_path / "none.sqlite"))
    junk = tmp_path / "junk.sqlite"
    junk.write_text("not a database at all\n" * 10)
    with pytest.raises(rpd.DataError, match="not an SQLite database"):
        rpd.results.load(str(junk))
    other = tmp_path / "other.sqlite"
    sqlite3.connect(other).execute("CREATE TABLE t(x)").connection.commit()
    with pytest.raises(rpd.DataError, match="missing tables"):
        rpd.results.load(str(other))
    with pytest.raises(rpd.ConfigError, match="form"):
        rpd.results.load(database, form="tall")


def test_bad_config(tmp_path):
    bad = tmp_path / "bad.yaml"
    bad.write_text("name: x\nscenario: paper_case\ntrials: many\n")
    with pytest.raises(rpd.ConfigError, match=r"bad\.yaml:3:\d+: trials"):
        rpd.load_experiment(str(bad))

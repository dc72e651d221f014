"""Traces as NumPy arrays: read, convert, build from arrays, write; malformed arrays refused."""

import math

import numpy as np
import pytest

import rpd


@pytest.fixture
def grip_trace(source_dir):
    return rpd.read_trace(str(source_dir / "tests/data/trace/grip_full.csv"))


def test_to_numpy_matches_the_csv_file(grip_trace, source_dir):
    a = grip_trace.to_numpy()
    assert a.dtype == np.float64
    assert a.shape == (len(grip_trace), len(grip_trace.columns))
    # cross-check against the file read independently: every numeric column, and labels by name
    lines = (source_dir / "tests/data/trace/grip_full.csv").read_text().splitlines()
    header = lines[0].split(",")
    assert header == grip_trace.columns
    kinds = rpd.bo_kinds()
    for row, line in zip(a, lines[1:]):
        for name, text, value in zip(header, line.split(","), row):
            if name == "label":
                assert (kinds[int(value)] if not math.isnan(value) else "") == text
            elif text == "":
                assert math.isnan(value)
            else:
                assert value == float(text), name


def test_from_numpy_round_trip(grip_trace, tmp_path):
    a = grip_trace.to_numpy()
    back = rpd.Trace.from_numpy(a, form=grip_trace.form, joint_names=grip_trace.joint_names,
                                object_names=grip_trace.object_names,
                                metadata=grip_trace.metadata)
    assert back == grip_trace
    path = tmp_path / "copy.csv"
    rpd.write_trace(back, str(path))
    assert rpd.read_trace(str(path)) == grip_trace
    assert back.labels() == grip_trace.labels()


def test_state_columns_round_trip(demonstration):
    a = demonstration.to_numpy()
    assert demonstration.joint_names and demonstration.object_names
    assert a.shape[1] == 19 + len(demonstration.joint_names) + 7 * len(demonstration.object_names)
    back = rpd.Trace.from_numpy(a, joint_names=demonstration.joint_names,
                                object_names=demonstration.object_names,
                                metadata=demonstration.metadata)
    assert back == demonstration


def test_minimal_form():
    a = np.array([[0.0, 0, 0, 0, 0, 0, 0, 0.1, 0.2, 0.3, 4939],
                  [0.1, 1, 0, 0, 0, 0, 0, 0.1, 0.2, 0.31, 4939]])
    t = rpd.Trace.from_numpy(a, form="minimal")
    assert t.form == "minimal" and len(t) == 2 and not t.has_labels()
    np.testing.assert_array_equal(t.to_numpy(), a)


def test_malformed_arrays(grip_trace):
    a = grip_trace.to_numpy()
    with pytest.raises(rpd.DataError, match=r"expected an array of shape \(samples, 19\)"):
        rpd.Trace.from_numpy(a[:, :5])
    bad = a.copy()
    bad[1, 0] = bad[0, 0]  # time not increasing
    with pytest.raises(rpd.DataError, match=r"^numpy array:3: "):
        rpd.Trace.from_numpy(bad)
    bad = a.copy()
    bad[0, grip_trace.columns.index("label")] = 7
    with pytest.raises(rpd.DataError, match=r"row 0, column label: expected a BO index 0\.\.4"):
        rpd.Trace.from_numpy(bad)
    bad = a.copy()
    bad[2, grip_trace.columns.index("tcp_x")] = np.nan
    with pytest.raises(rpd.DataError):
        rpd.Trace.from_numpy(bad)
    with pytest.raises(rpd.ConfigError, match="form: expected one of"):
        rpd.Trace.from_numpy(a, form="wide")


def test_bo_sequence_files(source_dir, tmp_path):
    seq = rpd.read_bos(str(source_dir / "tests/data/trace/figure8.bos.yaml"))
    assert len(seq) > 0 and seq.bos[0].kind in rpd.bo_kinds()
    rpd.write_bos(seq, str(tmp_path / "s.bos.yaml"))
    assert rpd.read_bos(str(tmp_path / "s.bos.yaml")) == seq
    assert seq.format().splitlines()[0].startswith("(")

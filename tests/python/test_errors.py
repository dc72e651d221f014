"""rpd's errors become the Python exception hierarchy with the C++ messages."""

import re

import pytest

import rpd


def test_hierarchy():
    for cls in (rpd.ConfigError, rpd.ParseError, rpd.DataError, rpd.IoError):
        assert issubclass(cls, rpd.Error)
    assert issubclass(rpd.Error, Exception)


def test_io_error_message(tmp_path):
    missing = str(tmp_path / "none.csv")
    with pytest.raises(rpd.IoError) as e:
        rpd.read_trace(missing)
    assert str(e.value) == f"{missing}: cannot open for reading: No such file or directory"


def test_parse_error_names_file_line_column():
    with pytest.raises(rpd.ParseError, match=r"^goal\.cond:1:\d+: "):
        rpd.parse_condition("on(cyl1,", "goal.cond")


def test_parse_error_of_a_trace_file(tmp_path):
    path = tmp_path / "bad.csv"
    path.write_text("t,x\n0,1\n")
    with pytest.raises(rpd.ParseError, match=rf"^{path}:1: "):
        rpd.read_trace(str(path))


def test_config_error_lists_the_choices():
    with pytest.raises(rpd.ConfigError, match="no_such_scenario"):
        rpd.load_scenario("no_such_scenario")
    with pytest.raises(rpd.ConfigError, match=r"oracle: expected one of \[perfect"):
        rpd.make_oracle("psychic", rpd.load_scenario("paper_case"))


def test_data_error():
    import numpy as np

    unlabelled = rpd.Trace.from_numpy(np.array([[0.0, 0, 0, 0, 0, 0, 0, 0.1, 0.2, 0.3, 4939]]),
                                      form="minimal")
    with pytest.raises(rpd.DataError, match="label"):
        rpd.ground_truth_from_trace(unlabelled)
    # a sequence that does not follow the BO graph: no plan, and asking for one is a DataError
    scenario = rpd.load_scenario("paper_case")
    bos = rpd.ground_truth_from_scenario(scenario)
    bos.bos = bos.bos[2:3]
    r = rpd.induce(scenario, bos, "perfect")
    assert not r.ok and r.reason
    with pytest.raises(rpd.DataError, match="no plan was induced: " + re.escape(r.reason)):
        r.outline

"""Demonstrations, filtering, segmenters trained and applied from Python."""

import numpy as np
import pytest

import rpd


def test_generate_writes_traces(tmp_path):
    report = rpd.generate("paper_case", 1, 5, str(tmp_path), profile="expert")
    assert report.failures == [] and len(report.written) == 1
    t = rpd.read_trace(report.written[0])
    assert t.has_labels() and t.metadata.scenario == "paper_case"
    assert (tmp_path / "demonstrator.yaml").exists()


def test_demonstrate_is_deterministic(demonstration):
    again = rpd.demonstrate("paper_case", 3, profile="expert")
    assert again.ok and again.trace == demonstration


def test_filter(demonstration):
    f = rpd.filter_trace(demonstration)
    a = f.to_numpy()
    assert a.shape == (len(f), len(rpd.FilteredTrace.columns))
    assert 0 < len(f) < len(demonstration) and f.raw_sample_count == len(demonstration)
    # each kept vector is the raw sample it names (independent check through the raw array)
    raw = demonstration.to_numpy()
    cols = demonstration.columns
    samples = a[:, 0].astype(int)
    for name in ("t", "tcp_x", "tcp_y", "tcp_z", "grip_counts"):
        np.testing.assert_array_equal(a[:, rpd.FilteredTrace.columns.index(name)],
                                      raw[samples, cols.index(name)])
    coarse = rpd.filter_trace(demonstration, rpd.FilterOptions(zero_threshold_m=0.02))
    assert len(coarse) < len(f)
    with pytest.raises(rpd.ConfigError):
        rpd.filter_trace(demonstration, rpd.FilterOptions(max_step_m=-1.0))


def test_segmenters(demonstration, tmp_path):
    f = rpd.filter_trace(demonstration)
    truth = rpd.train_segmenter(rpd.SegmenterConfig("ground_truth"), [f])
    r = rpd.segment(truth, f, demonstration)
    assert r.ok and len(r.labels) == len(f)
    assert r.bos.source == "segmenter ground_truth" and r.bos.scenario == "paper_case"
    kinds = rpd.bo_kinds()
    labels = f.to_numpy()[:, rpd.FilteredTrace.columns.index("label")]
    assert r.labels == [kinds[int(k)] for k in labels]

    config = rpd.SegmenterConfig("tdnn", epochs_scale=0.002, seed=4)
    model = rpd.train_segmenter(config, [f])
    out = rpd.segment(model, f)
    assert out.activations.shape == (len(f), 5)
    model.save(str(tmp_path / "m.json"))
    loaded = rpd.load_segmenter(str(tmp_path / "m.json"))
    again = rpd.segment(loaded, f)
    assert again.labels == out.labels
    np.testing.assert_array_equal(again.activations, out.activations)

    rules = rpd.segment(rpd.train_segmenter(rpd.SegmenterConfig("rules"), []), f)
    assert rules.ok and set(rules.labels) <= set(kinds)
    assert set(rpd.segmenter_kinds()) >= {"tdnn", "rules", "foa", "ground_truth"}


def test_segment_takes_its_arguments_as_a_def_would(demonstration):
    # rpd.segment bypasses pybind11's dispatcher (bench/python/segment_overhead.py): positional
    # and keyword arguments, trace=None, and the TypeErrors of a Python function
    import inspect
    assert str(inspect.signature(rpd.segment)) == "(model, filtered, trace=None)"
    f = rpd.filter_trace(demonstration)
    truth = rpd.train_segmenter(rpd.SegmenterConfig("ground_truth"), [f])
    by_keyword = rpd.segment(filtered=f, model=truth, trace=demonstration)
    assert by_keyword.labels == rpd.segment(truth, f, demonstration).labels
    assert by_keyword.bos.scenario == "paper_case"
    assert rpd.segment(truth, f, None).labels == by_keyword.labels
    cases = [
        (lambda: rpd.segment(truth), r"missing required argument 'filtered' \(pos 2\)"),
        (lambda: rpd.segment("x", f), r"argument 'model' must be rpd.SegmenterModel, not str"),
        (lambda: rpd.segment(truth, truth), r"argument 'filtered' must be rpd.FilteredTrace"),
        (lambda: rpd.segment(truth, f, 3), r"argument 'trace' must be rpd.Trace, not int"),
        (lambda: rpd.segment(truth, f, None, 4), r"takes from 2 to 3 positional arguments but 4"),
        (lambda: rpd.segment(truth, f, bogus=1), r"unexpected keyword argument 'bogus'"),
        (lambda: rpd.segment(truth, filtered=f, model=truth), r"multiple values for argument 'model'"),
    ]
    for call, message in cases:
        with pytest.raises(TypeError, match=message):
            call()


def test_segmenter_config_is_checked(demonstration):
    f = rpd.filter_trace(demonstration)
    with pytest.raises(rpd.ConfigError, match="unknown option 'epoch_scale'"):
        rpd.SegmenterConfig("tdnn", epoch_scale=0.1)
    with pytest.raises(rpd.ConfigError, match="epochs_scale"):
        rpd.train_segmenter(rpd.SegmenterConfig("tdnn", epochs_scale=1000.0), [f])
    with pytest.raises(rpd.ConfigError, match="kind"):
        rpd.train_segmenter(rpd.SegmenterConfig("lstm"), [f])

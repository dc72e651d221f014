"""rpd: Robot Programming by Demonstration, from Python.

The C++ stages of rpd (the `rpd` command's library) bound with pybind11:

* traces: ``read_trace``, ``write_trace``, ``Trace.to_numpy`` / ``Trace.from_numpy``;
* demonstrations: ``generate`` (files, as ``rpd generate``), ``demonstrate`` (one, in memory);
* analysis: ``filter_trace``, ``SegmenterConfig``, ``train_segmenter``, ``load_segmenter``,
  ``segment``;
* induction: ``load_scenario``, ``ground_truth_from_scenario`` / ``_from_trace``, ``induce`` with
  a registered oracle (``make_oracle``, ``oracle_kinds``) or a Python subclass of ``Oracle``;
* execution: ``Induction.executable``, ``load_plans``, ``task_goal``, ``draw_test_worlds``,
  ``execute``, ``evaluate``, ``execute_direct_repetition``;
* experiments: ``load_experiment``, ``run_experiment``, and ``rpd.results.load(path)`` (a pandas
  DataFrame of a results database).

Errors of bad input raise ``rpd.Error`` subclasses (``ConfigError``, ``ParseError``,
``DataError``, ``IoError``) with rpd's own messages. The tutorial is in the repository's
README.md ("Python").
"""

from rpd._core import *  # noqa: F401,F403
from rpd._core import (  # noqa: F401  (the exception hierarchy, named for readers)
    ConfigError,
    DataError,
    Error,
    IoError,
    Oracle,
    ParseError,
)
from rpd import results  # noqa: F401

__all__ = [name for name in dir() if not name.startswith("_")]

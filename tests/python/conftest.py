"""Shared fixtures of the rpd package's tests (run by CTest: tests/python/CMakeLists.txt)."""

import os
import pathlib

import pytest

SOURCE_DIR = pathlib.Path(os.environ.get("RPD_SOURCE_DIR", pathlib.Path(__file__).parents[2]))


@pytest.fixture(scope="session")
def source_dir():
    return SOURCE_DIR


@pytest.fixture(scope="session")
def demonstration():
    """One expert demonstration of paper_case (seed 3), in memory."""
    import rpd

    d = rpd.demonstrate("paper_case", 3, profile="expert")
    assert d.ok, d.reason
    return d.trace

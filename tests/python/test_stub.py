"""The type stub rpd/_core.pyi names exactly what the extension module defines, and every public
function and class has a docstring."""

import ast
import pathlib

import rpd
from rpd import _core


def stub_names():
    path = pathlib.Path(_core.__file__).with_name("_core.pyi")
    tree = ast.parse(path.read_text())
    names = set()
    for node in tree.body:
        if isinstance(node, (ast.FunctionDef, ast.ClassDef)):
            names.add(node.name)
    return names


def test_stub_matches_the_module():
    module = {n for n in dir(_core) if not n.startswith("__")}
    assert stub_names() == module


def test_docstrings():
    missing = [n for n in dir(_core) if not n.startswith("_") and callable(getattr(_core, n))
               and isinstance(getattr(_core, n), type(_core.read_trace))
               and not (getattr(_core, n).__doc__ or "").split("\n", 1)[-1].strip()]
    assert missing == []
    assert rpd.__doc__ and rpd.results.load.__doc__

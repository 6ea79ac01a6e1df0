"""The type stubs (granshear/__init__.pyi) describe the module as built: every public name of
the extension is in the stubs and every name in the stubs exists, for the module and for each
class's public members, and each function's parameters carry the same names."""

import ast
import inspect
from pathlib import Path

import granshear as gs

STUBS = Path(__file__).resolve().parents[1] / "granshear" / "__init__.pyi"


def stub_tree():
    tree = ast.parse(STUBS.read_text())
    names, classes, functions = set(), {}, {}
    for node in tree.body:
        if isinstance(node, ast.ClassDef):
            names.add(node.name)
            classes[node.name] = {
                n.name for n in node.body if isinstance(n, ast.FunctionDef) and not n.name.startswith("_")
            }
        elif isinstance(node, ast.FunctionDef):
            names.add(node.name)
            functions[node.name] = [a.arg for a in node.args.args + node.args.kwonlyargs]
    return names, classes, functions


def test_stub_names_match_the_module():
    names, classes, functions = stub_tree()
    assert names == set(gs.__all__)
    for cls, members in classes.items():
        public = {m for m in dir(getattr(gs, cls)) if not m.startswith("_")}
        if issubclass(getattr(gs, cls), BaseException):
            public -= {"args", "with_traceback", "add_note"}
        assert members == public, cls
    for name, params in functions.items():
        assert list(inspect.signature(getattr(gs, name)).parameters) == params, name

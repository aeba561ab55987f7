"""The package documents itself: every public name has a docstring and a type stub, every stub
names something real, and the worked example in docs/python.md runs."""

import ast
import importlib
import inspect
import pathlib
import re

import pytest

import mhs

MODULES = ["mhs", "mhs.parking", "mhs.grid", "mhs.puzzle", "mhs.lattice", "mhs.arm"]
ROOT = pathlib.Path(__file__).resolve().parents[2]


def stub_names(module):
    stub = pathlib.Path(module.__file__).with_suffix(".pyi")
    tree = ast.parse(stub.read_text())
    names = {}
    for node in tree.body:
        if isinstance(node, (ast.FunctionDef, ast.ClassDef)):
            members = set()
            if isinstance(node, ast.ClassDef):
                for item in node.body:
                    if isinstance(item, ast.FunctionDef):
                        members.add(item.name)
                    elif isinstance(item, ast.AnnAssign):
                        members.add(item.target.id)
            names[node.name] = members
        elif isinstance(node, ast.AnnAssign):
            names[node.target.id] = set()
    return names


@pytest.mark.parametrize("name", MODULES)
def test_every_public_name_has_a_docstring_and_a_stub(name):
    module = importlib.import_module(name)
    assert module.__doc__
    stubs = stub_names(module)
    public = [n for n in getattr(module, "__all__", dir(module)) if not n.startswith("_")]
    for n in public:
        obj = getattr(module, n)
        if inspect.ismodule(obj) or n in ("plot",):
            continue
        assert n in stubs, f"{name}.{n} has no stub"
        if callable(obj):
            assert obj.__doc__ and obj.__doc__.strip(), f"{name}.{n} has no docstring"
        if inspect.isclass(obj):
            for member in stubs[n]:
                assert hasattr(obj, member), f"the stub of {name}.{n} names {member}, which it lacks"
    for n in stubs:
        assert hasattr(module, n), f"the stub of {name} names {n}, which it lacks"


def test_the_worked_example_runs(tmp_path, monkeypatch):
    pytest.importorskip("matplotlib")
    text = (ROOT / "docs/python.md").read_text()
    blocks = re.findall(r"```python\n(.*?)```", text, re.S)
    assert len(blocks) >= 4
    # The example's paths are the repository's (tests/data/...); what it writes lands in tmp_path.
    (tmp_path / "tests").symlink_to(ROOT / "tests")
    monkeypatch.chdir(tmp_path)
    scope = {}
    for block in blocks:
        exec(compile(block, "docs/python.md", "exec"), scope)
    assert (tmp_path / "case1.png").stat().st_size > 1000

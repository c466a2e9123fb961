"""The package's surface: every public name documented, and the .pyi stub naming exactly what exists."""

import ast
import inspect
import pathlib

import seareq


def public_members(cls):
    """The public names a seareq class defines itself or inherits from another seareq class."""
    return {name for klass in cls.__mro__ if klass.__module__.startswith("seareq") for name in vars(klass)
            if not name.startswith("_")}


def stub():
    tree = ast.parse((pathlib.Path(seareq.__file__).parent / "__init__.pyi").read_text())
    top = {n.name: n for n in tree.body if isinstance(n, (ast.FunctionDef, ast.ClassDef))}
    members = {name: {m.name for m in node.body if isinstance(m, ast.FunctionDef) and not m.name.startswith("_")}
               for name, node in top.items() if isinstance(node, ast.ClassDef)}
    return top, members


def test_every_public_name_has_a_docstring():
    for name in seareq.__all__:
        obj = getattr(seareq, name)
        if isinstance(obj, str):
            continue
        assert inspect.getdoc(obj), name
        if inspect.isclass(obj) and obj is not seareq.InputError:
            for member in public_members(obj):
                assert inspect.getdoc(getattr(obj, member)), f"{name}.{member}"


def test_the_stub_names_what_the_package_has():
    top, members = stub()
    assert set(top) == {n for n in seareq.__all__ if not isinstance(getattr(seareq, n), str)}
    for name, names in members.items():
        if name == "InputError":
            continue
        assert names == public_members(getattr(seareq, name)), name


def test_help_is_readable():
    text = inspect.getdoc(seareq.run)
    assert "threads" in text and "progress" in text and "KeyboardInterrupt" in text
    assert "[m]" in inspect.getdoc(seareq.trial) and "[Hz]" in inspect.getdoc(seareq.trial)

"""The package as installed: its public names, type stubs and py.typed marker, and
that every public function of the stubs exists in the module (and back)."""

import ast
import pathlib

import vehicle_dynamics as vd

PACKAGE = pathlib.Path(vd.__file__).parent


def test_stubs_and_marker_are_installed():
    assert (PACKAGE / "py.typed").exists()
    stub = ast.parse((PACKAGE / "_native.pyi").read_text())
    functions = {node.name for node in stub.body if isinstance(node, ast.FunctionDef)}
    classes = {node.name: node for node in stub.body if isinstance(node, ast.ClassDef)}
    assert functions == {"builtin", "load", "manoeuvre", "manoeuvre_batch"}
    methods = {node.name for node in classes["Model"].body if isinstance(node, ast.FunctionDef)}
    native = {name for name in dir(vd.Model) if not name.startswith("_")}
    assert methods == native


def test_public_names():
    assert set(vd.__all__) == {"DivergedError", "Model", "bicycle", "hmmwv", "load",
                               "manoeuvre", "manoeuvre_batch"}
    assert issubclass(vd.DivergedError, RuntimeError)
    assert isinstance(vd.hmmwv(), vd.Model)
    try:
        vd.hmmwv("other")
    except ValueError as error:
        assert "published" in str(error)
    else:
        raise AssertionError("hmmwv('other') did not raise")
    try:
        vd.builtin("truck")
    except ValueError as error:
        assert "bicycle" in str(error)
    else:
        raise AssertionError("builtin('truck') did not raise")


def test_manoeuvre_stubs_name_every_option():
    """The stubs' keywords of `manoeuvre` are the options the module takes (the
    library's option table, which a refused keyword lists)."""
    stub = ast.parse((PACKAGE / "_native.pyi").read_text())
    functions = {node.name: node for node in stub.body if isinstance(node, ast.FunctionDef)}
    try:
        vd.manoeuvre(vd.hmmwv(), "slalom", no_such_option=1.0)
    except TypeError as error:
        taken = set(str(error).split("the options are ")[1].split(", "))
    else:
        raise AssertionError("an unknown keyword did not raise")
    for name, extra in (("manoeuvre", "frame"), ("manoeuvre_batch", "threads")):
        keywords = {arg.arg for arg in functions[name].args.kwonlyargs}
        assert keywords == taken | {extra}, name

"""The hand-written stubs (eigenhand/__init__.pyi) name exactly the package's
public names, and each class's public members."""
import ast
import pathlib
import types

import eigenhand

STUB = pathlib.Path(eigenhand.__file__).with_name("__init__.pyi")


def stub_tree():
    return ast.parse(STUB.read_text())


def public(names):
    return {n for n in names if not n.startswith("_")}


def test_every_public_name_is_in_the_stub_and_back():
    tree = stub_tree()
    stubbed = public(n.name for n in tree.body if isinstance(n, (ast.ClassDef, ast.FunctionDef)))
    exported = public(n for n, v in vars(eigenhand).items() if not isinstance(v, types.ModuleType))
    assert stubbed == exported
    assert set(eigenhand.__all__) == exported


def test_every_class_member_is_in_the_stub_and_back():
    for node in stub_tree().body:
        if not isinstance(node, ast.ClassDef) or node.name == "InputError":
            continue
        stubbed = set()
        for item in node.body:
            if isinstance(item, ast.FunctionDef):
                stubbed.add(item.name)
            elif isinstance(item, ast.AnnAssign):
                stubbed.add(item.target.id)
        real = public(dir(getattr(eigenhand, node.name)))
        assert public(stubbed) == real, node.name


def test_the_package_is_typed():
    assert STUB.with_name("py.typed").exists()

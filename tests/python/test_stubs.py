"""The type stubs (phong/__init__.pyi) name everything the module has, so that editors complete
the whole API: every name of phong.__all__, and every public attribute of each class."""

import ast
import os

import phong


def stub_names():
    path = os.path.join(os.path.dirname(phong.__file__), "__init__.pyi")
    tree = ast.parse(open(path).read())
    top, members = set(), {}
    for node in tree.body:
        if isinstance(node, ast.ClassDef):
            top.add(node.name)
            names = members.setdefault(node.name, set())
            for item in node.body:
                if isinstance(item, (ast.FunctionDef, ast.AsyncFunctionDef)):
                    names.add(item.name)
                elif isinstance(item, ast.AnnAssign):
                    names.add(item.target.id)
        elif isinstance(node, ast.FunctionDef):
            top.add(node.name)
        elif isinstance(node, ast.AnnAssign):
            top.add(node.target.id)
        elif isinstance(node, ast.ImportFrom):
            top.update(alias.asname or alias.name for alias in node.names)
    return top, members


def test_stubs_name_the_whole_api():
    top, members = stub_names()
    assert set(phong.__all__) <= top, set(phong.__all__) - top
    for name in phong.__all__:
        item = getattr(phong, name)
        if isinstance(item, type) and not issubclass(item, phong.Error):
            public = {a for a in dir(item) if not a.startswith("_")}
            assert public <= members[name], f"{name}: {public - members[name]} missing from the stubs"

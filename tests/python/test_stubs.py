"""The type stubs and docstrings: every public name of the module is in _rigforge.pyi, and every class,
function, method and property explains itself to help()."""

import ast
import inspect
import pathlib
import re

import rigforge
import rigforge._rigforge as extension


def public(namespace):
    return {name: value for name, value in vars(namespace).items() if not name.startswith("_")}


def description(doc, name):
    """The docstring without pybind11's signature lines."""
    signature = re.compile(rf"^(\d+\. )?({re.escape(name)})?\(.*\) -> ")
    lines = [line for line in (doc or "").splitlines()
             if not signature.match(line.strip()) and line.strip() != "Overloaded function."]
    return "\n".join(lines).strip()


def stub_tree():
    path = pathlib.Path(extension.__file__).with_name("_rigforge.pyi")
    return ast.parse(path.read_text())


def test_the_stubs_name_everything_the_module_has():
    tree = stub_tree()
    top = {node.name: node for node in tree.body if isinstance(node, (ast.ClassDef, ast.FunctionDef))}
    for name, value in public(extension).items():
        if not callable(value):
            continue
        assert name in top, f"{name} is missing from _rigforge.pyi"
        if inspect.isclass(value) and not issubclass(value, BaseException):
            members = {node.name for node in top[name].body if isinstance(node, ast.FunctionDef)}
            for member in public(value):
                assert member in members, f"{name}.{member} is missing from _rigforge.pyi"


def test_the_package_exports_the_extension():
    for name in public(extension):
        assert getattr(rigforge, name) is getattr(extension, name)


def test_everything_has_a_docstring():
    undocumented = []
    for name, value in public(extension).items():
        if not callable(value):
            continue
        if not description(value.__doc__, name):
            undocumented.append(name)
        if inspect.isclass(value) and not issubclass(value, BaseException):
            for member_name, member in public(value).items():
                if isinstance(member, property):
                    doc = member.__doc__
                elif callable(member):
                    doc = member.__doc__
                else:
                    continue
                if not description(doc, member_name) and not member_name.startswith("__"):
                    undocumented.append(f"{name}.{member_name}")
    assert not undocumented, "no docstring: " + ", ".join(sorted(undocumented))

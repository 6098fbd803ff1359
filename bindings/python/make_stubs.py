"""Writes the type stubs of the extension rigforge._rigforge (_rigforge.pyi beside it) from the signatures and
docstrings pybind11 gives every function, method and property, so that editors complete and type checkers
check. Usage: make_stubs.py PACKAGE_DIR (the folder holding rigforge/, importable)."""

import inspect
import pathlib
import re
import sys

MODULE = "rigforge._rigforge"


def without_array_details(text):
    """numpy.ndarray[numpy.float32[3, 1]] and the like as plain numpy.ndarray (shapes are in the docstrings)."""
    out, at = "", 0
    while (found := text.find("numpy.ndarray[", at)) >= 0:
        out += text[at:found] + "numpy.ndarray"
        depth, at = 0, found + len("numpy.ndarray")
        while at < len(text):
            depth += {"[": 1, "]": -1}.get(text[at], 0)
            at += 1
            if depth == 0:
                break
    return out + text[at:]


def python_type(text):
    """A pybind11 type name as a stub's annotation: a C++ name (a type the module does not bind) as Any."""
    text = without_array_details(text.replace(MODULE + ".", "").replace("rigforge.", ""))
    text = re.sub(r"\b[A-Za-z_][\w:]*::[\w:<>, ]*", "typing.Any", text)
    for generic in ("List", "Dict", "Tuple"):
        text = re.sub(rf"\b{generic}\[", generic.lower() + "[", text)
    text = re.sub(r"\b(Union|Callable|Iterator|Sequence)\[", r"typing.\1[", text)
    text = re.sub(r"Optional\[([^\[\]]*(\[[^\[\]]*\])?)\]", r"\1 | None", text)
    return re.sub(r"\bobject\b", "typing.Any", text)


def split_arguments(text):
    """The arguments of a signature, split at top-level commas."""
    parts, depth, current = [], 0, ""
    for char in text:
        if char in "[(":
            depth += 1
        elif char in "])":
            depth -= 1
        if char == "," and depth == 0:
            parts.append(current.strip())
            current = ""
        else:
            current += char
    if current.strip():
        parts.append(current.strip())
    return parts


def stub_argument(argument):
    if argument in ("*", "/") or argument.startswith("*"):
        return argument
    name, _, rest = argument.partition(":")
    annotation, equals, default = rest.partition("=")
    annotated = f"{name.strip()}: {python_type(annotation.strip())}" if annotation.strip() else name.strip()
    return annotated + (" = ..." if equals else "")


def signatures(name, doc):
    """The overload signatures at the head of a pybind11 docstring, as (arguments, return type) pairs."""
    found = []
    for line in (doc or "").splitlines():
        match = re.match(rf"^(?:\d+\. )?{re.escape(name)}\((.*)\) -> (.+)$", line.strip())
        if match:
            found.append((match.group(1), match.group(2)))
    return found


def description(doc, name):
    """The docstring without its signature lines."""
    lines = [line for line in (doc or "").splitlines()
             if not re.match(rf"^(?:\d+\. )?{re.escape(name)}\(", line.strip()) and line.strip() != "Overloaded function."]
    return "\n".join(lines).strip()


def docstring(text, indent):
    if not text:
        return ""
    text = text.replace("\\", "\\\\").replace('"""', '\\"\\"\\"')
    return f'{indent}"""{text}"""\n'


def function_stub(name, function, indent, method):
    doc = function.__doc__ or ""
    overloads = signatures(name, doc)
    out = ""
    for arguments, returned in overloads or [("*args, **kwargs", "typing.Any")]:
        if len(overloads) > 1:
            out += f"{indent}@typing.overload\n"
        if method and isinstance(function, staticmethod):
            out += f"{indent}@staticmethod\n"
        stubbed = ", ".join(stub_argument(a) for a in split_arguments(arguments))
        out += f"{indent}def {name}({stubbed}) -> {python_type(returned)}:\n"
        out += docstring(description(doc, name), indent + "    ") or f"{indent}    ...\n"
        if docstring(description(doc, name), ""):
            out += f"{indent}    ...\n"
    return out


def property_stub(name, prop, indent):
    """A property, typed by its getter's signature (pybind11 writes "(self: X) -> T" at its head)."""
    returned = "typing.Any"
    head = (prop.fget.__doc__ or "").strip().splitlines() if prop.fget is not None else []
    match = re.search(r"\) -> (.+)$", head[0]) if head else None
    if match:
        returned = python_type(match.group(1))
    doc = "\n".join(line for line in (prop.__doc__ or "").splitlines() if not re.match(r"^\(.*\) -> ", line.strip())).strip()
    out = f"{indent}@property\n{indent}def {name}(self) -> {returned}:\n"
    out += docstring(doc, indent + "    ") + f"{indent}    ...\n"
    if prop.fset is not None:
        out += f"{indent}@{name}.setter\n{indent}def {name}(self, value: {returned}) -> None: ...\n"
    return out


def class_stub(name, cls):
    bases = [base.__name__ for base in cls.__bases__ if base.__name__ not in ("object", "pybind11_object")]
    out = f"class {name}({', '.join(bases)}):\n" if bases else f"class {name}:\n"
    out += docstring((cls.__doc__ or "").strip(), "    ")
    members = 0
    for member_name, member in sorted(vars(cls).items()):
        if member_name.startswith("_") and member_name not in ("__init__", "__len__", "__getitem__", "__setitem__",
                                                                "__mul__", "_repr_png_"):
            continue
        if member_name == "__init__" and "Initialize self" in (member.__doc__ or ""):
            continue  # no constructor bound: made by the module's functions only
        if isinstance(member, property):
            out += property_stub(member_name, member, "    ")
        elif isinstance(member, staticmethod):
            out += function_stub(member_name, member.__func__, "    ", False).replace("    def", "    @staticmethod\n    def", 1)
        elif callable(member):
            out += function_stub(member_name, member, "    ", True)
        else:
            continue
        members += 1
    if members == 0 and not cls.__doc__:
        out += "    ...\n"
    return out + "\n"


def main():
    package_dir = pathlib.Path(sys.argv[1])
    sys.path.insert(0, str(package_dir.parent))
    module = __import__(MODULE, fromlist=["_rigforge"])
    out = '"""Type stubs of rigforge._rigforge, generated from its docstrings by make_stubs.py."""\n\n'
    out += "import typing\n\nimport numpy\n\n"
    out += "__version__: str\n\n"
    for name, value in vars(module).items():
        if name.startswith("_"):
            continue
        if inspect.isclass(value) and issubclass(value, BaseException):
            base = value.__bases__[0]
            base_name = base.__name__ if base.__module__ == "rigforge" else base.__name__
            out += f"class {name}({base_name}):\n" + docstring((value.__doc__ or "").strip(), "    ")
            if issubclass(value, module.Error) and value is module.Error:
                out += "    code: str\n    file: str\n    location: str\n    message: str\n"
            out += "    ...\n\n"
    for name, value in vars(module).items():
        if name.startswith("_") or (inspect.isclass(value) and issubclass(value, BaseException)):
            continue
        if inspect.isclass(value):
            out += class_stub(name, value)
        elif callable(value):
            out += function_stub(name, value, "", False) + "\n"
    (package_dir / "_rigforge.pyi").write_text(out)


if __name__ == "__main__":
    main()

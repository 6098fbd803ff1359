"""Finds the Python module `rigforge`: the one installed for Blender's Python first (a system install, or a
build tree on PYTHONPATH), the copy bundled in the add-on's zip (vendor/rigforge) otherwise."""

import importlib
import sys

_module = None
_error = ""


def rigforge():
    """The rigforge module, or None when neither an installed nor the bundled copy imports (see error())."""
    global _module, _error
    if _module is not None:
        return _module
    reasons = []
    try:
        _module = importlib.import_module("rigforge")
        return _module
    except ImportError as error:
        reasons.append(f"installed: {error}")
    try:
        # The bundled package imports as rigforge_blender.vendor.rigforge: its __init__ only uses relative
        # imports, and the extension's init function is named after its file (_rigforge), not its package.
        _module = importlib.import_module(__package__ + ".vendor.rigforge")
        # `import rigforge` elsewhere (scripts, the Python console) finds the same module: loading the extension
        # a second time under another name would register its classes twice.
        sys.modules.setdefault("rigforge", _module)
        sys.modules.setdefault("rigforge._rigforge", sys.modules[_module.__name__ + "._rigforge"])
        return _module
    except ImportError as error:
        reasons.append(f"bundled: {error}")
    _error = "; ".join(reasons)
    return None


def error():
    """Why rigforge() returned None, '' when it did not."""
    return _error


def origin():
    """Where the module was found, for the preferences and reports."""
    module = rigforge()
    if module is None:
        return "not found (" + _error + ")"
    where = "bundled" if module.__name__ != "rigforge" else "installed"
    return f"rigforge {module.__version__}, {where}: {module.__file__}"

"""Writes the type stubs of the extension module voxflow._voxflow
(_voxflow.pyi, and py.typed so type checkers use them) by introspecting the
built module: its classes, their properties and methods with the
signatures pybind11 puts in their docstrings, and its functions.

    python3 make_stubs.py BUILD/python/voxflow     # the package folder

pybind11 names arguments it takes as plain Python objects "object"; those
are typed here by their name (PARAMETER_TYPES), which is the one part of
the stubs written by hand. Run at build time (python/CMakeLists.txt), and
by tests/python/test_stubs.py, which checks the stubs with mypy."""
import inspect
import pathlib
import re
import sys

# Arguments the bindings take as "object" (checked by hand in C++), by name.
PARAMETER_TYPES = {
    "path": "str | os.PathLike[str]",
    "series": "int | str | None",
    "placement": "str",
    "spacing": "Sequence[float]",
    "model_to_world": "numpy.ndarray | Sequence[Sequence[float]] | None",
    "data_range": "tuple[float, float] | None",
    "origin": "Sequence[float] | None",
    "direction": "numpy.ndarray | Sequence[Sequence[float]] | None",
    "labels": "list[dict[str, Any]] | dict[int, str] | None",
    "array": "numpy.ndarray",
    "reference": "Volume",
    "size": "tuple[int, int] | None",
    "times": "Sequence[float] | None",
    "steps": "Sequence[numpy.ndarray | Volume]",
    "data": "Volume | VolumeSequence | numpy.ndarray | Sequence[numpy.ndarray]",
    "color": "numpy.ndarray",
    "depth": "numpy.ndarray | None",
    "cls": "type",
    "index": "int | slice",
}

# Signatures a name cannot give (a result that depends on the argument).
OVERRIDES = {
    ("VolumeSequence", "__getitem__"): [
        "@overload",
        "def __getitem__(self, index: int) -> Volume: ...",
        "@overload",
        "def __getitem__(self, index: slice) -> VolumeSequence: ...",
    ],
    ("VolumeSequence", "__iter__"): ["def __iter__(self) -> Iterator[Volume]: ..."],
}

HEADER = '''"""Type stubs of voxflow._voxflow, generated from the built module by
python/tools/make_stubs.py (do not edit)."""
import os
from typing import Any, Callable, Iterator, Optional, Sequence, overload

import numpy
'''


def clean_type(text):
    t = text.strip()
    t = t.replace("voxflow._voxflow.", "")
    t = re.sub(r"numpy\.ndarray\[[^\]]*\]", "numpy.ndarray", t)
    t = re.sub(r"\bList\[", "list[", t)
    t = re.sub(r"\bDict\[", "dict[", t)
    t = re.sub(r"\bTuple\[", "tuple[", t)
    t = t.replace("os.PathLike", "str | os.PathLike[str]") if t == "os.PathLike" else t
    if t == "object":
        return "Any"
    if t == "handle":
        return "Any"
    return t


def signatures(func):
    """(parameters, return type) of each signature in a pybind11 docstring."""
    doc = inspect.getdoc(getattr(func, "__wrapped__", func)) or ""
    name = getattr(func, "__name__", "")
    found = re.findall(r"^(?:\d+\. )?" + re.escape(name) + r"\((.*)\) -> (.+)$", doc, re.M)
    return found


def stub_params(params, method):
    out = []
    for i, p in enumerate(split_parameters(params)):
        if method and i == 0 and p.startswith("self"):
            out.append("self")
            continue
        name, _, rest = p.partition(":")
        typ, eq, _default = rest.partition("=")
        name = name.strip()
        typ = clean_type(typ) if typ.strip() else "Any"
        if typ == "Any" and name in PARAMETER_TYPES:
            typ = PARAMETER_TYPES[name]
        out.append(f"{name}: {typ}" + (" = ..." if eq else ""))
    return ", ".join(out)


def function_lines(func, name, method, indent):
    found = signatures(func)
    if not found:  # a Python function added by the package: its own signature, untyped
        try:
            sig = str(inspect.signature(func))
        except (TypeError, ValueError):
            sig = "(self, *args: Any, **kwargs: Any)" if method else "(*args: Any, **kwargs: Any)"
        sig = re.sub(r"=[^,)]+", "= ...", sig)
        return [f"{indent}def {name}{sig} -> Any: ..."]
    lines = []
    for params, result in found:
        if len(found) > 1:
            lines.append(f"{indent}@overload")
        lines.append(f"{indent}def {name}({stub_params(params, method)}) -> {clean_type(result)}: ...")
    return lines


def property_type(prop):
    found = signatures(prop.fget) if prop.fget else []
    if not found:
        doc = inspect.getdoc(prop.fget) or ""
        m = re.search(r"\) -> (.+)$", doc, re.M)
        return clean_type(m.group(1)) if m else "Any"
    return clean_type(found[0][1])


DUNDERS = {"__init__", "__getitem__", "__setitem__", "__len__", "__iter__", "__contains__", "__getattr__",
           "__setattr__", "__reversed__", "__dir__"}


def class_lines(cls, module):
    base = cls.__bases__[0]
    base_name = base.__name__ if base.__module__ == module.__name__ else ""
    if issubclass(cls, BaseException):
        bases = ", ".join(b.__name__ for b in cls.__bases__)
        return [f"class {cls.__name__}({bases}): ..."]
    lines = [f"class {cls.__name__}{'(' + base_name + ')' if base_name else ''}:"]
    body = []
    for attr, value in sorted(vars(cls).items()):
        if attr.startswith("__") and attr not in DUNDERS:
            continue
        if (cls.__name__, attr) in OVERRIDES:
            body += ["    " + line for line in OVERRIDES[(cls.__name__, attr)]]
        elif isinstance(value, property):
            typ = property_type(value)
            body += ["    @property", f"    def {attr}(self) -> {typ}: ..."]
            if value.fset is not None:
                body += [f"    @{attr}.setter", f"    def {attr}(self, value: {typ}) -> None: ..."]
        elif isinstance(value, staticmethod):
            body += ["    @staticmethod"] + function_lines(value.__func__, attr, False, "    ")
        elif callable(value):
            body += function_lines(getattr(cls, attr), attr, True, "    ")
    return lines + (body or ["    ..."])


def generate(module):
    out = [HEADER]
    classes = [v for _, v in sorted(vars(module).items()) if inspect.isclass(v) and v.__module__ in (module.__name__, "voxflow")]
    # Bases first (the exceptions' VoxflowError), in a stable order.
    ordered, seen = [], set()

    def visit(c):
        if c in seen:
            return
        for b in c.__bases__:
            if b in classes:
                visit(b)
        seen.add(c)
        ordered.append(c)

    for c in classes:
        visit(c)
    for c in ordered:
        out.append("\n".join(class_lines(c, module)) + "\n")
    for name, value in sorted(vars(module).items()):
        if inspect.isclass(value) or name in ("__doc__", "__file__", "__loader__", "__name__", "__package__", "__spec__"):
            continue
        if callable(value):
            out.append("\n".join(function_lines(value, name, False, "")))
        elif isinstance(value, str):
            out.append(f"{name}: str")
        else:
            out.append(f"{name}: Any")
    return "\n".join(out) + "\n"


def main():
    package = pathlib.Path(sys.argv[1]).resolve()
    sys.path.insert(0, str(package.parent))
    import voxflow  # noqa: F401  (installs the package's additions on the classes)
    global split_parameters
    from voxflow._arguments import split_parameters  # one reading of pybind11's signatures
    from voxflow import _voxflow

    text = generate(_voxflow)
    target = package / "_voxflow.pyi"
    if not target.exists() or target.read_text() != text:
        target.write_text(text)
    (package / "py.typed").write_text("")


if __name__ == "__main__":
    main()

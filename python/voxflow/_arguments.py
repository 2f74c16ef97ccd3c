"""Clear messages for calls whose arguments do not fit.

pybind11 answers a wrong argument with "incompatible function arguments"
and a wall of signatures; the wrappers installed here (voxflow/__init__.py)
catch exactly that TypeError and raise one that names the function, what it
takes, what it was given and, for a misspelt keyword, the nearest one."""
import difflib
import functools
import re

# "    1. (self: Network, type: str) -> ProcessorHandle", or for a
# constructor "    1. voxflow._voxflow.Volume(array: handle, ...)".
_SIGNATURE = re.compile(r"^\s*\d+\.\s*[\w.]*\((.*)\)(?:\s*->.*)?$", re.M)


def split_parameters(text):
    """A signature's parameter text split at its top-level commas (not those
    inside brackets: "size: tuple[int, int]" stays one). Also used by
    tools/make_stubs.py."""
    parts, depth, current = [], 0, ""
    for ch in text:
        if ch in "([{":
            depth += 1
        elif ch in ")]}":
            depth -= 1
        if ch == "," and depth == 0:
            parts.append(current.strip())
            current = ""
        else:
            current += ch
    if current.strip():
        parts.append(current.strip())
    return parts


def _parameters(message):
    """The parameter lists ("name: type = default", self left out) of each
    signature in pybind11's message."""
    found = []
    for params in _SIGNATURE.findall(message):
        parts = split_parameters(params)
        found.append([_readable(p) for p in parts if not p.startswith("self:") and p != "self"])
    return found


def _readable(parameter):
    """"spacing: handle = (...)" -> "spacing = (...)": arguments the bindings
    check themselves are typed "handle"/"object", which says nothing."""
    name, _, rest = parameter.partition(":")
    typ, eq, default = rest.partition("=")
    if typ.strip() in ("handle", "object"):
        return name.strip() + (" = " + default.strip() if eq else "")
    return parameter


def _given(args, kwargs):
    shown = [f"{a!r} ({type(a).__name__})" for a in args]
    shown += [f"{k}={v!r} ({type(v).__name__})" for k, v in kwargs.items()]
    return ", ".join(shown) or "nothing"


def explain(name, error, args, kwargs):
    """The TypeError to raise instead of pybind11's `error` for a call of
    `name` with `args` (without self) and `kwargs`."""
    signatures = _parameters(str(error))
    takes = " or ".join("(" + ", ".join(p) + ")" for p in signatures) or "other arguments"
    known = {p.split(":")[0].split("=")[0].strip() for ps in signatures for p in ps}
    hints = []
    for k in kwargs:
        if known and k not in known:
            close = difflib.get_close_matches(k, sorted(known), n=1)
            hints.append(f"there is no argument '{k}'" + (f" (did you mean '{close[0]}'?)" if close else ""))
    message = f"{name}() takes {takes}; got {_given(args, kwargs)}"
    if hints:
        message += ": " + "; ".join(hints)
    return TypeError(message)


def _is_pybind_mismatch(error):
    return "incompatible function arguments" in str(error) or "incompatible constructor arguments" in str(error)


def wrap_function(func, name):
    @functools.wraps(func)
    def call(*args, **kwargs):
        try:
            return func(*args, **kwargs)
        except TypeError as e:
            if not _is_pybind_mismatch(e):
                raise
            raise explain(name, e, args, kwargs) from None
    return call


def wrap_method(method, name):
    @functools.wraps(method)
    def call(self, *args, **kwargs):
        try:
            return method(self, *args, **kwargs)
        except TypeError as e:
            if not _is_pybind_mismatch(e):
                raise
            raise explain(name, e, args, kwargs) from None
    return call


def wrap_init(init, name):
    @functools.wraps(init)
    def __init__(self, *args, **kwargs):
        try:
            init(self, *args, **kwargs)
            return
        except TypeError as e:
            error = explain(name, e, args, kwargs) if _is_pybind_mismatch(e) else e
        except Exception as e:  # noqa: BLE001  (re-raised below, unchanged)
            error = e
        # The object was not made: nothing may look at it (a traceback
        # printer showing this frame's locals would call its repr).
        del self
        raise error.with_traceback(None) from None
    return __init__


def install(namespace, functions, classes):
    """Wraps the module functions named in `functions` and the public
    methods (and __init__) of `classes`, in place."""
    for fname in functions:
        namespace[fname] = wrap_function(namespace[fname], fname)
    for cls in classes:
        for attr, value in list(vars(cls).items()):
            if attr.startswith("_") and attr != "__init__":
                continue
            if isinstance(value, staticmethod) or type(value).__name__ == "builtin_function_or_method":
                # static methods (Volume.like): pybind11 keeps them as staticmethod objects
                func = value.__func__ if isinstance(value, staticmethod) else value
                setattr(cls, attr, staticmethod(wrap_function(func, f"{cls.__name__}.{attr}")))
            elif type(value).__name__ == "instancemethod":
                if attr == "__init__":
                    setattr(cls, attr, wrap_init(getattr(cls, attr), cls.__name__))
                else:
                    setattr(cls, attr, wrap_method(getattr(cls, attr), f"{cls.__name__}.{attr}"))

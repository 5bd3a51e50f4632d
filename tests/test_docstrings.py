"""Docstrings document what the signatures take, and their examples run.

For every public function, class and method of the public modules: a
docstring exists, and when it has a numpydoc ``Parameters`` section, every
parameter of the signature is listed there.  A one-line docstring of a function
with obvious arguments passes (there is no section to be incomplete).
"""

from __future__ import annotations

import dataclasses
import doctest
import importlib
import inspect
import pkgutil
import re
import sys
import types

import pytest

#: Modules whose public API is audited; ``.*`` adds every submodule of a package.
PUBLIC_MODULES = (
    "symveh", "symveh.numeric", "symveh.verify", "symveh.analysis.*", "symveh.handling.*", "symveh.delay",
    "symveh.nested", "symveh.laws", "symveh.codegen",
)

#: Modules whose ``>>>`` examples are run.
DOCTEST_MODULES = ("symveh.model", "symveh.numeric", "symveh.verify")

#: Known offenders (``module.qualname``) in modules maintained elsewhere: to document.
#: Remove an entry once its docstring is complete (a test fails while a fixed one stays listed).
ALLOWLIST: set[str] = {
    "symveh.laws.OneSidedPower.eval",  # to document
}

_SECTION = re.compile(r"^(?P<title>[A-Z][A-Za-z ]*)\n(?P<rule>-+)$", re.MULTILINE)
_PARAMETER_SECTIONS = ("Parameters", "Other Parameters")


def _modules() -> list[types.ModuleType]:
    found: dict[str, types.ModuleType] = {}
    for entry in PUBLIC_MODULES:
        name = entry.removesuffix(".*")
        module = importlib.import_module(name)
        found[name] = module
        if entry.endswith(".*"):
            for info in pkgutil.walk_packages(module.__path__, f"{name}."):
                found[info.name] = importlib.import_module(info.name)
    return list(found.values())


def _public_objects(module: types.ModuleType) -> list[object]:
    """Functions and classes ``module`` exports.

    Its ``__all__``, else its names without a leading ``_`` that it (or, for a
    package, one of its submodules) defines; imported helpers do not count.
    """
    if hasattr(module, "__all__"):
        objects = [getattr(module, n) for n in module.__all__]
    else:
        objects = [obj for n, obj in vars(module).items()
                   if not n.startswith("_") and _within(getattr(obj, "__module__", None), module.__name__)]
    return [obj for obj in objects if inspect.isclass(obj) or inspect.isfunction(inspect.unwrap(obj))]


def _within(name: str | None, package: str) -> bool:
    return name == package or (name or "").startswith(package + ".")


def _callables(obj: object) -> list[tuple[str, object, object]]:
    """(qualified name, object whose docstring counts, function whose signature counts) for ``obj``.

    A class's constructor parameters are documented in the class docstring, as
    numpydoc has it; its public methods document their own.
    """
    if not inspect.isclass(obj):
        fn = inspect.unwrap(obj)
        return [(f"{fn.__module__}.{fn.__qualname__}", fn, fn)]
    name = f"{obj.__module__}.{obj.__qualname__}"
    out = [(name, obj, obj.__init__ if "__init__" in vars(obj) else None)]
    for attr, member in vars(obj).items():
        if attr.startswith("_"):
            continue
        fn = member.__func__ if isinstance(member, (classmethod, staticmethod)) else member
        if inspect.isfunction(fn):
            out.append((f"{name}.{attr}", fn, fn))
    return out


def documented_parameters(doc: str) -> set[str] | None:
    """Names listed in the ``Parameters`` (and ``Other Parameters``) sections, or None without one.

    Parameters
    ----------
    doc : str
        A cleaned docstring (:func:`inspect.getdoc`).
    """
    headers = list(_SECTION.finditer(doc))
    names: set[str] | None = None
    for k, header in enumerate(headers):
        if header["title"] not in _PARAMETER_SECTIONS or len(header["rule"]) < len(header["title"]):
            continue
        end = headers[k + 1].start() if k + 1 < len(headers) else len(doc)
        if names is None:
            names = set()
        for line in doc[header.end():end].splitlines():
            if not line.strip() or line.startswith((" ", "\t")):
                continue  # a description line, or a blank one
            head = line.split(" : ", 1)[0] if " : " in line else line.rstrip(":")
            names |= {n.strip().lstrip("*") for n in head.split(",") if n.strip()}
    return names


def _signature_parameters(fn: object) -> list[str]:
    try:
        params = inspect.signature(fn).parameters.values()
    except (TypeError, ValueError):
        return []
    return [p.name for p in params if p.name not in ("self", "cls")
            and p.kind not in (p.VAR_POSITIONAL, p.VAR_KEYWORD)]


def _generated_doc(obj: object, doc: str) -> bool:
    """True for the ``Name(field: type, ...)`` placeholder a dataclass without a docstring gets."""
    return dataclasses.is_dataclass(obj) and doc.startswith(f"{obj.__name__}(")


def _problems(module: types.ModuleType) -> dict[str, str]:
    """``module.qualname`` -> what is wrong with its docstring."""
    problems: dict[str, str] = {}
    for obj in _public_objects(module):
        for name, holder, fn in _callables(obj):
            # A method may inherit its docstring (an override of a documented protocol method); a class may not.
            doc = inspect.getdoc(holder) if holder.__doc__ or not inspect.isclass(holder) else None
            if not doc or _generated_doc(holder, doc):
                problems[name] = "no docstring"
                continue
            listed = documented_parameters(doc)
            if listed is None or fn is None:
                continue
            missing = [p for p in _signature_parameters(fn) if p not in listed]
            if missing:
                problems[name] = f"Parameters section lacks {', '.join(missing)}"
    return problems


MODULES = _modules()


def test_the_parameter_parser_reads_numpydoc_entries():
    doc = inspect.cleandoc("""Summary.

    Parameters
    ----------
    a : int
        First; ``b : not a parameter`` in prose.
    b, c : float
    **options
        Passed on.

    Returns
    -------
    d : float
    """)
    assert documented_parameters(doc) == {"a", "b", "c", "options"}
    assert documented_parameters("Summary only.") is None


def test_the_audit_finds_undocumented_parameters_and_missing_docstrings(monkeypatch):
    fake = types.ModuleType("fake", "A module.")
    monkeypatch.setitem(sys.modules, "fake", fake)  # dataclasses look their module up
    source = '''
import dataclasses

def complete(a, b=1):
    """Summary.

    Parameters
    ----------
    a, b : int
    """

def incomplete(a, *extra, b, **options):
    """Summary.

    Parameters
    ----------
    a : int
    """

def one_line(a, b):
    """Obvious from the names."""

def bare(a):
    pass

@dataclasses.dataclass
class Record:
    size: float

class Thing:
    """A thing.

    Parameters
    ----------
    size : float
    """

    def __init__(self, size, colour):
        pass

    def grow(self, by):
        pass
'''
    exec(compile(source, "fake.py", "exec"), vars(fake))
    assert _problems(fake) == {
        "fake.incomplete": "Parameters section lacks b",
        "fake.bare": "no docstring",
        "fake.Record": "no docstring",
        "fake.Thing": "Parameters section lacks colour",
        "fake.Thing.grow": "no docstring",
    }


@pytest.mark.parametrize("module", MODULES, ids=lambda m: m.__name__)
def test_public_parameters_are_documented(module):
    problems = {k: v for k, v in _problems(module).items() if k not in ALLOWLIST}
    assert not problems, "\n".join(f"{k}: {v}" for k, v in sorted(problems.items()))


def test_allowlist_names_only_current_offenders():
    offenders: set[str] = set()
    for module in MODULES:
        offenders |= set(_problems(module))
    fixed = sorted(ALLOWLIST - offenders)
    assert not fixed, f"documented now (or gone); remove from ALLOWLIST: {', '.join(fixed)}"


@pytest.mark.parametrize("name", DOCTEST_MODULES)
def test_docstring_examples_run(name):
    module = importlib.import_module(name)
    modules = [module]
    if hasattr(module, "__path__"):
        modules += [importlib.import_module(i.name) for i in pkgutil.walk_packages(module.__path__, f"{name}.")]
    attempted = 0
    for m in modules:
        result = doctest.testmod(m, optionflags=doctest.ELLIPSIS | doctest.NORMALIZE_WHITESPACE)
        assert result.failed == 0, f"{result.failed} example(s) of {m.__name__} fail"
        attempted += result.attempted
    assert attempted > 0, f"{name} has no examples to run"

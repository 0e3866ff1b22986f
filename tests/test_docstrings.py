"""The public API's docstrings are numpy style: every public function and method names its
parameters under "Parameters" and what it gives under "Returns"; a dataclass names its fields
under "Attributes". The public API: what ``ridesim`` exports, the public names of ridesim.api,
and the modules docs/reference.md renders (mkdocstrings, ``::: module``)."""
from __future__ import annotations

import dataclasses
import importlib
import inspect
import re
from pathlib import Path

import ridesim
from ridesim import api

ROOT = Path(__file__).resolve().parents[1]
_HEADER = re.compile(r"^(\w[\w ]*)\n-{3,}$", re.M)
_ENTRY = re.compile(r"^(\*{0,2}\w+(?:, \*{0,2}\w+)*)(?: :|$)")


def sections(doc: str | None) -> dict[str, str]:
    """Section title -> its text, of a numpy-style docstring."""
    text = inspect.cleandoc(doc or "")
    heads = list(_HEADER.finditer(text))
    return {h.group(1): text[h.end(): heads[i + 1].start() if i + 1 < len(heads) else len(text)]
            for i, h in enumerate(heads)}


def entries(section: str) -> set[str]:
    """The names a section's entries give (``name : type``, ``a, b : type``, ``**options``)."""
    out = set()
    for line in section.splitlines():
        m = _ENTRY.match(line)  # entries start at the section's indent; descriptions are indented
        if m:
            out.update(n.lstrip("*") for n in m.group(1).split(", "))
    return out


def function_problems(name: str, f) -> list[str]:
    """What the docstring of function or method ``f`` lacks."""
    if not (f.__doc__ or "").strip():
        return [f"{name}: no docstring"]
    sig = inspect.signature(f)
    params = [p for p in sig.parameters if p not in ("self", "cls")]
    got = sections(f.__doc__)
    out = []
    if params:
        missing = [p for p in params if p not in entries(got.get("Parameters", ""))]
        if missing:
            out.append(f"{name}: no Parameters entry for {', '.join(missing)}")
    if sig.return_annotation is inspect.Signature.empty:
        out.append(f"{name}: no return annotation")
    elif sig.return_annotation not in (None, "None") and "Returns" not in got:
        out.append(f"{name}: no Returns section")
    return out


def class_problems(name: str, cls: type) -> list[str]:
    """What the docstrings of class ``cls`` and of its public methods and properties lack."""
    if not (cls.__doc__ or "").strip():
        return [f"{name}: no docstring"]
    out = []
    if dataclasses.is_dataclass(cls):
        documented = entries(sections(cls.__doc__).get("Attributes", ""))
        missing = [f.name for f in dataclasses.fields(cls) if f.name not in documented]
        if missing:
            out.append(f"{name}: no Attributes entry for {', '.join(missing)}")
    for attr, member in vars(cls).items():
        if attr.startswith("_"):
            continue
        if isinstance(member, property):
            if not (member.__doc__ or "").strip():
                out.append(f"{name}.{attr}: no docstring")
        elif isinstance(member, (classmethod, staticmethod)):
            out += function_problems(f"{name}.{attr}", member.__func__)
        elif inspect.isfunction(member):
            out += function_problems(f"{name}.{attr}", member)
    return out


def problems(name: str, obj) -> list[str]:
    if inspect.isclass(obj):
        return class_problems(name, obj)
    if inspect.isfunction(obj):
        return function_problems(name, obj)
    return []  # a constant (POSITIONS, __version__)


def rendered_modules() -> list[str]:
    """The modules docs/reference.md renders (``::: ridesim``, ...)."""
    return re.findall(r"^::: ([\w.]+)", (ROOT / "docs" / "reference.md").read_text(), re.M)


def public_api() -> dict[str, object]:
    """Qualified name -> object of every public name the checks cover, each object once."""
    found = [(f"ridesim.{n}", getattr(ridesim, n)) for n in ridesim.__all__]
    found += [(f"ridesim.api.{n}", obj) for n, obj in vars(api).items()
              if not n.startswith("_") and (inspect.isfunction(obj) or inspect.isclass(obj))
              and obj.__module__.startswith("ridesim")]
    for mod_name in rendered_modules():
        mod = importlib.import_module(mod_name)
        names = getattr(mod, "__all__", [n for n in vars(mod) if not n.startswith("_")])
        found += [(f"{mod_name}.{n}", getattr(mod, n)) for n in names]
    out, seen = {}, set()
    for name, obj in found:
        if id(obj) not in seen:
            seen.add(id(obj))
            out[name] = obj
    return out


def test_reference_renders_the_package():
    assert "ridesim" in rendered_modules()


def test_public_functions_have_parameters_and_returns_sections():
    found = [msg for name, obj in public_api().items() for msg in problems(name, obj)]
    assert found == []


def test_the_check_sees_missing_sections():
    def f(x: int, *, scale: float = 1.0) -> float:
        """Scaled.

        Parameters
        ----------
        x : int
            A number.
        """
        return x * scale

    def g(**options):
        """No sections at all."""

    @dataclasses.dataclass
    class C:
        """Fields.

        Attributes
        ----------
        a, b : float
            Two of them.
        """

        a: float
        b: float
        c: float

        def m(self) -> None:
            """Nothing to return, nothing to take."""

    assert problems("f", f) == ["f: no Parameters entry for scale", "f: no Returns section"]
    assert problems("g", g) == ["g: no Parameters entry for options", "g: no return annotation"]
    assert problems("C", C) == ["C: no Attributes entry for c"]

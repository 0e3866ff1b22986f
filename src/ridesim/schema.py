"""The declarative vehicle-file schema: each key once, with its type, unit, bounds, default and doc.

A ``Section`` is one TOML table (``[axles.front.spring]``) as a tuple of ``Field``. The reader
(:meth:`Section.read`), ``vehicle check``, the exporter and the generated reference page
(docs/vehicle-file.md) all come from the same fields. A subsystem (a tyre model, a body
source, a suspension template, the powertrain) declares its own sections beside its code.

Every error names the file, the key path, what was found and what was expected (one line).
"""
from __future__ import annotations

import difflib
import math
import re
from collections.abc import Callable
from dataclasses import dataclass, replace
from pathlib import Path
from typing import Any

from ridesim import inputs
from ridesim.errors import UserError

#: Largest magnitude of any number that has no bound of its own.
MAX_MAGNITUDE = 1e9


class _Required:
    def __repr__(self) -> str:
        return "REQUIRED"


REQUIRED: Any = _Required()  # a Field default: the key must be given
OPTIONAL: Any = type("_Optional", (), {"__repr__": lambda self: "OPTIONAL"})()  # may be absent: no value then

KINDS = ("number", "integer", "vector", "inertia", "choice", "string", "path", "flag", "integers", "numbers",
         "table", "tables", "any")


@dataclass(frozen=True)
class Field:
    """One key of a table.

    ``kind``: number, integer, vector (``n`` numbers), inertia (three principal inertias, the
    triangle inequality), choice (one of ``choices``), string, path (a file name relative to
    the vehicle file), flag (true/false), integers / numbers (a non-empty list), table (one
    ``section``), tables (a list of ``section`` tables, ``[[...]]``) or any (the owner checks it).
    ``lo``/``hi``: the inclusive bounds of each number (``strict_lo``: lo itself excluded);
    ``why``: the reason for them (docs/bad-input.md's table). ``expect``: what a value must be
    where the kind alone does not say it (an ``any`` field its owner checks).
    """

    key: str
    kind: str
    doc: str
    unit: str = "-"
    lo: float | None = None
    hi: float | None = None
    default: Any = REQUIRED
    choices: tuple[str, ...] = ()
    n: int = 3
    strict_lo: bool = False
    section: "Section | None" = None
    why: str = ""
    expect: str = ""

    def __post_init__(self) -> None:
        if self.kind not in KINDS:
            raise ValueError(f"field {self.key}: kind {self.kind!r} not in {KINDS}")
        if self.kind in ("table", "tables") and self.section is None:
            raise ValueError(f"field {self.key}: a {self.kind} field needs its section")

    @property
    def required(self) -> bool:
        return self.default is REQUIRED

    def expected(self) -> str:
        """What a value must be, as an error's 'expected' and the reference page's 'type'."""
        if self.expect:
            return self.expect
        rng = _range(self.lo, self.hi, self.strict_lo)
        unit = _unit(self.unit)
        return {
            "number": f"a number{rng}{unit}",
            "integer": f"an integer{rng}",
            "vector": f"a list of {self.n} numbers{rng}{unit}",
            "inertia": f"three principal inertias{rng}{unit} (each at most the sum of the other two)",
            "choice": "one of " + ", ".join(repr(c) for c in self.choices),
            "string": "a non-empty string",
            "path": "a file name (relative to the vehicle file)",
            "flag": "true or false",
            "integers": f"a non-empty list of integers{rng}",
            "numbers": f"a non-empty list of numbers{rng}{unit}",
            "table": f"a [{self.section.path if self.section else ''}] table",
            "tables": f"a list of [[{self.section.path if self.section else ''}]] tables",
            "any": self.doc,
        }[self.kind]


    def missing(self) -> str:
        """What a missing key's error expects: the field's doc, then its kind."""
        return f"{self.doc} ({self.expected()})" if self.kind != "any" or self.expect else self.doc


def _range(lo: float | None, hi: float | None, strict_lo: bool = False) -> str:
    """' >= LO and <= HI' (or one side, or nothing): a range as errors and the docs write it."""
    sides = ([f"{'>' if strict_lo else '>='} {lo:g}"] if lo is not None else []) + \
        ([f"<= {hi:g}"] if hi is not None else [])
    text = " and ".join(sides)
    return f" {text}" if text else ""


def _unit(unit: str) -> str:
    return "" if unit in ("-", "") else f" {unit}"


@dataclass(frozen=True)
class Section:
    """One TOML table: its key path as the docs write it (``axles.<axle>.spring``), one line
    of doc, and its fields. ``open_keys``: the table's keys are the user's own names (e.g. FE
    node groups), each read as ``fields[0]``."""

    path: str
    doc: str
    fields: tuple[Field, ...]
    open_keys: bool = False

    def field(self, key: str) -> Field:
        return next(f for f in self.fields if f.key == key)

    def replace(self, key: str, **changes: Any) -> "Section":
        """This section with field ``key`` changed (e.g. its choices, known only per template)."""
        return replace(self, fields=tuple(replace(f, **changes) if f.key == key else f for f in self.fields))

    @property
    def keys(self) -> tuple[str, ...]:
        return tuple(f.key for f in self.fields)

    def read(self, rd: "Reader", d: Any, path: str) -> dict[str, Any]:
        """The table at ``path`` checked against the fields: known keys only, required ones
        present, each value of its kind and within its bounds. Returns key -> value, with
        defaults filled in (keys whose default is OPTIONAL and that are absent are left out);
        table fields give dicts, tables fields lists of dicts."""
        if self.open_keys:
            rd.table(d, path, (), tuple(d) if isinstance(d, dict) else ())
            return {k: rd.value(self.fields[0], d, k, path) for k in d}
        rd.table(d, path, tuple(f.key for f in self.fields if f.required),
                 tuple(f.key for f in self.fields if not f.required),
                 describe=lambda key, _: self.field(key).missing())
        out: dict[str, Any] = {}
        for f in self.fields:
            if f.key in d:
                out[f.key] = rd.value(f, d, f.key, path)
            elif f.default is not OPTIONAL:
                out[f.key] = f.default
                rd.defaulted.append((join(path, f.key), f.default))
        return out

    def dump(self, values: dict[str, Any]) -> dict[str, Any]:
        """The table as the exporter writes it, the reverse of :meth:`read`: ``values`` (key ->
        value as read) in the fields' order, None left out, tuples as lists, a table field's
        value written by its section."""
        if self.open_keys:
            return {k: _dump(self.fields[0], v) for k, v in values.items()}
        unknown = sorted(set(values) - set(self.keys))
        if unknown:
            raise ValueError(f"[{self.path}] has no field {', '.join(unknown)}")
        return {f.key: _dump(f, values[f.key]) for f in self.fields if values.get(f.key) is not None}

    def values_of(self, obj: Any) -> dict[str, Any]:
        """The values of ``obj`` (a dataclass whose attributes are named as the fields' keys;
        a table field's value likewise, or None) for :meth:`dump`."""
        out = {}
        for f in self.fields:
            v = getattr(obj, f.key)
            out[f.key] = f.section.values_of(v) if f.kind == "table" and v is not None else v
        return out

    def markdown(self, level: int = 3, title: str | None = None) -> str:
        """The section's reference table (key, type and range, unit, default, doc and the
        bounds' reason) under the heading ``title`` (default: its key path)."""
        rows = [f"{'#' * level} {title or f'`[{self.path}]`'}", "", _cell(self.doc), "",
                "| key | type | unit | default | what it is |", "|---|---|---|---|---|"]
        for f in self.fields:
            default = ("required" if f.required else "optional" if f.default is OPTIONAL
                       else f"`{_toml(f.default)}`")
            kind = {"table": f"`[{f.section.path}]`" if f.section else "", "tables": f"`[[{f.section.path}]]`"
                    if f.section else ""}.get(f.kind) or _cell(f.expected())
            doc = _cell(f.doc + (f" (bounds: {f.why})" if f.why and f.why != f.doc else ""))
            rows.append(f"| `{f.key}` | {kind} | {f.unit} | {default} | {doc} |")
        return "\n".join(rows)


def _dump(f: Field, v: Any) -> Any:
    if f.kind == "table":
        return f.section.dump(v)
    if f.kind == "tables":
        return [f.section.dump(t) for t in v]
    return plain(v)


def plain(v: Any) -> Any:
    """TOML-ready data: tuples as lists, lists and dicts walked."""
    if isinstance(v, (tuple, list)):
        return [plain(x) for x in v]
    if isinstance(v, dict):
        return {k: plain(x) for k, x in v.items()}
    return v


def _cell(text: str) -> str:
    """Text for a Markdown table cell (no column break, no HTML tag from ``<axle>``)."""
    return re.sub(r"<(?=[A-Za-z/])", "&lt;", text.replace("|", "\\|"))


def _toml(v: Any) -> str:
    if isinstance(v, bool):
        return "true" if v else "false"
    if isinstance(v, str):
        return f'"{v}"'
    if isinstance(v, (tuple, list)):
        return "[" + ", ".join(_toml(x) for x in v) + "]"
    if isinstance(v, float):
        return f"{v:g}"
    return str(v)


class Reader:
    """Walks a parsed TOML document and raises ``error`` (a UserError) naming the file and key
    path. ``base_dir``: where relative file names are found. ``bound``: key path -> (lo, hi,
    unit) or None, for numbers read without bounds of their own. ``defaulted``: (key path,
    default) of each key a section filled in."""

    def __init__(self, origin: str, base_dir=None, error: type[UserError] = UserError,
                 bound: Callable[[str], tuple[float, float, str] | None] | None = None):
        self.origin = origin
        self.base_dir = base_dir
        self.error = error
        self.bound = bound or (lambda path: None)
        self.defaulted: list[tuple[str, Any]] = []

    def file(self, name: str) -> str:
        """A file name the document gives, absolute: relative to the document's folder (the
        working folder for a document that is not a file, ``<built-in ...>``)."""
        base = Path(self.origin).parent if not self.origin.startswith("<") else Path.cwd()
        return str((base / name).resolve())

    def fail(self, path: str, found: Any, expected: str) -> UserError:
        return self.error(f"{self.origin}: {path}: found {inputs.shorten(found)}, expected {expected}")

    def table(self, d: Any, path: str, required: tuple[str, ...], optional: tuple[str, ...] = (),
              describe: Callable[[str, str], str] | None = None) -> dict:
        """``d`` as a table holding every ``required`` key and no key outside required + optional."""
        if not isinstance(d, dict):
            raise self.fail(path, d, "a table")
        allowed = required + optional
        for key in d:
            if key not in allowed:
                close = difflib.get_close_matches(key, allowed, n=1)
                hint = f" (did you mean '{close[0]}'?)" if close else ""
                raise self.error(f"{self.origin}: {join(path, key)}: unknown key{hint}; "
                                 f"expected one of {', '.join(allowed)}")
        for key in required:
            if key not in d:
                what = describe(key, path) if describe else "a value"
                raise self.error(f"{self.origin}: {join(path, key)}: missing; expected {what}")
        return d

    def value(self, f: Field, d: dict, key: str, path: str) -> Any:
        """``d[key]`` read as field ``f``."""
        p = join(path, key)
        v = d[key]
        if f.kind == "number":
            return self.number(d, key, path, f.lo, f.hi, f.strict_lo, f.unit)
        if f.kind == "integer":
            if isinstance(v, bool) or not isinstance(v, int) or not _within(f, v):
                raise self.fail(p, v, f.expected())
            return v
        if f.kind == "vector":
            return self.vector(d, key, path, f.n, limit=None, lo=f.lo, hi=f.hi, unit=f.unit)
        if f.kind == "inertia":
            return self.inertia(d, key, path, f.lo, f.hi)
        if f.kind == "choice":
            return self.choice(d, key, path, f.choices)
        if f.kind in ("string", "path"):
            if not isinstance(v, str) or not v.strip() or "\0" in v:
                raise self.fail(p, v, f.expected())
            return v.strip() if f.kind == "string" else v
        if f.kind == "flag":
            if not isinstance(v, bool):
                raise self.fail(p, v, f.expected())
            return v
        if f.kind in ("integers", "numbers"):
            ok = isinstance(v, list) and v and all(
                not isinstance(x, bool) and isinstance(x, int if f.kind == "integers" else (int, float))
                and math.isfinite(float(x)) and _within(f, x) for x in v)
            if not ok:
                raise self.fail(p, v, f.expected())
            return tuple(v) if f.kind == "integers" else tuple(float(x) for x in v)
        if f.kind == "table":
            return f.section.read(self, v, p)
        if f.kind == "tables":
            if not isinstance(v, list) or not v:
                raise self.fail(p, v, f.expected())
            return [f.section.read(self, t, f"{p}[{i}]") for i, t in enumerate(v)]
        return v

    def number(self, d: dict, key: str, path: str, lo: float | None = None, hi: float | None = None,
               strict_lo: bool = False, unit: str = "-") -> float:
        """A finite number within ``lo``/``hi`` (else the ``bound`` of its key path, else
        +-MAX_MAGNITUDE); ``unit`` for the error."""
        v = d[key]
        p = join(path, key)
        if isinstance(v, bool) or not isinstance(v, (int, float)):
            raise self.fail(p, v, "a number")
        v = float(v)
        if not math.isfinite(v):
            raise self.fail(p, v, "a finite number")
        b = self.bound(p) if lo is None and hi is None else None
        if b is not None:
            lo, hi, unit = b
        if (lo is not None and (v <= lo if strict_lo else v < lo)) or (hi is not None and v > hi):
            raise self.fail(p, v, f"a number{_range(lo, hi, strict_lo)}{_unit(unit)}")
        if abs(v) > MAX_MAGNITUDE:
            raise self.fail(p, v, f"a number of magnitude <= {MAX_MAGNITUDE:g}")
        return v

    def vector(self, d: dict, key: str, path: str, n: int = 3, positive: bool = False,
               limit: float | None = None, lo: float | None = None, hi: float | None = None,
               unit: str = "") -> tuple[float, ...]:
        """``n`` finite numbers, each within ``lo``..``hi`` (else the ``bound`` of the key path),
        positive if asked, and within +-``limit`` (default 1e5) when no bound applies."""
        v = d[key]
        p = join(path, key)
        if lo is not None or hi is not None:
            b = (-math.inf if lo is None else lo, math.inf if hi is None else hi, unit)
        else:
            b = self.bound(p) if not positive and limit is None else None
        if not isinstance(v, list) or len(v) != n:
            raise self.fail(p, v, f"a list of {n} numbers")
        out = []
        for x in v:
            if isinstance(x, bool) or not isinstance(x, (int, float)) or not math.isfinite(float(x)):
                raise self.fail(p, v, f"a list of {n} finite numbers")
            if b is not None and not b[0] <= x <= b[1]:
                raise self.fail(p, v, f"values in {b[0]:g}..{b[1]:g}{_unit(b[2])}")
            if positive and x <= 0:
                raise self.fail(p, v, f"{n} positive numbers")
            if b is None and abs(x) > (1e5 if limit is None else limit):
                raise self.fail(p, v, f"values within +-{1e5 if limit is None else limit:g}")
            out.append(float(x))
        return tuple(out)

    def inertia(self, d: dict, key: str, path: str, lo: float | None = None,
                hi: float | None = None) -> tuple[float, ...]:
        """Three principal inertias within their bound that a rigid body can have (A + B >= C)."""
        v = self.vector(d, key, path, lo=lo, hi=hi, unit="kg m^2")
        if 2.0 * max(v) > sum(v) * (1.0 + 1e-9):
            raise self.fail(join(path, key), list(v), "principal inertias that obey the triangle inequality "
                            "(each at most the sum of the other two)")
        return v

    def choice(self, d: dict, key: str, path: str, choices: tuple[str, ...]) -> str:
        v = d[key]
        if not isinstance(v, str) or v not in choices:
            raise self.fail(join(path, key), v, "one of " + ", ".join(repr(c) for c in choices))
        return v


def _within(f: Field, x: float) -> bool:
    if f.lo is not None and (x <= f.lo if f.strict_lo else x < f.lo):
        return False
    return f.hi is None or x <= f.hi


def join(path: str, key: str) -> str:
    """``path.key`` (``key`` alone at the top level)."""
    return f"{path}.{key}" if path else key

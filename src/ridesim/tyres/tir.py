"""MF-Tyre / MF-Swift property files (``.tir``): one reader for the formats users hold.

Formats: PAC2002 (FILE_VERSION 3, PROPERTY_FILE_FORMAT 'PAC2002'), MF-Tyre 5.2 (FITTYP 5/6/52),
MF 6.1 (FITTYP 61), MF 6.2 (FITTYP 62) and MF-Swift 6.x (an MF 6.1/6.2 file with [STRUCTURAL]).
No maintained Python reader exists, so this parses the format itself: ``[SECTION]`` headers,
``KEY = value`` lines, ``$`` and ``!`` comments, quoted strings, ``{...}`` table headers
followed by rows of numbers (DEFLECTION_LOAD_CURVE, BOTTOMING_CURVE; [SHAPE] is skipped),
Windows line ends, UTF-8 or Latin-1. [UNITS] other than SI are converted (``UNIT_FACTORS``),
each key by its dimension, to SI rounded to 12 significant digits.

What ridesim reads (by key name, in whichever section the format puts it; the output is by
the canonical section of ``USED``) and what it estimates where a file lacks a key is in
``USED`` and ``ESTIMATES`` (docs/tyre-files.md lists both with their sources). Keys whose
physics ridesim does not model are named in ``TirFile.not_modelled`` (never silently).

Every error is one line naming the file, the section and the key.
"""
from __future__ import annotations

import math
import re
from dataclasses import dataclass, field
from pathlib import Path

from ridesim.errors import UserError

MAX_BYTES = 4 * 1024 * 1024  # a .tir is a few kB; refuse anything that is not one

# dimension exponents (length, force, mass, time)
_ONE, _L, _F, _M = (0, 0, 0, 0), (1, 0, 0, 0), (0, 1, 0, 0), (0, 0, 1, 0)
_F_L, _FT_L, _ML2, _HZ, _T, _L_T = (-1, 1, 0, 0), (-1, 1, 0, 1), (2, 0, 1, 0), (0, 0, 0, -1), (0, 0, 0, 1), (1, 0, 0, -1)

# (section, key) -> (dimension, lower bound, strict?, upper bound), in SI after conversion
USED: dict[tuple[str, str], tuple[tuple, float, bool, float]] = {
    ("DIMENSION", "UNLOADED_RADIUS"): (_L, 0.1, False, 1.5),
    ("DIMENSION", "WIDTH"): (_L, 0.05, False, 1.0),
    ("VERTICAL", "FNOMIN"): (_F, 100.0, False, 1e5),
    ("VERTICAL", "VERTICAL_STIFFNESS"): (_F_L, 1e4, False, 1e7),
    ("VERTICAL", "VERTICAL_DAMPING"): (_FT_L, 0.0, False, 1e5),
    ("VERTICAL", "BREFF"): (_ONE, 0.0, False, 100.0),
    ("VERTICAL", "DREFF"): (_ONE, -10.0, False, 10.0),  # r_e itself is checked at the static load
    ("VERTICAL", "FREFF"): (_ONE, -10.0, False, 10.0),
    ("VERTICAL", "Q_FZ2"): (_ONE, -1e3, False, 1e3),  # a characteristic that softens up to 2.5 FNOMIN is refused
    ("STRUCTURAL", "FREQ_LONG"): (_HZ, 5.0, False, 500.0),
    ("STRUCTURAL", "DAMP_LONG"): (_ONE, 0.0, False, 1.0),
    ("STRUCTURAL", "FREQ_WINDUP"): (_HZ, 5.0, False, 500.0),
    ("STRUCTURAL", "DAMP_WINDUP"): (_ONE, 0.0, False, 1.0),
    ("INERTIA", "BELT_MASS"): (_M, 0.1, False, 500.0),
    ("INERTIA", "BELT_IYY"): (_ML2, 1e-3, False, 500.0),
    ("CONTACT_PATCH", "ELLIPS_LENGTH"): (_ONE, 0.1, False, 10.0),
    ("CONTACT_PATCH", "ELLIPS_HEIGHT"): (_ONE, 0.1, False, 10.0),
    ("CONTACT_PATCH", "ELLIPS_ORDER"): (_ONE, 1.0, True, 10.0),
    ("CONTACT_PATCH", "ELLIPS_SHIFT"): (_ONE, 0.05, False, 5.0),
    ("CONTACT_PATCH", "Q_RA1"): (_ONE, 0.0, True, 10.0),
    ("CONTACT_PATCH", "Q_RA2"): (_ONE, 0.0, False, 10.0),
    ("LONGITUDINAL_COEFFICIENTS", "PKX1"): (_ONE, 0.1, False, 1000.0),
    ("LONGITUDINAL_COEFFICIENTS", "PKX2"): (_ONE, -1000.0, False, 1000.0),
    ("LONGITUDINAL_COEFFICIENTS", "PKX3"): (_ONE, -100.0, False, 100.0),
}
# read when present (never required): used by the model or its checks
OPTIONAL: dict[tuple[str, str], tuple[tuple, float, bool, float]] = {
    ("DIMENSION", "RIM_RADIUS"): (_L, 0.02, False, 1.5),
    ("VERTICAL", "Q_FZ1"): (_ONE, 0.0, True, 1e3),
    ("STRUCTURAL", "LONGITUDINAL_STIFFNESS"): (_F_L, 1e4, False, 1e8),
    ("STRUCTURAL", "PCFX1"): (_ONE, -10.0, False, 10.0),
    ("STRUCTURAL", "PCFX2"): (_ONE, -10.0, False, 10.0),
    ("STRUCTURAL", "DAMP_RESIDUAL"): (_T, 0.0, False, 0.1),
    ("INERTIA", "MASS"): (_M, 0.1, False, 1000.0),
}
SECTIONS = tuple(sorted({sec for sec, _ in (*USED, *OPTIONAL)} | {"DEFLECTION_LOAD_CURVE"}))
# read so that they are never silently ignored: not modelled, named with their value when not neutral
NOT_MODELLED: dict[str, tuple[tuple, float, str]] = {  # key -> (dimension, neutral value, what it changes)
    "Q_V1": (_ONE, 0.0, "free radius growth with speed"),
    "Q_V2": (_ONE, 0.0, "vertical stiffness growth with speed"),
    "Q_BVX": (_ONE, 0.0, "vertical load change with speed"),
    "Q_BVT": (_ONE, 0.0, "vertical load change with speed (transient)"),
    "Q_FCX": (_ONE, 0.0, "vertical stiffness change with F_x"),
    "Q_RE0": (_ONE, 1.0, "ratio of free to effective radius at zero speed"),
    "PCFX3": (_ONE, 0.0, "longitudinal stiffness change with pressure (nominal pressure assumed)"),
    "DAMP_VLOW": (_T, 0.0, "extra residual damping at low speed"),
    "BOTTOM_OFFST": (_L, 0.0, "rim-road bottoming"),
    "BOTTOM_STIFF": (_F_L, 0.0, "rim-road bottoming"),
}
CURVES = ("DEFLECTION_LOAD_CURVE", "BOTTOMING_CURVE")
_ZERO_IS_ABSENT = {"RIM_RADIUS", "MASS", "BELT_MASS", "BELT_IYY", "Q_FZ1"}  # files write 0 for "not given"  # tables of (deflection m, load N)

# Estimates for a key the file lacks (the rigid ring needs them; the envelope tyre does not).
# key -> (value or a function of the file's SI values, where it comes from)
_TNO = "TNO MF-Swift 6.2 example 205/60R15 (reference/tyre_data.md)"
_MFDOC = "MF-Tyre/MF-Swift documentation default (reference/ride_components.md)"
_CAMS = "MF-Swift default (tyres/cams.py TandemCamParams)"
ESTIMATES: dict[str, tuple] = {
    "FREQ_LONG": (80.0, _MFDOC), "DAMP_LONG": (0.04, _MFDOC),
    "FREQ_WINDUP": (70.0, _MFDOC), "DAMP_WINDUP": (0.04, _MFDOC),
    "BELT_MASS": (lambda k: 0.828 * k["MASS"] if "MASS" in k
                  else 7.698 * (k["WIDTH"] / 0.205) * (k["UNLOADED_RADIUS"] / 0.3135),
                  "0.828 x MASS; else 7.698 kg x (WIDTH/0.205) x (R0/0.3135), as the " + _TNO),
    "BELT_IYY": (lambda k: k["BELT_MASS"] * (0.804 * k["UNLOADED_RADIUS"]) ** 2,
                 "BELT_MASS x (0.804 R0)^2: the radius of gyration of the " + _TNO),
    "ELLIPS_LENGTH": (1.0, _CAMS), "ELLIPS_HEIGHT": (1.0, _CAMS), "ELLIPS_ORDER": (1.8, _CAMS),
    "ELLIPS_SHIFT": (0.8, _CAMS), "Q_RA1": (0.5, _CAMS), "Q_RA2": (1.0, _CAMS),
    "BREFF": (8.386, _TNO), "DREFF": (0.25826, _TNO), "FREFF": (0.07394, _TNO),
}
RING_ONLY = frozenset(ESTIMATES)  # the envelope tyre uses none of them

# unit name (lower case, without a plural s) -> factor to SI
UNIT_FACTORS = {
    "LENGTH": {"meter": 1.0, "metre": 1.0, "m": 1.0, "millimeter": 1e-3, "millimetre": 1e-3, "mm": 1e-3,
               "centimeter": 1e-2, "centimetre": 1e-2, "cm": 1e-2, "kilometer": 1e3, "km": 1e3,
               "inch": 0.0254, "in": 0.0254, "foot": 0.3048, "feet": 0.3048, "ft": 0.3048},
    "FORCE": {"newton": 1.0, "n": 1.0, "kilonewton": 1e3, "kn": 1e3, "meganewton": 1e6,
              "pound_force": 4.4482216152605, "lbf": 4.4482216152605, "kilogram_force": 9.80665, "kgf": 9.80665},
    "MASS": {"kg": 1.0, "kilogram": 1.0, "gram": 1e-3, "g": 1e-3, "tonne": 1e3, "mg": 1e-6,
             "pound_mass": 0.45359237, "lbm": 0.45359237, "lb": 0.45359237, "slug": 14.5939029372},
    "TIME": {"second": 1.0, "sec": 1.0, "s": 1.0, "millisecond": 1e-3, "ms": 1e-3, "minute": 60.0, "min": 60.0,
             "hour": 3600.0, "h": 3600.0},
    "ANGLE": {"radian": 1.0, "rad": 1.0, "degree": math.pi / 180, "deg": math.pi / 180},  # no angle key is read
}
# FILE_VERSION, FITTYP and PROPERTY_FILE_FORMAT values this reader knows
FILE_VERSIONS = (2.0, 3.0)
FITTYPS = {5: "MF 5.2", 6: "MF 5.2", 52: "MF 5.2", 61: "MF 6.1", 62: "MF 6.2"}
PROPERTY_FORMATS = {"PAC2002": "PAC2002", "MF_05": "MF 5.2", "MF_52": "MF 5.2", "MF_61": "MF 6.1",
                    "MF_62": "MF 6.2", "MF-TYRE": "MF 5.2", "USER": None}

_SECTION = re.compile(r"^\[([A-Za-z0-9_]+)\]$")
_KEY = re.compile(r"^([A-Za-z_][A-Za-z0-9_]*)\s*=\s*(.*)$")


class TirError(UserError):
    """A property file that cannot be used; the message names file, section and key."""


@dataclass(frozen=True)
class TirFile:
    """A parsed file: ``values[section][key]`` as written (numbers or strings, file units),
    ``tables[section]`` (rows of numbers), the format found, the keys ridesim ignores, and the
    SI keys ridesim uses (``si``; from ``used()``), with what was estimated."""

    path: str
    values: dict[str, dict[str, float | str]]
    unused: tuple[str, ...]
    format: str = "MF"
    si: dict[str, dict] = field(default_factory=dict)
    estimated: dict[str, float] = field(default_factory=dict)
    not_modelled: dict[str, float] = field(default_factory=dict)

    def used(self) -> dict[str, dict]:
        """What ridesim reads, SI, by canonical section (floats; curves as lists), estimates included."""
        return {sec: dict(keys) for sec, keys in self.si.items()}


def _strip_comment(line: str) -> str:
    """The line without its ``$`` / ``!`` comment (those characters inside quotes are kept)."""
    quote = None
    for i, ch in enumerate(line):
        if quote:
            quote = None if ch == quote else quote
        elif ch in "'\"":
            quote = ch
        elif ch in "$!":
            return line[:i].strip()
    return line.strip()


def _number(text: str) -> float:
    """A used key's value: one number and nothing after it, Fortran's 1.0D+03 too (ValueError otherwise)."""
    tokens = text.split()
    if len(tokens) != 1:
        raise ValueError(text)
    return float(re.sub(r"(?<=[0-9.])[dD](?=[+-]?[0-9])", "e", tokens[0]))


def read(path: str | Path) -> TirFile:
    """Parse and check a .tir file (see the module docstring for what is read)."""
    from ridesim import inputs

    p = Path(path)
    try:
        raw = inputs.read_bytes(p, "MF-Tyre/MF-Swift property file (.tir)", max_bytes=MAX_BYTES)
    except UserError as e:
        raise TirError(str(e)) from None
    try:
        text = raw.decode("utf-8")
    except UnicodeDecodeError:
        text = raw.decode("latin-1")  # older .tir files are Latin-1 (their comments)
    return parse(text, str(p))


def _numbers(s: str) -> list[float] | None:
    try:
        return [float(t) for t in s.split()]
    except ValueError:
        return None


def _scan(text: str, origin: str):
    """Sections (key -> raw text), tables (rows) and whether the text ends mid-line."""
    values: dict[str, dict[str, str]] = {}
    tables: dict[str, list[list[float]]] = {}
    section = None
    for n, line in enumerate(text.splitlines(), 1):
        s = _strip_comment(line)
        if not s:
            continue
        m = _SECTION.match(s)
        if m:
            section = m.group(1).upper()
            if section in values:
                raise TirError(f"{origin}: line {n}: section [{section}] appears twice; expected each section once")
            values[section] = {}
            continue
        m = _KEY.match(s)
        if m is None:
            row = _numbers(s)
            if section is not None and s.startswith("{"):
                continue  # a table header such as {pen fz}
            if section is not None and row is not None:
                if section in CURVES:
                    tables.setdefault(section, []).append(row)
                continue  # a row of a table section such as [SHAPE]
            raise TirError(f"{origin}: line {n}: found {s[:60]!r}, expected [SECTION] or KEY = value")
        if section is None:
            raise TirError(f"{origin}: line {n}: {m.group(1)} before any [SECTION]; expected a section header first")
        key = m.group(1).upper()
        if key in values[section]:
            raise TirError(f"{origin}: [{section}] {key}: given twice (line {n}); expected each key once")
        values[section][key] = m.group(2).strip()
    cut = bool(text) and not text.endswith(("\n", "\r"))
    return values, tables, cut, section


def _find(values: dict, key: str) -> tuple[str, str] | None:
    """(section, raw text) of a key, wherever the format puts it (not [UNITS] or [MDI_HEADER])."""
    for sec, keys in values.items():
        if key in keys and sec not in ("UNITS", "MDI_HEADER"):
            return sec, keys[key]
    return None


def _unit_factors(values: dict, origin: str) -> dict[str, float]:
    units = values.get("UNITS", {})
    out = {}
    for dim, table in UNIT_FACTORS.items():
        given = units.get(dim)
        name = "si" if given is None else given.strip().strip("'\"").strip().lower().replace(" ", "_")
        if name == "si":
            out[dim] = 1.0
            continue
        base = name[:-1] if name not in table and name.endswith("s") else name
        if base not in table:
            raise TirError(f"{origin}: [UNITS] {dim}: found {given!r}, expected one of "
                           f"{', '.join(sorted(k for k in table if len(k) > 3))}")
        out[dim] = table[base]
    return out


def _to_si(value: float, dim: tuple, f: dict[str, float]) -> float:
    scale = f["LENGTH"] ** dim[0] * f["FORCE"] ** dim[1] * f["MASS"] ** dim[2] * f["TIME"] ** dim[3]
    return value if scale == 1.0 else float(f"{value * scale:.12g}")  # a unit change without a rounding trail


def _format(values: dict, origin: str) -> str:
    """The format's name, from FILE_VERSION, FITTYP and PROPERTY_FILE_FORMAT (TirError if unknown)."""
    def num(sec, key):
        raw = values.get(sec, {}).get(key)
        if raw is None:
            return None
        try:
            return _number(raw.strip("'\""))
        except ValueError:
            raise TirError(f"{origin}: [{sec}] {key}: found {raw[:40]!r}, expected a number") from None

    version = num("MDI_HEADER", "FILE_VERSION")
    if version is not None and version not in FILE_VERSIONS:
        raise TirError(f"{origin}: [MDI_HEADER] FILE_VERSION: found {version:g}, expected "
                       f"{' or '.join(f'{v:g}' for v in FILE_VERSIONS)} (PAC2002, MF-Tyre 5.2 and 6.x files are 3)")
    name = None
    fittyp = num("MODEL", "FITTYP")
    if fittyp is not None:
        if fittyp not in FITTYPS:
            raise TirError(f"{origin}: [MODEL] FITTYP: found {fittyp:g}, expected one of "
                           f"{', '.join(f'{k} ({v})' for k, v in FITTYPS.items())}")
        name = FITTYPS[int(fittyp)]
    fmt = values.get("MODEL", {}).get("PROPERTY_FILE_FORMAT")
    if fmt is not None:
        key = fmt.strip().strip("'\"").strip().upper()
        if key not in PROPERTY_FORMATS:
            raise TirError(f"{origin}: [MODEL] PROPERTY_FILE_FORMAT: found {fmt!r}, expected one of "
                           f"{', '.join(repr(k) for k in PROPERTY_FORMATS)}")
        name = PROPERTY_FORMATS[key] or name
    name = name or "MF"
    if "STRUCTURAL" in values and name.startswith("MF 6"):
        name = f"MF-Swift {name[3:]}"
    return name


def parse(text: str, origin: str) -> TirFile:
    """Parse .tir text (``origin`` names it in errors), convert to SI and check what ridesim uses."""
    values, tables, cut, last = _scan(text, origin)
    if not values:
        raise TirError(f"{origin}: no [SECTION] found; expected an MF-Tyre/MF-Swift property file (.tir)")
    fmt = _format(values, origin)
    factors = _unit_factors(values, origin)
    known = {k for _, k in (*USED, *OPTIONAL)} | set(NOT_MODELLED) | {"MBELT", "FITTYP", "PROPERTY_FILE_FORMAT"}
    si: dict[str, dict] = {}
    flat: dict[str, float] = {}
    for (sec, key), (dim, *_b) in {**USED, **OPTIONAL}.items():
        flat_key = _read_number(values, key, dim, factors, origin)
        if flat_key is not None and not (key in _ZERO_IS_ABSENT and flat_key == 0.0):
            flat[key] = flat_key
    mbelt = _read_number(values, "MBELT", _M, factors, origin)
    if "BELT_MASS" not in flat and mbelt is not None and mbelt != 0.0:
        flat["BELT_MASS"] = mbelt  # PAC2002 / MF 5.2's belt mass
    not_modelled = {}
    for key, (dim, neutral, _) in NOT_MODELLED.items():
        x = _read_number(values, key, dim, factors, origin)
        if x is not None and x != neutral:
            not_modelled[key] = x

    def missing(sec: str, key: str, expect: str) -> TirError:
        truncated = cut and (sec == last or sec not in values)
        return TirError(f"{origin}: [{sec}] {key}: missing; expected {expect}"
                        + (" (the file ends mid-line: is it truncated?)" if truncated else ""))

    for key in ("UNLOADED_RADIUS", "WIDTH", "FNOMIN", "PKX1", "PKX2", "PKX3"):
        if key not in flat:
            sec = next(s for s, k in USED if k == key)
            raise missing(sec, key, f"a number ({fmt} files give it in [{sec}])")
    for (sec, key) in (*USED, *OPTIONAL):
        if key in flat:
            check_value(flat[key], sec, key, origin)
    curves = {name: _curve(tables.get(name), name, factors, origin) for name in CURVES if name in values}
    _vertical(flat, curves, origin, fmt, missing)
    if "VERTICAL_DAMPING" not in flat:
        raise missing("VERTICAL", "VERTICAL_DAMPING", "a number in N s/m")
    for (sec, key) in (*USED, *OPTIONAL):
        if key in flat:
            si.setdefault(sec, {})[key] = check_value(flat[key], sec, key, origin)
    if "DEFLECTION_LOAD_CURVE" in curves:
        d, f = curves["DEFLECTION_LOAD_CURVE"]
        si["DEFLECTION_LOAD_CURVE"] = {"DEFLECTION": d, "LOAD": f}
    estimated = estimates_for(si)
    check_vertical(si, origin)
    if "BOTTOMING_CURVE" in curves:
        d, f = curves["BOTTOMING_CURVE"]
        not_modelled["BOTTOMING_CURVE"] = d[0]
    _check_rim(si, origin)
    unused = tuple(f"[{sec}] {key}" for sec, keys in values.items() if sec not in ("MDI_HEADER", "UNITS")
                   for key in keys if key not in known and sec not in CURVES)
    typed: dict[str, dict[str, float | str]] = {
        sec: {k: _typed(v) for k, v in keys.items()} for sec, keys in values.items()}
    return TirFile(origin, typed, unused, fmt, si, estimated, not_modelled)


def _typed(raw: str) -> float | str:
    try:
        return _number(raw)
    except ValueError:
        return raw.strip("'\"")


def _read_number(values: dict, key: str, dim: tuple, factors: dict, origin: str) -> float | None:
    hit = _find(values, key)
    if hit is None:
        return None
    sec, raw = hit
    try:
        x = _number(raw)
    except ValueError:
        last = list(values)[-1]
        cut = sec == last and key == list(values[last])[-1] and not raw  # the file's last line ends at '='
        raise TirError(f"{origin}: [{sec}] {key}: found {raw[:40]!r}, expected one number "
                       + ("(the file ends after '=': is it truncated?)" if cut else
                          "(in the file's [UNITS], nothing after it but a comment)")) from None
    if not math.isfinite(x):
        raise TirError(f"{origin}: [{sec}] {key}: found {raw[:40]!r}, expected a finite number")
    return _to_si(x, dim, factors)


def _curve(rows, name: str, factors: dict, origin: str) -> tuple[list[float], list[float]]:
    """A (deflection m, load N) table: two columns, at least two rows, both strictly increasing."""
    if not rows or len(rows) < 2 or any(len(r) != 2 for r in rows):
        raise TirError(f"{origin}: [{name}]: found {len(rows or [])} rows, expected at least 2 rows of "
                       "two numbers (deflection, load) after a {...} header")
    d = [_to_si(r[0], _L, factors) for r in rows]
    f = [_to_si(r[1], _F, factors) for r in rows]
    if not all(math.isfinite(x) for x in d + f) or d[0] < 0 or f[0] < 0 or (d[0] == 0 and f[0] > 0):
        raise TirError(f"{origin}: [{name}]: found a first row ({d[0]:g} m, {f[0]:g} N), expected finite, "
                       "non-negative deflections and loads, and no load at zero deflection")
    for i in range(1, len(d)):
        if not (d[i] > d[i - 1] and f[i] > f[i - 1]):
            raise TirError(f"{origin}: [{name}]: row {i + 1} ({rows[i][0]:g}, {rows[i][1]:g}) does not follow row {i} "
                           f"({rows[i - 1][0]:g}, {rows[i - 1][1]:g}); expected deflection and load both "
                           "increasing (a monotonic curve)")
    return d, f


def _vertical(flat: dict, curves: dict, origin: str, fmt: str, missing) -> None:
    """The vertical characteristic: DEFLECTION_LOAD_CURVE, else Q_FZ1/Q_FZ2, else VERTICAL_STIFFNESS
    (with Q_FZ2); VERTICAL_STIFFNESS is set to the characteristic's slope at FNOMIN."""
    from ridesim.tyres import vertical

    r0, fz0 = flat["UNLOADED_RADIUS"], flat["FNOMIN"]
    if "DEFLECTION_LOAD_CURVE" in curves:
        d, f = curves["DEFLECTION_LOAD_CURVE"]
        if not f[0] <= fz0 <= f[-1]:
            raise TirError(f"{origin}: [DEFLECTION_LOAD_CURVE]: loads {f[0]:g}..{f[-1]:g} N, expected a curve that "
                           f"covers FNOMIN {fz0:g} N")
        flat["VERTICAL_STIFFNESS"] = float(f"{vertical.Curve(d, f).stiffness(fz0):.12g}")
        flat.pop("Q_FZ1", None)
        flat["Q_FZ2"] = 0.0
        return
    q2 = flat.get("Q_FZ2", 0.0)
    if "Q_FZ1" in flat and flat["Q_FZ1"] > 0:
        try:
            law = vertical.Quadratic(r0, fz0, flat["Q_FZ1"], q2)
        except ValueError as e:
            raise TirError(f"{origin}: [VERTICAL] Q_FZ2: {e}") from None
        flat["VERTICAL_STIFFNESS"] = float(f"{law.stiffness(fz0):.12g}")
        return
    flat.pop("Q_FZ1", None)
    if "VERTICAL_STIFFNESS" not in flat:
        raise missing("VERTICAL", "VERTICAL_STIFFNESS",
                      f"a number in N/m, or Q_FZ1 (MF 6.1+) or a [DEFLECTION_LOAD_CURVE] ({fmt} file)")


def check_vertical(tir: dict, origin: str) -> None:
    """The keys must give a vertical characteristic (Q_FZ2 small enough for VERTICAL_STIFFNESS)."""
    from ridesim.tyres import vertical

    try:
        vertical.characteristic(tir)
    except ValueError as e:
        raise TirError(f"{origin}: [VERTICAL] Q_FZ2: {e}") from None


def estimates_for(tir: dict) -> dict[str, float]:
    """Fill in (in place) every estimable key ``tir`` lacks (ESTIMATES); returns those filled."""
    flat = {k: v for keys in tir.values() for k, v in keys.items() if not isinstance(v, list)}
    tir["VERTICAL"].setdefault("Q_FZ2", 0.0)  # no Q_FZ2: the format's linear spring, not an estimate
    out = {}
    for key, (value, _) in ESTIMATES.items():
        if key not in flat:
            flat[key] = out[key] = float(f"{(value(flat) if callable(value) else value):.4g}")  # an estimate: 4 digits
            sec = next(s for s, k in USED if k == key)
            tir.setdefault(sec, {})[key] = out[key]
    return out


def section_keys(sec: str) -> tuple[str, ...]:
    """The keys a vehicle file's [tyre.tir.SECTION] may give."""
    if sec == "DEFLECTION_LOAD_CURVE":
        return ("DEFLECTION", "LOAD")
    return tuple(k for s_, k in (*USED, *OPTIONAL) if s_ == sec)


def check_curve(keys: dict, origin: str) -> dict[str, list[float]]:
    """A vehicle file's [tyre.tir.DEFLECTION_LOAD_CURVE]: DEFLECTION (m) and LOAD (N) lists, as the .tir table."""
    d, f = keys.get("DEFLECTION"), keys.get("LOAD")
    ok = all(isinstance(x, list) and all(isinstance(y, (int, float)) and not isinstance(y, bool) for y in x)
             for x in (d, f))
    if not ok or len(d) != len(f):
        raise TirError(f"{origin}.DEFLECTION_LOAD_CURVE: found {sorted(keys)}, expected DEFLECTION (m) and LOAD (N), "
                       "lists of numbers of equal length")
    units = {k: 1.0 for k in UNIT_FACTORS}
    d2, f2 = _curve([[a, b] for a, b in zip(d, f)], "DEFLECTION_LOAD_CURVE", units, origin)
    return {"DEFLECTION": d2, "LOAD": f2}


def _check_rim(si: dict, origin: str) -> None:
    """The rim must fit inside the loaded tyre: RIM_RADIUS below the radius at FNOMIN."""
    rim = si["DIMENSION"].get("RIM_RADIUS")
    if rim is None:
        return
    from ridesim.tyres import vertical

    r0 = si["DIMENSION"]["UNLOADED_RADIUS"]
    loaded = r0 - vertical.characteristic(si).deflection(si["VERTICAL"]["FNOMIN"])
    if rim >= loaded:
        raise TirError(f"{origin}: [DIMENSION] UNLOADED_RADIUS: found {r0:g} m, expected more than the rim: RIM_RADIUS "
                       f"{rim:g} m reaches the road at FNOMIN (loaded radius {loaded:.4f} m)")


def check_value(v, sec: str, key: str, origin: str) -> float:
    """One used key's value, checked against its physical range (TirError otherwise)."""
    _, lo, strict, hi = {**USED, **OPTIONAL}[(sec, key)]
    if isinstance(v, bool) or not isinstance(v, (int, float)) or not math.isfinite(v):
        raise TirError(f"{origin}: [{sec}] {key}: found {v!r}, expected a finite number")
    if (v <= lo if strict else v < lo) or v > hi:
        raise TirError(f"{origin}: [{sec}] {key}: found {v!r}, expected a number in "
                       f"{'(' if strict else '['}{lo:g}, {hi:g}] (SI)")
    return float(v)


def estimate_note(origin: str, estimated: dict[str, float]) -> str:
    """The one warning line for a rigid ring built on estimates."""
    return (f"ridesim: warning: {origin}: the rigid ring runs on estimates for keys the file lacks: "
            f"{', '.join(estimated)} (their values: ridesim vehicle check or tyre --json; sources: docs/tyre-files.md)")


def not_modelled_note(origin: str, keys: dict[str, float]) -> str:
    """The one warning line for keys a file sets whose physics ridesim does not model."""
    what = ", ".join(f"{k} = {v:.4g} ({NOT_MODELLED[k][2] if k in NOT_MODELLED else 'bottoming from this deflection'})"
                     for k, v in keys.items())
    return f"ridesim: warning: {origin}: not modelled (their effect is absent): {what}"

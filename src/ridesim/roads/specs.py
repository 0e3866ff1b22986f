"""Road specs: a road from a TOML table (``{kind = "bar", height_mm = 10}``) or a CLI string
(``"bar:height_mm=10"``) whose keys carry their units (mm for feature sizes, m for positions and
road lengths); a road file (TOML) read and checked."""
from __future__ import annotations

import dataclasses
import difflib
import math
import os
from pathlib import Path

from ridesim import inputs
from ridesim.errors import UserError
from ridesim.roads.crg import CrgRoad
from ridesim.roads.profiles import (MAX_SPEC_CHARS, BarCleat, CsvProfile, HaversineBump, Iso8608, Pothole, Road,
                                    RoadError, Step)


def _mm(key, raw):
    return 1e-3 * _number(key, raw)


def _number(key, raw):
    if isinstance(raw, bool) or not isinstance(raw, (int, float, str)):
        raise RoadError(f"{key} must be a number, found {raw!r}")
    try:
        value = float(raw)
    except ValueError:
        raise RoadError(f"{key} must be a number, found {raw!r}") from None
    if not math.isfinite(value):
        raise RoadError(f"{key} must be a finite number, found {raw!r}")
    return value


def _integer(key, raw):
    if isinstance(raw, int) and not isinstance(raw, bool):
        return raw
    if isinstance(raw, str) and raw.strip().lstrip("+-").isdigit():
        return int(raw)
    raise RoadError(f"{key} must be an integer, found {raw!r}")


def _text(key, raw):
    if not isinstance(raw, (str, os.PathLike)) or not str(raw).strip():
        raise RoadError(f"{key} must be a non-empty string, found {raw!r}")
    return str(raw).strip()


#: kind -> (road class, {spec key: (dataclass field, converter)}).
_SPECS = {
    "bar": (BarCleat, {"height_mm": ("rise", _mm), "length_mm": ("length", _mm), "position_m": ("position", _number)}),
    "haversine": (HaversineBump,
                  {"height_mm": ("rise", _mm), "length_mm": ("length", _mm), "position_m": ("position", _number)}),
    "step": (Step, {"height_mm": ("rise", _mm), "position_m": ("position", _number)}),
    "pothole": (Pothole,
                {"depth_mm": ("depth", _mm), "length_mm": ("length", _mm), "position_m": ("position", _number)}),
    "iso8608": (Iso8608, {"class": ("road_class", _text), "length_m": ("length", _number), "seed": ("seed", _integer),
                          "correlation": ("correlation", _number), "dx_m": ("dx", _number),
                          "n0_cycles_per_m": ("n0", _number), "waviness": ("w", _number)}),
    "csv": (CsvProfile, {"path": ("path", _text)}),
    "crg": (CrgRoad, {"path": ("path", _text), "offset_m": ("offset_m", _number), "start_m": ("start_m", _number)}),
}


def _unknown(what: str, found: str, valid) -> str:
    close = difflib.get_close_matches(found, list(valid), n=1)
    hint = f" (did you mean {close[0]!r}?)" if close else ""
    return f"unknown {what} {found!r}{hint}; valid: {', '.join(valid)}"


def _parse_spec_string(spec: str) -> tuple[str, dict]:
    kind, _, rest = spec.partition(":")
    values = {}
    for item in filter(None, (item.strip() for item in rest.split(","))):
        key, sep, value = item.partition("=")
        key = key.strip()
        if not sep or not key:
            raise RoadError(f"expected key=value, found {item!r}")
        if key in values:
            raise RoadError(f"key {key!r} given twice")
        values[key] = value.strip()
    return kind, values


def source_file(spec: dict | str) -> str | None:
    """The file a ``csv`` or ``crg`` road spec reads (as written in it), else None; never raises."""
    try:
        if isinstance(spec, str):
            kind, values = _parse_spec_string(spec)
        elif isinstance(spec, dict):
            kind, values = spec.get("kind"), spec
        else:
            return None
    except RoadError:
        return None
    return str(values["path"]) if str(kind).strip().lower() in ("csv", "crg") and "path" in values else None


def road_from_spec(spec: dict | str) -> Road:
    """Build a road from a TOML table ({kind="bar", height_mm=10, ...}) or a CLI string ("bar:height_mm=10").

    Kinds and keys: bar, haversine (height_mm, length_mm, position_m), step
    (height_mm, negative = down; position_m), pothole (depth_mm, length_mm,
    position_m), iso8608 (class, length_m, seed, correlation, dx_m,
    n0_cycles_per_m, waviness), csv (path), crg (path, offset_m: an OpenCRG file,
    :mod:`ridesim.roads.crg`). Raises RoadError (a ValueError)
    naming the offending key, what was found and the valid choices.
    """
    if isinstance(spec, str) and len(spec) > MAX_SPEC_CHARS:
        raise RoadError(f"road spec {inputs.shorten(spec)}: {len(spec)} characters; expected at most {MAX_SPEC_CHARS}")
    try:
        if isinstance(spec, str):
            kind, values = _parse_spec_string(spec)
        elif isinstance(spec, dict):
            values = dict(spec)
            if "kind" not in values:
                raise RoadError(f"missing key 'kind'; valid kinds: {', '.join(_SPECS)}")
            kind = values.pop("kind")
        else:
            raise TypeError(f"road spec must be a dict or a string, found {type(spec).__name__}")
        kind = str(kind).strip().lower()
        if kind not in _SPECS:
            raise RoadError(_unknown("road kind", kind, _SPECS))
        cls, keys = _SPECS[kind]
        kwargs = {}
        for key, raw in values.items():
            if key not in keys:
                raise RoadError(_unknown(f"key for kind {kind!r}:", key, keys))
            name, convert = keys[key]
            kwargs[name] = convert(key, raw)
        required = {f.name for f in dataclasses.fields(cls)
                    if f.init and f.default is dataclasses.MISSING and f.default_factory is dataclasses.MISSING}
        missing = [key for key, (name, _) in keys.items() if name in required and name not in kwargs]
        if missing:
            raise RoadError(f"missing required key {missing[0]!r} for kind {kind!r}; keys: {', '.join(keys)}")
        return cls(**kwargs)
    except ValueError as err:
        raise RoadError(f"road spec {inputs.shorten(spec, 120)}: {err}") from None


def load_road_file(path: str | Path) -> dict:
    """A road described in TOML: a ``[road]`` table (or the top level) with ``kind`` and its keys."""
    p = Path(path)
    try:
        doc = inputs.load_toml(p, "road file")
    except UserError as err:
        raise RoadError(str(err)) from None
    table = doc.get("road", doc)
    if not isinstance(table, dict):
        raise RoadError(f"{p}: road: found {table!r}, expected a table with kind = ... and its keys")
    try:
        road_from_spec(table)  # validate now, with the file named in the error
    except RoadError as err:
        raise RoadError(f"{p}: {err}") from None
    return dict(table)

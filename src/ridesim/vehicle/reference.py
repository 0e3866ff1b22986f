"""Every key of a vehicle file, from the declared sections: the reference page
(docs/vehicle-file.md, written by tools/vehicle_file_doc.py) and docs/bad-input.md's bounds.

:func:`sections` lists (heading, Section) pairs: the vehicle file's own tables (fields.py),
the force elements' (force_elements.py) and the subsystems', read off their registries: each
suspension template's hardpoints, masses and bushings, each body source's [body.flex], the
tyre models' [tyre], the seat models, the powertrain and its mount models.
"""
from __future__ import annotations

import fnmatch
import os
import re
from dataclasses import replace

from ridesim import powertrain
from ridesim.bodies import BODIES
from ridesim.powertrain import layout as powertrain_layout
from ridesim.schema import Field, Section, join
from ridesim.seats import layout as seats
from ridesim.templates import TEMPLATES
from ridesim import tyres
from ridesim.tyres import TYRES
from ridesim.vehicle import fields, force_elements as fe

PAGE = "docs/vehicle-file.md"
_HEADER = """# Vehicle file reference

Every key of a vehicle file, table by table: its type and bounds, unit, default and meaning.
`<axle>` is `front` or `rear`; points are the right corner's, in mm in the vehicle frame
(X rearward, Y right, Z up). How to write and check a file: [Vehicle files](vehicle-files.md);
the bounds and what an error says: [Bad input](bad-input.md).

This page is generated from the declared keys (`python tools/vehicle_file_doc.py`); a test
checks that it is up to date."""


def sections() -> list[tuple[str, Section]]:
    """(heading, Section) of every table a vehicle file can hold, in the reference page's order;
    a table that depends on the suspension type (or another choice) once per choice."""
    own = {s.path: s for s in fields.SECTIONS}
    per_template = [entry for name, t in TEMPLATES.items() for entry in (
        (f"`[{fields.hardpoints(t).path}]`, suspension = \"{name}\"", fields.hardpoints(t)),
        (f"`[axles.<axle>.masses]`, suspension = \"{name}\"", t.masses_section))]
    bushings = [(f"`[axles.<axle>.bushings]`, suspension = \"{name}\"", fe.bushings(t.bushing_joints))
                for name, t in TEMPLATES.items()]
    flex = [entry for name, src in BODIES.items() for entry in _nested(f'`[body.flex]`, source = "{name}"',
                                                                         src.section)]
    tyre = next(iter(TYRES.values())).section  # every tyre model reads the same [tyre] keys
    tyre = tyre.replace("model", kind="choice", choices=TYRES.names(), default=tyres.DEFAULT.name)
    mounts = [(f"`[[powertrain.mounts]]`, model = \"{name}\"", Section(
        "powertrain.mounts", f"A powertrain mount, model \"{name}\": {m.section.doc}",
        tuple(replace(f, choices=(name,)) if f.key == "model" else f for f in powertrain_layout.MOUNT_FIELDS)
        + m.section.fields)) for name, m in powertrain.MOUNTS.items()]
    seat = [(f"`[seats.<position>]`, model = \"{name}\"", Section(
        "seats.<position>", f"A seat with its occupant at one of {', '.join(seats.POSITIONS)} (docs/seats.md).",
        (Field("model", "choice", "the seat model", choices=(name,)),)
        + tuple(Field(key, "number", what, unit, lo, hi) for key, (lo, hi, unit, what) in cls.KEYS.items())))
        for name, cls in seats.MODELS.items()]
    out = [("The top level", own[""])]
    out += [_entry(own["body"]), _entry(own["body.visual"])] + flex
    out += [_entry(own["axles"]), _entry(own["axles.<axle>"])] + per_template
    out += [_entry(s) for s in (own["axles.<axle>.spring"], fe.DAMPER, fe.BUMP_STOP, fe.REBOUND_STOP)]
    out += [_entry(tyre), _entry(own["axles.<axle>.targets"]), _entry(fe.BUSHING)] + bushings
    out += [_entry(own["axles.<axle>.anti_roll_bar"]), _entry(own["sensors"])] + seat
    out += [_entry(powertrain_layout.SECTION)] + mounts
    return out


def _entry(s: Section) -> tuple[str, Section]:
    return f"`[{s.path}]`", s


def _nested(heading: str, s: Section) -> list[tuple[str, Section]]:
    """``s`` under ``heading``, then the tables its table fields hold (``[[...]]`` for a list of tables)."""
    out = [(heading, s)]
    for f in s.fields:
        if f.kind in ("table", "tables"):
            out += _nested(f"`[[{f.section.path}]]`" if f.kind == "tables" else f"`[{f.section.path}]`", f.section)
    return out


def bounds() -> list[tuple[str, Field]]:
    """(key pattern, field) of every bounded number (``*``: any one key); three or more keys of
    a table with the same bounds are one row (``axles.*.hardpoints.*``)."""
    groups: dict[tuple, list[Field]] = {}
    for _, sec in sections():
        for f in sec.fields:
            if f.lo is not None or f.hi is not None:
                glob = re.sub(r"<[^>]+>", "*", sec.path)
                groups.setdefault((glob, f.lo, f.hi, f.strict_lo, f.unit, f.why), []).append(f)
    out: dict[str, Field] = {}
    for (glob, *_), fs in groups.items():
        keys = sorted({f.key for f in fs})
        if len(keys) < 3:
            out.update({join(glob, f.key): f for f in fs})
        else:
            common = os.path.commonprefix([k[::-1] for k in keys])[::-1]
            out[join(glob, "*" + common[common.find("_"):] if "_" in common else "*")] = fs[0]
    return list(out.items())


def bound(path: str) -> Field | None:
    """The field whose bounds hold for the value at key ``path`` (None: no bounds of its own)."""
    return next((f for pattern, f in bounds() if fnmatch.fnmatchcase(path, pattern)
                 and pattern.count(".") == path.count(".")), None)


def bounds_markdown() -> str:
    """docs/bad-input.md's table of the bounds."""
    rows = ["| key | range | unit | note |", "|---|---|---|---|"]
    for pattern, f in bounds():
        lo = "" if f.lo is None else f"{'> ' if f.strict_lo else ''}{f.lo:g} "
        hi = "" if f.hi is None else f" {f.hi:g}"
        rows.append(f"| `{pattern}` | {lo}..{hi} | {f.unit} | {f.why or f.doc} |")
    return "\n".join(rows)


def markdown() -> str:
    """docs/vehicle-file.md."""
    return "\n\n".join([_HEADER] + [s.markdown(3, heading) for heading, s in sections()]) + "\n"

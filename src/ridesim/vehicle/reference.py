"""Every key of a vehicle file, from the declared sections: the reference page
(docs/vehicle-file.md, written by tools/vehicle_file_doc.py) and docs/bad-input.md's bounds.

:func:`sections` lists (heading, Section) pairs: the vehicle file's own tables (fields.py),
the force elements' (force_elements.py) and the subsystems'. The hook for the subsystem
registries is :func:`_subsystem_sections`: until the suspension templates, tyre models, body
sources and seat models declare their sections in their registries, it builds them from the
reader's key lists; a registry that declares them replaces its part there.
"""
from __future__ import annotations

import fnmatch
import os
import re
from dataclasses import replace

from ridesim.schema import OPTIONAL, REQUIRED, Field, Section, join
from ridesim.seats import layout as seats
from ridesim.templates import TEMPLATES
from ridesim.vehicle import fields, force_elements as fe, reader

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
    sub = _subsystem_sections()
    per_template = [(f"`[{fields.hardpoints(t).path}]`, suspension = \"{name}\"", fields.hardpoints(t))
                    for name, t in TEMPLATES.items()]
    bushings = [(f"`[axles.<axle>.bushings]`, suspension = \"{name}\"", fe.bushings(name)) for name in fe.JOINTS]
    out = [("The top level", own[""])]
    out += [_entry(own["body"]), _entry(own["body.visual"])] + sub["body.flex"]
    out += [_entry(own["axles"]), _entry(own["axles.<axle>"])] + per_template + sub["axles.<axle>.masses"]
    out += [_entry(s) for s in (own["axles.<axle>.spring"], fe.DAMPER, fe.BUMP_STOP, fe.REBOUND_STOP)]
    out += sub["axles.<axle>.tyre"] + [_entry(own["axles.<axle>.targets"]), _entry(fe.BUSHING)] + bushings
    out += [_entry(own["axles.<axle>.anti_roll_bar"]), _entry(own["sensors"])] + sub["seats.<position>"]
    return out


def _entry(s: Section) -> tuple[str, Section]:
    return f"`[{s.path}]`", s


def _subsystem_sections() -> dict[str, list[tuple[str, Section]]]:
    """The subsystems' tables by key path, built from the reader's key lists (the registries'
    own sections replace them as they land)."""
    lump = Section("body.flex.lumps", "One lumped mass of the body: the four suspension mounts and one lump per "
                   "sensor are required; a sensor's lump sits at its sensor.", (
                       Field("name", "string", "the lump's name (unique; " + ", ".join(reader.LUMPS_REQUIRED) + ")"),
                       Field("mass_kg", "number", "its mass", "kg", 0.0, 5000.0, strict_lo=True),
                       Field("pos_mm", "vector", "its position (not for a sensor's lump)", "mm", default=OPTIONAL),
                   ))
    source = Field("source", "choice", "the body source", choices=reader.BODY_SOURCES, default=reader.BODY_SOURCES[0])
    zeta = Field("damping_ratio", "number", "modal damping of the body's modes", "-", 0.0, 0.5,
                 why="modal damping of the body's modes")
    lumped = Section("body.flex", "The lumped body: masses coupled so that their free-free modes are the paper's "
                     "Table 14.", (
                         source,
                         Field("target", "choice", "the column of Table 14 the modes are tuned to",
                               choices=reader.MODE_TARGETS),
                         zeta,
                         Field("lumps", "tables", "the lumped masses (absent: the paper sedan's layout)",
                               default=OPTIONAL, section=lump),
                     ))
    fe_body = Section("body.flex", "The body from your own FE modes (docs/fe-body.md).", (
        replace(source, default=REQUIRED),
        Field("modes_file", "path", "the modes: .npz, or a Nastran .op2 with grid_file"),
        Field("grid_file", "path", "the Nastran grid (.bdf/.dat) of an .op2", default=OPTIONAL),
        Field("length_unit", "choice", "the FE model's length unit", choices=reader.FE_LENGTH_UNITS, default="mm"),
        Field("modes", "integers", "the mode numbers to keep (or max_hz)", lo=1, default=OPTIONAL),
        Field("max_hz", "number", "keep the modes up to this frequency (or modes)", "Hz", 0.0, 1e4, strict_lo=True,
              default=OPTIONAL),
        replace(zeta, kind="any", default=OPTIONAL, expect="a ratio in 0..0.5, or a list of one per mode"),
        Field("node_tolerance_mm", "number", "how far a body point may lie from its FE node", "mm", 0.0, 1e4,
              strict_lo=True, default=50.0),
        Field("nodes", "any", "FE node ids of the body points, by group", default=OPTIONAL,
              expect="[body.flex.nodes.<group>] tables (groups " + ", ".join(reader.FE_NODE_GROUPS)
              + "): point name = FE node id"),
    ))
    masses = [(f"`[axles.<axle>.masses]`, suspension = \"{name}\"", Section(
        "axles.<axle>.masses", f"The unsprung parts of the {TEMPLATES[name].title} (each corner).",
        tuple(_mass(k) for k in keys))) for name, keys in reader._MASS_KEYS.items()]
    tyre_why = {"free_radius_mm": "and within 150 mm of the design radius (wheel centre above tyre_contact)",
                "stiffness_n_per_mm": "radial stiffness", "damping_ns_per_m": "radial damping",
                "width_mm": "and at least 10 mm less than the free radius (a rim fits)"}
    units = {"n_per_mm": "N/mm", "ns_per_m": "N s/m", "mm": "mm"}  # by key ending, the longest first
    tyre = Section("axles.<axle>.tyre", "The tyre of the axle (docs/tyres.md): its model, a .tir property file "
                   "and overrides of the numbers the file gives.", (
                       Field("model", "choice", "the tyre model", choices=reader.TYRE_MODELS, default="envelope"),
                       Field("property_file", "path", "an MF-Tyre/MF-Swift .tir file (beside the vehicle file, "
                             "else among ridesim's own)", default=OPTIONAL),
                       Field("tir", "any", "overrides of the .tir keys ridesim reads", default=OPTIONAL,
                             expect="[tyre.tir.<SECTION>] tables of .tir keys (docs/tyre-files.md)"),
                   ) + tuple(Field(key, "number", f"the .tir's [{sec}] {tkey} unless given here",
                                   next(u for s, u in units.items() if key.endswith("_" + s)), lo, hi,
                                   default=OPTIONAL, why=tyre_why[key])
                             for key, (sec, tkey, _, (lo, hi)) in reader._TYRE_KEYS.items()))
    seat = [(f"`[seats.<position>]`, model = \"{name}\"", Section(
        "seats.<position>", f"A seat with its occupant at one of {', '.join(seats.POSITIONS)} (docs/seats.md).",
        (Field("model", "choice", "the seat model", choices=(name,)),)
        + tuple(Field(key, "number", what, unit, lo, hi) for key, (lo, hi, unit, what) in cls.KEYS.items())))
        for name, cls in seats.MODELS.items()]
    by_source = [(f'`[body.flex]`, source = "{name}"', s) for name, s in zip(reader.BODY_SOURCES, (lumped, fe_body))]
    return {"body.flex": by_source[:1] + [(f"`[[{lump.path}]]`", lump)] + by_source[1:],
            "axles.<axle>.masses": masses, "axles.<axle>.tyre": [_entry(tyre)], "seats.<position>": seat}



def _mass(key: str) -> Field:
    f = fields.MASS_INERTIA if key.endswith("_kgm2") else fields.MASS
    part = key.removesuffix("_inertia_kgm2").removesuffix("_kg").replace("_", " ")
    return replace(f, key=key, doc=f"{f.doc.split(' of ')[0]} of the {part}")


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

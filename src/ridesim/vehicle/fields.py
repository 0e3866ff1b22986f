"""The vehicle file's own tables, each key once (schema.Section): the top level, [body], each
axle, its [spring], [targets] and [anti_roll_bar], and the [sensors].

The reader (vehicle/reader.py) reads through these sections and the exporter writes through
them; vehicle/reference.py lists them, with the force elements' (force_elements.py) and the
subsystems' (suspension templates, tyre models, body sources, seats), for docs/vehicle-file.md
and docs/bad-input.md's table of bounds. Units are in the key names.
"""
from __future__ import annotations

from dataclasses import replace

from ridesim.schema import OPTIONAL, Field, Section
from ridesim.templates import TEMPLATES, Template
from ridesim.vehicle import force_elements as fe

SENSOR_NAMES = ("driver", "floor", "steering", "vip", "passenger")
AXLES = ("front", "rear")
FRAME_MM = 20000.0  # each coordinate within a 20 m vehicle frame
MAX_TARGET_POINTS = 1000
#: Functional requirement (SDF) -> its [targets] key.
TARGET_KEYS = {"toe": "toe_deg", "camber": "camber_deg", "wheelbase_change": "wheelbase_change_mm",
               "kingpin_offset": "kingpin_offset_mm", "caster": "caster_deg"}


def _point(key: str, doc: str, why: str = "each coordinate") -> Field:
    return Field(key, "vector", doc, "mm", -FRAME_MM, FRAME_MM, why=why)


VISUAL = Section("body.visual", "The body's look in a video only (`ridesim render`): your own mesh instead of "
                 "the drawn shell.", (
                     Field("mesh", "path", "the body's mesh in the vehicle frame (STL, OBJ, glTF/GLB or PLY)",
                           expect="a mesh file name (STL, OBJ, glTF/GLB or PLY, relative to the vehicle file)"),
                     Field("units", "choice", "the unit of the mesh's coordinates", choices=("mm", "m"),
                           default="mm"),
                 ))

BODY = Section("body", "The sprung body as a whole (occupants and seats included): its rigid-body data and "
               "how it flexes.", (
                   Field("mass_kg", "number", "sprung mass", "kg", 50.0, 50000.0,
                         why="a body from a small car to a heavy truck"),
                   _point("cg_mm", "centre of gravity (vehicle frame)", "each coordinate, within a 20 m vehicle frame"),
                   Field("inertia_kgm2", "inertia", "principal inertias about the CG (roll, pitch, yaw)", "kg m^2",
                         1.0, 1e6, why="each principal inertia; the three obey the triangle inequality"),
                   Field("flex", "any", "how the body flexes: lumped masses tuned to the paper's Table 14, or your "
                         "FE modes (docs/fe-body.md)", expect="a [body.flex] table"),
                   Field("visual", "table", "your own body mesh for videos", default=OPTIONAL, section=VISUAL),
               ))

SPRING = Section("axles.<axle>.spring", "The coil spring and linear damper on the template's spring line. The "
                 "preload at design is preload_n, follows from free_length_mm, or (neither given) is solved so "
                 "that the wheel sits at zero stroke; a force table fixes rate and preload itself.", (
                     Field("rate_n_per_mm", "number", "spring rate (or force_table_n)", "N/mm", 1.0, 1000.0,
                           default=OPTIONAL, why="a road-vehicle coil spring"),
                     Field("damping_ns_per_m", "number", "linear damping (or a [damper] force table)", "N s/m",
                           0.0, 1e5, default=OPTIONAL, why="a damper, linear"),
                     Field("preload_n", "number", "spring force at design", "N", 0.0, 1e5, default=OPTIONAL,
                           why="spring force at design"),
                     Field("free_length_mm", "number", "free length: preload = rate x (free length - installed "
                           "length)", "mm", 1.0, 5000.0, default=OPTIONAL, why=">= the installed length"),
                     Field("force_table_n", "any", "force against the spring's length between the spring points, "
                           "compression positive (docs/force-elements.md)", default=OPTIONAL,
                           expect="[[length_mm, force_n], ...]: lengths increasing, forces decreasing, covering "
                           "the installed length"),
                 ))

ANTI_ROLL_BAR = Section("axles.<axle>.anti_roll_bar", "A torsion bar across the axle, its axis along Y on the "
                        "body; right corner points (the left mirrors them), the drop link an SS link.", (
                            Field("rate_nm_per_deg", "number", "torque per degree of twist between the two lever "
                                  "arms", "N m/deg", 0.0, 1e5, why="a road-vehicle bar"),
                            Field("attach", "choice", "where the drop link's lower end sits",
                                  expect="'carrier' or an SR arm of the template (e.g. 'lower_arm')"),
                            _point("pivot_mm", "on the bar axis, where the lever leaves it"),
                            _point("link_upper_mm", "the lever end (drop link top), >= 10 mm from the bar axis"),
                            _point("link_lower_mm", "the drop link's lower end, on attach"),
                        ))

_TRAVEL = Field("travel_mm", "numbers", "wheel strokes at which the curves are given (linear in between)", "mm",
                -500.0, 500.0, why=f"2..{MAX_TARGET_POINTS} strictly increasing strokes")
_CURVE = {"deg": (90.0, "deg"), "mm": (1000.0, "mm")}  # a target curve's bound by its unit


def _target(fr: str) -> Field:
    key = TARGET_KEYS[fr]
    hi, unit = _CURVE[key.rsplit("_", 1)[1]]
    return Field(key, "numbers", f"desired {fr.replace('_', ' ')} at each stroke", unit, -hi, hi,
                 why="a desired curve, not identically zero")


TARGETS = Section("axles.<axle>.targets", "The desired curves of the performance index (Eq. 5): one per "
                  "functional requirement of the axle (all five on a steered front axle, else toe, camber and "
                  "wheelbase change), each as long as travel_mm.",
                  (_TRAVEL,) + tuple(_target(fr) for fr in TARGET_KEYS))


def targets(frs: tuple[str, ...]) -> Section:
    """[targets] of an axle whose functional requirements are ``frs``: each one required."""
    return replace(TARGETS, fields=(_TRAVEL,) + tuple(TARGETS.field(TARGET_KEYS[fr]) for fr in frs))


def hardpoints(tpl: Template) -> Section:
    """[hardpoints] of template ``tpl``: its points, then tyre_contact, each required."""
    return Section("axles.<axle>.hardpoints", f"The right corner's points of the {tpl.title} (mm, vehicle "
                   "frame, y > 0); the left corner mirrors them.",
                   tuple(_point(h.name, f"the {h.label} point") for h in tpl.hardpoints)
                   + (_point("tyre_contact", "the tyre's contact point at design, >= 100 mm below the wheel "
                             "centre"),))


#: A [masses] key of a template: a part's mass or principal inertias (used until the templates
#: declare their own [masses] sections).
MASS = Field("<part>_kg", "number", "mass of an unsprung part", "kg", 0.1, 1000.0, why="an unsprung part")
MASS_INERTIA = Field("<part>_inertia_kgm2", "inertia", "principal inertias of an unsprung part about its CG",
                     "kg m^2", 1e-4, 1000.0, why="each principal inertia; triangle inequality")

AXLE = Section("axles.<axle>", "One axle (front or rear): its suspension type, the right corner's geometry and "
               "its parts; the left corner mirrors the right.", (
                   Field("suspension", "choice", "the suspension type (its template)", choices=TEMPLATES.names()),
                   Field("hardpoints", "any", "the right corner's points, named per template",
                         expect="an [axles.<axle>.hardpoints] table"),
                   Field("static_toe_deg", "number", "static toe (docs/conventions.md)", "deg", -10.0, 10.0,
                         default=0.0, why="static alignment"),
                   Field("static_camber_deg", "number", "static camber (docs/conventions.md)", "deg", -10.0, 10.0,
                         default=0.0, why="static alignment"),
                   Field("dp_set", "choice", "design parameters: the paper's set or every hardpoint coordinate",
                         choices=("paper", "all"), default="paper"),
                   Field("masses", "any", "the unsprung parts' masses and inertias, named per template",
                         expect="an [axles.<axle>.masses] table"),
                   Field("spring", "table", "the spring and the linear damper", section=SPRING),
                   Field("damper", "table", "a damper force table instead of the linear damping",
                         default=OPTIONAL, section=fe.DAMPER),
                   Field("tyre", "any", "the tyre: its model and data", expect="an [axles.<axle>.tyre] table"),
                   Field("targets", "any", "the desired curves of the performance index",
                         expect="an [axles.<axle>.targets] table"),
                   Field("bump_stop", "table", "a bump stop", default=OPTIONAL, section=fe.BUMP_STOP),
                   Field("rebound_stop", "table", "a rebound stop", default=OPTIONAL, section=fe.REBOUND_STOP),
                   Field("bushings", "any", "bushings of body-side joints (absent: rigid)", default=OPTIONAL,
                         expect="an [axles.<axle>.bushings] table"),
                   Field("anti_roll_bar", "any", "an anti-roll bar", default=OPTIONAL,
                         expect="an [axles.<axle>.anti_roll_bar] table"),
               ))

AXLES_SECTION = Section("axles", "The two axles.", tuple(
    Field(pos, "table", f"the {pos} axle", section=AXLE) for pos in AXLES))

_SENSOR_DOCS = {"driver": "driver's seat", "floor": "floor at the driver's heel point", "steering": "steering "
                "wheel centre", "vip": "rear (VIP) seat", "passenger": "front passenger's seat"}
SENSORS = Section("sensors", "Where ride comfort is measured (vehicle frame): each a body lump of the lumped "
                  "body, a node group of an FE body.",
                  tuple(_point(f"{s}_mm", _SENSOR_DOCS[s]) for s in SENSOR_NAMES))

VEHICLE = Section("", "The top level of a vehicle file.", (
    Field("name", "string", "the vehicle's name, in reports and file names"),
    Field("body", "table", "the sprung body", section=BODY),
    Field("axles", "table", "the front and rear axles", section=AXLES_SECTION),
    Field("sensors", "table", "the measuring points", section=SENSORS),
    Field("seats", "any", "seats with occupants, per position (docs/seats.md)", default=OPTIONAL,
          expect="a [seats.<position>] table per seat"),
    Field("powertrain", "any", "the engine and gearbox on its mounts (docs/powertrain.md)", default=OPTIONAL,
          expect="a [powertrain] table"),
))

#: The sections declared here, in the reference page's order (per-template ones by template).
SECTIONS: tuple[Section, ...] = (VEHICLE, BODY, VISUAL, AXLES_SECTION, AXLE, SPRING, TARGETS, ANTI_ROLL_BAR,
                                 SENSORS)

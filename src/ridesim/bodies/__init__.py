"""Body sources: what the vehicle file's ``[body.flex] source`` names.

``lumps`` (the default): lumped masses on a rigid core, coupled so that the body's free-free
modes are the paper's Table 14 (lumped.py); ``fe``: the user's own FE modes (fe.py). Each is
one object (base.BodySource) that owns its keys, its rigid properties, its part of the MJCF and
its modes; the vehicle reader, the builder, the statics and the CLI ask ``BODIES`` and never
branch on the name. A new body source is its own module plus its name in ``BODIES``' list.
"""
from __future__ import annotations

from typing import TYPE_CHECKING, Any

from ridesim.bodies.base import BodySource, Models, ModesTable, Part
from ridesim.registry import Registry

if TYPE_CHECKING:
    from ridesim import schema
    from ridesim.vehicle.reader import Vehicle

__all__ = ["BODIES", "DEFAULT", "BodySource", "Models", "ModesTable", "Part", "check", "of", "read"]

#: Body source name (the vehicle file's ``[body.flex] source``) -> its object.
BODIES: Registry[BodySource] = Registry.of_modules("body source", __name__, ("lumped", "fe"), "SOURCE")
DEFAULT = "lumps"  # a [body.flex] without ``source``


def of(vehicle: Vehicle) -> BodySource:
    """The body source of a vehicle."""
    return BODIES.get(vehicle.body.flex.source)


def read(rd: schema.Reader, d: Any, sensors: tuple[str, ...], path: str = "body.flex") -> Any:
    """``[body.flex]`` read by the source it names (``source``, default DEFAULT) into that source's settings."""
    if not isinstance(d, dict):
        raise rd.fail(path, d, "a table")
    name = rd.choice(d, "source", path, tuple(BODIES.names())) if "source" in d else DEFAULT
    return BODIES.get(name).read(rd, d, path, sensors)


def check(rd: schema.Reader, vehicle: Vehicle) -> None:
    """What the body asks of the rest of the vehicle file: seats only on a body that carries them."""
    if vehicle.seats and not of(vehicle).carries_seats:
        carriers = " or ".join(f'"{b.name}"' for b in BODIES.values() if b.carries_seats)
        raise rd.error(f"{rd.origin}: seats: a seat stands on a body lump; expected body.flex.source = {carriers}")

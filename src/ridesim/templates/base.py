"""The template data types: hardpoints, composite joints, the unsprung masses and the template
that holds them. What a template says drives the kinematics, the DP list, the vehicle file's
``masses`` and ``bushings`` keys and the MJCF corner (the builder reads the joints: a body per
SR arm, a tendon per SS link, the strut of an SC joint)."""
from __future__ import annotations

from dataclasses import dataclass, field
from typing import Any, Literal

from ridesim import schema

Attach = str  # "carrier", "body", or the name of an SR joint whose arm carries the point


@dataclass(frozen=True)
class Hardpoint:
    """One named point of the right corner; ``attach`` says which body carries it: the
    wheel carrier, the body, or the arm of the SR joint of that name (it turns about the
    arm's bush axis)."""

    name: str
    label: str
    attach: Attach
    design_parameter: bool = True  # counts in the DP list (x, y, z each)


@dataclass(frozen=True)
class Joint:
    """A composite joint of paper Table 2 between the wheel carrier and the body.

    kind "SS": link with a ball at each end; points = (carrier point, body point); 1 equation.
    kind "SR": arm, ball on the carrier, revolute bush axis on the body;
               points = (ball, bush front, bush rear); 2 equations.
    kind "SC": strut, the carrier's strut axis slides through the body's top mount
               (spherical-cylindrical / cylindrical-universal); points = (strut lower
               point on the carrier, top mount on the body); 2 equations.
    """

    name: str
    label: str
    kind: Literal["SS", "SR", "SC"]
    points: tuple[str, ...]

    @property
    def equations(self) -> int:
        return {"SS": 1, "SR": 2, "SC": 2}[self.kind]


@dataclass(frozen=True)
class NewDP:
    """One of the paper's new DPs (Tables 10, 11): base DP numbers moved together, the FR
    (1-based) it is paired with in Eqs. 7 and 8, and words for the report."""

    name: str
    members: tuple[int, ...]
    fr: int
    definition: str


@dataclass(frozen=True)
class Part:
    """One unsprung part: mass (kg) and principal inertias about its CG (kg m^2)."""

    kg: float
    inertia_kgm2: tuple[float, float, float]


@dataclass(frozen=True)
class Masses:
    """One corner's unsprung masses (an axle's ``masses`` table): the wheel carrier, the wheel
    with its tyre and, by SR joint name, each arm (kg; principal inertias about the CG, kg m^2)."""

    carrier_kg: float
    wheel_kg: float
    carrier_inertia_kgm2: tuple[float, float, float]
    wheel_inertia_kgm2: tuple[float, float, float]
    arms: dict[str, Part] = field(default_factory=dict)

    @property
    def unsprung_kg(self) -> float:
        """Carrier, wheel and arms (kg), summed in that order."""
        total = self.carrier_kg + self.wheel_kg
        for arm in self.arms.values():
            total += arm.kg
        return total

    def to_dict(self) -> dict[str, Any]:
        """The ``masses`` table in the vehicle file's layout."""
        out: dict[str, Any] = {"carrier_kg": self.carrier_kg, "wheel_kg": self.wheel_kg}
        out.update({f"{n}_kg": a.kg for n, a in self.arms.items()})
        out.update({"carrier_inertia_kgm2": list(self.carrier_inertia_kgm2),
                    "wheel_inertia_kgm2": list(self.wheel_inertia_kgm2)})
        out.update({f"{n}_inertia_kgm2": list(a.inertia_kgm2) for n, a in self.arms.items()})
        return out


@dataclass(frozen=True)
class Template:
    """A suspension type: its hardpoints, joints and the derived-quantity definitions.

    ``paper_groups`` / ``paper_order``: the paper's new DPs (Tables 10, 11) and design order
    (Table 12, FR numbers) for this type; empty where the paper gives none."""

    name: str
    title: str
    hardpoints: tuple[Hardpoint, ...]
    joints: tuple[Joint, ...]
    spring_points: tuple[str, str]  # (wheel side: carrier or arm, body side) of the spring/damper line
    steering_axis: tuple[str, str] | None  # (lower, upper) points, or None: no steer axis
    paper_dp_points: int  # how many leading hardpoints make the paper's DP set
    paper_groups: tuple[NewDP, ...] = ()
    paper_order: tuple[int, ...] = ()

    def __post_init__(self) -> None:
        names = [h.name for h in self.hardpoints]
        if len(set(names)) != len(names):
            raise ValueError(f"template {self.name}: duplicate hardpoint names")
        for j in self.joints:
            for p in j.points:
                if p not in names:
                    raise ValueError(f"template {self.name}: joint {j.name} names unknown point {p}")
        arms = {j.name for j in self.joints if j.kind == "SR"}
        for h in self.hardpoints:
            if h.attach not in ("carrier", "body") and h.attach not in arms:
                raise ValueError(f"template {self.name}: point {h.name} is attached to {h.attach!r}, "
                                 "not the carrier, the body or an SR arm")
        if sum(j.equations for j in self.joints) != 5:
            raise ValueError(f"template {self.name}: the joints must give 5 equations (one free stroke)")
        if sum(j.kind == "SC" for j in self.joints) > 1:
            raise ValueError(f"template {self.name}: at most one strut (SC joint)")
        for p in self.spring_points:
            if p not in names:
                raise ValueError(f"template {self.name}: spring point {p} is not a hardpoint")
        wheel_side, body_side = (self.hardpoint(p).attach for p in self.spring_points)
        if not self.spring_on_strut and (wheel_side == "body" or body_side != "body"):
            raise ValueError(f"template {self.name}: the spring must run from the carrier or an arm to the body")

    @property
    def arms(self) -> tuple[Joint, ...]:
        """The SR joints: each an arm on a hinge along its bush axis (its own body and masses)."""
        return tuple(j for j in self.joints if j.kind == "SR")

    @property
    def links(self) -> tuple[Joint, ...]:
        """The SS joints: each a ball-ended link held at its length."""
        return tuple(j for j in self.joints if j.kind == "SS")

    @property
    def strut(self) -> Joint | None:
        """The SC joint (the carrier slides along its axis through the top mount), if any."""
        return next((j for j in self.joints if j.kind == "SC"), None)

    @property
    def spring_on_strut(self) -> bool:
        """The spring and damper act along the strut (on its slide), not as a separate line."""
        return self.strut is not None and tuple(self.spring_points) == self.strut.points

    @property
    def bushing_joints(self) -> dict[str, str]:
        """Body-side joints that may take a bushing (the vehicle file's ``bushings`` keys) -> kind:
        "arm" (an SR arm's pivot: 3 translations + the conical rotation), "mount" (the strut's top
        mount, named by its point: 3 translations), "link" (an SS link: along the link only)."""
        out = {j.name: "arm" for j in self.arms}
        if self.strut is not None:
            out[self.strut.points[1]] = "mount"
        out.update({j.name: "link" for j in self.links})
        return out

    @property
    def masses_section(self) -> schema.Section:
        """The axle's ``masses`` table: carrier, wheel and one mass per SR arm, then their
        principal inertias (bounds: the vehicle reader's, ``axles.*.masses.*``)."""
        parts = [("carrier", "wheel carrier (knuckle, upright)"), ("wheel", "wheel with its tyre")]
        parts += [(j.name, j.label) for j in self.arms]
        return schema.Section("axles.<axle>.masses", f"Unsprung masses of one {self.title} corner.", tuple(
            [schema.Field(f"{n}_kg", "number", f"{what}: mass", "kg") for n, what in parts]
            + [schema.Field(f"{n}_inertia_kgm2", "inertia", f"{what}: principal inertias about its CG", "kg m^2")
               for n, what in parts]))

    def read_masses(self, rd: schema.Reader, d: Any, path: str) -> Masses:
        """The ``masses`` table at ``path`` (errors name the file and key)."""
        v = self.masses_section.read(rd, d, path)
        return Masses(v["carrier_kg"], v["wheel_kg"], v["carrier_inertia_kgm2"], v["wheel_inertia_kgm2"],
                      {j.name: Part(v[f"{j.name}_kg"], v[f"{j.name}_inertia_kgm2"]) for j in self.arms})

    @property
    def names(self) -> tuple[str, ...]:
        return tuple(h.name for h in self.hardpoints)

    def hardpoint(self, name: str) -> Hardpoint:
        for h in self.hardpoints:
            if h.name == name:
                return h
        raise KeyError(name)

    def dp_points(self, dp_set: str = "paper") -> tuple[str, ...]:
        """Hardpoints whose x, y, z are DPs: 'paper' (Tables 5/6 as the paper counts) or 'all'."""
        dps = [h.name for h in self.hardpoints if h.design_parameter]
        if dp_set == "paper":
            return tuple(dps[: self.paper_dp_points])
        if dp_set == "all":
            return tuple(dps)
        raise ValueError(f"dp set must be 'paper' or 'all', not {dp_set!r}")

    def dp_list(self, dp_set: str = "paper") -> list[tuple[int, str, int]]:
        """[(DP number from 1, hardpoint name, coordinate index 0..2), ...], hardpoint-major."""
        out = []
        for i, name in enumerate(self.dp_points(dp_set)):
            for c in range(3):
                out.append((3 * i + c + 1, name, c))
        return out


def dp_label(name: str, coord: int) -> str:
    return f"{name}.{'xyz'[coord]}"

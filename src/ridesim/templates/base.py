"""The template data types: hardpoints, composite joints and the template that holds them."""
from __future__ import annotations

from dataclasses import dataclass
from typing import Literal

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
class Template:
    """A suspension type: its hardpoints, joints and the derived-quantity definitions."""

    name: str
    title: str
    hardpoints: tuple[Hardpoint, ...]
    joints: tuple[Joint, ...]
    spring_points: tuple[str, str]  # (wheel side: carrier or arm, body side) of the spring/damper line
    steering_axis: tuple[str, str] | None  # (lower, upper) points, or None: no steer axis
    paper_dp_points: int  # how many leading hardpoints make the paper's DP set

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

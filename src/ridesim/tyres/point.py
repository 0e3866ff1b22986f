"""``model = "point"``: the radial spring (radial.py) on the raw road height under the contact
point, for comparison (a rigid point contact does not envelope a cleat)."""
from __future__ import annotations

from collections.abc import Callable
from dataclasses import dataclass

from ridesim.tyres.base import Tyre
from ridesim.tyres.cams import PointFollower
from ridesim.tyres.radial import RadialSpring


@dataclass(frozen=True)
class Point(RadialSpring):
    def enveloping(self, tyre: Tyre, load: Callable[[], float]) -> PointFollower:
        return PointFollower()


TYRE = Point("point", "the raw road on the radial spring")

"""``model = "envelope"``: the radial spring (radial.py) on the road's effective height and slope
from tandem circular cams of the tyre's free radius (cams.py): a 10 mm cleat is enveloped."""
from __future__ import annotations

from collections.abc import Callable
from dataclasses import dataclass

from ridesim.tyres.base import Tyre
from ridesim.tyres.cams import TandemCamParams
from ridesim.tyres.radial import RadialSpring


@dataclass(frozen=True)
class Envelope(RadialSpring):
    def enveloping(self, tyre: Tyre, load: Callable[[], float]) -> TandemCamParams:
        """Circles of the free radius, 0.32 radius apart (TandemCamParams' defaults)."""
        return TandemCamParams(radius=tyre.free_radius_m)


TYRE = Envelope("envelope", "tandem cams on a radial spring")

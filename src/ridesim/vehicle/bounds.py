"""The bounds of a ride run: speed, duration, settling time, timestep and the run's size.

The bounds of every number a vehicle file holds are declared with its key
(vehicle/fields.py and the subsystems' sections; docs/bad-input.md lists them).
"""
from __future__ import annotations

#: A ride run (inclusive): speed km/h, duration and settling time s, timestep s.
RUN = {"speed_kph": (1.0, 250.0), "duration_s": (0.1, 120.0), "settle_s": (0.0, 10.0), "timestep_s": (1e-5, 0.005)}
MAX_RUN_STEPS = 600_000  # e.g. 120 s at 0.2 ms: under 1 GiB of records; refused before anything is allocated
MIN_WINDOW_S = 0.04  # the metrics window must hold one RMSI interval (Eq. 10, dT = 0.04 s)

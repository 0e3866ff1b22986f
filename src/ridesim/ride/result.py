"""The result of a ride run: its time histories and the metrics taken from them.

:class:`RunResult` is ``ridesim.Run``: what a run returns (:func:`ridesim.simulate`,
``ridesim.ride.run.postprocess``), what ``ridesim simulate -o`` saves (:meth:`RunResult.save`:
the saved-run arrays of docs/conventions.md) and what :func:`ridesim.load_run` reads back
(:meth:`RunResult.from_arrays`). It needs numpy only, not MuJoCo.
"""
from __future__ import annotations

import json
from dataclasses import dataclass, field
from pathlib import Path
from typing import TYPE_CHECKING, Any

import numpy as np

from ridesim.errors import UserError
from ridesim.files import atomic_path

if TYPE_CHECKING:  # pragma: no cover
    import pandas

AXES = {"x": 0, "y": 1, "z": 2}
SEAT_PREFIX = "seat_"  # acc keys of the seat surfaces (ridesim.seats): seat_<position>
# saved-run array prefix -> the RunResult field (name -> array) it holds, in the file's order
SAVED = (("acc_", "acc"), ("acc_wheel_", "wheel_acc"), ("tyre_load_", "tyre_load_n"), ("stroke_", "stroke_mm"),
         ("fx_", "fx_n"), ("omega_", "omega"))
REQUIRED = ("t", "window")


def _plain(value):
    """A numpy scalar of a run's settings (np.int64(40) km/h) as the Python number JSON writes."""
    if isinstance(value, np.generic):
        return value.item()
    raise TypeError(f"{type(value).__name__} is not a setting a saved run can record")


class Accelerations(dict):
    """Accelerations by position (``driver`` ..., ``seat_<position>``): (N, 3) arrays in m/s^2,
    chassis axes, gravity removed; called, one column of one position."""

    def __call__(self, position: str, axis: str = "z") -> np.ndarray:
        """One acceleration column.

        Parameters
        ----------
        position : str
            A position (``"driver"``, ``"floor"``, ``"steering"``, ``"vip"``, ``"passenger"``)
            or a seat surface (``"seat_driver"`` ...).
        axis : str
            ``"x"`` (rearward), ``"y"`` (right) or ``"z"`` (up).

        Returns
        -------
        numpy.ndarray
            The acceleration (m/s^2) at each sample, shape (N,).
        """
        return self[position][:, AXES[axis]]


@dataclass(eq=False)
class RunResult:
    """One ride run: its time histories (SI) and the metrics taken from them.

    Attributes
    ----------
    spec : dict
        The run's settings as the saved run's ``spec_json`` records them (road, speed_kph,
        duration_s, settle_s, tyre, timestep_s: the step it ran at, window_s, window_road_m).
    t : numpy.ndarray
        Time of each sample (s), shape (N,).
    acc : Accelerations
        Per position, (N, 3) accelerations (m/s^2, chassis axes, gravity removed);
        ``acc("vip", "z")`` is one column.
    window : tuple of float
        Start and end (s) of the window the metrics are taken over.
    wheel_acc, tyre_load_n, stroke_mm, fx_n, omega : dict
        Per corner (fl, fr, rl, rr): wheel-centre acceleration (N x 3, m/s^2), vertical tyre
        load (N), suspension stroke (mm, + bump), longitudinal tyre force (N, + forward), rim
        spin (rad/s, + rolling forward).
    max_link_violation_m : float
        Worst linkage closure error of the run (m); NaN for a run read from a file (not saved).
    """

    spec: dict[str, Any]
    t: np.ndarray
    acc: Accelerations
    window: tuple[float, float]
    wheel_acc: dict[str, np.ndarray] = field(default_factory=dict)
    tyre_load_n: dict[str, np.ndarray] = field(default_factory=dict)
    stroke_mm: dict[str, np.ndarray] = field(default_factory=dict)
    max_link_violation_m: float = 0.0
    fx_n: dict[str, np.ndarray] = field(default_factory=dict)
    omega: dict[str, np.ndarray] = field(default_factory=dict)

    def __post_init__(self):
        self.spec = json.loads(json.dumps(self.spec, default=_plain))  # as spec_json records it (tuples as lists)
        self.acc = Accelerations(self.acc)
        self.window = (float(self.window[0]), float(self.window[1]))

    def __repr__(self) -> str:
        s = self.spec
        return (f"<ridesim.Run {s.get('road', '?')!r} at {s.get('speed_kph', '?')} km/h, "
                f"{self.t.size} samples to {self.t[-1]:g} s>")

    @property
    def positions(self) -> tuple[str, ...]:
        """The measuring positions (driver, floor, steering, vip, passenger), seat surfaces left out."""
        return tuple(p for p in self.acc if not p.startswith(SEAT_PREFIX))

    # --- metrics ---------------------------------------------------------------------------
    def rmsi_mean(self, axis: str = "z") -> dict[str, float]:
        """Mean impulsive RMS (Eq. 10, dT = 0.04 s) over the window, per position.

        Parameters
        ----------
        axis : str
            The chassis axis: ``"z"`` (vertical, the paper's), ``"x"`` or ``"y"``.

        Returns
        -------
        dict
            Position -> mean RMSI (m/s^2).
        """
        from ridesim.ride import metrics

        return {p: float(metrics.rmsi_mean(self.t, self.acc(p, axis), window=self.window)) for p in self.positions}

    def rmsi_means(self, axis: int = 2) -> dict[str, float]:
        """:meth:`rmsi_mean` with the axis as a column index.

        Parameters
        ----------
        axis : int
            0 (x), 1 (y) or 2 (z).

        Returns
        -------
        dict
            Position -> mean RMSI (m/s^2).
        """
        return self.rmsi_mean("xyz"[axis])

    def comfort(self, weighting: str = "Wk") -> dict[str, dict]:
        """ISO 2631-1 summary of the vertical acceleration per position.

        Parameters
        ----------
        weighting : str
            Frequency weighting (``"Wk"``, ``"Wd"``, ...: ``ridesim.ride.metrics.WEIGHTING_NAMES``).

        Returns
        -------
        dict
            Position -> {rmsi_mean, a_w, vdv, mtvv, crest_factor, label} (m/s^2; VDV m/s^1.75).
        """
        from ridesim.ride import metrics

        return {p: metrics.summary(self.t, self.acc(p), weighting, window=self.window) for p in self.positions}

    def seats(self) -> dict[str, dict[str, float]]:
        """Per seat (ridesim.seats; empty without): a_w (Wk, m/s^2) on the seat surface and on the floor
        beneath it, SEAT = 100 a_w_seat / a_w_floor (%, ISO 10326-1), the seat surface's mean RMSI and VDV.

        Returns
        -------
        dict
            Position -> {a_w_seat, a_w_floor, seat_pct, rmsi_mean_seat, vdv_seat}.
        """
        return self._seats({})

    def _seats(self, floors: dict[str, dict]) -> dict[str, dict[str, float]]:
        """:meth:`seats`, with the floor positions' Wk summaries that ``floors`` already holds."""
        from ridesim.ride import metrics

        out = {}
        for key in self.acc:
            if key.startswith(SEAT_PREFIX):
                pos = key.removeprefix(SEAT_PREFIX)
                seat = metrics.summary(self.t, self.acc(key), "Wk", window=self.window)
                floor = floors.get(pos) or metrics.summary(self.t, self.acc(pos), "Wk", window=self.window)
                out[pos] = {"a_w_seat": seat["a_w"], "a_w_floor": floor["a_w"],
                            "seat_pct": 100.0 * seat["a_w"] / floor["a_w"] if floor["a_w"] > 0 else float("nan"),
                            "rmsi_mean_seat": seat["rmsi_mean"], "vdv_seat": seat["vdv"]}
        return out

    def metrics(self) -> dict[str, Any]:
        """The figures of ``ridesim simulate --json``.

        Returns
        -------
        dict
            ``rmsi_mean`` and ``rmsi_mean_x`` (position -> m/s^2), ``iso2631_wk`` (position ->
            a_w, vdv, mtvv), ``window_s`` ([start, end] s), ``units``, and ``seat``
            (:meth:`seats`) for a car with seats.
        """
        iso = self.comfort()
        seats = self._seats(iso)  # the floor beneath each seat: its position's summary, once
        return {"rmsi_mean": {p: float(iso[p]["rmsi_mean"]) for p in iso}, "rmsi_mean_x": self.rmsi_mean("x"),
                "iso2631_wk": {p: {k: iso[p][k] for k in ("a_w", "vdv", "mtvv")} for p in iso},
                "window_s": list(self.window), "units": "m/s^2", **({"seat": seats} if seats else {})}

    # --- the saved run ---------------------------------------------------------------------
    @property
    def arrays(self) -> dict[str, np.ndarray]:
        """The saved-run arrays (docs/conventions.md): ``t``, ``window``, ``acc_<position>``,
        per corner ``acc_wheel_<c>``, ``tyre_load_<c>``, ``stroke_<c>``, ``fx_<c>``, ``omega_<c>``,
        and ``spec_json``."""
        out = {"t": self.t, "window": np.array(self.window)}
        for prefix, name in SAVED:
            out.update({prefix + k: a for k, a in getattr(self, name).items()})
        out["spec_json"] = np.array(json.dumps(self.spec))
        return out

    @classmethod
    def from_arrays(cls, arrays: dict[str, np.ndarray], origin: str = "saved run") -> "RunResult":
        """A run from its saved-run arrays (what :attr:`arrays` gives and :meth:`save` writes).

        Parameters
        ----------
        arrays : dict
            Name -> array, as ``numpy.load`` reads a saved run.
        origin : str
            What the arrays came from (a file name), for the error message.

        Returns
        -------
        RunResult
            The run; ``max_link_violation_m`` is NaN (a saved run does not hold it).

        Raises
        ------
        UserError
            An array of the layout is missing, or one is not of it.
        """
        missing = [k for k in REQUIRED if k not in arrays]
        if missing:
            raise UserError(f"{origin}: not a ridesim saved run: missing {', '.join(missing)}")
        fields: dict[str, dict] = {name: {} for _, name in SAVED}
        for key, a in arrays.items():
            if key in REQUIRED or key == "spec_json":
                continue
            prefix = max((p for p, _ in SAVED if key.startswith(p)), key=len, default=None)
            if prefix is None:
                raise UserError(f"{origin}: not a ridesim saved run: unknown array {key!r}")
            fields[dict(SAVED)[prefix]][key.removeprefix(prefix)] = a
        try:
            spec = json.loads(str(arrays["spec_json"])) if "spec_json" in arrays else {}
        except ValueError as err:
            raise UserError(f"{origin}: spec_json: found no JSON object ({err}); expected the run's settings as "
                            "ridesim saves them") from None
        return cls(spec, arrays["t"], window=tuple(arrays["window"]), max_link_violation_m=float("nan"), **fields)

    def save(self, path: str | Path) -> Path:
        """Write the run as ``.npz`` (atomically), readable by :func:`ridesim.load_run` and numpy.

        Parameters
        ----------
        path : str or Path
            The file (``.npz``).

        Returns
        -------
        Path
            ``path``.
        """
        with atomic_path(path, suffix=".npz") as tmp:
            with open(tmp, "wb") as fh:
                np.savez(fh, **self.arrays)
        return Path(path)

    def to_dataframe(self) -> "pandas.DataFrame":
        """Every time history as a column.

        Returns
        -------
        pandas.DataFrame
            Indexed by ``t_s``; a column per saved-run array of one value per sample, N x 3
            arrays as ``<name>_x``, ``<name>_y``, ``<name>_z``.
        """
        import pandas as pd

        n = self.t.size
        cols: dict[str, np.ndarray] = {}
        for name, a in self.arrays.items():
            if name == "t" or a.ndim == 0 or a.shape[0] != n:
                continue
            if a.ndim == 1:
                cols[name] = a
            elif a.ndim == 2 and a.shape[1] == 3:
                cols.update({f"{name}_{ax}": a[:, i] for ax, i in AXES.items()})
            else:
                cols.update({f"{name}_{i}": a[:, i] for i in range(a.shape[1])})
        return pd.DataFrame(cols, index=pd.Index(self.t, name="t_s"))

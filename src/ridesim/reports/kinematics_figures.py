"""Tables, CSV, JSON and figures of SDF curves (what `ridesim kinematics` writes)."""
from __future__ import annotations

import csv
import io

import numpy as np

from ridesim import files
from ridesim.kinematics.sdf import EXTRA_NAMES, EXTRA_UNITS, SDF_NAMES, SDF_UNITS

COLUMNS = SDF_NAMES + EXTRA_NAMES + ("wheel_rate",)
UNITS = {**SDF_UNITS, **EXTRA_UNITS, "wheel_rate": "n_per_mm"}
TITLES = {
    "toe": "toe (+ in)", "camber": "camber (+ top out)", "wheelbase_change": "wheelbase change",
    "kingpin_offset": "kingpin offset (scrub)", "caster": "caster", "kingpin_inclination": "kingpin inclination",
    "mechanical_trail": "mechanical trail", "track_change": "track change (both wheels)",
    "spring_length": "spring/damper length", "motion_ratio": "motion ratio (-dL/ds)",
    "roll_centre_height": "roll-centre height above contact",
    "wheel_rate": "wheel rate (spring + stops) x MR^2",
}


def _col(name: str) -> str:
    u = UNITS[name]
    return f"{name}_{u}" if u != "-" else name


def _value(x: float):
    return float(x) if np.isfinite(x) else None


def as_json(axle: str, curves: dict[str, np.ndarray]) -> dict:
    """the output contract of docs/conventions.md layout: {"axle", "curves": [{"travel_mm", "toe_deg", ...}]}."""
    rows = []
    for i, s in enumerate(curves["travel"]):
        row = {"travel_mm": float(s)}
        row.update({_col(n): _value(curves[n][i]) for n in COLUMNS})
        rows.append(row)
    return {"axle": axle, "curves": rows}


def write_csv(path, results: dict[str, dict[str, np.ndarray]]) -> None:
    buf = io.StringIO()
    w = csv.writer(buf)
    w.writerow(["axle", "travel_mm"] + [_col(n) for n in COLUMNS])
    for axle, c in results.items():
        for i, s in enumerate(c["travel"]):
            w.writerow([axle, f"{s:.6g}"] + ["" if not np.isfinite(c[n][i]) else f"{c[n][i]:.9g}" for n in COLUMNS])
    files.write_text(path, buf.getvalue())


def table(axle: str, c: dict[str, np.ndarray]) -> str:
    names = ("toe", "camber", "wheelbase_change", "kingpin_offset", "caster", "motion_ratio", "wheel_rate")
    names = tuple(n for n in names if n in c)
    head = f"{axle} axle\n{'travel mm':>10}" + "".join(f"{_col(n):>22}" for n in names)
    lines = [head]
    step = max(1, (len(c["travel"]) - 1) // 8)
    for i in range(0, len(c["travel"]), step):
        vals = "".join(f"{c[n][i]:22.4f}" if np.isfinite(c[n][i]) else f"{'-':>22}" for n in names)
        lines.append(f"{c['travel'][i]:10.1f}{vals}")
    if "static_wheel_rate" in c:
        lines.append(f"static wheel rate (spring + stops at 0 mm, x MR^2): {float(c['static_wheel_rate']):.2f} N/mm")
    return "\n".join(lines)


def plot(path, vehicle, results: dict[str, dict[str, np.ndarray]]) -> None:
    """One panel per SDF (and extra) against wheel travel, axles overlaid, targets dashed."""
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    files.check_figure_path(path)

    names = [n for n in COLUMNS if any(np.isfinite(r[n]).any() for r in results.values())]
    ncol = 4
    nrow = int(np.ceil(len(names) / ncol))
    fig, axes = plt.subplots(nrow, ncol, figsize=(4.0 * ncol, 3.0 * nrow), squeeze=False)
    colours = {"front": "tab:blue", "rear": "tab:red"}
    for ax, name in zip(axes.flat, names):
        for axle, c in results.items():
            if not np.isfinite(c[name]).any():
                continue
            ax.plot(c[name], c["travel"], color=colours[axle], label=f"{axle}")
            tg = vehicle.axle(axle).targets
            if name in tg.curves:
                ax.plot(tg.at(name, c["travel"]), c["travel"], "--", color=colours[axle], alpha=0.6,
                        label=f"{axle} target")
        ax.set_title(TITLES[name], fontsize=10)
        ax.set_xlabel(UNITS[name])
        ax.set_ylabel("wheel travel (mm, + bump)")
        ax.grid(alpha=0.3)
    for ax in list(axes.flat)[len(names):]:
        ax.axis("off")
    axes.flat[0].legend(fontsize=8)
    fig.suptitle(f"{vehicle.name}: kinematic curves against wheel travel")
    fig.tight_layout()
    files.save_figure(fig, path, dpi=110)


def roll_line(r: dict) -> str:
    """One line: the axle's roll rates at design (as :func:`ridesim.roll_stiffness` gives them)."""
    return (f"roll at design: wheel rate spring {r['spring_wheel_rate_n_per_mm']:.2f} + bar "
            f"{r['bar_wheel_rate_n_per_mm']:.2f} N/mm; axle roll stiffness spring {r['spring_nm_per_deg']:.0f} + bar "
            f"{r['bar_nm_per_deg']:.0f} = {r['total_nm_per_deg']:.0f} N m/deg (track {r['track_mm']:.0f} mm)")

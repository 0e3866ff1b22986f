"""Compliance steer: toe change per kN of longitudinal force at the contact centre.

For each vehicle file given (default: the built-in car, rigid joints, and
docs/examples/sedan_force_elements.toml, with bushings), the front-right and rear-right
corners on their quarter-car rig (ridesim.model.compliance.compliance_steer); prints a
Markdown table and writes JSON.
Usage: python tools/compliance_steer.py [VEHICLE.toml ...] [--json-out compliance_steer.json]
"""
from __future__ import annotations

import argparse
import json
from pathlib import Path

from ridesim.model import compliance
from ridesim.vehicle import reader as vehicle

EXAMPLE = Path(__file__).resolve().parents[1] / "docs" / "examples" / "sedan_force_elements.toml"


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__)
    ap.add_argument("vehicles", nargs="*", default=[None, str(EXAMPLE)])
    ap.add_argument("--json-out", default="compliance_steer.json")
    args = ap.parse_args()
    rows = []
    print("| vehicle | corner | toe, braking (deg/kN, + in) | toe, driving (deg/kN) | contact fore-aft give (mm/kN) |")
    print("|---|---|---|---|---|")
    for path in args.vehicles:
        v = vehicle.load(path)
        for corner in ("fr", "rr"):
            r = compliance.compliance_steer(v, corner)
            rows.append({"vehicle": v.name, "corner": corner, **r})
            print(f"| {v.name} | {corner} | {r['toe_per_kn_brake_deg']:+.3f} | {r['toe_per_kn_drive_deg']:+.3f} | "
                  f"{r['x_per_kn_mm']:.2f} |")
    Path(args.json_out).write_text(json.dumps(rows, indent=1))


if __name__ == "__main__":
    main()

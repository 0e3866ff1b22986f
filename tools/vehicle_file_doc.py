"""Write docs/vehicle-file.md (every key of a vehicle file) and docs/bad-input.md's table of
bounds from the declared sections (ridesim.vehicle.reference); tests/test_docs.py checks both.

    PYTHONPATH=src python tools/vehicle_file_doc.py
"""
from __future__ import annotations

import re
from pathlib import Path

from ridesim import files
from ridesim.vehicle import reference

ROOT = Path(__file__).resolve().parents[1]
BOUNDS_TABLE = re.compile(r"^\| key \| range \| unit \| note \|\n(?:\|.*\|\n)+", re.M)


def main() -> None:
    files.write_text(ROOT / reference.PAGE, reference.markdown())
    bad = ROOT / "docs" / "bad-input.md"
    text, n = BOUNDS_TABLE.subn(lambda _: reference.bounds_markdown() + "\n", bad.read_text())
    if n != 1:
        raise SystemExit(f"{bad}: expected one table of bounds, found {n}")
    files.write_text(bad, text)
    print(f"wrote {reference.PAGE} and the bounds in {bad.relative_to(ROOT)}")


if __name__ == "__main__":
    main()

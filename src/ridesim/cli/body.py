"""``ridesim body``: the vehicle's body as a file."""
from __future__ import annotations

import sys

from ridesim.cli.common import _vehicle
from ridesim.outputs import OutputPlan


def cmd_body(args) -> int:
    from ridesim.model import modal

    v = _vehicle(args)
    with OutputPlan() as plan:
        npz = plan.file(args.file, "FILE", suffixes=(".npz",))
        arrays = modal.export_npz(v, npz)
    print(f"wrote {args.file}: {len(arrays['node_id'])} nodes, {len(arrays['freq_hz'])} modes "
          f"({int((arrays['freq_hz'] < 1.0).sum())} rigid)", file=sys.stderr)
    return 0


def add_parser(sub, add) -> None:
    """The options of `ridesim body`."""
    bh = sub.add_parser("body", help="the vehicle's body as a file")
    bsub = bh.add_subparsers(dest="action", required=True)
    be = bsub.add_parser("export-npz", help="write the lumped body (its free-free modes) in the FE body NPZ format")
    be.add_argument("file", metavar="FILE.npz")
    be.add_argument("--vehicle", metavar="FILE")
    bh.set_defaults(func=cmd_body)

"""The ``ridesim`` command: argument parsing, printing and files; no physics in here.

One module per subcommand (its ``cmd_*`` function and its ``add_parser``); what they share is in
:mod:`ridesim.cli.common`.
"""
from __future__ import annotations

import argparse
import functools
import sys

from ridesim import __version__
from ridesim.cli import (body, correlate, design, design_matrix, generate, hardpoints, index, kinematics, linear, modal,
                         mount, render, report, rig, road, simulate, sweep, tyre, vehicle)
from ridesim.errors import UserError

USER_ERRORS: tuple[type[BaseException], ...] = (UserError, OSError)
COMMANDS = (kinematics, hardpoints, index, generate, modal, design_matrix, design, simulate, render, sweep, tyre,  # --help's order
            linear, report, road, vehicle, body, correlate, rig, mount)


@functools.lru_cache(maxsize=1)
def build_parser() -> argparse.ArgumentParser:
    """The ``ridesim`` parser, built once per process (~10 ms: 19 commands' options); parse_args
    leaves it as it was, so a process that runs several commands (the tests) reuses it."""
    p = _Parser(prog="ridesim", description="Full-vehicle ride simulation and "
                                "axiomatic suspension design on MuJoCo.")
    p.add_argument("--version", action=_Version, nargs=0,
                   help="show ridesim's version and those of Python, MuJoCo and numpy it runs on, and exit")
    sub = p.add_subparsers(dest="command", required=True, metavar="COMMAND")

    def add(name, func, help_):
        sp = sub.add_parser(name, help=help_, description=help_)
        sp.add_argument("--vehicle", metavar="FILE", help="vehicle file (TOML); default: built-in paper sedan")
        sp.set_defaults(func=func)
        return sp

    for command in COMMANDS:
        command.add_parser(sub, add)
    return p


class _Version(argparse.Action):
    """``--version``: the versions looked up when asked for (the package metadata reads cost
    ~30 ms, on every command otherwise)."""

    def __call__(self, parser, namespace, values, option_string=None):
        print(version_text())
        parser.exit()


def version_text() -> str:
    """``ridesim X (Python P, MuJoCo M, numpy N, ...)``: what a bug report needs to reproduce a number."""
    import platform
    from importlib import metadata

    libs = []
    for dist in ("mujoco", "numpy", "scipy"):
        try:
            libs.append(f"{'MuJoCo' if dist == 'mujoco' else dist} {metadata.version(dist)}")
        except metadata.PackageNotFoundError:
            libs.append(f"{dist} not installed")
    return f"ridesim {__version__} (Python {platform.python_version()}, {', '.join(libs)})"


RANGE_OPTIONS = ("--travel",)  # values like -80:80:41 that argparse would take for an option


def _join_range_values(argv: list[str]) -> list[str]:
    out, i = [], 0
    while i < len(argv):
        if argv[i] in RANGE_OPTIONS and i + 1 < len(argv) and argv[i + 1].startswith("-"):
            out.append(f"{argv[i]}={argv[i + 1]}")
            i += 2
            continue
        out.append(argv[i])
        i += 1
    return out


class _Parser(argparse.ArgumentParser):
    """argparse with its usage errors on one line (exit 2), like every other ridesim error."""

    def error(self, message: str):
        msg = shorten_line(" ".join(message.split()))
        self.exit(2, f"ridesim: error: {self.prog}: {msg} (see {self.prog} --help)\n")


MAX_ERROR_CHARS = 600  # an error line is cut here (with a note) so that no message echoes a huge value


def shorten_line(msg: str) -> str:
    return msg if len(msg) <= MAX_ERROR_CHARS else msg[:MAX_ERROR_CHARS] + f" ... ({len(msg)} characters)"


def _interrupted() -> int:
    from ridesim import interrupts

    print("ridesim: interrupted; no output was written (finished sweep runs stay in the store)", file=sys.stderr)
    return interrupts.exit_code()


def _error_text(e: BaseException) -> str:
    """A user error's line: an OSError that no writer named (not a files.WriteError) as
    ``FILE: what happened``, without Python's ``[Errno N]``."""
    if isinstance(e, UserError) or not isinstance(e, OSError):
        return str(e)
    from ridesim.files import reason

    return f"{e.filename}: {reason(e)}" if e.filename is not None else reason(e)


def main(argv: list[str] | None = None) -> int:
    """The command: exit 0 on success, 2 on a user error (one line on stderr), 130 on Ctrl-C,
    70 on a bug (one line; RIDESIM_DEBUG=1 shows the traceback)."""
    import os

    from ridesim import interrupts, mjlog, notes

    interrupts.install()
    notes.take()  # none left from an earlier command in this process
    try:
        mjlog.install()
        argv = _join_range_values(list(sys.argv[1:] if argv is None else argv))
        args = build_parser().parse_args(argv)
        rc = args.func(args)
        for text in notes.take():
            print(f"ridesim: note: {text}", file=sys.stderr)
        warned = mjlog.take()
        if warned:
            print(f"ridesim: note: {mjlog.summary(warned)}", file=sys.stderr)
        return rc
    except KeyboardInterrupt:
        return _interrupted()
    except USER_ERRORS as e:
        if interrupts.requested():  # a Ctrl-C that a library turned into another error
            return _interrupted()
        print(f"ridesim: error: {shorten_line(' '.join(_error_text(e).split()))}", file=sys.stderr)
        return 2
    except (MemoryError, RecursionError) as e:
        print(f"ridesim: error: the input is too large or too deeply nested to handle ({type(e).__name__})",
              file=sys.stderr)
        return 2
    except Exception as e:
        if interrupts.requested():  # e.g. an import interrupted half way fails with ImportError
            return _interrupted()
        if os.environ.get("RIDESIM_DEBUG"):
            raise
        print(f"ridesim: internal error: {type(e).__name__}: {shorten_line(' '.join(str(e).split()))} "
              "(a bug in ridesim; RIDESIM_DEBUG=1 shows the traceback)", file=sys.stderr)
        return 70

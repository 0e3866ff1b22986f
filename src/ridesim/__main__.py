"""`python -m ridesim` and the `ridesim` script: the command, with Ctrl-C handled from the start.

The handler goes in before the command's modules load (numpy, scipy: ~0.7 s), so a Ctrl-C
then is the same one line and exit code 130 as a Ctrl-C during the work, not a traceback."""
import gc
import sys

from ridesim import interrupts


def run() -> int:
    interrupts.install()
    try:
        from ridesim.cli import main
    except KeyboardInterrupt:
        print("ridesim: interrupted; no output was written", file=sys.stderr)
        return interrupts.exit_code()
    rc = main()
    # the command is done and its files closed (every output goes through files.atomic_path and is
    # closed there; an object left in a cycle is not finalised now): the interpreter's teardown need
    # not walk what it built for cycles (the exit of a 20 s run: ~70 -> ~20 ms)
    gc.freeze()
    return rc


if __name__ == "__main__":
    raise SystemExit(run())

"""Progress bars of long work (sweeps, ride matrices, renders): tqdm on stderr.

Shown only where a person watches: on a terminal, and not with ``--json`` (the commands
pass ``enabled=False`` then). Off a terminal (a log file, a pipe, CI) nothing is drawn.
"""
from __future__ import annotations

import sys


def bar(total: int, label: str, unit: str = "run", enabled: bool = True, stream=None):
    """A tqdm bar of ``total`` steps on ``stream`` (default stderr); disabled off a terminal."""
    from tqdm import tqdm

    # no monitor thread (tqdm starts one with its first bar, even a disabled one): with a thread
    # running, a process pool cannot fork (studies.sweep._mp_context) and pays a forkserver's start
    tqdm.monitor_interval = 0
    stream = sys.stderr if stream is None else stream
    try:
        tty = bool(stream.isatty())
    except (AttributeError, ValueError):
        tty = False
    return tqdm(total=total, desc=label, unit=unit, file=stream, disable=not (enabled and tty and total > 0),
                dynamic_ncols=True, leave=True)

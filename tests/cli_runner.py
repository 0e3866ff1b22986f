"""Run the ``ridesim`` command in the tests: in this process through the entry point that
``python -m ridesim`` calls (:func:`ridesim.cli.main`), or as a real process.

In process, a call sees what a fresh process would: its own stdout and stderr (Python's
``sys.stdout``/``sys.stderr``, their ``.buffer``, and file descriptors 1 and 2 for what C code
writes), the folder ``cwd``, ``MPLBACKEND=Agg``, Python's default warning filters, empty
per-process caches and no MuJoCo warnings collected before it; the environment, the signal
handlers, the folder and the caches are restored afterwards. Calls are serialised (a lock),
so tests may call it from threads.
"""
from __future__ import annotations

import contextlib
import importlib
import io
import os
import signal
import subprocess
import sys
import tempfile
import threading
import warnings
from dataclasses import dataclass
from pathlib import Path


@dataclass
class CliResult:
    returncode: int
    stdout: str
    stderr: str


# per-process caches (module, attribute): a fresh process starts with them empty
PROCESS_CACHES = (("ridesim.ride.run", "_EQUILIBRIA"), ("ridesim.ride.run", "_BUSHING_FITS"),
                  ("ridesim.ride.run", "_NOTED_STEPS"), ("ridesim.notes", "_notes"),
                  ("ridesim.bodies.lumped", "_COUPLINGS"), ("ridesim.bodies.fe_ritz", "_PLANS"),
                  ("ridesim.ride.road_input", "_PROFILES"), ("ridesim.studies.sweep", "_DIGESTS"),
                  ("ridesim.studies.sweep", "_PARSED"))
# a fresh interpreter's warning filters (python -W default is not set), first match wins
DEFAULT_WARNING_FILTERS = (("default", DeprecationWarning, "__main__"), ("ignore", DeprecationWarning, ""),
                           ("ignore", PendingDeprecationWarning, ""), ("ignore", ImportWarning, ""),
                           ("ignore", ResourceWarning, ""))
_LOCK = threading.RLock()


class _Timeout(BaseException):
    """Raised by the alarm in the command's frame; no ``except Exception`` of ridesim takes it."""


def run_in_process(*args, cwd: Path | str | None = None, timeout: float = 120.0) -> CliResult:
    """``ridesim ARGS`` through ``ridesim.cli.main`` in this process, in folder ``cwd``; raises
    ``subprocess.TimeoutExpired`` after ``timeout`` s (checked between Python bytecodes, on the
    main thread only)."""
    from ridesim import cli

    argv = [str(a) for a in args]
    with _LOCK, _Captured() as cap, _fresh_process_state(cwd), _alarm(argv, timeout):
        try:
            rc = cli.main(argv)
        except SystemExit as e:  # argparse: --help, --version, usage errors
            rc = _exit_status(e.code)
    return CliResult(rc, cap.stdout, cap.stderr)


def run_subprocess(*args, cwd: Path | str | None = None, timeout: float = 120.0) -> CliResult:
    """``python -m ridesim ARGS`` in a fresh process (the real entry point)."""
    env = dict(os.environ, MPLBACKEND="Agg")
    proc = subprocess.run([sys.executable, "-m", "ridesim", *map(str, args)], cwd=cwd, env=env,
                          capture_output=True, text=True, timeout=timeout)
    return CliResult(proc.returncode, proc.stdout, proc.stderr)


def _exit_status(code) -> int:
    """The exit status the interpreter gives ``SystemExit(code)`` (a message is printed, then 1)."""
    if code is None:
        return 0
    if isinstance(code, int):
        return code
    print(code, file=sys.stderr)
    return 1


class _Captured:
    """stdout and stderr of the command: the Python streams (text and ``.buffer``) and the
    file descriptors 1 and 2, read back as ``subprocess.run(text=True)`` would."""

    def __enter__(self):
        self._py = {name: io.TextIOWrapper(io.BytesIO(), encoding="utf-8", errors=errors, write_through=True)
                    for name, errors in (("stdout", "strict"), ("stderr", "backslashreplace"))}
        self._fd = {}
        for stream in (sys.stdout, sys.stderr, sys.__stdout__, sys.__stderr__):  # the test's own text first
            if stream is not None:
                stream.flush()
        for fd in (1, 2):
            tmp = tempfile.TemporaryFile()
            self._fd[fd] = (os.dup(fd), tmp)
            os.dup2(tmp.fileno(), fd)
        self._stack = contextlib.ExitStack()
        self._stack.enter_context(contextlib.redirect_stdout(self._py["stdout"]))
        self._stack.enter_context(contextlib.redirect_stderr(self._py["stderr"]))
        return self

    def __exit__(self, *exc):
        self._stack.close()
        texts = {}
        for fd, name in ((1, "stdout"), (2, "stderr")):
            saved, tmp = self._fd[fd]
            os.dup2(saved, fd)
            os.close(saved)
            tmp.seek(0)
            stream = self._py[name]
            stream.flush()
            raw = stream.buffer.getvalue() + tmp.read()  # C-level output after the Python text
            tmp.close()
            texts[name] = raw.decode("utf-8", "replace").replace("\r\n", "\n").replace("\r", "\n")
        self.stdout, self.stderr = texts["stdout"], texts["stderr"]
        return False


@contextlib.contextmanager
def _fresh_process_state(cwd):
    """cwd, environment, warning filters, signal handlers, MuJoCo's warning hook and the
    per-process caches as a fresh ``python -m ridesim`` finds them; all restored after."""
    from ridesim import mjlog

    main = threading.current_thread() is threading.main_thread()
    old_cwd, old_env = os.getcwd(), dict(os.environ)
    handlers = {s: signal.getsignal(s) for s in (signal.SIGINT, signal.SIGTERM)} if main else {}
    mjlog.take()  # warnings that tests outside the CLI left in the collector
    try:
        os.environ["MPLBACKEND"] = "Agg"
        if cwd is not None:
            os.chdir(cwd)
        with fresh_caches(), warnings.catch_warnings():
            warnings.resetwarnings()
            for action, category, module in DEFAULT_WARNING_FILTERS:
                warnings.filterwarnings(action, category=category, module=module, append=True)
            warnings.showwarning = _print_warning
            yield
    finally:
        os.chdir(old_cwd)
        for k in set(os.environ) - set(old_env):
            del os.environ[k]
        os.environ.update(old_env)
        for s, h in handlers.items():
            signal.signal(s, h)
        import mujoco

        mujoco.set_mju_user_warning(None)  # MuJoCo's own handler again, as outside the command
        mjlog.take()


@contextlib.contextmanager
def fresh_caches():
    """Empty per-process caches (PROCESS_CACHES) inside the block, the previous ones after it."""
    caches = [(importlib.import_module(m), name) for m, name in PROCESS_CACHES]
    saved = [getattr(mod, name) for mod, name in caches]
    try:
        for mod, name in caches:
            setattr(mod, name, type(getattr(mod, name))())
        yield
    finally:
        for (mod, name), value in zip(caches, saved):
            setattr(mod, name, value)


def clear_caches() -> None:
    """Empty the per-process caches in place (inside :func:`fresh_caches`: the block's own)."""
    for m, name in PROCESS_CACHES:
        getattr(importlib.import_module(m), name).clear()


def _print_warning(message, category, filename, lineno, file=None, line=None):
    sys.stderr.write(warnings.formatwarning(message, category, filename, lineno, line))


@contextlib.contextmanager
def _alarm(argv, timeout: float):
    if threading.current_thread() is not threading.main_thread() or not timeout:
        yield
        return

    def ring(signum, frame):
        raise _Timeout

    old = signal.signal(signal.SIGALRM, ring)
    signal.setitimer(signal.ITIMER_REAL, timeout)
    try:
        yield
    except _Timeout:
        raise subprocess.TimeoutExpired(["ridesim", *argv], timeout) from None
    finally:
        signal.setitimer(signal.ITIMER_REAL, 0)
        signal.signal(signal.SIGALRM, old)

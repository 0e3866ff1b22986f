"""What the user gives, before it is believed: files opened only if they are regular files
of bounded size, parsed documents checked for shape (nesting, lengths, integer size) before
any conversion, and values quoted briefly in error messages.

Every reader of a user file goes through :func:`check_input_file` (libraries that want a
path), :func:`read_bytes` or :func:`read_text`; TOML documents through :func:`load_toml`.
All failures are :class:`~ridesim.errors.UserError` (one line, exit 2 from the CLI).
"""
from __future__ import annotations

import csv
import io
import math
import os
import stat
import tomllib
from pathlib import Path
from typing import Any, Iterator

from ridesim.errors import UserError

MiB = 1 << 20
MAX_TEXT_BYTES = 4 * MiB  # a vehicle, road or study TOML file (the built-in car is ~10 KiB)
MAX_DATA_BYTES = 256 * MiB  # a data file (CSV road profile, FE modes, CRG), unless the reader says otherwise

# Shape of a parsed document (TOML/JSON), checked before any value is converted.
MAX_DEPTH = 12  # tables and lists nested inside each other
MAX_ITEMS = 100_000  # entries of one list or table
MAX_STRING = 4096  # characters of one string
MAX_INT = 2**53  # |integer|: beyond this a float would not hold it exactly


def shorten(value: Any, limit: int = 60) -> str:
    """``repr(value)`` cut to about ``limit`` characters (so an error line stays one short line)."""
    if isinstance(value, (list, tuple)) and len(value) > 8:
        text = repr(type(value)(value[:4]))[:-1] + f", ... ({len(value)} items)" + repr(type(value)())[-1]
    elif isinstance(value, dict) and len(value) > 8:
        text = "{" + ", ".join(repr(k) for k in list(value)[:4]) + f", ... ({len(value)} keys)}}"
    elif isinstance(value, int) and not isinstance(value, bool) and abs(value) > 10**30:
        text = f"an integer of {len(str(abs(value)))} digits"
    else:
        text = repr(value)
    return text if len(text) <= limit else text[: limit - 4] + " ..."


def check_input_file(path: str | os.PathLike, what: str = "data file", max_bytes: int = MAX_DATA_BYTES) -> Path:
    """The path of a regular, readable file of at most ``max_bytes``; otherwise UserError.

    A FIFO, a device (``/dev/zero``), a socket or a folder is refused without opening it,
    so nothing blocks and nothing reads without end. Use it before handing a path to a
    library (pyNastran, pycrg, ``np.load``); use :func:`read_bytes` to read it yourself.
    """
    p = _path(path, what)
    try:
        st = os.stat(p)
    except OSError as e:
        raise UserError(f"{p}: cannot read the {what} ({e.strerror})") from None
    _check_stat(p, st, what, max_bytes)
    if not os.access(p, os.R_OK):
        raise UserError(f"{p}: cannot read the {what} (permission denied)")
    return p


def read_bytes(path: str | os.PathLike, what: str = "data file", max_bytes: int = MAX_DATA_BYTES) -> bytes:
    """The contents of a regular file of at most ``max_bytes`` (checked on the open file too)."""
    p = _path(path, what)
    try:
        fd = os.open(p, os.O_RDONLY | getattr(os, "O_NONBLOCK", 0) | getattr(os, "O_NOCTTY", 0))
    except OSError as e:
        raise UserError(f"{p}: cannot read the {what} ({e.strerror})") from None
    try:
        _check_stat(p, os.fstat(fd), what, max_bytes)
    except BaseException:
        os.close(fd)
        raise
    with os.fdopen(fd, "rb") as fh:
        data = fh.read(max_bytes + 1)
    if len(data) > max_bytes:  # grew while we read it
        raise UserError(f"{p}: the {what} is larger than {_size(max_bytes)}; expected at most that")
    return data


def read_text(path: str | os.PathLike, what: str = "data file", max_bytes: int = MAX_TEXT_BYTES,
              encoding: str = "utf-8") -> str:
    """:func:`read_bytes` decoded; a byte that is not ``encoding`` text is a UserError naming its offset."""
    data = read_bytes(path, what, max_bytes)
    try:
        return data.decode(encoding)
    except UnicodeDecodeError as e:
        raise UserError(f"{path}: found a byte that is not {encoding.upper()} text (at offset {e.start}); "
                        f"expected a {what} ({encoding.upper()} text)") from None


class CsvLineError(ValueError):
    """A line the csv module cannot read: ``line_num`` (1-based) and the csv module's ``reason``."""

    def __init__(self, line_num: int, reason: str):
        super().__init__(f"line {line_num}: {reason}")
        self.line_num, self.reason = line_num, reason


def csv_rows(text: str) -> Iterator[tuple[int, list[str]]]:
    """(line number, stripped fields) of each CSV row of ``text`` that holds anything and is not a
    ``#`` comment; a line the csv module cannot read raises CsvLineError (the caller names the file)."""
    reader = csv.reader(io.StringIO(text, newline=""))
    while True:
        try:
            fields = next(reader)
        except StopIteration:
            return
        except csv.Error as err:
            raise CsvLineError(reader.line_num, str(err)) from None
        fields = [f.strip() for f in fields]
        if any(fields) and not fields[0].startswith("#"):
            yield reader.line_num, fields


def number_row(fields: list[str], header, where: str, error: type[UserError]) -> list[float]:
    """The fields of one CSV data row under ``header`` as finite floats; ``error`` (one line naming
    ``where``, the file and line, and the column) on a wrong count or a value that is not one."""
    if len(fields) != len(header):
        raise error(f"{where}: expected {len(header)} values ({','.join(header)}), found {len(fields)}: "
                    f"{shorten(','.join(fields))}")
    out = []
    for name, text in zip(header, fields):
        try:
            value = float(text) if len(text) <= 64 else math.nan  # (no number is written that long)
        except ValueError:
            raise error(f"{where}: column {name} expected a number, found {shorten(text)}; each value a "
                        "finite number") from None
        if not math.isfinite(value):
            raise error(f"{where}: column {name} expected a finite number, found {shorten(text)}")
        out.append(value)
    return out


def parse_toml(text: str, origin: str) -> dict:
    """TOML text -> a document whose shape passed :func:`check_structure`; errors name ``origin``."""
    if "\0" in text:
        raise UserError(f"{origin}: found a NUL character (at offset {text.index(chr(0))}); expected TOML text")
    try:
        doc = tomllib.loads(text)
    except tomllib.TOMLDecodeError as e:
        raise UserError(f"{origin}: TOML syntax error: {' '.join(str(e).split())}") from None
    except RecursionError:
        raise UserError(f"{origin}: tables or lists nested too deeply to read; expected at most "
                        f"{MAX_DEPTH} levels") from None
    except ValueError as e:  # e.g. Python's limit on the digits of an integer
        raise UserError(f"{origin}: cannot read a value ({' '.join(str(e).split())[:120]})") from None
    check_structure(doc, origin)
    return doc


def load_toml(path: str | os.PathLike, what: str = "TOML file", max_bytes: int = MAX_TEXT_BYTES) -> dict:
    """Read (:func:`read_text`) and parse (:func:`parse_toml`) a TOML file."""
    return parse_toml(read_text(path, what, max_bytes), str(path))


def check_structure(doc: Any, origin: str, max_depth: int = MAX_DEPTH, max_items: int = MAX_ITEMS,
                    max_string: int = MAX_STRING, max_int: int = MAX_INT) -> None:
    """Refuse (UserError naming the key path) a document too deep, too long or with huge integers.

    Run it on a parsed document before converting any value: it is iterative (no
    recursion limit to hit) and looks at every value once.
    """
    stack: list[tuple[Any, str, int]] = [(doc, "", 0)]
    while stack:
        value, where, depth = stack.pop()
        at = f"{origin}: {where}" if where else origin
        if isinstance(value, (dict, list)):
            if depth >= max_depth:
                raise UserError(f"{at}: nested {depth + 1} levels deep; expected at most {max_depth}")
            if len(value) > max_items:
                raise UserError(f"{at}: found {len(value)} entries; expected at most {max_items}")
            if isinstance(value, dict):
                for k, v in value.items():
                    if len(k) > max_string:
                        raise UserError(f"{at}: found a key of {len(k)} characters; expected at most {max_string}")
                    stack.append((v, f"{where}.{k}" if where else k, depth + 1))
            else:
                stack.extend((v, f"{where}[{i}]", depth + 1) for i, v in enumerate(value))
        elif isinstance(value, str):
            if len(value) > max_string:
                raise UserError(f"{at}: found a string of {len(value)} characters; expected at most {max_string}")
            if any(ord(c) < 32 and c not in "\t\n\r" for c in value):
                raise UserError(f"{at}: found {shorten(value)}, a string with control characters; expected text")
        elif isinstance(value, int) and not isinstance(value, bool) and abs(value) > max_int:
            raise UserError(f"{at}: found {shorten(value)}; expected an integer of magnitude <= 2^53")


# --- helpers ---------------------------------------------------------------------------
def _path(path: str | os.PathLike, what: str) -> Path:
    text = os.fspath(path)
    if not text:
        raise UserError(f"empty path given for the {what}")
    if "\0" in str(text):
        raise UserError(f"{shorten(text)}: a file name with a NUL character; expected a path")
    return Path(text)


def _check_stat(p: Path, st: os.stat_result, what: str, max_bytes: int) -> None:
    if stat.S_ISDIR(st.st_mode):
        raise UserError(f"{p}: is a folder; expected the {what} as a regular file")
    if not stat.S_ISREG(st.st_mode):
        kind = ("a FIFO (named pipe)" if stat.S_ISFIFO(st.st_mode) else "a device" if stat.S_ISCHR(st.st_mode)
                or stat.S_ISBLK(st.st_mode) else "a socket" if stat.S_ISSOCK(st.st_mode) else "not a regular file")
        raise UserError(f"{p}: is {kind}; expected the {what} as a regular file")
    if st.st_size > max_bytes:
        raise UserError(f"{p}: the {what} is {_size(st.st_size)}; expected at most {_size(max_bytes)}")


def _size(n: int) -> str:
    return f"{n / MiB:.3g} MiB" if n >= MiB else f"{n} bytes"

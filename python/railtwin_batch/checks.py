"""Checks of the command line's input made before any work starts: the output directory can
be written, the design's values are in their ranges. Each raises :class:`BadInput` (exit 2)
with a message that names the option, the value and what is allowed."""

from __future__ import annotations

import math
import os
import secrets
from pathlib import Path
from typing import Iterable

from .track import BadInput


def writable_dir(option: str, path: str) -> Path:
    """Makes sure the output directory ``path`` (given as ``option``) can be written: it is
    a directory or can be made one, and a file can be created in it. Creates it (and any
    missing parents) and returns it; BadInput otherwise, before any run."""
    p = Path(path)
    if p.exists() and not p.is_dir():
        raise BadInput(f"{option} {path}: exists and is not a directory")
    # the nearest existing ancestor must be a directory (a/b where a is a file: not one)
    for parent in p.parents:
        if parent.exists():
            if not parent.is_dir():
                raise BadInput(f"{option} {path}: {parent} exists and is not a directory")
            break
    try:
        p.mkdir(parents=True, exist_ok=True)
    except OSError as e:
        raise BadInput(f"{option} {path}: cannot create the directory: "
                       f"{e.strerror or e}") from None
    probe = p / f".railtwin-batch-write-test.{secrets.token_hex(4)}"
    try:
        fd = os.open(probe, os.O_WRONLY | os.O_CREAT | os.O_EXCL, 0o600)
    except OSError as e:
        raise BadInput(f"{option} {path}: cannot write in this directory: "
                       f"{e.strerror or e}") from None
    os.close(fd)
    os.unlink(probe)
    return p


def _fmt(v: float) -> str:
    return f"{v:g}"


def in_range(option: str, values: Iterable[float], low: float = -math.inf,
             high: float = math.inf, low_open: bool = False, high_open: bool = False,
             what: str = "", unit: str = "") -> None:
    """BadInput unless every value lies in the interval (``low_open``/``high_open``: the
    end excluded); NaN is never in range. The message names the option, the first bad
    value and the interval."""
    for v in values:
        ok = (v > low if low_open else v >= low) and (v < high if high_open else v <= high)
        if not ok:  # NaN fails every comparison
            raise BadInput(f"{option} {_fmt(v)}: allowed is {interval(low, high, low_open, high_open, what, unit)}")


def interval(low: float, high: float, low_open: bool = False, high_open: bool = False,
             what: str = "", unit: str = "") -> str:
    """``0 <= gamma <= 1``, ``speed > 0 km/h``, ..."""
    name = what or "value"
    u = f" {unit}" if unit else ""
    lo = "<" if low_open else "<="
    hi = "<" if high_open else "<="
    if math.isinf(low) and math.isinf(high):
        return f"a finite {name}"
    if math.isinf(high):
        return f"{name} {'>' if low_open else '>='} {_fmt(low)}{u}"
    if math.isinf(low):
        return f"{name} {hi} {_fmt(high)}{u}"
    return f"{_fmt(low)} {lo} {name} {hi} {_fmt(high)}{u}"


def integer_at_least(option: str, value: int, low: int) -> None:
    if value < low:
        raise BadInput(f"{option} {value}: allowed an integer >= {low}")

"""Atomic output files: written to a temporary file in the same directory, then renamed, so
that no partial file is left behind."""

from __future__ import annotations

import contextlib
import os
import secrets
from pathlib import Path


def _create_beside(path: Path) -> str:
    """A new, empty temporary file next to ``path`` with the mode of any new file (0666 less
    the umask; ``tempfile.mkstemp`` would make it 0600)."""
    for _ in range(100):
        tmp = path.parent / f".{path.name}.{secrets.token_hex(6)}.tmp"
        try:
            fd = os.open(tmp, os.O_WRONLY | os.O_CREAT | os.O_EXCL, 0o666)
        except FileExistsError:
            continue
        os.close(fd)
        return str(tmp)
    raise FileExistsError(f"{path.parent}: cannot create a temporary file for {path.name}")


@contextlib.contextmanager
def atomic_path(path: Path):
    """Yields a temporary path next to ``path``; renames it onto ``path`` on success."""
    path = Path(path)
    path.parent.mkdir(parents=True, exist_ok=True)
    tmp = _create_beside(path)
    try:
        yield tmp
        os.replace(tmp, path)
    except BaseException:
        with contextlib.suppress(FileNotFoundError):
            os.unlink(tmp)
        raise


def write_csv(df, path: Path) -> Path:
    """pandas DataFrame to CSV, atomically."""
    with atomic_path(path) as tmp:
        df.to_csv(tmp, index=False)
    return Path(path)

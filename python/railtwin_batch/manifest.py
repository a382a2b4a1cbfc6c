"""The files a command writes into its output directory, listed in a manifest there, so that
the next run into the same directory removes what it does not write again (the heatmap of a
failure position the new sweep does not have, a profile of a seed it does not use) and
nothing else: only files the previous manifest lists, of the names the command writes, that
are regular files inside the directory. A user's own files are never listed, so never
removed."""

from __future__ import annotations

import contextlib
import fnmatch
import json
from pathlib import Path
from typing import Iterable, List, Set

from .atomic import atomic_path

# The names `railtwin-batch sweep` writes (relative to --out-dir, POSIX separators).
SWEEP_FILES = ("results.csv", "kf_factors.csv", "histograms.png", "heatmap_x*.png",
               "profiles/*.csv")


class Manifest:
    """``with Manifest(out_dir, "sweep") as m: m.add(path) ...``: on a normal exit, removes
    the files of the previous manifest that were not added this time (``removed`` lists
    them) and writes the new manifest (``path``); on an exception, removes nothing and
    lists the old and the new files, so that a later run still knows both."""

    def __init__(self, out_dir: Path, command: str, owned: Iterable[str] = SWEEP_FILES) -> None:
        self.out_dir = Path(out_dir)
        self.command = command
        self.owned = tuple(owned)
        self.path = self.out_dir / f"{command}-manifest.json"
        self.files: Set[str] = set()
        self.removed: List[Path] = []
        self._old: Set[str] = set()

    def _owned(self, rel: str) -> bool:
        if rel.startswith("/") or ".." in Path(rel).parts:
            return False
        return any(fnmatch.fnmatchcase(rel, pat) for pat in self.owned)

    def _read(self) -> Set[str]:
        try:
            doc = json.loads(self.path.read_text())
        except (OSError, ValueError):
            return set()
        if not isinstance(doc, dict) or doc.get("command") != self.command:
            return set()
        files = doc.get("files")
        if not isinstance(files, list):
            return set()
        return {f for f in files if isinstance(f, str) and self._owned(f)}

    def _rel(self, path: Path) -> str:
        p = Path(path).resolve()
        return p.relative_to(self.out_dir.resolve()).as_posix()

    def add(self, path: Path) -> None:
        """A file this run wrote (inside the output directory)."""
        rel = self._rel(path)
        if not self._owned(rel):
            raise ValueError(f"{path}: not a file name {self.command} writes ({', '.join(self.owned)})")
        self.files.add(rel)

    def __enter__(self) -> "Manifest":
        self._old = self._read()
        return self

    def _write(self, files: Set[str]) -> None:
        doc = {"command": self.command,
               "note": "files written by the last railtwin-batch run into this directory; "
                       "the next run removes those it does not write again",
               "files": sorted(files)}
        with atomic_path(self.path) as tmp:
            Path(tmp).write_text(json.dumps(doc, indent=2) + "\n")

    def __exit__(self, exc_type, exc, tb) -> bool:
        if exc_type is not None:
            with contextlib.suppress(OSError):
                self._write(self._old | self.files)
            return False
        root = self.out_dir.resolve()
        for rel in sorted(self._old - self.files):
            p = self.out_dir / rel
            # a regular file (not a link, not a directory) inside the output directory
            if p.is_symlink() or not p.is_file() or root not in p.resolve().parents:
                continue
            p.unlink()
            self.removed.append(p)
        self._write(self.files)
        return False

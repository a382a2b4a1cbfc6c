"""No top-level module of a crate imports a module that imports it
(scripts/check_module_cycles.py on the crates' sources)."""

import pathlib
import subprocess
import sys

import pytest

REPO = pathlib.Path(__file__).resolve().parents[2]
SCRIPT = REPO / "scripts" / "check_module_cycles.py"


def check(src: str) -> subprocess.CompletedProcess:
    return subprocess.run(
        [sys.executable, str(SCRIPT), "--graph", str(REPO / src)],
        capture_output=True,
        text=True,
    )


@pytest.mark.parametrize("src", ["crates/railtwin-identify/src", "fmu/src", "crates/railtwin-cli/src"])
def test_no_module_cycle(src):
    r = check(src)
    assert r.returncode == 0 and "no cycle" in r.stdout, r.stdout + r.stderr


def test_a_cycle_is_found_and_named(tmp_path):
    """The check itself: a crate whose `a` uses `b` (grouped, inline) and `b` uses `a`
    through a root re-export fails, naming both; a `super::` from a submodule counts."""
    src = tmp_path / "src"
    (src / "a").mkdir(parents=True)
    (src / "lib.rs").write_text("mod a;\nmod b;\nmod c;\npub use a::Thing;\n")
    (src / "a" / "mod.rs").write_text("mod inner;\n// use crate::c; (a comment)\n")
    (src / "a" / "inner.rs").write_text("use super::super::{b::B, c};\npub struct Thing;\n")
    (src / "b.rs").write_text('pub struct B;\nfn f() -> crate::Thing { let _ = "crate::c"; crate::Thing }\n')
    (src / "c.rs").write_text("pub struct C;\n")
    r = check(str(src))
    assert r.returncode == 1, r.stdout
    assert "cycle between a, b" in r.stdout, r.stdout
    assert "a -> b, c" in r.stdout and "b -> a\n" in r.stdout, r.stdout
    (src / "b.rs").write_text("pub struct B;\n")
    r = check(str(src))
    assert r.returncode == 0 and "no cycle between its 3 top-level modules" in r.stdout, r.stdout

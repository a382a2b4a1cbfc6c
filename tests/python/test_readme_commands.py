"""The README cannot drift from the code: every command of its example blocks runs here as
written, in README order, from an empty directory (with the README's scenario example as
``my.toml``), and must exit 0. The blocks are read from README.md itself: ```text and ```sh
blocks (lines of ``railtwin``, ``.venv/bin/railtwin-batch`` and ``fmpy``; a trailing ``\\``
continues a line, ``#`` starts a comment) and ```python blocks (run with the venv's Python).

Two commands are long as written; the environment makes their inputs small without changing
the command lines: ``RAILTWIN_BENCH_MAX_DISTANCE_M`` cuts every run of ``railtwin bench
--suite``, ``RAILTWIN_SWEEP_DISTANCE_M`` is the default ``--distance`` of
``railtwin-batch sweep``.

The commands quoted inline in the README's text and tables are too long to run (whole
benchmarks, ignored tests, the fuzzer); their subcommands, options, packages, tests, examples,
benches and scripts must exist.

Also here: the README links only files of the repository, and no tracked file points outside
it.
"""

import os
import pathlib
import re
import shlex
import subprocess
import sys
import time

import pytest

REPO = pathlib.Path(__file__).resolve().parents[2]
README = (REPO / "README.md").read_text()
PROGRAMS = ("railtwin", ".venv/bin/railtwin-batch", "fmpy")


def _blocks():
    """(language, body) of every fenced block, in README order."""
    return re.findall(r"^```(\w*)\n(.*?)^```", README, re.S | re.M)


def _command_lines(body: str):
    """The command lines of a block: continuation lines joined, comments dropped."""
    out, cur = [], ""
    for raw in body.splitlines():
        line = (cur + " " + raw.strip()) if cur else raw.strip()
        if line.endswith("\\"):
            cur = line[:-1].rstrip()
            continue
        cur = ""
        argv = shlex.split(line, comments=True)
        if argv and argv[0] in PROGRAMS:
            out.append(argv)
    return out


def readme_steps():
    """("cmd", argv) and ("python", source) steps, in README order."""
    steps = []
    for lang, body in _blocks():
        if lang in ("text", "sh"):
            steps += [("cmd", argv) for argv in _command_lines(body)]
        elif lang == "python":
            steps.append(("python", body))
    return steps


def _scenario_example() -> str:
    blocks = [b for lang, b in _blocks() if lang == "toml"]
    assert len(blocks) == 1, f"expected one ```toml scenario example in the README, found {len(blocks)}"
    return blocks[0]


def _subcommands(exe: str):
    """The subcommands `railtwin --help` lists."""
    text = subprocess.run([exe, "--help"], capture_output=True, text=True, check=True).stdout
    section = text.split("Commands:", 1)[1].split("\n\n", 1)[0]
    return {line.split()[0] for line in section.splitlines() if line.strip()} - {"help"}


def test_the_readme_names_every_command(railtwin_cli):
    steps = readme_steps()
    named = {argv[1] for kind, argv in steps if kind == "cmd" and argv[0] == "railtwin"}
    missing = _subcommands(railtwin_cli) - named
    assert not missing, f"railtwin commands not in the README's examples: {sorted(missing)}"
    batch = {argv[1] for kind, argv in steps if kind == "cmd" and argv[0].endswith("railtwin-batch")}
    assert {"validate-paper", "sweep"} <= batch, batch


def test_every_readme_command_runs_as_written(railtwin_cli, tmp_path):
    steps = readme_steps()
    assert len(steps) >= 15, f"only {len(steps)} README commands found"
    (tmp_path / "my.toml").write_text(_scenario_example())
    # The batch example's scenarios: empty files are the paper's default case.
    (tmp_path / "a.toml").write_text("")
    (tmp_path / "b.toml").write_text('[run]\nspeed_kmh = 62.0\n')
    (tmp_path / ".venv").symlink_to(REPO / ".venv")
    env = dict(os.environ)
    env.pop("RAILTWIN_FMU", None)  # the README's commands use dist/railtwin.fmu of their cwd
    env["PATH"] = os.pathsep.join([str(pathlib.Path(railtwin_cli).parent), str(REPO / ".venv" / "bin"),
                                   env.get("PATH", "")])
    env["RAILTWIN_BENCH_MAX_DISTANCE_M"] = "2"
    env["RAILTWIN_SWEEP_DISTANCE_M"] = "2"
    for kind, step in steps:
        if kind == "cmd":
            shown = shlex.join(step)
            argv = step
        else:
            shown = "python: " + step.strip().splitlines()[0]
            argv = [str(REPO / ".venv" / "bin" / "python"), "-c", step]
        t0 = time.perf_counter()
        r = subprocess.run(argv, cwd=tmp_path, env=env, capture_output=True, text=True, timeout=900)
        print(f"{time.perf_counter() - t0:6.1f} s  {shown}")
        assert r.returncode == 0, f"README command `{shown}` exited {r.returncode}:\n{r.stdout[-2000:]}\n{r.stderr[-3000:]}"
    # What the commands say they write is there.
    for p in ["out/paper/paper.json", "run.csv", "plots/contact_force.png", "out/batch/a.csv",
              "out/batch/b.csv", "dist/railtwin.fmu", "synth/experiment.toml", "result.json",
              "plots/gamma.png", "out/validate-paper/validate.json", "out/sweep/results.csv"]:
        assert (tmp_path / p).is_file(), f"{p} was not written"


def _inline_commands():
    """Inline code spans of the README (outside fenced blocks) that are commands."""
    prose = re.sub(r"^```.*?^```", "", README, flags=re.S | re.M)
    spans = [" ".join(m.split()) for m in re.findall(r"`([^`]+)`", prose)]
    # "... sweep" in the batch table continues railtwin-batch.
    spans = [("railtwin-batch" + sp[3:]) if sp.startswith("... sweep") else sp for sp in spans]
    return [shlex.split(sp.replace("[", " ").replace("]", " ")) for sp in spans
            if re.match(r"(\S+=\S+ )?(railtwin|\.venv/bin/railtwin-batch|railtwin-batch|cargo|bash"
                        r"|\.venv/bin/python) ", sp)]


def test_every_inline_readme_command_names_options_that_exist(railtwin_cli):
    """Commands in the README's prose and tables are too long to run in the suite (whole
    benchmarks, the fuzzer, ignored tests): their subcommands, options, packages, tests,
    examples and benches must exist."""
    cmds = _inline_commands()
    assert len(cmds) >= 15, cmds
    helps = {}
    batch = [str(REPO / ".venv" / "bin" / "railtwin-batch")]
    packages = {p.parent.name: p.parent for p in REPO.glob("*/Cargo.toml")}
    packages.update({p.parent.name: p.parent for p in REPO.glob("crates/*/Cargo.toml")})
    packages["railtwin-fmu"] = REPO / "fmu"
    packages["railtwin-cli"] = REPO / "crates" / "railtwin-cli"
    checked = 0
    for argv in cmds:
        if "=" in argv[0]:
            argv = argv[1:]  # an environment assignment
        if argv[0] == "cargo":
            if "-p" in argv:
                pkg = argv[argv.index("-p") + 1]
                assert pkg in packages, f"{shlex.join(argv)}: no package {pkg}"
                for flag, sub in [("--test", "tests"), ("--example", "examples"), ("--bench", "benches")]:
                    if flag in argv:
                        name = argv[argv.index(flag) + 1]
                        assert (packages[pkg] / sub / f"{name}.rs").is_file(), f"{shlex.join(argv)}: no {sub}/{name}.rs"
                checked += 1
            continue
        if argv[0] in ("bash", ".venv/bin/python"):
            script = REPO / argv[1]
            assert script.is_file(), f"{shlex.join(argv)}: no {argv[1]}"
            if argv[0] == ".venv/bin/python" and len(argv) > 2:
                r = subprocess.run([sys.executable, str(script), "--help"], capture_output=True, text=True)
                for opt in (t for t in argv[2:] if t.startswith("--")):
                    assert opt in r.stdout, f"{shlex.join(argv)}: {opt} is not an option of {argv[1]}"
            checked += 1
            continue
        prog = [railtwin_cli] if argv[0] == "railtwin" else batch
        sub = argv[1] if len(argv) > 1 and not argv[1].startswith(("-", "<")) else None
        if sub is None:
            continue
        key = (prog[0], sub)
        if key not in helps:
            r = subprocess.run(prog + [sub, "--help"], capture_output=True, text=True)
            assert r.returncode == 0, f"{shlex.join(argv)}: `{sub} --help` exited {r.returncode}: {r.stderr}"
            helps[key] = r.stdout
        for tok in argv[2:]:
            opt = tok.split("=", 1)[0]
            if opt.startswith("--"):
                assert re.search(re.escape(opt) + r"\b", helps[key]), f"{shlex.join(argv)}: {opt} is not an option of {sub}"
        checked += 1
    assert checked >= 25, checked


def _tracked_files():
    r = subprocess.run(["git", "ls-files"], cwd=REPO, capture_output=True, text=True)
    if r.returncode == 0:
        return [REPO / f for f in r.stdout.splitlines()]
    skip = {".git", "target", ".venv", "dist", "out"}
    return [p for p in REPO.rglob("*") if p.is_file() and not skip & set(p.relative_to(REPO).parts)]


def test_the_readme_links_only_files_of_the_repository():
    links = re.findall(r"\]\(([^)\s]+)\)", README)
    assert links, "no links found in the README"
    for target in links:
        assert not re.match(r"[a-z]+://", target), f"README links outside the repository: {target}"
        path = (REPO / target.split("#", 1)[0]).resolve()
        assert path.is_relative_to(REPO), f"README links outside the repository: {target}"
        assert path.exists(), f"README links a missing file: {target}"


def test_no_tracked_file_points_outside_the_repository():
    # Written split so that this file does not match itself.
    words = ["MODEL" + "_NOTES", "FMU" + "_NOTES", "IDENTIFY" + "_NOTES", "STYLE" + ".md", "../" + "shared", "shared" + "/"]
    hits = []
    for p in _tracked_files():
        try:
            text = p.read_text()
        except (UnicodeDecodeError, OSError):
            continue
        for n, line in enumerate(text.splitlines(), 1):
            hits += [f"{p.relative_to(REPO)}:{n}: {w}" for w in words if w in line]
    assert not hits, "references to files outside the repository:\n" + "\n".join(hits)


if __name__ == "__main__":
    sys.exit(pytest.main([__file__, "-q"]))

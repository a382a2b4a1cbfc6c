"""The README cannot drift from the code: every command of its example blocks runs here as
written, in README order, from an empty directory (with the README's scenario example as
``my.toml``), and must exit 0. The blocks are read from README.md itself: ```text and ```sh
blocks (lines of ``railtwin``, ``.venv/bin/railtwin-batch`` and ``fmpy``; a trailing ``\\``
continues a line, ``#`` starts a comment) and ```python blocks (run with the venv's Python).

Two commands are long as written; the environment makes their inputs small without changing
the command lines: ``RAILTWIN_BENCH_MAX_DISTANCE_M`` cuts every run of ``railtwin bench
--suite``, ``RAILTWIN_SWEEP_DISTANCE_M`` is the default ``--distance`` of
``railtwin-batch sweep``.

The commands quoted inline in the text and tables of the README and of docs/*.md are too
long to run (whole benchmarks, ignored tests, the fuzzer); their subcommands, options,
packages, tests, examples, benches and scripts must exist.

Also here: the README is a front page (fewer than 400 lines); README.md, docs/*.md and
CHANGELOG.md speak in the project's voice (no word of how the work was done); every relative
link of README.md and docs/*.md resolves to a file of the repository (and an anchor to a
heading of it), the README links every page of docs/, and no tracked file points outside the
repository.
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
DOCS = sorted((REPO / "docs").glob("*.md"))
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


def _inline_commands(text: str = README):
    """Inline code spans of a Markdown text (outside fenced blocks) that are commands."""
    prose = re.sub(r"^```.*?^```", "", text, flags=re.S | re.M)
    spans = [" ".join(m.split()) for m in re.findall(r"`([^`]+)`", prose)]
    # "... sweep" in the batch table continues railtwin-batch.
    spans = [("railtwin-batch" + sp[3:]) if sp.startswith("... sweep") else sp for sp in spans]
    return [shlex.split(sp.replace("[", " ").replace("]", " ")) for sp in spans
            if re.match(r"(\S+=\S+ )?(railtwin|\.venv/bin/railtwin-batch|railtwin-batch|cargo|bash"
                        r"|\.venv/bin/python) ", sp)]


def _check_inline_commands(railtwin_cli, cmds):
    """Checks that the subcommands, options, packages, tests, examples, benches and scripts
    of `cmds` exist; returns how many commands were checked."""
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
    return checked


def test_every_inline_readme_command_names_options_that_exist(railtwin_cli):
    """Commands in the README's prose and tables are too long to run in the suite (whole
    benchmarks, the fuzzer, ignored tests): their subcommands, options, packages, tests,
    examples and benches must exist."""
    cmds = _inline_commands()
    assert len(cmds) >= 5, cmds
    assert _check_inline_commands(railtwin_cli, cmds) >= 5


# The pages that reproduce the README's measured results; each quotes the commands that do.
MEASURED_PAGES = ("verification.md", "paper.md", "speed.md", "batch.md", "identify.md", "fmu.md")


def test_every_inline_docs_command_names_options_that_exist(railtwin_cli):
    """The same check for the commands quoted in docs/*.md, where the README's measured
    results are reproduced: every such page quotes its commands, and they exist."""
    names = {p.name for p in DOCS}
    missing = [n for n in MEASURED_PAGES if n not in names]
    assert not missing, f"docs pages missing: {missing}"
    total = 0
    for page in DOCS:
        cmds = _inline_commands(page.read_text())
        if page.name in MEASURED_PAGES:
            assert cmds, f"docs/{page.name} quotes no command that reproduces its results"
        try:
            total += _check_inline_commands(railtwin_cli, cmds)
        except AssertionError as e:
            raise AssertionError(f"docs/{page.name}: {e}") from None
    assert total >= 40, total


def test_the_readme_is_a_front_page():
    n = len(README.splitlines())
    assert n < 400, f"README.md has {n} lines: move the long material into docs/"


# Words of a work log, not of the project; each spelled with a character class so that this
# pattern is not itself a hit of a search of the tree for them.
SESSION_WORDS = re.compile(r"s[e]ssion \d|other s[e]ssions|h[e]lper|this s[e]ssion", re.I)


def test_the_docs_speak_in_the_projects_voice():
    hits = []
    for p in [REPO / "README.md", REPO / "CHANGELOG.md", *DOCS]:
        if not p.is_file():
            continue
        for n, line in enumerate(p.read_text().splitlines(), 1):
            if SESSION_WORDS.search(line):
                hits.append(f"{p.relative_to(REPO)}:{n}: {line.strip()}")
    assert not hits, "words of how the work was done (history goes to CHANGELOG.md, by version):\n" + "\n".join(hits)
    assert (REPO / "CHANGELOG.md").is_file(), "CHANGELOG.md is missing"


def _slug(heading: str) -> str:
    """GitHub's anchor of a Markdown heading."""
    s = re.sub(r"[^\w\- ]", "", heading.strip().lower())
    return s.replace(" ", "-")


def _anchors(path: pathlib.Path):
    text = re.sub(r"^```.*?^```", "", path.read_text(), flags=re.S | re.M)
    seen, out = {}, set()
    for h in re.findall(r"^#{1,6} (.+)$", text, re.M):
        a = _slug(h)
        k = seen.get(a, 0)
        seen[a] = k + 1
        out.add(a if k == 0 else f"{a}-{k}")
    return out


def test_every_relative_link_of_the_readme_and_the_docs_resolves():
    """Every relative link of README.md and docs/*.md names a file of the repository (and,
    with `#anchor`, a heading of it); the README links every page of docs/."""
    bad = []
    for page in [REPO / "README.md", *DOCS]:
        text = re.sub(r"^```.*?^```", "", page.read_text(), flags=re.S | re.M)
        for target in re.findall(r"\]\(([^)\s]+)\)", text):
            if re.match(r"[a-z]+://", target) or target.startswith("mailto:"):
                continue
            where, _, anchor = target.partition("#")
            path = (page.parent / where).resolve() if where else page
            if not path.is_relative_to(REPO) or not path.exists():
                bad.append(f"{page.relative_to(REPO)}: {target}: no such file in the repository")
            elif anchor and path.suffix == ".md" and anchor not in _anchors(path):
                bad.append(f"{page.relative_to(REPO)}: {target}: no heading #{anchor} in {path.relative_to(REPO)}")
    assert not bad, "\n".join(bad)
    linked = set(re.findall(r"\]\(docs/([\w.-]+\.md)", README))
    unlinked = [p.name for p in DOCS if p.name not in linked]
    assert not unlinked, f"docs pages the README does not link: {unlinked}"
    for n in MEASURED_PAGES:
        assert n in linked, f"the README does not link docs/{n}"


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


def _installed_by_scripts():
    """What the test command's scripts install: Debian packages (apt-get install), Rust
    targets (rustup target add), crates (cargo install) and PyPI packages (pip install),
    read from the scripts themselves."""
    names = set()
    for script in ("scripts/test.sh", "scripts/build-fmu.sh", "scripts/wine-setup.sh"):
        text = (REPO / script).read_text()
        for m in re.finditer(r"apt-get install ([^\n|;&}]*)", text):
            names |= {w.strip('"') for w in m.group(1).split()
                      if not w.startswith("-") and w not in (">/dev/null", "\\")}
        names |= {w.strip('"') for w in re.findall(r"rustup target add (\S+)", text)}
        names |= {w.strip('"') for w in re.findall(r"cargo install (\S+)", text)}
        for m in re.finditer(r"pip install -q ([^\n]*)", text):
            names |= {w.strip('"') for w in m.group(1).split()
                      if not w.startswith("-") and not w.startswith("./") and w != "-e"
                      and not w.startswith("python/") and not w.startswith("$")}
    return {n for n in names if re.fullmatch(r"[A-Za-z0-9][\w.+<>=,-]*", n)}


def test_the_readme_states_what_the_test_command_installs_and_what_it_costs():
    names = _installed_by_scripts()
    assert {"gcc-mingw-w64-x86-64", "wine64", "cargo-zigbuild", "ziglang",
            "x86_64-pc-windows-gnu"} <= names, names
    setup = README.split("## Set-up", 1)[1].split("\n## ", 1)[0]
    missing = sorted(n for n in names if n not in setup)
    assert not missing, f"installed by the scripts, not named in the README's set-up: {missing}"
    assert "root" in setup, "the set-up says the test command needs root"
    # the measured wall times and disk use of the two commands, filled in
    for placeholder in ("WALLTIME_MAIN", "WALLTIME_TEST", "DISK_TARGET", "DISK_VENV"):
        assert placeholder not in README, f"{placeholder} not filled in"
    assert re.search(r"\d+ min", setup) and re.search(r"\d+(\.\d+)? GB", setup), setup

#!/usr/bin/env bash
# The test command of the README: installs what it needs on a fresh machine, then runs every
# test (Rust and Python). Exits non-zero on the first failure.
set -euo pipefail
cd "$(dirname "$0")/.."

echo "== formatting and lints"
cargo fmt --all -- --check
# in the release profile: its build scripts and proc macros are then those of the test build
# below, compiled once
cargo clippy --workspace --all-targets --locked --release -- -D warnings

echo "== Python venv (.venv)"
if [ ! -x .venv/bin/python ]; then
    python3 -m venv .venv
fi
if ! .venv/bin/python -c "import fmpy, fmu_manipulation_toolbox, pytest, xdist, numpy" 2>/dev/null; then
    .venv/bin/pip install -q fmpy fmu-manipulation-toolbox pytest pytest-xdist numpy
fi
# railtwin-batch (python/): validate-paper and sweeps on Dask; tests in tests/python/test_sweep.py etc.
if ! .venv/bin/python -c "import railtwin_batch, distributed, pandas, matplotlib, tqdm" 2>/dev/null; then
    .venv/bin/pip install -q -e python/
fi

# The cargo builds below and maturin's build of the bindings see the same pyo3 settings (those
# maturin sets), so pyo3 is compiled once, not once for cargo and again for maturin.
export PYO3_PYTHON="$PWD/.venv/bin/python3" PYO3_BUILD_EXTENSION_MODULE=1
PYO3_ENVIRONMENT_SIGNATURE=$(.venv/bin/python3 -c 'import sys; i = sys.implementation.name; v = sys.version_info; print(f"{i}-{v[0]}.{v[1]}-{64 if sys.maxsize > 2**32 else 32}bit")')
export PYO3_ENVIRONMENT_SIGNATURE

echo "== Rust tests: build (and the railtwin binary, which packages the FMU below)"
cargo test --workspace --locked --release --no-run

echo "== FMU (Linux glibc 2.17 and Windows builds, packaged to dist/railtwin.fmu and dist/railtwin-fmi3.fmu)"
RAILTWIN_BIN=./target/release/railtwin bash scripts/build-fmu.sh dist/railtwin.fmu dist/railtwin-fmi3.fmu

echo "== Windows under Wine (test host, shim, prefix; tests/python/test_fmu_windows.py)"
bash scripts/wine-setup.sh

echo "== Chromium (headless, for tests/python/test_report_html.py)"
if ! command -v chromium >/dev/null 2>&1; then
    export DEBIAN_FRONTEND=noninteractive
    { apt-get install -y -q --no-install-recommends chromium >/dev/null \
        || { apt-get update -q >/dev/null && apt-get install -y -q --no-install-recommends chromium >/dev/null; }; } \
        || echo "chromium could not be installed (apt-get failed; it needs root): the report's browser test will be skipped"
fi

echo "== Rust tests"
cargo test --workspace --locked --release

echo "== Python bindings (crates/railtwin-py, the module railtwin, built by maturin)"
# Always reinstalled: cargo rebuilds what changed. Here that is 40-80 s (measured on the
# shared 2-core machine): pyo3 and numpy the first time, and railtwin-py with some of the
# railtwin crates, which cargo rebuilds for maturin after the workspace build above (their
# fingerprints differ); a second install in a row takes about 5 s.
if ! .venv/bin/python -c "import maturin" 2>/dev/null; then
    .venv/bin/pip install -q "maturin>=1.16,<2"
fi
t0=$(date +%s)
# maturin (the build backend) runs from the venv's bin
PATH="$PWD/.venv/bin:$PATH" .venv/bin/pip install -q --no-build-isolation ./crates/railtwin-py
echo "built and installed the bindings in $(( $(date +%s) - t0 )) s"

echo "== Python tests (tests/python, two worker processes, each test file on one of them)"
set +e
.venv/bin/python -m pytest -q --durations=15 -n 2 --dist loadfile tests/python
rc=$?
set -e
if [ "$rc" -eq 5 ]; then
    echo "error: pytest collected no tests in tests/python" >&2
    exit 1
fi
exit "$rc"

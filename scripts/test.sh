#!/usr/bin/env bash
# The test command of the README: installs what it needs on a fresh machine, then runs every
# test (Rust and Python). Exits non-zero on the first failure.
set -euo pipefail
cd "$(dirname "$0")/.."

echo "== formatting and lints"
cargo fmt --all -- --check
cargo clippy --workspace --all-targets --locked -- -D warnings

echo "== Rust tests"
cargo test --workspace --locked --release

echo "== Python tests (railtwin-batch: the FMU through fmpy and Dask)"
# The packaged FMU the tests load (RAILTWIN_FMU overrides); build-fmu.sh makes .venv too.
scripts/build-fmu.sh dist/railtwin.fmu
if ! .venv/bin/python -c "import railtwin_batch, fmpy, distributed, pandas, matplotlib, tqdm, pytest" 2>/dev/null; then
    echo "== installing railtwin-batch (pip install -e python/) and pytest into .venv"
    .venv/bin/pip install -q -e python/ pytest
fi
.venv/bin/python -m pytest tests/python -q

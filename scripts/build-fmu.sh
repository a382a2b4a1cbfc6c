#!/usr/bin/env bash
# Builds the railtwin FMU so that it loads on Linux with glibc 2.17 or newer, and packages it.
#
#   scripts/build-fmu.sh [OUT]      (default OUT: dist/railtwin.fmu)
#
# Installs what it needs, idempotently: the zig toolchain from PyPI (`ziglang`, into the repo's
# venv .venv) and cargo-zigbuild (crates.io). Then
#   cargo zigbuild --release --target x86_64-unknown-linux-gnu.2.17 -p railtwin-fmu
# links the cdylib against glibc 2.17 symbol versions (docs/fmu.md, Packaging), and `railtwin fmu`
# zips modelDescription.xml, binaries/linux64/railtwin.so and documentation/index.html.
set -euo pipefail
cd "$(dirname "$0")/.."
OUT=${1:-dist/railtwin.fmu}

if [ ! -x .venv/bin/python ]; then
    python3 -m venv .venv
fi
if ! .venv/bin/python -c "import ziglang" 2>/dev/null; then
    echo "== installing ziglang into .venv"
    .venv/bin/pip install -q ziglang
fi
if ! command -v cargo-zigbuild >/dev/null 2>&1; then
    echo "== installing cargo-zigbuild"
    cargo install cargo-zigbuild --locked
fi
# cargo-zigbuild runs zig as `python3 -m ziglang` when no `zig` is on PATH: use the venv's.
export PATH="$PWD/.venv/bin:$PATH"

echo "== building railtwin-fmu for glibc 2.17"
# The shipped binary carries no debug info or symbol table beyond the exported fmi2* functions
# (7 MB -> about 1 MB: hosts unzip it on every load). Panics are caught and logged by message.
CARGO_PROFILE_RELEASE_DEBUG=0 CARGO_PROFILE_RELEASE_STRIP=symbols \
    cargo zigbuild --release --locked --target x86_64-unknown-linux-gnu.2.17 -p railtwin-fmu
cargo build --release --locked -p railtwin-cli
./target/release/railtwin fmu --out "$OUT" \
    --binary target/x86_64-unknown-linux-gnu/release/librailtwin_fmu.so

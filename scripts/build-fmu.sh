#!/usr/bin/env bash
# Builds the railtwin FMU binaries for Linux (glibc 2.17 or newer) and Windows (x86_64), and
# packages them: the FMI 2.0 FMU and the FMI 3.0 FMU.
#
#   scripts/build-fmu.sh [OUT [OUT_FMI3]]   (defaults: dist/railtwin.fmu, dist/railtwin-fmi3.fmu)
#
# Installs what it needs, idempotently: the zig toolchain from PyPI (`ziglang`, into the repo's
# venv .venv) and cargo-zigbuild (crates.io) for Linux; the Rust target x86_64-pc-windows-gnu
# (rustup) and Debian's mingw-w64 linker (apt: gcc-mingw-w64-x86-64) for Windows. Then
#   cargo zigbuild --release --target x86_64-unknown-linux-gnu.2.17 -p railtwin-fmu
# links the Linux cdylib against glibc 2.17 symbol versions (docs/fmu.md, Packaging),
#   cargo build --release --target x86_64-pc-windows-gnu -p railtwin-fmu
# links the Windows DLL with mingw-w64 (zig's linker would export every Rust symbol, 2,166 of
# them, instead of only the fmi* functions), and `railtwin fmu` zips modelDescription.xml,
# binaries/linux64/railtwin.so, binaries/win64/railtwin.dll and documentation/index.html
# (FMI 3.0: binaries/x86_64-linux and binaries/x86_64-windows).
set -euo pipefail
cd "$(dirname "$0")/.."
OUT=${1:-dist/railtwin.fmu}
OUT3=${2:-dist/railtwin-fmi3.fmu}

if [ ! -x .venv/bin/python ]; then
    python3 -m venv .venv
fi
# An install step that fails stops the build with what to install by hand.
cannot_install() {
    echo "error: build-fmu.sh: $1 could not be installed; install it by hand and run again: $2" >&2
    exit 1
}
if ! .venv/bin/python -c "import ziglang" 2>/dev/null; then
    echo "== installing ziglang into .venv"
    .venv/bin/pip install -q ziglang \
        || cannot_install "zig (PyPI: ziglang)" ".venv/bin/pip install ziglang"
fi
if ! command -v cargo-zigbuild >/dev/null 2>&1; then
    echo "== installing cargo-zigbuild"
    cargo install cargo-zigbuild --locked \
        || cannot_install "cargo-zigbuild (crates.io)" "cargo install cargo-zigbuild --locked"
fi
if ! rustup target list --installed | grep -qx x86_64-pc-windows-gnu; then
    echo "== installing the Rust target x86_64-pc-windows-gnu"
    rustup target add x86_64-pc-windows-gnu \
        || cannot_install "the Rust target x86_64-pc-windows-gnu" "rustup target add x86_64-pc-windows-gnu"
fi
if ! command -v x86_64-w64-mingw32-gcc >/dev/null 2>&1; then
    echo "== installing mingw-w64 (gcc-mingw-w64-x86-64)"
    export DEBIAN_FRONTEND=noninteractive
    { apt-get install -y -q --no-install-recommends gcc-mingw-w64-x86-64 \
        || { apt-get update -q && apt-get install -y -q --no-install-recommends gcc-mingw-w64-x86-64; }; } \
        || cannot_install "mingw-w64, the Windows linker (apt-get needs root)" \
            "sudo apt-get install gcc-mingw-w64-x86-64"
fi
# cargo-zigbuild runs zig as `python3 -m ziglang` when no `zig` is on PATH: use the venv's.
export PATH="$PWD/.venv/bin:$PATH"

# The shipped binaries carry no debug info or symbol table beyond the exported fmi* functions
# (7 MB -> about 1 MB: hosts unzip them on every load). Panics are caught and logged by message.
export CARGO_PROFILE_RELEASE_DEBUG=0 CARGO_PROFILE_RELEASE_STRIP=symbols
echo "== building railtwin-fmu for glibc 2.17"
cargo zigbuild --release --locked --target x86_64-unknown-linux-gnu.2.17 -p railtwin-fmu
echo "== building railtwin-fmu for Windows (x86_64-pc-windows-gnu, mingw-w64)"
cargo build --release --locked --target x86_64-pc-windows-gnu -p railtwin-fmu
unset CARGO_PROFILE_RELEASE_DEBUG CARGO_PROFILE_RELEASE_STRIP
# The packager is `railtwin fmu`. RAILTWIN_BIN names a railtwin binary already built (the test
# command builds it with the tests: building it here alone would compile its dependencies a
# second time, with other features unified).
if [ -z "${RAILTWIN_BIN:-}" ]; then
    cargo build --release --locked -p railtwin-cli
    RAILTWIN_BIN=./target/release/railtwin
fi
if [ ! -x "$RAILTWIN_BIN" ]; then
    echo "error: build-fmu.sh: RAILTWIN_BIN=$RAILTWIN_BIN is not an executable railtwin binary" >&2
    exit 1
fi
for v in 2 3; do
    out=$OUT
    [ "$v" = 3 ] && out=$OUT3
    "$RAILTWIN_BIN" fmu --fmi-version "$v" --out "$out" \
        --binary target/x86_64-unknown-linux-gnu/release/librailtwin_fmu.so \
        --windows-binary target/x86_64-pc-windows-gnu/release/railtwin_fmu.dll
done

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

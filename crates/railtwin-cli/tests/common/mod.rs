//! What the CLI integration tests share: running the real `railtwin` binary.

use std::path::Path;
use std::process::{Command, Output};

/// Runs `railtwin` with `args` in `dir` and returns its exit status and output.
pub fn railtwin(args: &[&str], dir: &Path) -> Output {
    Command::new(env!("CARGO_BIN_EXE_railtwin"))
        .args(args)
        .current_dir(dir)
        .output()
        .expect("the railtwin binary runs")
}

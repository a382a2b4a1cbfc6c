//! `railtwin verify`: the model's analytic and convergence checks, as a pass/fail table.

use clap::Args;
use railtwin_model::verify;

use crate::CliError;

/// Arguments of `railtwin verify`.
#[derive(Debug, Args)]
#[command(
    after_help = "Each check compares the model with an independent reference: a closed-form \
solution (Newmark on a single-DOF oscillator, the Winkler beam), a second method (the transfer-matrix \
solution of the discretely supported rail, the printed coefficients of Eqs. 1-10), or the order of \
convergence that theory predicts. Exits with code 1 if any check fails."
)]
pub struct VerifyArgs {}

/// Runs every check and prints the table; an error if one fails.
pub fn run(_args: VerifyArgs) -> Result<(), CliError> {
    let checks = verify::all_checks();
    println!(
        "{:<46} {:>15} {:>15} {:>10} {:>8}  result",
        "check", "value", "reference", "error", "tol"
    );
    for c in &checks {
        println!(
            "{:<46} {:>15.8e} {:>15.8e} {:>10.2e} {:>8.1e}  {}",
            c.name,
            c.value,
            c.reference,
            c.error,
            c.tolerance,
            if c.passed() { "pass" } else { "FAIL" }
        );
        println!("    {}", c.what);
    }
    let failed: Vec<&str> = checks
        .iter()
        .filter(|c| !c.passed())
        .map(|c| c.name)
        .collect();
    println!(
        "{} passed, {} failed",
        checks.len() - failed.len(),
        failed.len()
    );
    if failed.is_empty() {
        Ok(())
    } else {
        Err(CliError::Other(format!(
            "checks failed: {}",
            failed.join(", ")
        )))
    }
}

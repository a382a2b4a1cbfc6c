//! The library behind the `railtwin` command line: every command and the pieces they share
//! (reading scenario files, the time-history columns, the run loop, the errors and their exit
//! codes). The binary (`main.rs`) only parses the arguments; the Python bindings
//! (`crates/railtwin-py`) call the same functions, so a scenario, a run or a bad input gives
//! the same result and the same message in both.

pub mod atomic_file;
pub mod bench_suite;
pub mod cli_error;
pub mod cmd_bench;
pub mod cmd_fmu;
pub mod cmd_identify;
pub mod cmd_identify_line;
pub mod cmd_identify_line_follow;
pub mod cmd_monitor;
pub mod cmd_paper;
pub mod cmd_profile;
pub mod cmd_simulate;
pub mod cmd_synth;
pub mod cmd_verify;
pub mod history;
pub mod outputs;
pub mod plots;
pub mod report_html;
pub mod runner;
pub mod sample;
pub mod scenario_file;
pub mod summary;

pub use cli_error::CliError;

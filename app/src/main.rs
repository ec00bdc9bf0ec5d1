//! quakesway: what happens to people in a room during a strong earthquake.
//!
//! With no arguments it opens the scenario editor; the subcommands are the
//! headless command line. Exit codes: 0 success, 2 invalid input, 1 any
//! other failure.

use std::process::ExitCode;

use clap::Parser as _;
use quakesway_app::cli;

fn main() -> ExitCode {
    let cli = cli::Cli::parse();
    match cli::run(cli) {
        Ok(()) => ExitCode::SUCCESS,
        Err(err) => {
            eprintln!("error: {err:#}");
            ExitCode::from(cli::exit_code(&err))
        }
    }
}
